// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Internal interface of the corner fit (used by corner_fit.cpp and by the module's tests).
#ifndef OPENCV_SUBPIX_CORNER_FIT_HPP
#define OPENCV_SUBPIX_CORNER_FIT_HPP

#include <vector>
#include "corner_model.hpp"

namespace cv { namespace subpix {

//! Gray values of one window; pixel coordinates relative to the window centre (an image pixel).
struct WindowData
{
    Point center;
    int halfW = 0, halfH = 0, stride = 0;
    std::vector<float> buf;           // (2w+3)x(2h+3) gray values incl. a 1-pixel rim, NaN outside
    std::vector<float> u, v, val;     // the pixels the fit uses
    std::vector<float> cu, cv, cval;  // those with even u and v (the coarse stage)
    bool clipped = false;             // some pixels were outside the image or not finite

    //! false when too few pixels are usable (less than half of the window or 25 pixels)
    bool load(const Mat& img, Point2d corner, Size win, Size zeroZone);
    //! gray value at (i, j), |i| <= halfW + 1, |j| <= halfH + 1
    const float* row(int j) const { return buf.data() + (size_t)(j + halfH + 1) * stride + (halfW + 1); }
    float at(int i, int j) const { return row(j)[i]; }
};

//! Points and weights of the quadrature over a pixel's area (one point at the centre when n = 1).
struct PixelQuadrature
{
    std::vector<Point2d> offsets;
    std::vector<double> weights;
    void set(int n);
};

struct FitSettings
{
    CornerModelParams params;
    int maxIters = 100;
    double eps = 0;
    double maxShift = 7.5;
    double minContrast = 0;
};

struct CornerFit
{
    int status = CORNER_OUTSIDE;
    int iterations = 0;
    double x = 0, y = 0;  // refined corner, window coordinates
    double rmse = -1, sigma = 0, alpha = 0, beta = 0, gain = 0, offset = 0;
    double covXX = 0, covXY = 0, covYY = 0;
    double curvA = 0, curvB = 0;
};


//! initial parameters (paper Sec. 3.2): corner from the gradients near offset (cornerSubPix's
//! normal equations, one step), edge angles from the gradient orientations, sigma given,
//! gain/offset from the gray levels; false for no two edge directions
bool initialiseCorner(const WindowData& w, Point2d offset, double initialSigma, double* p);

struct StageData;  // scratch buffers of the fit (corner_fit.cpp)

//! Levenberg–Marquardt fit of one window, corner starting at offset (window coordinates)
void fitCorner(const WindowData& w, Point2d offset, const FitSettings& s, CornerFit& out, StageData& scratch);

inline void PixelQuadrature::set(int n)
{
    n = std::max(1, std::min(n, 4));
    offsets.clear(); weights.clear();
    if (n == 1)
    {
        offsets.push_back(Point2d(0, 0)); weights.push_back(1.0);
        return;
    }
    const double* x; const double* wt;
    gaussLegendre(n, x, wt);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
        {
            offsets.push_back(Point2d(0.5 * x[i], 0.5 * x[j]));
            weights.push_back(0.25 * wt[i] * wt[j]);
        }
}

//! model value kappa + lambda * C_f at pixel (u, v) and its Jacobian J[0..NPARAMS) (parameter order P_*)
inline double modelAt(const CornerFrame& f, const PixelQuadrature& quad, double u, double v, double* J)
{
    // pixel value = kappa + lambda * (area average of C_f over the pixel)
    double C = 0, dC[NGEOM] = {0};
    for (size_t q = 0; q < quad.weights.size(); q++)
    {
        double d[NGEOM];
        const double w = quad.weights[q];
        C += w * f.eval(u + quad.offsets[q].x, v + quad.offsets[q].y, d);
        for (int i = 0; i < NGEOM; i++) dC[i] += w * d[i];
    }
    const double lambda = f.p[P_GAIN];
    for (int i = 0; i < NGEOM; i++) J[i] = lambda * dC[i];
    J[P_GAIN] = C;
    J[P_OFFSET] = 1;
    return f.p[P_OFFSET] + lambda * C;
}

}} // namespace cv::subpix

#endif

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The stages of the corner fit (corner_normal.cpp, corner_stage.cpp): the normal equations of the
// model over a stage's pixels, the parameters a stage frees, and the fit's schedule.
#ifndef OPENCV_SUBPIX_CORNER_STAGE_HPP
#define OPENCV_SUBPIX_CORNER_STAGE_HPP

#include <Eigen/Dense>
#include "corner_fit.hpp"
#include "model_kernel.hpp"

namespace cv { namespace subpix {

typedef Eigen::Matrix<double, NPARAMS, NPARAMS> MatP;
typedef Eigen::Matrix<double, NPARAMS, 1> VecP;

//! Accumulated normal equations of one model evaluation over the window.
struct Normal
{
    MatP A;       // J^T J
    VecP g;       // J^T r, r = model - data
    double cost;  // sum r^2 (with censored pixels: + their terms, accumulateCensored)
    double rss;   // sum r^2 over the uncensored pixels
    int n;        // the uncensored pixels
    //! residual variance with k free parameters (of the uncensored pixels)
    double variance(int k) const { return rss / std::max(1, n - k); }
};

//! the pixels one stage of the fit uses (pointers into the WindowData) and the fit's scratch buffers
struct StageData
{
    const float* u = 0;
    const float* v = 0;
    const float* val = 0;
    int n = 0;
    CensoredSet x = kNoCensoredPixels;  // the censored pixels (WindowData::censor)
    bool coarse = false;                 // the pixels are the coarse grid
    // the quadrature path's pixel averages, and the kernels' scratch
    std::vector<float> C, dC[NGEOM];
    BatchWorkspace ws;

    //! the pixel quadrature of q x q points (set once for the corners this scratch serves)
    const PixelQuadrature& quadrature(int q)
    {
        if (q != quadN) { quad.set(q); quadN = q; }
        return quad;
    }

    //! all pixels of the window, or the coarse grid
    void select(const WindowData& w, bool coarseGrid)
    {
        const PixelSet px = w.fitPixels(coarseGrid);
        u = px.u; v = px.v; val = px.g; n = px.n;
        x = w.censoredPixels(coarseGrid);
        coarse = coarseGrid;
    }

private:
    PixelQuadrature quad;
    int quadN = 0;
};

//! the parameters a stage of the fit frees (bit i: parameter i); the others are held
enum : unsigned
{
    FREE_STRAIGHT = ((1u << NPARAMS) - 1) & ~((1u << P_CURV_A) | (1u << P_CURV_B) | (1u << P_OFFSET_U) |
                                             (1u << P_OFFSET_V) | (1u << P_GAIN_U) | (1u << P_GAIN_V)),
    FREE_CURVED = (1u << P_CURV_A) | (1u << P_CURV_B),
    FREE_OFFSET_PLANE = (1u << P_OFFSET_U) | (1u << P_OFFSET_V),
    FREE_GAIN_PLANE = (1u << P_GAIN_U) | (1u << P_GAIN_V),
    FREE_PLANES = FREE_OFFSET_PLANE | FREE_GAIN_PLANE
};

inline int freeCount(unsigned free)
{
    int n = 0;
    for (int i = 0; i < NPARAMS; i++) n += (free >> i) & 1;
    return n;
}

/** normal equations of the model f over the stage's pixels (the kernel chosen for this CPU), with
the censored pixels' terms: the curvature columns when curved, those of the illumination planes when planes */
void accumulate(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, bool curved, bool planes);

inline void accumulate(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, unsigned free)
{
    accumulate(f, quad, sd, ne, (free & FREE_CURVED) != 0, (free & FREE_PLANES) != 0);
}

//! the lags (dx, dy) of the noise's autocovariance: half of those within kNoiseLag px (max norm) on
//! the grid (dy > 0, or dy = 0 and dx > 0; the others are their opposites) after lag 0: 40, for JPEG,
//! which correlates the noise across its 8x8 blocks (doc/results/thresholds.md)
constexpr int kNoiseLag = 4;
constexpr int kNoiseLags = 1 + (2 * kNoiseLag + 1) * (2 * kNoiseLag + 1) / 2;
//! the lags within this many px (max norm) each have their own covariance (12: demosaicing's and
//! sharpening's reach); those beyond share one per ring (max norm 3, 4): pooled pairs keep the
//! estimate's sampling variance near that of the 12
constexpr int kNoiseLagOwn = 2;
//! noise sigmas from a censored level within which a pixel's reading is a truncated sample, left out
//! of the autocovariance's moments (at 2 sigmas 2.3 % of the readings are cut: their bias is small)
constexpr double kTruncationSigmas = 2;

//! the noise's autocovariance over a window (stationary across it), with the position's sums it enters
struct NoiseLags
{
    double c[kNoiseLags];       // c_l: the noise's covariance of two pixels at lag +-l (c_0 its variance; gray levels^2)
    double s = 0;               // its low-frequency density within kNoiseLagOwn, c_0 + 2 sum_{0<|l|<=2} c_l: the variance a smooth sum of pixels sees
    Matx22d S[kNoiseLags];      // Z^T E_l Z, z_a the position's move per unit residual at pixel a
    double sampling = 0;        // v: the relative sampling variance of the position's noise density tr(S_0^-1 C) / 2 (white noise; from the pairs' counts)
    //! the sandwich A^-1 J^T Sigma J A^-1 of the least-squares position with Sigma = sum_l c_l E_l,
    //! times 1 + v: an estimate t' of the position's noise density t with relative variance v makes
    //! E[e^T C^-1 e] = 2 E[t / t'] ~= 2 (1 + v)
    Matx22d positionCovariance() const;
};

/** The noise's autocovariance (JPEG, demosaicing and sharpening correlate neighbouring pixels) at the
fit's parameters f over the stage's pixels (all of the window's, sd) with ne's A = J^T J on the free
parameters, estimated without bias from the residual's: the residual is the noise less its projection
on the model (H the hat matrix), which a plain autocorrelation would read as a negative correlation
along the edges. linearised: from the residual (I - H) r of the linearised fit with all the free
parameters, where f is not their optimum (the light test's point, the fit without the planes it tests);
else from r itself (the fit's own residual, with whatever misfit it keeps). False where it cannot be
computed. */
bool noiseLags(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, const WindowData& w, const Normal& ne,
               unsigned free, bool linearised, NoiseLags& out);

//! the fit's schedule for one corner type from the initial parameters p0 (coarse stage, final
//! step, curved edges, covariance); offset: the caller's corner (the maxShift bound)
void fitModel(const WindowData& w, Point2d offset, const FitSettings& s, int shape, const double* p0, CornerFit& out,
              StageData& scratch);

}} // namespace cv::subpix

#endif

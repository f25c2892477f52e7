// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The blurred straight edge of a quadrilateral (cornerSubPixQuad): value and derivatives in one place.
#ifndef OPENCV_SUBPIX_QUAD_MODEL_HPP
#define OPENCV_SUBPIX_QUAD_MODEL_HPP

#include <cmath>
#include "model_math.hpp"

namespace cv { namespace subpix {

/** The gray level of the edge from corner a to corner b at pixel p, for a region of level
kappa + lambda inside (on the side `inside` = +1: left of a -> b in image coordinates, -1: right)
against kappa - lambda outside, blurred by a Gaussian of sigma px:
    I(p) = kappa + lambda (2 Phi(s / sigma) - 1),  s = inside (e x (p - a)) / |e|,  e = b - a,
s the signed distance of p to the line (> 0 inside). Far from the corners (the other edges more
than 3 sigma away) this is the exact blurred half-plane; the box of the pixel adds its variance
1/12 to sigma^2 (the projection of a unit box on any normal: symmetric, so it does not move the edge). */
struct EdgeSample
{
    double value;
    double s;                   // signed distance (px)
    double da[2], db[2];        // dI / d(a.x, a.y), dI / d(b.x, b.y)
    double dsigma, dkappa, dlambda;
};

//! the line of an edge from a to b: what every pixel of its band shares
struct EdgeLine
{
    double ax, ay, bx, by, ex, ey, L2, L;
    EdgeLine(double ax_, double ay_, double bx_, double by_)
        : ax(ax_), ay(ay_), bx(bx_), by(by_), ex(bx_ - ax_), ey(by_ - ay_), L2(ex * ex + ey * ey), L(std::sqrt(L2)) {}
    //! signed distance of (px, py) to the line, > 0 on the side `inside` (as EdgeSample::s)
    double distance(double px, double py, double inside) const { return inside * (ex * (py - ay) - ey * (px - ax)) / L; }
};

inline EdgeSample edgeSample(double px, double py, const EdgeLine& l, double inside, double sigma, double kappa, double lambda)
{
    EdgeSample o;
    const double ax = l.ax, ay = l.ay, bx = l.bx, by = l.by, ex = l.ex, ey = l.ey, L2 = l.L2, L = l.L;
    const double qx = px - ax, qy = py - ay;   // p - a
    const double rx = bx - px, ry = by - py;   // b - p
    o.s = l.distance(px, py, inside);
    // (Phi and its density from one exponential, as the corner model's kernels: 3e-7 of the contrast)
    double pdf;
    const double z = o.s / sigma, cdf2 = 2 * mathCdfPdf(z, pdf) - 1;
    o.value = kappa + lambda * cdf2;
    const double dIds = 2 * lambda * pdf / sigma;
    // ds/db = inside (q_y, -q_x) / L - s e / L^2;  ds/da = inside (r_y, -r_x) / L + s e / L^2
    // (moving both corners by d moves the line by d: ds/da + ds/db = -inside (e_y, -e_x) / L)
    const double sL2 = o.s / L2;
    o.db[0] = dIds * (inside * qy / L - sL2 * ex);
    o.db[1] = dIds * (-inside * qx / L - sL2 * ey);
    o.da[0] = dIds * (inside * ry / L + sL2 * ex);
    o.da[1] = dIds * (-inside * rx / L + sL2 * ey);
    o.dsigma = -dIds * z;
    o.dkappa = 1;
    o.dlambda = cdf2;
    return o;
}

}} // namespace cv::subpix

#endif

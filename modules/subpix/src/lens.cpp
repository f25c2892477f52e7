// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Lens (the camera models of cv::projectPoints and cv::fisheye) and the straightened frame of a window.
#include "precomp.hpp"
#include "lens.hpp"

namespace cv { namespace subpix {

namespace {
//! the inversion of the distortion stops when a step, or the distance of the point it found from
//! the pixel's, is below this (normalised units, ~1e-11 px; the rounding of the model is ~1e-16)
constexpr double kInverseTol = 1e-14;
//! and gives up (no ray) after this many steps (each halved at most kInverseHalvings times), or
//! when the point it found is farther than kInverseResidual from the pixel's normalised point
constexpr int kInverseIters = 50;
constexpr int kInverseHalvings = 12;
constexpr double kInverseResidual = 1e-10;
//! the frame's Jacobians by central differences with this step (px); any invertible affine map
//! would do (toImage inverts toFrame exactly), this one makes the frame unit the pixel
constexpr double kFrameStep = 0.01;
} // namespace

Lens::Lens(InputArray _K, InputArray _dist, bool fisheye, const char* fn)
{
    const std::string f(fn);
    Mat K = _K.getMat(), D = _dist.getMat();
    if (K.empty() || K.total() != 9 || K.channels() != 1 || (K.depth() != CV_32F && K.depth() != CV_64F))
        CV_Error(Error::StsBadArg, f + ": the camera matrix must be a 3x3 CV_32F or CV_64F matrix");
    Matx33d k;
    Mat km(3, 3, CV_64F, k.val);
    K.reshape(1, 3).convertTo(km, CV_64F);
    if (!checkRange(Mat(k)) || !(k(0, 0) > 0) || !(k(1, 1) > 0) || k(1, 0) != 0 || k(2, 0) != 0 || k(2, 1) != 0 ||
        std::abs(k(2, 2) - 1) > 1e-12)
        CV_Error(Error::StsBadArg, f + ": the camera matrix must be finite, [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0");
    fx_ = k(0, 0); skew_ = k(0, 1); cx_ = k(0, 2); fy_ = k(1, 1); cy_ = k(1, 2);
    fisheye_ = fisheye;
    const int n = D.empty() ? 0 : (int)D.total() * D.channels();
    if (!D.empty() && (!(D.isContinuous() || D.rows == 1 || D.cols == 1) || (D.depth() != CV_32F && D.depth() != CV_64F)))
        CV_Error(Error::StsBadArg, f + ": the distortion coefficients must be a CV_32F or CV_64F vector");
    if (fisheye ? n != 4 : !(n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14))
        CV_Error(Error::StsBadArg, fisheye ? f + ": cv::fisheye needs 4 distortion coefficients (k1, k2, k3, k4)"
                                           : f + ": the distortion coefficients must be 0, 4, 5, 8, 12 or 14 values");
    if (n > 0)
    {
        Mat d;
        D.reshape(1, 1).convertTo(d, CV_64F);
        if (!checkRange(d))
            CV_Error(Error::StsBadArg, f + ": the distortion coefficients must be finite");
        // 14: cv::calibrateCamera's full vector; the tilted sensor (tauX, tauY) must be 0
        if (n == 14 && (d.at<double>(12) != 0 || d.at<double>(13) != 0))
            CV_Error(Error::StsBadArg, f + ": a tilted sensor (tauX, tauY of the 14 coefficients not 0) is not supported");
        for (int i = 0; i < std::min(n, 12); i++) { k_[i] = d.at<double>(i); distorted_ = distorted_ || k_[i] != 0; }
    }
    distorted_ = distorted_ || fisheye;  // an equidistant fisheye bends lines even with k = 0
}

Vec2d Lens::distort(const Vec2d& x, Matx22d* J) const
{
    const double* k = k_;
    const double r2 = x[0] * x[0] + x[1] * x[1];
    // radial factor (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6), then the
    // tangential (p1, p2) and thin-prism (s1..s4) terms
    const double num = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4])), den = 1 + r2 * (k[5] + r2 * (k[6] + r2 * k[7]));
    const double rad = num / den;
    const double xy = x[0] * x[1];
    const Vec2d xd(x[0] * rad + 2 * k[2] * xy + k[3] * (r2 + 2 * x[0] * x[0]) + r2 * (k[8] + r2 * k[9]),
                   x[1] * rad + k[2] * (r2 + 2 * x[1] * x[1]) + 2 * k[3] * xy + r2 * (k[10] + r2 * k[11]));
    if (J)
    {
        const double dnum = k[0] + r2 * (2 * k[1] + 3 * r2 * k[4]), dden = k[5] + r2 * (2 * k[6] + 3 * r2 * k[7]);
        const double drad = (dnum * den - num * dden) / (den * den);  // d rad / d r^2
        const double px = k[8] + 2 * r2 * k[9], py = k[10] + 2 * r2 * k[11];  // d prism / d r^2
        (*J)(0, 0) = rad + 2 * x[0] * x[0] * drad + 2 * k[2] * x[1] + 6 * k[3] * x[0] + 2 * x[0] * px;
        (*J)(0, 1) = 2 * x[0] * x[1] * drad + 2 * k[2] * x[0] + 2 * k[3] * x[1] + 2 * x[1] * px;
        (*J)(1, 0) = 2 * x[0] * x[1] * drad + 2 * k[2] * x[0] + 2 * k[3] * x[1] + 2 * x[0] * py;
        (*J)(1, 1) = rad + 2 * x[1] * x[1] * drad + 6 * k[2] * x[1] + 2 * k[3] * x[0] + 2 * x[1] * py;
    }
    return xd;
}

double Lens::thetaD(double t, double* d) const
{
    const double t2 = t * t;
    if (d) *d = 1 + t2 * (3 * k_[0] + t2 * (5 * k_[1] + t2 * (7 * k_[2] + t2 * 9 * k_[3])));
    return t * (1 + t2 * (k_[0] + t2 * (k_[1] + t2 * (k_[2] + t2 * k_[3]))));
}

bool Lens::ray(Point2d pixel, Vec3d& r, const Vec3d* start) const
{
    // normalised (distorted) point of the pixel
    const double yd = (pixel.y - cy_) / fy_, xd = (pixel.x - cx_ - skew_ * yd) / fx_;
    if (fisheye_)
    {
        // theta from theta_d by Newton's method (theta_d is increasing on the lens's field)
        const double td = std::sqrt(xd * xd + yd * yd);
        if (td < 1e-300) { r = Vec3d(0, 0, 1); return true; }
        double t = start && norm(*start) > 0 ? std::atan2(std::sqrt((*start)[0] * (*start)[0] + (*start)[1] * (*start)[1]), (*start)[2]) : td, d = 1;
        for (int it = 0; it < kInverseIters; it++)
        {
            const double step = (thetaD(t, &d) - td) / d;
            if (!(d > 0) || !std::isfinite(step)) return false;
            t -= step;
            if (std::abs(step) < kInverseTol) break;
        }
        if (!(t >= 0 && t < CV_PI) || !(d > 0) || std::abs(thetaD(t, 0) - td) > kInverseResidual) return false;
        const double s = std::sin(t) / td;
        r = Vec3d(xd * s, yd * s, std::cos(t));
        return true;
    }
    if (!distorted_) { r = Vec3d(xd, yd, 1); return true; }
    // the undistorted point by Newton's method from the distorted one (or from the start ray's),
    // each step halved until it brings the point closer (strong distortions fold: beyond the
    // fold no point lands there)
    const Vec2d target(xd, yd);
    Vec2d x = start && (*start)[2] > 0 ? Vec2d((*start)[0] / (*start)[2], (*start)[1] / (*start)[2]) : target;
    Matx22d J, Jn;
    Vec2d e = distort(x, &J) - target;
    double res = norm(e);
    for (int it = 0; it < kInverseIters && res > kInverseTol; it++)
    {
        const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
        if (!(det > 0)) return false;  // on the far side of the fold
        Vec2d step((J(1, 1) * e[0] - J(0, 1) * e[1]) / det, (J(0, 0) * e[1] - J(1, 0) * e[0]) / det);
        Vec2d en = distort(x - step, &Jn) - target;
        for (int h = 0; h < kInverseHalvings && !(norm(en) < res); h++) { step *= 0.5; en = distort(x - step, &Jn) - target; }
        if (!(norm(en) < res)) break;
        x -= step; e = en; J = Jn; res = norm(en);
        if (norm(step) < kInverseTol) break;
    }
    if (!(res <= kInverseResidual) || !(J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0) > 0)) return false;
    r = Vec3d(x[0], x[1], 1);
    return true;
}

bool Lens::project(const Vec3d& r, Point2d& pixel) const
{
    Vec2d xd;
    if (fisheye_)
    {
        const double rho = std::sqrt(r[0] * r[0] + r[1] * r[1]);
        const double t = std::atan2(rho, r[2]);
        if (!(t < CV_PI)) return false;
        const double s = rho > 1e-300 ? thetaD(t, 0) / rho : 0;
        xd = Vec2d(r[0] * s, r[1] * s);
    }
    else
    {
        if (!(r[2] > 0)) return false;
        const Vec2d x(r[0] / r[2], r[1] / r[2]);
        xd = distorted_ ? distort(x, 0) : x;
    }
    pixel = Point2d(fx_ * xd[0] + skew_ * xd[1] + cx_, fy_ * xd[1] + cy_);
    return std::isfinite(pixel.x) && std::isfinite(pixel.y);
}

namespace {
//! J = d map / d x at x by central differences of step kFrameStep; false where map fails
template<typename Map> bool centralJacobian(Map map, Point2d x, Matx22d& J)
{
    Point2d p[4];
    const Point2d d[4] = {Point2d(kFrameStep, 0), Point2d(-kFrameStep, 0), Point2d(0, kFrameStep), Point2d(0, -kFrameStep)};
    for (int i = 0; i < 4; i++)
        if (!map(x + d[i], p[i])) return false;
    J = Matx22d((p[0].x - p[1].x) / (2 * kFrameStep), (p[2].x - p[3].x) / (2 * kFrameStep),
                (p[0].y - p[1].y) / (2 * kFrameStep), (p[2].y - p[3].y) / (2 * kFrameStep));
    return true;
}
} // namespace

bool StraightFrame::set(const Lens& lens, Point2d centre)
{
    lens_ = &lens;
    centre_ = centre;
    Vec3d r0;
    if (!lens.ray(centre, r0)) return false;
    r0 *= 1.0 / norm(r0);
    // rotation whose third row is the centre's ray: the gnomonic projection about it
    const Vec3d a = std::abs(r0[0]) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    Vec3d e1 = a - a.dot(r0) * r0;
    e1 *= 1.0 / norm(e1);
    const Vec3d e2 = r0.cross(e1);
    R_ = Matx33d(e1[0], e1[1], e1[2], e2[0], e2[1], e2[2], r0[0], r0[1], r0[2]);
    // A: the inverse of d(gnomonic)/d(pixel) at the centre (central differences)
    A_ = Ai_ = Matx22d::eye();
    Matx22d J;
    if (!centralJacobian([&](Point2d p, Point2d& g) { return toFrame(p, g); }, centre, J) ||
        !(std::abs(determinant(J)) > 1e-300)) return false;
    Ai_ = J;
    A_ = J.inv();
    return true;
}

bool StraightFrame::toFrame(Point2d pixel, Point2d& s, Vec3d* near) const
{
    Vec3d r;
    if (!lens_->ray(pixel, r, near)) return false;
    if (near) *near = r;
    const Vec3d q = R_ * r;
    if (!(q[2] > 0)) return false;  // more than 90 degrees from the centre's ray
    const Vec2d g = A_ * Vec2d(q[0] / q[2], q[1] / q[2]);
    s = Point2d(g[0], g[1]);
    return true;
}

namespace {
//! value at the odd offset x of the Lagrange cubic through the 4 nodes of the even lattice
//! lo, lo + 2, .., hi nearest to x (f(k): the value at node lo + 2k; at least 4 nodes)
template<typename F> Point2d lagrangeCubic(int x, int lo, int hi, F f)
{
    // nodes x - 3, x - 1, x + 1, x + 3, shifted inside the lattice at its ends
    const int k0 = std::max(0, std::min((x - 3 - lo) / 2, (hi - lo) / 2 - 3));
    Point2d v(0, 0);
    for (int a = 0; a < 4; a++)
    {
        const int xa = lo + 2 * (k0 + a);
        double w = 1;
        for (int b = 0; b < 4; b++)
            if (b != a) w *= double(x - (lo + 2 * (k0 + b))) / double(xa - (lo + 2 * (k0 + b)));
        v += w * f(k0 + a);
    }
    return v;
}
} // namespace

bool StraightFrame::gridToFrame(int hw, int hh, std::vector<Point2d>& s) const
{
    // the lattice: even offsets -2a..2a, -2b..2b covering the window, at least 5 nodes each way
    const int a = std::max((hw + 1) / 2, 2), b = std::max((hh + 1) / 2, 2);
    const int nx = 2 * a + 1, ny = 2 * b + 1;
    std::vector<Point2d> L((size_t)nx * ny);
    Vec3d near(0, 0, 0);
    for (int J = 0; J < ny; J++)
        for (int I = 0; I < nx; I++)
            if (!toFrame(centre_ + Point2d(2 * I - 2 * a, 2 * J - 2 * b), L[(size_t)J * nx + I], &near)) return false;
    // the lattice rows at every column of the window, then every row
    const int W = 2 * hw + 1, H = 2 * hh + 1;
    std::vector<Point2d> rows((size_t)ny * W);
    for (int J = 0; J < ny; J++)
    {
        const Point2d* r = &L[(size_t)J * nx];
        for (int i = -hw; i <= hw; i++)
            rows[(size_t)J * W + i + hw] = (i & 1) == 0 ? r[(i + 2 * a) / 2]
                                         : lagrangeCubic(i, -2 * a, 2 * a, [&](int k) { return r[k]; });
    }
    s.resize((size_t)W * H);
    for (int j = -hh; j <= hh; j++)
        for (int i = -hw; i <= hw; i++)
            s[(size_t)(j + hh) * W + i + hw] = (j & 1) == 0 ? rows[(size_t)((j + 2 * b) / 2) * W + i + hw]
                                             : lagrangeCubic(j, -2 * b, 2 * b, [&](int k) { return rows[(size_t)k * W + i + hw]; });
    return true;
}

bool StraightFrame::toImage(Point2d s, Point2d& pixel) const
{
    const Vec2d g = Ai_ * Vec2d(s.x, s.y);
    return lens_->project(R_.t() * Vec3d(g[0], g[1], 1), pixel);
}

bool StraightFrame::jacobianToImage(Point2d s, Matx22d& J) const
{
    return centralJacobian([&](Point2d q, Point2d& p) { return toImage(q, p); }, s, J);
}

}} // namespace cv::subpix

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Univariate and bivariate standard normal distribution functions.
#ifndef OPENCV_SUBPIX_NORMAL_CDF_HPP
#define OPENCV_SUBPIX_NORMAL_CDF_HPP

#include <cmath>
#include "opencv2/core.hpp"
#include "model_math.hpp"

namespace cv { namespace subpix {

static const double kInvSqrt2   = 0.70710678118654752440;
static const double kInvSqrt2Pi = 0.39894228040143267794;
static const double kPi         = 3.14159265358979323846;

//! standard normal density
inline double normPdf(double x) { return kInvSqrt2Pi * std::exp(-0.5 * x * x); }
//! standard normal CDF (libm, full precision)
inline double normCdf(double x) { return 0.5 * std::erfc(-x * kInvSqrt2); }

//! log Phi(t) and the inverse Mills ratio phi(t) / Phi(t) of the standard normal distribution
//! (below t = -30, where Phi underflows soon after, their asymptotic forms)
inline void logPhiMills(double t, double& logPhi, double& mills)
{
    const double logSqrt2Pi = 0.91893853320467274;
    if (t < -30)
    {
        logPhi = -0.5 * t * t - std::log(-t) - logSqrt2Pi;
        mills = -t - 1 / t;
        return;
    }
    const double P = 0.5 * std::erfc(-t * 0.70710678118654752);
    logPhi = std::log(P);
    mills = std::exp(-0.5 * t * t - logSqrt2Pi) / P;
}

/** Upper orthant probability L(h, k; rho) = P(X > h, Y > k) of the standard bivariate normal with
correlation rho, for |rho| <= kMaxRho. Drezner–Wesolowsky as refined by Genz (2004):
  L = Phi(-h) Phi(-k) + 1/(2 pi) * int_0^{asin rho} exp(-(h^2 + k^2 - 2hk sin t) / (2 cos^2 t)) dt,
integrated by Gauss–Legendre quadrature. Genz uses 6/12/20 points (|rho| < 0.3 / 0.75 / 0.925,
error < 1e-14); a corner model needs far less: the fewest points whose error is below 3e-8 for
|h|, |k| <= 4 (the apex tier), 1 to 8 as |rho| grows (kNodesUpTo; measured against a 1-D integral,
see the tests: the edges of a chessboard seen nearly square-on, |rho| < 0.18, take 2).
The nodes depend on rho only, so they are set once per rho and reused for every pixel. */
class BivariateNormal
{
public:
    static const int kMaxNodes = 8;
    static constexpr double kMaxRho = 0.925;

    void setRho(double rho);

    //! upperT for doubles, the value alone
    inline double upper(double h, double k, double phPk) const
    {
        double dh, dk;
        return upperT<double>(h, k, phPk, dh, dk);
    }
    /** L(h, k; rho), given Phi(-h) Phi(-k) already computed by the caller (T = double or FloatChunk),
    and the derivatives of the quadrature's terms (the integral) by h and by k in dh, dk: with the
    nodes fixed by rho, the exact derivatives of the L evaluated (dL/dh = -phi(h) Phi(-k) + dh),
    from the same exponentials. */
    template<typename T> SUBPIX_INLINE T upperT(const T& h, const T& k, const T& phPk, T& dh, T& dk) const
    {
        typedef typename MathScalar<T>::type S;
        const T hk = h * k, hs = S(0.5) * (h * h + k * k);
        T s = phPk;
        dh = h * S(0); dk = h * S(0);
        for (int i = 0; i < n_; i++)
        {
            // d/dh of (sn hk - hs) inv is (sn k - h) inv
            const T e = S(a_[i]) * mathExp(T((S(sn_[i]) * hk - hs) * S(inv_[i])));
            s += e;
            const T ei = e * S(inv_[i]);
            dh += ei * (S(sn_[i]) * k - h);
            dk += ei * (S(sn_[i]) * h - k);
        }
        return s;
    }

private:
    int n_ = 0;
    double a_[kMaxNodes], sn_[kMaxNodes], inv_[kMaxNodes];
};

//! the largest Gauss–Legendre rule used: 8 points (the bivariate normal; pixel quadrature uses <= 4)
constexpr int kMaxGaussLegendre = 8;

//! n-point Gauss–Legendre nodes and weights on [-1, 1] (n <= kMaxGaussLegendre), computed once and cached.
struct GLTable
{
    double x[kMaxGaussLegendre + 1][kMaxGaussLegendre], w[kMaxGaussLegendre + 1][kMaxGaussLegendre];
    GLTable()
    {
        // Newton iteration on the Legendre polynomial P_n, started at the Chebyshev estimate
        for (int n = 1; n <= kMaxGaussLegendre; n++)
            for (int i = 0; i < n; i++)
            {
                double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
                for (int it = 0; it < 100; it++)
                {
                    double p0 = 1, p1 = 0;
                    for (int j = 1; j <= n; j++)
                    {
                        double p2 = p1; p1 = p0;
                        p0 = ((2.0 * j - 1) * z * p1 - (j - 1.0) * p2) / j;
                    }
                    dp = n * (z * p0 - p1) / (z * z - 1);
                    double dz = p0 / dp;
                    z -= dz;
                    if (std::abs(dz) < 1e-16) break;
                }
                x[n][i] = z;
                w[n][i] = 2 / ((1 - z * z) * dp * dp);
            }
    }
};
inline void gaussLegendre(int n, const double*& nodes, const double*& weights)
{
    CV_Assert(n >= 1 && n <= kMaxGaussLegendre);
    static const GLTable table;  // thread-safe initialisation (C++11 magic static)
    nodes = table.x[n];
    weights = table.w[n];
}

inline void BivariateNormal::setRho(double rho)
{
    CV_DbgAssert(std::abs(rho) <= kMaxRho);
    // the largest |rho| at which n = 1 .. 8 points integrate to within 3e-8 (measured over |h|, |k| <= 4
    // against 30 points, a little below where the error reaches it)
    static const double kNodesUpTo[kMaxNodes] = {0.015, 0.18, 0.42, 0.6, 0.74, 0.83, 0.88, 1.0};
    const double ar = std::abs(rho);
    int n = 1;
    while (n < kMaxNodes && ar > kNodesUpTo[n - 1]) n++;
    const double asr = 0.5 * std::asin(rho);
    const double* x; const double* w;
    gaussLegendre(n, x, w);
    // substitute t = asr * (1 + x), x in [-1, 1]
    n_ = asr == 0 ? 0 : n;
    for (int i = 0; i < n_; i++)
    {
        const double sn = std::sin(asr * (1 + x[i]));
        a_[i] = w[i] * asr / (2 * kPi);
        sn_[i] = sn;
        inv_[i] = 1 / (1 - sn * sn);
    }
}


}} // namespace cv::subpix

#endif

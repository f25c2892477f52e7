// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The blurred-corner model: value and analytic Jacobian, exact and tanh forms (one switch).
#ifndef OPENCV_SUBPIX_CORNER_MODEL_HPP
#define OPENCV_SUBPIX_CORNER_MODEL_HPP

#include "opencv2/subpix.hpp"
#include "normal_cdf.hpp"

namespace cv { namespace subpix {

//! parameter order of the 7-parameter corner model
enum { P_X = 0, P_Y, P_ALPHA, P_BETA, P_SIGMA, P_GAIN, P_OFFSET, NPARAMS };
//! number of parameters of the geometric part C_f (x0, y0, alpha, beta, sigma)
enum { NGEOM = 5 };

/** Quantities of the model that depend on the parameters only (not on the pixel): set once per
Gauss–Newton iteration, shared by all pixels of the window.
Model: I(u, v) = kappa + lambda * C_f(u, v), C_f = G_sigma * (sgn chi(alpha) sgn chi(beta)),
chi(w) = (u - x0) sin w - (v - y0) cos w. */
struct CornerFrame
{
    //! beyond kTail standard deviations from an edge, Phi(-kTail) = 3.2e-5: the edge is a step
    //! there (an error of 6e-5 of the contrast, far below any noise level that 8 bits can hold)
    static constexpr double kTail = 4.0;

    int model = CORNER_MODEL_EXACT;
    double p[NPARAMS] = {0};
    double sa = 0, ca = 1, sb = 1, cb = 0;   // sin/cos of alpha and beta
    double invSigma = 1;
    double rho = 0, sab = 0;                 // cos(alpha - beta), sin(alpha - beta)
    BivariateNormal bvn;                     // exact model
    double invSrho = 1;                      // 1 / sqrt(1 - rho^2)
    double c = 1.203, cs = 0;                // tanh model: erf(x/sqrt2) ~ tanh(cs x), cs = c/sqrt2
    double st2 = 0, ct2 = 1;                 // sin/cos of theta2 = (alpha + beta)/2
    double g = 0, dg = 0;                    // 1 - 4 theta1/pi, and d/dtheta1
    double d1 = 1, d2 = 0, dd1 = 0, dd2 = 0; // delta1, delta2 of Eq. 9 and d/dtheta1

    //! false when the shear is too small for the model (|rho| above BivariateNormal::kMaxRho)
    bool set(int modelType, const double* params, double tanhRho)
    {
        model = modelType;
        for (int i = 0; i < NPARAMS; i++) p[i] = params[i];
        const double alpha = p[P_ALPHA], beta = p[P_BETA];
        sa = std::sin(alpha); ca = std::cos(alpha);
        sb = std::sin(beta);  cb = std::cos(beta);
        invSigma = 1 / p[P_SIGMA];
        rho = std::cos(alpha - beta);
        sab = std::sin(alpha - beta);
        if (!(std::abs(rho) <= BivariateNormal::kMaxRho) || !(p[P_SIGMA] > 0))
            return false;
        if (model == CORNER_MODEL_EXACT)
        {
            bvn.setRho(rho);
            invSrho = 1 / std::sqrt(1 - rho * rho);
        }
        else
        {
            c = tanhRho; cs = c * kInvSqrt2;
            // theta1 = (beta - alpha)/2 is the half opening of the wedge, reduced to [0, pi/2)
            double t1 = 0.5 * (beta - alpha), t2 = 0.5 * (beta + alpha);
            t1 = t1 - kPi * 0.5 * std::floor(t1 / (kPi * 0.5));
            st2 = std::sin(t2); ct2 = std::cos(t2);
            g = 1 - 4 * t1 / kPi; dg = -4 / kPi;
            if (t1 < kPi / 4)
            {
                const double tn = std::tan(t1);
                d1 = 1; d2 = tn; dd1 = 0; dd2 = 1 + tn * tn;
            }
            else
            {
                const double ct = 1 / std::tan(t1);
                d1 = ct; d2 = 1; dd1 = -(1 + ct * ct); dd2 = 0;
            }
        }
        return true;
    }

    /** C_f at the point (u, v) of the window and its derivatives dC[0..4] with respect to
    (x0, y0, alpha, beta, sigma). tier (optional): 0 when the point is far from both edges (C = +-1,
    dC = 0), 1 near one edge, 2 near the apex. */
    inline double eval(double u, double v, double* dC, int* tier = 0) const
    {
        if (model == CORNER_MODEL_EXACT) return evalExact(u, v, dC, tier);
        if (tier) *tier = 1;
        return evalTanh(u, v, dC);
    }

    inline double evalExact(double u, double v, double* dC, int* tier = 0) const
    {
        const double du = u - p[P_X], dv = v - p[P_Y];
        const double h = (du * sa - dv * ca) * invSigma;  // signed distances to the edges, in sigmas
        const double k = (du * sb - dv * cb) * invSigma;
        const bool nearH = std::abs(h) < kTail, nearK = std::abs(k) < kTail;
        double C, Ch, Ck, Cr;
        if (!nearH && !nearK)
        {
            // far from both edges: the ideal step corner, no information on the geometry
            if (tier) *tier = 0;
            C = (h > 0) == (k > 0) ? 1.0 : -1.0;
            for (int i = 0; i < NGEOM; i++) dC[i] = 0;
            return C;
        }
        if (tier) *tier = nearH && nearK ? 2 : 1;
        if (!nearK)
        {
            // near edge alpha only: one blurred step, sign set by the side of edge beta
            const double sk = k > 0 ? 1.0 : -1.0;
            double ph;
            C = sk * (2 * normCdfPdf(h, ph) - 1);
            Ch = sk * 2 * ph; Ck = 0; Cr = 0;
        }
        else if (!nearH)
        {
            const double sh = h > 0 ? 1.0 : -1.0;
            double pk;
            C = sh * (2 * normCdfPdf(k, pk) - 1);
            Ck = sh * 2 * pk; Ch = 0; Cr = 0;
        }
        else
        {
            // near the apex: C_f = 1 - 2 Phi(-h) - 2 Phi(-k) + 4 Phi_2(-h, -k; rho)
            double fh, fk, fzh, fzk;
            const double Ph = 1 - normCdfPdf(h, fh), Pk = 1 - normCdfPdf(k, fk);  // Phi(-h), Phi(-k)
            const double L = bvn.upper(h, k, Ph * Pk);
            C = 1 - 2 * Ph - 2 * Pk + 4 * L;
            // dL/dh = -phi(h) Phi((rho h - k)/s), dL/drho = phi_2(h, k; rho) = phi(h) phi((k - rho h)/s)/s
            const double zh = (rho * h - k) * invSrho, zk = (rho * k - h) * invSrho;
            Ch = 2 * fh * (1 - 2 * normCdfPdf(zh, fzh));
            Ck = 2 * fk * (1 - 2 * normCdfPdf(zk, fzk));
            Cr = 4 * fh * fzh * invSrho;
        }
        // chain rule: h = chi(alpha)/sigma, k = chi(beta)/sigma, rho = cos(alpha - beta)
        dC[P_X] = -(Ch * sa + Ck * sb) * invSigma;
        dC[P_Y] = (Ch * ca + Ck * cb) * invSigma;
        dC[P_ALPHA] = Ch * (du * ca + dv * sa) * invSigma - Cr * sab;
        dC[P_BETA] = Ck * (du * cb + dv * sb) * invSigma + Cr * sab;
        dC[P_SIGMA] = -(Ch * h + Ck * k) * invSigma;
        return C;
    }

    inline double evalTanh(double u, double v, double* dC) const
    {
        const double du = u - p[P_X], dv = v - p[P_Y];
        const double h = (du * sa - dv * ca) * invSigma;
        const double k = (du * sb - dv * cb) * invSigma;
        // product of the two blurred edges (Eq. 8), erf(x/sqrt2) ~ tanh(c x/sqrt2)
        const double ea = std::tanh(cs * h), eb = std::tanh(cs * k);
        const double dea = cs * (1 - ea * ea), deb = cs * (1 - eb * eb);
        // remainder term (Eq. 9): Delta = g (1 - t(q)^2), q^2 = (d1 m^2 + d2 n^2)/sigma^2,
        // m, n = distances to the bisector theta2 and to its normal
        const double m = du * st2 - dv * ct2, n = du * ct2 + dv * st2;
        const double Q = d1 * m * m + d2 * n * n;
        const double q = std::sqrt(Q) * invSigma;
        const double tq = std::tanh(cs * q);
        const double D = 1 - tq * tq;
        // dD/dQ = -2 t t'(q) / (2 sigma sqrt(Q)) = -(t/q) t'(q) / sigma^2, finite at q = 0
        const double tOverQ = q > 1e-8 ? tq / q : cs;
        const double dDdQ = -tOverQ * cs * (1 - tq * tq) * invSigma * invSigma;
        const double dQdx = -2 * (d1 * m * st2 + d2 * n * ct2);
        const double dQdy = 2 * (d1 * m * ct2 - d2 * n * st2);
        const double dQdt2 = 2 * m * n * (d1 - d2);
        const double dQdt1 = m * m * dd1 + n * n * dd2;
        const double dDelta_t1 = dg * D + g * dDdQ * dQdt1;
        const double dDelta_t2 = g * dDdQ * dQdt2;
        const double Ch = eb * dea, Ck = ea * deb;
        dC[P_X] = -(Ch * sa + Ck * sb) * invSigma + g * dDdQ * dQdx;
        dC[P_Y] = (Ch * ca + Ck * cb) * invSigma + g * dDdQ * dQdy;
        // theta1 = (beta - alpha)/2, theta2 = (beta + alpha)/2
        dC[P_ALPHA] = Ch * (du * ca + dv * sa) * invSigma + 0.5 * (dDelta_t2 - dDelta_t1);
        dC[P_BETA] = Ck * (du * cb + dv * sb) * invSigma + 0.5 * (dDelta_t2 + dDelta_t1);
        // d/dsigma at fixed Q: dq/dsigma = -q/sigma, hence dD/dsigma = -2 Q dDdQ / sigma
        dC[P_SIGMA] = -(Ch * h + Ck * k) * invSigma - 2 * g * dDdQ * Q * invSigma;
        return ea * eb + g * D;
    }
};

}} // namespace cv::subpix

#endif

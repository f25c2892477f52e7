// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The blurred-corner model: value and analytic Jacobian, exact and tanh forms (one switch).
#ifndef OPENCV_SUBPIX_CORNER_MODEL_HPP
#define OPENCV_SUBPIX_CORNER_MODEL_HPP

#include "opencv2/subpix.hpp"
#include "normal_cdf.hpp"
#include "model_math.hpp"
#include <vector>

namespace cv { namespace subpix {

//! parameter order: the paper's 7 (corner, edge angles, blur, gain, offset), the curvatures of
//! the two edges (held at 0 unless CornerModelParams::curvedEdges) and the slopes of the offset and
//! gain planes (held at 0 unless CornerModelParams::illumination frees them); the linear ones
//! (P_GAIN..P_GAIN_V) in the order of their Jacobian columns (C, 1, u, v, u C, v C)
enum { P_X = 0, P_Y, P_ALPHA, P_BETA, P_SIGMA, P_CURV_A, P_CURV_B, P_GAIN, P_OFFSET, P_OFFSET_U, P_OFFSET_V,
       P_GAIN_U, P_GAIN_V, NPARAMS };
//! number of linear parameters with the illumination planes (gain, offset and the four slopes)
enum { NLINEAR = NPARAMS - P_GAIN };
//! number of parameters of the geometric part C_f (x0, y0, alpha, beta, sigma, curvatures)
enum { NGEOM = 7 };

/** Quantities of the model that depend on the parameters only (not on the pixel): set once per
Gauss–Newton iteration, shared by all pixels of the window.
Model: I(u, v) = K(u, v) + Lambda(u, v) C_f(u, v) with the offset and gain planes
K = kappa + kappa_u u + kappa_v v, Lambda = lambda + lambda_u u + lambda_v v (u, v: window coordinates,
the slopes 0 for even light), C_f = G_sigma * (sgn chi(alpha) sgn chi(beta)),
chi(w) = (u - x0) sin w - (v - y0) cos w, or with curved edges (exact model)
chi_c(w) = chi(w) + c_w t(w)^2, t(w) = (u - x0) cos w + (v - y0) sin w the position along the edge:
a parabola through the corner, whose blurred step is taken as erf(chi_c / (sqrt2 sigma)). */
struct CornerModel
{
    //! beyond kTail standard deviations from an edge, Phi(-kTail) = 3.2e-5: the edge is a step
    //! there (an error of 6e-5 of the contrast, far below any noise level that 8 bits can hold)
    static constexpr double kTail = 4.0;

    int model = CORNER_MODEL_EXACT;
    int shape = CORNER_TYPE_X;               // CORNER_TYPE_X (saddle) or CORNER_TYPE_L (wedge)
    double bvnWeight = 4;                    // weight of Phi_2 in C_f: 4 (X) or 2 (L)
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

    //! set() would succeed for these parameters (without its quadrature's nodes)
    static bool admissible(const double* params)
    {
        const double sa = std::sin(params[P_ALPHA]), ca = std::cos(params[P_ALPHA]);
        const double sb = std::sin(params[P_BETA]), cb = std::cos(params[P_BETA]);
        return std::abs(ca * cb + sa * sb) <= BivariateNormal::kMaxRho && params[P_SIGMA] > 0;
    }
    //! false when the shear is too small for the model (|rho| above BivariateNormal::kMaxRho);
    //! the L model (a wedge) is always the exact one
    bool set(int modelType, const double* params, double tanhRho, int cornerShape = CORNER_TYPE_X)
    {
        shape = cornerShape;
        model = shape == CORNER_TYPE_L ? (int)CORNER_MODEL_EXACT : modelType;
        bvnWeight = shape == CORNER_TYPE_L ? 2 : 4;
        for (int i = 0; i < NPARAMS; i++) p[i] = params[i];
        const double alpha = p[P_ALPHA], beta = p[P_BETA];
        sa = std::sin(alpha); ca = std::cos(alpha);
        sb = std::sin(beta);  cb = std::cos(beta);
        invSigma = 1 / p[P_SIGMA];
        rho = ca * cb + sa * sb;  // cos(alpha - beta)
        sab = sa * cb - ca * sb;  // sin(alpha - beta)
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
    (x0, y0, alpha, beta, sigma), in double precision. tier (optional): 0 when the point is far
    from both edges (C = +-1, dC = 0), 1 near one edge, 2 near the apex. The fit evaluates the
    same formulas (the *Term templates below) on float chunks of pixels: model_kernel.hpp. */
    inline double eval(double u, double v, double* dC, int* tier = 0) const;

    //! 0: far from both edges, 1: near one edge only, 2: near the apex (both edges). For the
    //! wedge, a point far outside either edge is far (C = -1 there whatever the other edge).
    inline int tierOf(double h, double k) const
    {
        if (shape == CORNER_TYPE_L && (h <= -kTail || k <= -kTail)) return 0;
        return (std::abs(h) < kTail) + (std::abs(k) < kTail);
    }
    //! C_f far from both edges (tier 0)
    inline double farValue(double h, double k) const
    {
        if (shape == CORNER_TYPE_L) return h > 0 && k > 0 ? 1.0 : -1.0;
        return (h > 0) == (k > 0) ? 1.0 : -1.0;
    }
};

//! signed distance chi_c to an edge with inclination w (sin, cos given) and curvature c
template<typename T, typename S> SUBPIX_INLINE T edgeDistance(const T& du, const T& dv, S sw, S cw, S c)
{
    const T t = du * cw + dv * sw;
    return du * sw - dv * cw + c * t * t;
}

// ---- the model's formulas, written once for T = double (tests, Fisher information) and
// ---- T = FloatChunk (the fit's inner loop, model_kernel.simd.hpp)

//! one blurred edge at signed distance x (in sigmas): C = erf(x/sqrt2) = 2 Phi(x) - 1, dC/dx = 2 phi(x)
template<typename T> SUBPIX_INLINE void edgeTerm(const T& x, T& C, T& dCdx)
{
    typedef typename MathScalar<T>::type S;
    T pdf;
    const T cdf = mathCdfPdf(x, pdf);
    C = S(2) * cdf - S(1);
    dCdx = S(2) * pdf;
}

/** near the apex: C_f = 1 - 2 Phi(-h) - 2 Phi(-k) + W Phi_2(-h, -k; rho) and dC/dh, dC/dk, dC/drho,
with W = 4 for the X-corner (the saddle sgn chi_a sgn chi_b) and W = 2 for the L-corner: the wedge
{chi_a > 0, chi_b > 0} blurred is Phi_2(h, k; rho) = 1 - Phi(-h) - Phi(-k) + Phi_2(-h, -k; rho),
so C_f = 2 Phi_2(h, k; rho) - 1 is the same expression with half the weight on Phi_2. */
template<typename T> SUBPIX_INLINE void apexTerm(const CornerModel& f, const T& h, const T& k, T& C, T& Ch, T& Ck, T& Cr)
{
    typedef typename MathScalar<T>::type S;
    T fh, fk, Lh, Lk;
    const S W = (S)f.bvnWeight;
    const T Ph = S(1) - mathCdfPdf(h, fh), Pk = S(1) - mathCdfPdf(k, fk);  // Phi(-h), Phi(-k)
    const T L = f.bvn.upperT(h, k, T(Ph * Pk), Lh, Lk);
    C = S(1) - S(2) * (Ph + Pk) + W * L;
    // dL/dh = -phi(h) Phi(-k) + the quadrature's terms' derivative (the exact derivative of the L
    // evaluated, from its exponentials: no normal CDF of (rho h - k)/s), likewise dL/dk;
    // dL/drho = phi_2(h, k; rho) = exp(-(h^2 - 2 rho hk + k^2) / (2 s^2)) / (2 pi s), s^2 = 1 - rho^2
    Ch = S(2) * fh + W * (Lh - fh * Pk);
    Ck = S(2) * fk + W * (Lk - fk * Ph);
    const S rho = (S)f.rho, is = (S)f.invSrho;
    Cr = (W * is * S(0.15915494309189533577)) * mathExp(T((rho * (h * k) - S(0.5) * (h * h + k * k)) * (is * is)));
}

//! chain rule from (h, k, rho) to (x0, y0, alpha, beta, sigma, c_alpha, c_beta):
//! h = chi_c(alpha)/sigma, k = chi_c(beta)/sigma, rho = cos(alpha - beta); Curved = false: the
//! straight edges' first five columns only (their curvatures 0)
template<bool Curved = true, typename T, typename Out>
SUBPIX_INLINE void chainRule(const CornerModel& f, const T& du, const T& dv, const T& h, const T& k,
                      const T& Ch, const T& Ck, const T& Cr, Out* dC)
{
    typedef typename MathScalar<T>::type S;
    const S sa = (S)f.sa, ca = (S)f.ca, sb = (S)f.sb, cb = (S)f.cb, is = (S)f.invSigma, sab = (S)f.sab;
    const T ta = du * ca + dv * sa, tb = du * cb + dv * sb;  // along the edges
    const T Chs = Ch * is, Cks = Ck * is;
    if (!Curved)
    {
        dC[P_X] = -(Chs * sa + Cks * sb);
        dC[P_Y] = Chs * ca + Cks * cb;
        dC[P_ALPHA] = Chs * ta - Cr * sab;
        dC[P_BETA] = Cks * tb + Cr * sab;
        dC[P_SIGMA] = -(Chs * h + Cks * k);
        return;
    }
    const S qa = (S)f.p[P_CURV_A], qb = (S)f.p[P_CURV_B];
    const T a = du * sa - dv * ca, b = du * sb - dv * cb;  // across the edges
    // d chi_c / d(x0, y0) = (-sin w, cos w) - 2 c t (cos w, sin w); d chi_c / dw = t (1 - 2 c chi)
    dC[P_X] = -(Chs * (sa + S(2) * qa * ta * ca) + Cks * (sb + S(2) * qb * tb * cb));
    dC[P_Y] = Chs * (ca - S(2) * qa * ta * sa) + Cks * (cb - S(2) * qb * tb * sb);
    dC[P_ALPHA] = Chs * ta * (S(1) - S(2) * qa * a) - Cr * sab;
    dC[P_BETA] = Cks * tb * (S(1) - S(2) * qb * b) + Cr * sab;
    dC[P_SIGMA] = -(Chs * h + Cks * k);
    dC[P_CURV_A] = Chs * ta * ta;
    dC[P_CURV_B] = Cks * tb * tb;
}

//! the paper's model (Eq. 8-9) with erf(x/sqrt2) ~ tanh(c x/sqrt2): value and dC[0..4]
template<typename T, typename Out>
SUBPIX_INLINE T tanhTerm(const CornerModel& f, const T& du, const T& dv, Out* dC)
{
    typedef typename MathScalar<T>::type S;
    const S sa = (S)f.sa, ca = (S)f.ca, sb = (S)f.sb, cb = (S)f.cb, is = (S)f.invSigma, cs = (S)f.cs;
    const S st2 = (S)f.st2, ct2 = (S)f.ct2, d1 = (S)f.d1, d2 = (S)f.d2, g = (S)f.g;
    const T h = (du * sa - dv * ca) * is;
    const T k = (du * sb - dv * cb) * is;
    // product of the two blurred edges (Eq. 8)
    const T ea = mathTanh(T(cs * h)), eb = mathTanh(T(cs * k));
    const T dea = cs * (S(1) - ea * ea), deb = cs * (S(1) - eb * eb);
    // remainder term (Eq. 9): Delta = g (1 - t(q)^2), q^2 = (d1 m^2 + d2 n^2)/sigma^2,
    // m, n = distances to the bisector theta2 and to its normal
    const T m = du * st2 - dv * ct2, n = du * ct2 + dv * st2;
    const T Q = d1 * m * m + d2 * n * n;
    const T q = mathSqrt(Q) * is;
    const T tq = mathTanh(T(cs * q));
    const T D = S(1) - tq * tq;
    // dD/dQ = -2 t t'(q) / (2 sigma sqrt(Q)) = -(t/q) t'(q) / sigma^2, finite at q = 0
    const T tOverQ = mathSelectPositive(T(q - S(1e-6)), T(tq / mathMax(q, S(1e-6))), T(q * S(0) + cs));
    const T dDdQ = -tOverQ * (cs * is * is) * D;
    const T dQdx = S(-2) * (d1 * m * st2 + d2 * n * ct2);
    const T dQdy = S(2) * (d1 * m * ct2 - d2 * n * st2);
    const T dQdt2 = (S(2) * (d1 - d2)) * m * n;
    const T dQdt1 = (S)f.dd1 * m * m + (S)f.dd2 * n * n;
    const T dDelta_t1 = (S)f.dg * D + g * dDdQ * dQdt1;
    const T dDelta_t2 = g * dDdQ * dQdt2;
    const T Ch = eb * dea, Ck = ea * deb;
    dC[P_X] = -(Ch * sa + Ck * sb) * is + g * dDdQ * dQdx;
    dC[P_Y] = (Ch * ca + Ck * cb) * is + g * dDdQ * dQdy;
    // theta1 = (beta - alpha)/2, theta2 = (beta + alpha)/2
    dC[P_ALPHA] = Ch * (du * ca + dv * sa) * is + S(0.5) * (dDelta_t2 - dDelta_t1);
    dC[P_BETA] = Ck * (du * cb + dv * sb) * is + S(0.5) * (dDelta_t2 + dDelta_t1);
    // d/dsigma at fixed Q: dq/dsigma = -q/sigma, hence dD/dsigma = -2 Q dDdQ / sigma
    dC[P_SIGMA] = -(Ch * h + Ck * k) * is - (S(2) * g * is) * dDdQ * Q;
    dC[P_CURV_A] = h * S(0);  // straight edges only
    dC[P_CURV_B] = h * S(0);
    return ea * eb + g * D;
}

inline double CornerModel::eval(double u, double v, double* dC, int* tier) const
{
    const double du = u - p[P_X], dv = v - p[P_Y];
    double C, Ch = 0, Ck = 0, Cr = 0;
    if (model == CORNER_MODEL_TANH)
    {
        if (tier) *tier = 1;
        return tanhTerm(*this, du, dv, dC);
    }
    const double h = edgeDistance(du, dv, sa, ca, p[P_CURV_A]) * invSigma;
    const double k = edgeDistance(du, dv, sb, cb, p[P_CURV_B]) * invSigma;
    const int t = tierOf(h, k);
    if (tier) *tier = t;
    if (t == 0)
        C = farValue(h, k);
    else if (t == 1)
    {
        const bool onH = std::abs(h) < kTail;
        const double s = (onH ? k : h) > 0 ? 1.0 : -1.0;
        double Ce, De;
        edgeTerm(onH ? h : k, Ce, De);
        C = s * Ce;
        (onH ? Ch : Ck) = s * De;
    }
    else
        apexTerm(*this, h, k, C, Ch, Ck, Cr);
    chainRule(*this, du, dv, h, k, Ch, Ck, Cr, dC);
    return C;
}

}} // namespace cv::subpix

#endif

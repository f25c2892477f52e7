// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Initial values of the fit (paper Sec. 3.2): the corner, the edge angles, the blur, the gain and
// offset from the window's gradients and gray levels, for the X-corner and the L-corner.
#include "precomp.hpp"
#include "corner_fit.hpp"

namespace cv { namespace subpix {

namespace {

//! atan2 to about 1.5e-3 rad (a degree-7 odd polynomial on [0, 1] and octant folding)
inline float atan2Approx(float y, float x)
{
    const float ax = std::abs(x), ay = std::abs(y);
    const float a = std::min(ax, ay) / std::max(std::max(ax, ay), 1e-30f), s2 = a * a;
    float r = ((-0.0464964749f * s2 + 0.15931422f) * s2 - 0.327622764f) * s2 * a + a;
    if (ay > ax) r = 0.5f * (float)kPi - r;
    if (x < 0) r = (float)kPi - r;
    return y < 0 ? -r : r;
}

//! the histogram of gradient orientations has bins of 5 degrees (mod pi)
constexpr int kOrientationBins = 36;
//! gradients below this share of the largest squared one carry no weight worth an orientation
constexpr float kMinGradientShare = 0.01f;
//! the blur estimate uses the gradients above this share of the largest squared one
constexpr float kBlurGradientShare = 0.02f;
//! the gradient corner (cornerSubPix's normal equations) starts the fit when it is within this
//! distance of the caller's corner (px); farther, it found another structure
constexpr double kMaxGradientStart = 2.5;
//! the second edge is the highest local maximum of the orientation histogram at least this many
//! bins (25 degrees) from the first (a shoulder of the first peak is no second edge) ...
constexpr int kMinPeakSeparation = 5;
//! ... with at least this share of the first peak's weight (else: a single edge, or no structure)
constexpr double kSecondPeakShare = 0.08;
//! each peak is refined by the circular mean of the orientations within this many bins of it
constexpr int kPeakHalfWidth = 2;
//! the gray-level regression takes the pixels this far from both edges (px), or all of them
//! when fewer than kMinLevelPixels are
constexpr float kLevelMargin = 2.f;
constexpr double kMinLevelPixels = 10;
//! the blur estimate: at least this (px) and at most kMaxSigmaShare of the window's half-size
constexpr double kMinInitialSigma = 0.5;
constexpr double kMaxSigmaShare = 0.4;
//! the gain and the blur from each other (gainAndBlur): this many fixed-point steps, while the
//! levels show at least kMinLevelShare of each edge's step
constexpr int kGainBlurSteps = 3;
constexpr double kMinLevelShare = 0.3;
//! the Sobel kernel's own smoothing adds about this to the squared blur (px^2)
constexpr double kSobelBlur2 = 0.4;
//! edges that start closer than the model allows are opened to this |cos(beta - alpha)|
constexpr double kMaxInitialCos = 0.9;

//! a Sobel gradient of the window (Sobel = 8 x the derivative)
struct Grad { float i, j, gx, gy, mag2; };

//! the Sobel gradients at the pixels px (those that are flat, NaN or Inf left out); the largest mag2
float sobelGradients(const WindowData& w, const PixelSet& px, std::vector<Grad>& grads)
{
    grads.resize(px.n);
    int ng = 0;
    float mag2Max = 0;
    for (int m = 0; m < px.n; m++)
    {
        const int i = (int)px.u[m], j = (int)px.v[m];
        const float* r0 = w.row(j - 1) + i; const float* r1 = w.row(j) + i; const float* r2 = w.row(j + 1) + i;
        const float gx = (r0[1] + 2 * r1[1] + r2[1]) - (r0[-1] + 2 * r1[-1] + r2[-1]);
        const float gy = (r2[-1] + 2 * r2[0] + r2[1]) - (r0[-1] + 2 * r0[0] + r0[1]);
        const float mag2 = gx * gx + gy * gy;
        if (!(mag2 > 0) || !(mag2 < std::numeric_limits<float>::infinity())) continue;
        Grad& g = grads[ng++];
        g.i = (float)i; g.j = (float)j; g.gx = gx; g.gy = gy; g.mag2 = mag2;
        mag2Max = std::max(mag2Max, mag2);
    }
    grads.resize(ng);
    return mag2Max;
}

//! what the gradients tell: the orientation histogram, the gradient corner's normal equations and
//! the sums of the blur estimate
struct GradientStats
{
    double hist[kOrientationBins] = {0}, binC[kOrientationBins] = {0}, binS[kOrientationBins] = {0};
    double gxx = 0, gxy = 0, gyy = 0, bx = 0, by = 0;  // Foerstner / cornerSubPix normal equations
    double s1g = 0, s2g = 0;                           // sum |g|, sum |g|^2 (blur)
};

/** The histogram of gradient orientations (mod pi), weighted by the squared gradient magnitude
(edges stand out of the noise floor by their SNR squared) and tapered by the distance to the
initial corner; per bin also the weighted doubled-angle vector (to refine the peaks). Besides, the
normal equations of the point closest to all the lines through each pixel orthogonal to its
gradient (cornerSubPix's), and the sums of the blur estimate. */
void gradientStats(const std::vector<Grad>& grads, float mag2Max, const WindowData& w, Point2d offset, GradientStats& st)
{
    const int NB = kOrientationBins;
    const float invR2 = 1.f / (float)(w.halfW * w.halfW + w.halfH * w.halfH);
    const float thr = kMinGradientShare * mag2Max, thrSigma = kBlurGradientShare * mag2Max;
    const float ox = (float)offset.x, oy = (float)offset.y;
    double gxx = 0, gxy = 0, gyy = 0, bx = 0, by = 0, s1g = 0, s2g = 0;
    for (const Grad& g : grads)
    {
        if (g.mag2 < thr) continue;
        const float dx = g.i - ox, dy = g.j - oy;
        const float taper = 1.f - (dx * dx + dy * dy) * invR2;
        if (!(taper > 0)) continue;
        const float t2 = taper * taper, gx = g.gx, gy = g.gy, wgt = g.mag2 * t2, inv = 1.f / g.mag2;
        float a = atan2Approx(gy, gx);  // 0.1 degree accuracy: enough for 5-degree bins
        if (a < 0) a += (float)kPi;
        const int bin = std::min(NB - 1, std::max(0, (int)(a * (float)(NB / kPi))));
        st.hist[bin] += wgt;
        st.binC[bin] += wgt * ((gx * gx - gy * gy) * inv);
        st.binS[bin] += wgt * (2 * gx * gy * inv);
        const float txx = t2 * gx * gx, txy = t2 * gx * gy, tyy = t2 * gy * gy;
        gxx += txx; gxy += txy; gyy += tyy;
        bx += txx * g.i + txy * g.j; by += txy * g.i + tyy * g.j;
        if (g.mag2 >= thrSigma)
        {
            const float d = std::sqrt(g.mag2) * 0.125f;  // Sobel = 8 x the derivative
            s1g += t2 * d; s2g += t2 * d * d;
        }
    }
    st.gxx = gxx; st.gxy = gxy; st.gyy = gyy; st.bx = bx; st.by = by; st.s1g = s1g; st.s2g = s2g;
}

//! the gradient corner, when it is well posed and within kMaxGradientStart of offset; else offset
Point2d gradientStart(const GradientStats& st, Point2d offset)
{
    const double det = st.gxx * st.gyy - st.gxy * st.gxy;
    if (!(det > 1e-9 * (st.gxx + st.gyy) * (st.gxx + st.gyy))) return offset;
    const Point2d q((st.gyy * st.bx - st.gxy * st.by) / det, (st.gxx * st.by - st.gxy * st.bx) / det);
    return std::hypot(q.x - offset.x, q.y - offset.y) < kMaxGradientStart ? q : offset;
}

//! the two edge inclinations alpha < beta < alpha + pi from the two peaks of the orientation
//! histogram; false for a single edge or no structure
bool edgeAngles(const GradientStats& st, double& alpha, double& beta)
{
    const int NB = kOrientationBins;
    double smooth[NB];
    for (int b = 0; b < NB; b++)
        smooth[b] = st.hist[(b + NB - 1) % NB] + 2 * st.hist[b] + st.hist[(b + 1) % NB];
    const int b1 = (int)(std::max_element(smooth, smooth + NB) - smooth);
    int b2 = -1;
    for (int b = 0; b < NB; b++)
    {
        int d = std::abs(b - b1); d = std::min(d, NB - d);
        if (d < kMinPeakSeparation) continue;
        if (smooth[b] < smooth[(b + NB - 1) % NB] || smooth[b] < smooth[(b + 1) % NB]) continue;
        if (b2 < 0 || smooth[b] > smooth[b2]) b2 = b;
    }
    if (!(smooth[b1] > 0) || b2 < 0 || smooth[b2] < kSecondPeakShare * smooth[b1])
        return false;
    // each peak: the weighted circular mean (doubled angles) of the orientations near it
    double sc[2] = {0, 0}, ss2[2] = {0, 0};
    for (int q = 0; q < 2; q++)
        for (int d = -kPeakHalfWidth; d <= kPeakHalfWidth; d++)
        {
            const int bin = ((q == 0 ? b1 : b2) + d + NB) % NB;
            sc[q] += st.binC[bin]; ss2[q] += st.binS[bin];
        }
    // an edge with normal angle phi has inclination phi + pi/2; order alpha < beta < alpha + pi
    alpha = 0.5 * std::atan2(ss2[0], sc[0]) + 0.5 * kPi; beta = 0.5 * std::atan2(ss2[1], sc[1]) + 0.5 * kPi;
    alpha -= kPi * std::floor(alpha / kPi);
    beta -= kPi * std::floor(beta / kPi);
    if (beta < alpha) beta += kPi;
    return true;
}

//! the X-corner's gray levels kappa +- lambda: least squares of the pixels far from both edges
//! (margin kLevelMargin, or 0 when too few are or they all have one sign) on sgn(chi_a) sgn(chi_b)
struct Levels { double kappa = 0, lambda = 0, n = 0, sse = 0; float margin = 0; };

bool levelRegression(const PixelSet& px, float cx, float cy, double alpha, double beta, Levels& out)
{
    const float sa = (float)std::sin(alpha), ca = (float)std::cos(alpha), sb = (float)std::sin(beta), cb = (float)std::cos(beta);
    const float* U = px.u; const float* V = px.v; const float* G = px.g;
    double s1 = 0, ss = 0, sv = 0, ssv = 0, svv = 0;
    float margin = kLevelMargin;
    // (all pixels when too few are far from the edges, or those that are see one sign only: the
    // wedge of a blurred L-corner in a small window can leave just two quadrants of one sign)
    for (int pass = 0; pass < 2 && (s1 < kMinLevelPixels || !(std::abs(s1 * s1 - ss * ss) > 1e-9 * s1 * s1)); pass++)
    {
        margin = pass == 0 ? kLevelMargin : 0.f;
        // per-block partial sums in float (at most 64 gray levels), the total in double
        s1 = ss = sv = ssv = svv = 0;
        for (int m0 = 0; m0 < px.n; m0 += 64)
        {
            float f1 = 0, fs = 0, fv = 0, fsv = 0, fvv = 0;
            const int m1 = std::min(px.n, m0 + 64);
            for (int m = m0; m < m1; m++)
            {
                const float du = U[m] - cx, dv = V[m] - cy;
                const float a = du * sa - dv * ca, b = du * sb - dv * cb;
                const float in = (std::abs(a) >= margin && std::abs(b) >= margin) ? 1.f : 0.f;
                const float sg = (a > 0) == (b > 0) ? in : -in;
                f1 += in; fs += sg; fv += in * G[m]; fsv += sg * G[m]; fvv += in * G[m] * G[m];
            }
            s1 += f1; ss += fs; sv += fv; ssv += fsv; svv += fvv;
        }
    }
    const double det = s1 * s1 - ss * ss;  // sum(s^2) = s1
    if (s1 < kMinLevelPixels || !(std::abs(det) > 1e-9 * s1 * s1))
        return false;
    out.lambda = (s1 * ssv - ss * sv) / det;
    out.kappa = (sv - out.lambda * ss) / s1;
    out.n = s1;
    out.sse = svv - out.kappa * sv - out.lambda * ssv;  // least squares: sum g^2 - beta^T X^T g
    out.margin = margin;
    return true;
}

/** The blur from the gradient profile: across a blurred step of height 2 lambda the derivative is
2 lambda phi(x/sigma)/sigma, so sum|g| / sum|g|^2 = sqrt(pi) sigma / lambda (sums over the
gradients above the noise, taper-weighted; less the Sobel kernel's own smoothing), within
[kMinInitialSigma, kMaxSigmaShare x the half-window]; 1 when the gradients tell nothing. */
double blurFromProfile(const GradientStats& st, double lambda, const WindowData& w)
{
    if (!(st.s2g > 0)) return 1.0;
    const double se = std::abs(lambda) * st.s1g / (std::sqrt(kPi) * st.s2g);
    const double maxSigma = std::max(kMaxSigmaShare * std::max(w.halfW, w.halfH), kMinInitialSigma);
    return std::min(std::max(std::sqrt(std::max(se * se - kSobelBlur2, 0.0)), kMinInitialSigma), maxSigma);
}

/** The share of the gain that the levels of the pixels beyond margin m (px) of a blurred edge show:
the mean of erf(d / (sigma sqrt2)) over the distances d in [m, H] (H the half-window; the pixels of
a window are spread about evenly over them), by its antiderivative
F(d) = d erf(d / (sigma sqrt2)) + sigma sqrt(2/pi) exp(-d^2 / (2 sigma^2)). */
double levelShare(double m, double H, double sigma)
{
    if (!(H > m) || !(sigma > 0)) return 1.0;
    auto F = [sigma](double d) {
        const double z = d / (sigma * 1.41421356237309505);
        return d * std::erf(z) + sigma * 0.79788456080286536 * std::exp(-z * z);
    };
    return (F(H) - F(m)) / (H - m);
}

/** The gain and the blur together: the levels' regression shrinks the gain by the share its pixels
show of each edge (levelShare, both edges), and the gradient profile gives the blur in units of
the gain (blurFromProfile); a few fixed-point steps from the regression's gain. */
void gainAndBlur(const GradientStats& st, const Levels& lv, const WindowData& w, double& lambda, double& sigma)
{
    const double H = std::min(w.halfW, w.halfH);
    lambda = lv.lambda;
    sigma = blurFromProfile(st, lambda, w);
    for (int it = 0; it < kGainBlurSteps; it++)
    {
        const double share = levelShare(lv.margin, H, sigma);
        if (!(share > kMinLevelShare)) break;
        lambda = lv.lambda / (share * share);
        sigma = blurFromProfile(st, lambda, w);
    }
}

} // namespace

bool initialiseCorner(const WindowData& w, Point2d offset, double initialSigma, InitialValues& out)
{
    // on the coarse grid (every other pixel) when it is large enough: initial values need no more
    const PixelSet px = w.pixels(w.cu.size() >= kCoarseGridPixels);
    // 1. gradients; 2. the edge directions, the gradient corner and the blur sums from them
    static thread_local std::vector<Grad> grads;
    const float mag2Max = sobelGradients(w, px, grads);
    GradientStats st;
    gradientStats(grads, mag2Max, w, offset, st);
    offset = gradientStart(st, offset);
    double alpha, beta;
    if (!edgeAngles(st, alpha, beta))
        return false;
    // 3. gain and offset from the gray levels far from both edges through the starting corner
    const float cx = (float)offset.x, cy = (float)offset.y;
    Levels lv;
    if (!levelRegression(px, cx, cy, alpha, beta, lv))
        return false;
    double* p = out.p;
    p[P_X] = offset.x; p[P_Y] = offset.y;
    p[P_ALPHA] = alpha; p[P_BETA] = beta;
    // 4. the blur: the caller's, or from the gradient profile (with the gain the levels show, gainAndBlur)
    double lambda, sigma;
    gainAndBlur(st, lv, w, lambda, sigma);
    p[P_SIGMA] = initialSigma > 0 ? initialSigma : sigma;
    p[P_GAIN] = lambda; p[P_OFFSET] = lv.kappa;
    p[P_CURV_A] = p[P_CURV_B] = 0;
    {
        // noisy orientations can start the edges closer than the model allows (|cos| > 0.925):
        // open them symmetrically to kMaxInitialCos and let the fit find the angle
        const double mid = 0.5 * (p[P_ALPHA] + p[P_BETA]);
        double d = p[P_BETA] - p[P_ALPHA];
        if (std::cos(d) > kMaxInitialCos) d = std::acos(kMaxInitialCos);
        else if (std::cos(d) < -kMaxInitialCos) d = kPi - std::acos(kMaxInitialCos);
        p[P_ALPHA] = mid - 0.5 * d; p[P_BETA] = mid + 0.5 * d;
    }
    // the frame of the gray-level regression, for the L-corner's initial values (wedgeInit)
    out.x0 = cx; out.y0 = cy; out.alpha0 = alpha; out.beta0 = beta; out.margin = lv.margin;
    // the X-corner's two levels explain the far pixels (RMS about them within kSaddleLevelsFit of
    // the gain): no need to look at the L-corner first; otherwise compare the two by their levels
    out.preferL = false;
    out.wedgeDone = false;
    // (in windows smaller than 11 x 11 levels that had to include the blurred pixels, margin 0,
    // tell neither: the X-corner first, the drop-in's usual case; see kMinLevelsHalfWindow)
    const bool levelsTell = lv.margin > 0 || std::min(w.halfW, w.halfH) >= kMinLevelsHalfWindow;
    const double tol = kSaddleLevelsFit * lv.lambda;
    if (levelsTell && !(lv.sse <= lv.n * tol * tol))
        wedgeInit(w, out);
    return true;
}

void quadrantLevels(const WindowData& w, double x0, double y0, double alpha, double beta, double margin,
                    double n[4], double sum[4], bool fitFrame, double* su, double* sv)
{
    const bool coarse = w.cu.size() >= kCoarseGridPixels;
    const PixelSet px = fitFrame ? w.fitPixels(coarse) : w.pixels(coarse);
    const float sa = (float)std::sin(alpha), ca = (float)std::cos(alpha), sb = (float)std::sin(beta), cb = (float)std::cos(beta);
    const float cx = (float)x0, cy = (float)y0, mg = (float)margin;
    // counts and sums of the far pixels, on the positive side of a, of b and of both (masks: the
    // loop vectorises); the quadrants follow
    float nf = 0, na = 0, nb = 0, nab = 0, gf = 0, ga = 0, gb = 0, gab = 0;
    for (int m = 0; m < px.n; m++)
    {
        const float du = px.u[m] - cx, dv = px.v[m] - cy;
        const float a = du * sa - dv * ca, b = du * sb - dv * cb;
        const float far = (std::abs(a) >= mg && std::abs(b) >= mg) ? 1.f : 0.f;
        const float ia = a > 0 ? far : 0.f, ib = b > 0 ? far : 0.f, iab = b > 0 ? ia : 0.f, g = px.g[m];
        nf += far; na += ia; nb += ib; nab += iab; gf += far * g; ga += ia * g; gb += ib * g; gab += iab * g;
    }
    n[0] = nf - na - nb + nab; n[1] = nb - nab; n[2] = na - nab; n[3] = nab;
    sum[0] = gf - ga - gb + gab; sum[1] = gb - gab; sum[2] = ga - gab; sum[3] = gab;
    if (!su || !sv) return;
    for (int q = 0; q < 4; q++) su[q] = sv[q] = 0;
    for (int m = 0; m < px.n; m++)
    {
        const float du = px.u[m] - cx, dv = px.v[m] - cy;
        const float a = du * sa - dv * ca, b = du * sb - dv * cb;
        if (!(std::abs(a) >= mg && std::abs(b) >= mg)) continue;
        const int q = 2 * (a > 0) + (b > 0);
        su[q] += px.u[m]; sv[q] += px.v[m];
    }
}

void wedgeInit(const WindowData& w, InitialValues& out)
{
    double qn[4], qs[4];
    quadrantLevels(w, out.x0, out.y0, out.alpha0, out.beta0, out.margin, qn, qs);
    wedgeFromQuadrants(qn, qs, out);
    out.wedgeDone = true;
}

void wedgeFromQuadrants(const double* qn, const double* qs, InitialValues& out)
{
    // piecewise-constant fits of the pixels far from both edges: the X-corner's two levels
    // (quadrants 0, 3 against 1, 2) and, for each quadrant, the L-corner's wedge against the rest;
    // the better one explains the larger sum of squares (n mean^2 per level)
    double n = 0, sum = 0;
    for (int q = 0; q < 4; q++) { n += qn[q]; sum += qs[q]; }
    auto explained = [](double na, double sa, double nb, double sb) {
        return (na > 0 ? sa * sa / na : 0.0) + (nb > 0 ? sb * sb / nb : 0.0);
    };
    const double eX = explained(qn[0] + qn[3], qs[0] + qs[3], qn[1] + qn[2], qs[1] + qs[2]);
    int best = 0;
    double eL = -1;
    for (int q = 0; q < 4; q++)
    {
        const double e = explained(qn[q], qs[q], n - qn[q], sum - qs[q]);
        if (e > eL) { eL = e; best = q; }
    }
    out.preferL = eL > eX;
    // the wedge {chi_a > 0, chi_b > 0} is quadrant `best`: turn each edge by pi where its side is negative
    std::copy(out.p, out.p + NPARAMS, out.pL);
    if (!(qn[best] > 0 && n - qn[best] > 0)) { out.preferL = false; return; }
    if (!(best & 2)) out.pL[P_ALPHA] += kPi;
    if (!(best & 1)) out.pL[P_BETA] += kPi;
    const double mw = qs[best] / qn[best], mr = (sum - qs[best]) / (n - qn[best]);
    out.pL[P_GAIN] = 0.5 * (mw - mr);
    out.pL[P_OFFSET] = 0.5 * (mw + mr);
}

}} // namespace cv::subpix

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Initial values of the fit (paper Sec. 3.2): the corner, the edge angles, the blur, the gain and
// offset from the window's gradients and gray levels, for the X-corner and the L-corner.
#include "precomp.hpp"
#include "corner_fit.hpp"
#include "model_kernel.hpp"

namespace cv { namespace subpix {

//! the initial X-corner levels explain the far pixels when their RMS about them is within this
//! share of the gain (the L-corner is then not looked at first)
constexpr double kSaddleLevelsFit = 0.3;
//! in windows of half-size below this (5 x 5, 7 x 7, 9 x 9) the gray levels of a blurred corner
//! tell a wedge from a saddle only far from the edges (2 px): else the X-corner is fitted first
//! (ablation.md row kMinLevelsHalfWindow)
SUBPIX_THRESHOLD(int, kMinLevelsHalfWindow, 5);

namespace {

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
//! the L-corner's start takes the quadrants' levels at a margin where each quadrant has at least
//! this many pixels (wedgeInit)
constexpr double kMinWedgePixels = 3;
//! edges that start closer than the model allows are opened to this |cos(beta - alpha)|
constexpr double kMaxInitialCos = 0.9;

/** The histogram of gradient orientations (mod pi), weighted by the squared gradient magnitude
(edges stand out of the noise floor by their SNR squared) and tapered by the distance to the
initial corner; per bin also the weighted doubled-angle vector (to refine the peaks). Besides, the
normal equations of the point closest to all the lines through each pixel orthogonal to its
gradient (cornerSubPix's), and the sums of the blur estimate (the kernel's gradientSums). */
void gradientStats(const WindowData& w, const PixelSet& px, bool coarse, Point2d offset, GradientSums& st)
{
    static thread_local std::vector<float> scratch;
    const int rows = 2 * w.halfH + 3;
    scratch.resize(gradientScratch(px.n, w.stride * rows));
    GradientInput in;
    in.buf = w.buf.data(); in.stride = w.stride; in.rows = rows;
    in.center = (w.halfH + 1) * w.stride + w.halfW + 1;
    in.rowStep = coarse ? 2 : 1;
    in.u = px.u; in.v = px.v; in.n = px.n;
    in.ox = (float)offset.x; in.oy = (float)offset.y;
    in.invR2 = 1.f / (float)(w.halfW * w.halfW + w.halfH * w.halfH);
    in.minShare = kMinGradientShare; in.blurShare = kBlurGradientShare;
    in.scratch = scratch.data();
    modelKernel().gradientSums(in, st);
}

//! the gradient corner, when it is well posed and within kMaxGradientStart of offset; else offset
Point2d gradientStart(const GradientSums& st, Point2d offset)
{
    const double det = st.gxx * st.gyy - st.gxy * st.gxy;
    if (!(det > 1e-9 * (st.gxx + st.gyy) * (st.gxx + st.gyy))) return offset;
    const Point2d q((st.gyy * st.bx - st.gxy * st.by) / det, (st.gxx * st.by - st.gxy * st.bx) / det);
    const Point2d d = q - offset;
    return d.x * d.x + d.y * d.y < kMaxGradientStart * kMaxGradientStart ? q : offset;
}

//! the two edge inclinations alpha < beta < alpha + pi from the two peaks of the orientation
//! histogram; false for a single edge or no structure
bool edgeAngles(const GradientSums& st, double& alpha, double& beta)
{
    const int NB = kOrientationBins;
    // the histogram smoothed (circular), with one bin of each neighbour on either side
    double smooth[NB + 2];
    for (int b = 0; b < NB; b++)
        smooth[b + 1] = st.hist[b == 0 ? NB - 1 : b - 1] + 2 * st.hist[b] + st.hist[b == NB - 1 ? 0 : b + 1];
    smooth[0] = smooth[NB]; smooth[NB + 1] = smooth[1];
    const double* sm = smooth + 1;
    int b1 = 0;
    double top = sm[0];
    for (int b = 1; b < NB; b++)
        if (sm[b] > top) { top = sm[b]; b1 = b; }  // (the first of equal maxima)
    // the second: the highest local maximum far enough from the first (the first of equal ones)
    int b2 = -1;
    double second = 0;
    for (int b = 0; b < NB; b++)
    {
        int d = std::abs(b - b1); d = std::min(d, NB - d);
        const bool peak = d >= kMinPeakSeparation && !(sm[b] < sm[b - 1]) && !(sm[b] < sm[b + 1]);
        if (peak && (b2 < 0 || sm[b] > second)) { b2 = b; second = sm[b]; }
    }
    if (!(sm[b1] > 0) || b2 < 0 || sm[b2] < kSecondPeakShare * sm[b1])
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

bool levelRegression(const PixelSet& px, float cx, float cy, double alpha, double beta, float ref, Levels& out)
{
    const float sa = (float)std::sin(alpha), ca = (float)std::cos(alpha), sb = (float)std::sin(beta), cb = (float)std::cos(beta);
    double s1 = 0, ss = 0, sv = 0, ssv = 0, svv = 0;
    float margin = kLevelMargin;
    // (all pixels when too few are far from the edges, or those that are see one sign only: the
    // wedge of a blurred L-corner in a small window can leave just two quadrants of one sign)
    for (int pass = 0; pass < 2 && (s1 < kMinLevelPixels || !(std::abs(s1 * s1 - ss * ss) > 1e-9 * s1 * s1)); pass++)
    {
        margin = pass == 0 ? kLevelMargin : 0.f;
        // the sums of the regression on s = sgn(chi_a) sgn(chi_b) of the gray levels less ref (the
        // window's mid level: no cancellation)
        LevelSums q;
        modelKernel().levelSums(px.u, px.v, px.g, px.n, cx, cy, sa, ca, sb, cb, margin, ref, q);
        s1 = q.n; ss = q.s; sv = q.g; ssv = q.sg; svv = q.gg;
    }
    const double det = s1 * s1 - ss * ss;  // sum(s^2) = s1
    if (s1 < kMinLevelPixels || !(std::abs(det) > 1e-9 * s1 * s1))
        return false;
    out.lambda = (s1 * ssv - ss * sv) / det;
    const double kappa = (sv - out.lambda * ss) / s1;
    out.kappa = kappa + ref;
    out.n = s1;
    out.sse = svv - kappa * sv - out.lambda * ssv;  // least squares: sum g^2 - beta^T X^T g
    out.margin = margin;
    return true;
}

/** The blur from the gradient profile: across a blurred step of height 2 lambda the derivative is
2 lambda phi(x/sigma)/sigma, so sum|g| / sum|g|^2 = sqrt(pi) sigma / lambda (sums over the
gradients above the noise, taper-weighted; less the Sobel kernel's own smoothing), within
[kMinInitialSigma, kMaxSigmaShare x the half-window]; 1 when the gradients tell nothing. */
double blurFromProfile(const GradientSums& st, double lambda, const WindowData& w)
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
void gainAndBlur(const GradientSums& st, const Levels& lv, const WindowData& w, double& lambda, double& sigma)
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
    const bool coarse = w.image.coarse.u.size() >= kCoarseGridPixels;
    const PixelSet px = w.pixels(coarse);
    // 1. gradients; 2. the edge directions, the gradient corner and the blur sums from them
    GradientSums st;
    gradientStats(w, px, coarse, offset, st);
    offset = gradientStart(st, offset);
    double alpha, beta;
    if (!edgeAngles(st, alpha, beta))
        return false;
    // 3. gain and offset from the gray levels far from both edges through the starting corner
    const float cx = (float)offset.x, cy = (float)offset.y;
    Levels lv;
    if (!levelRegression(px, cx, cy, alpha, beta, 0.5f * (w.minValue + w.maxValue), lv))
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

void quadrantLevels(const WindowData& w, const CornerLines& lines, double margin, QuadrantStats& out, bool fitFrame,
                    bool coordinates)
{
    const bool coarse = w.image.coarse.u.size() >= kCoarseGridPixels;
    const PixelSet px = fitFrame ? w.fitPixels(coarse) : w.pixels(coarse);
    QuadrantSums q;
    modelKernel().quadrantSums(px.u, px.v, px.g, px.n, (float)lines.x0, (float)lines.y0, (float)std::sin(lines.alpha),
                               (float)std::cos(lines.alpha), (float)std::sin(lines.beta), (float)std::cos(lines.beta),
                               (float)margin, 0.f, coordinates, q);
    for (int k = 0; k < 4; k++)
    {
        out.n[k] = q.n[k]; out.sum[k] = q.g[k];
        if (coordinates) { out.su[k] = q.u[k]; out.sv[k] = q.v[k]; }
    }
}

void wedgeInit(const WindowData& w, InitialValues& out)
{
    // the quadrants beyond the levels' margin of both edges; where one of them has (nearly) no pixels
    // there, as the wedge of a narrow L-corner near the window's border, at half the margin, then none
    QuadrantStats q;
    for (const double m : {(double)out.margin, 0.5 * out.margin, 0.0})
    {
        quadrantLevels(w, CornerLines{out.x0, out.y0, out.alpha0, out.beta0}, m, q);
        if (*std::min_element(q.n, q.n + 4) >= kMinWedgePixels) break;
    }
    wedgeFromQuadrants(q.n, q.sum, out);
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

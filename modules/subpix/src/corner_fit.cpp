// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// cornerSubPixModel: Levenberg–Marquardt fit of the blurred-corner model to each window.
#include "precomp.hpp"
#include "corner_fit.hpp"
#include "model_kernel.hpp"

#include <memory>

namespace cv { namespace subpix {

namespace {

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

//! fills buf with the gray values of the rows/columns that are inside the image
template<typename T> void fillGray(const Mat& img, Point c, int halfW, int halfH, int stride, float* buf)
{
    const int cn = img.channels();
    for (int j = -halfH - 1; j <= halfH + 1; j++)
    {
        const int y = c.y + j;
        if (y < 0 || y >= img.rows) continue;
        const int i0 = std::max(-halfW - 1, -c.x), i1 = std::min(halfW + 1, img.cols - 1 - c.x);
        const T* p = img.ptr<T>(y) + (c.x + i0) * cn;
        float* out = buf + (size_t)(j + halfH + 1) * stride + (i0 + halfW + 1);
        const int len = i1 - i0 + 1;
        if (cn == 1)
            for (int i = 0; i < len; i++) out[i] = (float)p[i];
        else  // BGR(A) to gray with the weights of cv::COLOR_BGR2GRAY
            for (int i = 0; i < len; i++, p += cn) out[i] = (float)(0.114 * p[0] + 0.587 * p[1] + 0.299 * p[2]);
    }
}

} // namespace

bool WindowData::load(const Mat& img, Point2d corner, Size win, Size zeroZone)
{
    center = Point(cvRound(corner.x), cvRound(corner.y));
    halfW = win.width; halfH = win.height;
    stride = 2 * halfW + 3;
    // gray values of the window plus a one-pixel rim for the gradients; NaN outside the image
    buf.assign((size_t)stride * (2 * halfH + 3), std::numeric_limits<float>::quiet_NaN());
    int expected = 0;
    switch (img.depth())
    {
    case CV_8U:  fillGray<uchar>(img, center, halfW, halfH, stride, buf.data()); break;
    case CV_16U: fillGray<ushort>(img, center, halfW, halfH, stride, buf.data()); break;
    case CV_32F: fillGray<float>(img, center, halfW, halfH, stride, buf.data()); break;
    default:     fillGray<double>(img, center, halfW, halfH, stride, buf.data()); break;
    }
    // the usable pixels, written through pointers into buffers of the largest size
    const size_t maxN = (size_t)(2 * halfW + 1) * (2 * halfH + 1);
    u.resize(maxN); v.resize(maxN); val.resize(maxN);
    cu.resize(maxN / 2 + halfW + halfH + 2); cv.resize(cu.size()); cval.resize(cu.size());
    float *pu = u.data(), *pv = v.data(), *pg = val.data(), *qu = cu.data(), *qv = cv.data(), *qg = cval.data();
    size_t n = 0, nc = 0;
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    for (int j = -halfH; j <= halfH; j++)
    {
        const float* r = row(j);
        // the row's pixels outside the zero zone: one run, or two on either side of it
        const int zw = std::abs(j) <= zeroZone.height ? zeroZone.width : -1;
        const int runs[2][2] = {{-halfW, zw >= 0 ? -zw - 1 : halfW}, {zw + 1, halfW}};
        for (int k = 0; k < (zw >= 0 ? 2 : 1); k++)
        {
            const int a = runs[k][0], b = runs[k][1];
            expected += std::max(0, b - a + 1);
            // branch-free: every pixel is written, the count advances over the finite ones (NaN
            // outside the image, or a NaN/Inf pixel, or beyond float)
            for (int i = a; i <= b; i++)
            {
                const float g = r[i];
                const bool ok = std::isfinite(g);
                pu[n] = (float)i; pv[n] = (float)j; pg[n] = g; n += ok;
                lo = ok ? std::min(lo, g) : lo; hi = ok ? std::max(hi, g) : hi;
            }
            if (j & 1) continue;
            for (int i = a + (a & 1); i <= b; i += 2)  // the coarse grid: even rows and columns
            {
                const float g = r[i];
                qu[nc] = (float)i; qv[nc] = (float)j; qg[nc] = g; nc += std::isfinite(g);
            }
        }
    }
    u.resize(n); v.resize(n); val.resize(n); cu.resize(nc); cv.resize(nc); cval.resize(nc);
    minValue = n > 0 ? lo : 0.f;
    maxValue = n > 0 ? hi : 0.f;
    halfRange = 0.5 * ((double)maxValue - (double)minValue);
    clipped = (int)val.size() < expected;
    straight = false;
    censored = false;
    clipLow = -std::numeric_limits<float>::infinity(); clipHigh = std::numeric_limits<float>::infinity();
    return (int)val.size() >= std::max(25, expected / 2);
}

bool WindowData::straighten(const Lens& lens)
{
    straight = false;
    if (!frame.set(lens, Point2d(center))) return false;
    // the frame coordinates of the window's grid (interpolated between exact ones), or, where some
    // of those have no ray (near the fold of a strong distortion), each pixel's own
    static thread_local std::vector<Point2d> grid;
    const bool onGrid = frame.gridToFrame(halfW, halfH, grid);
    const int W = 2 * halfW + 1;
    const size_t n = u.size();
    su.resize(n); sv.resize(n); sval.resize(n);
    scu.clear(); scv.clear(); scval.clear();
    size_t m = 0;
    Vec3d near(0, 0, 0);  // the previous pixel's ray, where the lens inversion starts (none yet)
    for (size_t k = 0; k < n; k++)
    {
        const int i = (int)u[k], j = (int)v[k];
        Point2d s;
        if (onGrid) s = grid[(size_t)(j + halfH) * W + i + halfW];
        else if (!frame.toFrame(Point2d(center.x + i, center.y + j), s, &near))
        {
            near = Vec3d(0, 0, 0);
            if (2 * (k + 1 - m) > n) return false;  // more than half of the pixels have no ray
            continue;
        }
        su[m] = (float)s.x; sv[m] = (float)s.y; sval[m] = val[k]; m++;
        if ((i & 1) == 0 && (j & 1) == 0)
        {
            scu.push_back((float)s.x); scv.push_back((float)s.y); scval.push_back(val[k]);
        }
    }
    su.resize(m); sv.resize(m); sval.resize(m);
    if (m < n) clipped = true;
    straight = true;
    return 2 * m >= n;
}

void WindowData::censor(float lo, float hi, double rounding, double noiseFloor)
{
    censored = false;
    if (!(lo > -std::numeric_limits<float>::infinity()) && !(hi < std::numeric_limits<float>::infinity())) return;
    if (minValue > lo + kClipTolerance && maxValue < hi - kClipTolerance) return;  // no pixel at a clipping level
    clipLow = lo; clipHigh = hi;  // (windowNoise leaves the clipped pixels out)
    const PixelSet all = fitPixels(false), coarse = fitPixels(true);
    auto side = [&](float g) { return g <= lo + kClipTolerance ? -1.f : g >= hi - kClipTolerance ? 1.f : 0.f; };
    int n = 0;
    for (int m = 0; m < all.n; m++) n += side(all.g[m]) == 0;
    if (n == all.n || n < std::max(25, (int)(kMinUncensoredShare * all.n))) return;
    auto split = [&](const PixelSet& px, std::vector<float>& ku_, std::vector<float>& kv_, std::vector<float>& kg,
                     std::vector<float>& xu_, std::vector<float>& xv_, std::vector<float>& xs) {
        ku_.clear(); kv_.clear(); kg.clear(); xu_.clear(); xv_.clear(); xs.clear();
        for (int m = 0; m < px.n; m++)
        {
            const float sd = side(px.g[m]);
            if (sd == 0) { ku_.push_back(px.u[m]); kv_.push_back(px.v[m]); kg.push_back(px.g[m]); }
            else { xu_.push_back(px.u[m]); xv_.push_back(px.v[m]); xs.push_back(sd); }
        }
    };
    split(all, ku, kv, kval, xu, xv, xside);
    split(coarse, kcu, kcv, kcval, xcu, xcv, xcside);
    censorLow = lo + rounding; censorHigh = hi - rounding;
    // the likelihood's noise: the window's, where no pixel is clipped (a clipped plateau has none)
    censorNoise = std::max(windowNoise(*this), noiseFloor);
    censored = censorNoise > 0 && std::isfinite(censorNoise);  // (else fitted as it reads)
}

bool initialiseCorner(const WindowData& w, Point2d offset, double initialSigma, InitialValues& out)  // offset: by value, refined below
{
    double* p = out.p;
    // on the coarse grid (every other pixel) when it is large enough: initial values need no more
    const PixelSet px = w.pixels(w.cu.size() >= kSparseGridPixels);
    const float* U = px.u; const float* V = px.v; const float* G = px.g;
    const int count = px.n;

    // 1. Sobel gradients (smooth across the derivative, robust to noise)
    struct Grad { float i, j, gx, gy, mag2; };
    static thread_local std::vector<Grad> grads;
    grads.resize(count);
    int ng = 0;
    float mag2Max = 0;
    for (int m = 0; m < count; m++)
    {
        const int i = (int)U[m], j = (int)V[m];
        const float* r0 = w.row(j - 1) + i; const float* r1 = w.row(j) + i; const float* r2 = w.row(j + 1) + i;
        const float gx = (r0[1] + 2 * r1[1] + r2[1]) - (r0[-1] + 2 * r1[-1] + r2[-1]);
        const float gy = (r2[-1] + 2 * r2[0] + r2[1]) - (r0[-1] + 2 * r0[0] + r0[1]);
        const float mag2 = gx * gx + gy * gy;
        if (!(mag2 > 0) || !(mag2 < std::numeric_limits<float>::infinity())) continue;  // flat, NaN or Inf
        Grad& g = grads[ng++];
        g.i = (float)i; g.j = (float)j; g.gx = gx; g.gy = gy; g.mag2 = mag2;
        mag2Max = std::max(mag2Max, mag2);
    }
    // 2. edge directions: two peaks of the histogram of gradient orientations (mod pi), weighted
    //    by the squared gradient magnitude (edges stand out of the noise floor by their SNR
    //    squared) and tapered by the distance to the initial corner; gradients below 1% of the
    //    largest squared one carry no weight worth an orientation. Per bin also the weighted
    //    doubled-angle vector (to refine the peaks) and the sums of the blur estimate (step 4).
    const int NB = 36;
    double hist[NB] = {0}, binC[NB] = {0}, binS[NB] = {0};
    const float invR2 = 1.f / (float)(w.halfW * w.halfW + w.halfH * w.halfH);
    const float thr = 0.01f * mag2Max, thrSigma = 0.02f * mag2Max;
    const float ox = (float)offset.x, oy = (float)offset.y;
    double gxx = 0, gxy = 0, gyy = 0, bx = 0, by = 0, s1g = 0, s2g = 0;
    for (int m = 0; m < ng; m++)
    {
        const Grad& g = grads[m];
        if (g.mag2 < thr) continue;
        const float dx = g.i - ox, dy = g.j - oy;
        const float taper = 1.f - (dx * dx + dy * dy) * invR2;
        if (!(taper > 0)) continue;
        const float t2 = taper * taper, gx = g.gx, gy = g.gy, wgt = g.mag2 * t2, inv = 1.f / g.mag2;
        float a = atan2Approx(gy, gx);  // 0.1 degree accuracy: enough for 5-degree bins
        if (a < 0) a += (float)kPi;
        const int bin = std::min(NB - 1, std::max(0, (int)(a * (float)(NB / kPi))));
        hist[bin] += wgt;
        binC[bin] += wgt * ((gx * gx - gy * gy) * inv);
        binS[bin] += wgt * (2 * gx * gy * inv);
        // Foerstner / cornerSubPix normal equations: the corner is the point closest to all the
        // lines through each pixel orthogonal to its gradient
        const float txx = t2 * gx * gx, txy = t2 * gx * gy, tyy = t2 * gy * gy;
        gxx += txx; gxy += txy; gyy += tyy;
        bx += txx * g.i + txy * g.j; by += txy * g.i + tyy * g.j;
        if (g.mag2 >= thrSigma)
        {
            const float d = std::sqrt(g.mag2) * 0.125f;  // Sobel = 8 x the derivative
            s1g += t2 * d; s2g += t2 * d * d;
        }
    }
    // starting corner: the gradient estimate when it is well posed and near the input
    {
        const double det = gxx * gyy - gxy * gxy;
        if (det > 1e-9 * (gxx + gyy) * (gxx + gyy))
        {
            const Point2d q((gyy * bx - gxy * by) / det, (gxx * by - gxy * bx) / det);
            if (std::hypot(q.x - offset.x, q.y - offset.y) < 2.5) offset = q;
        }
    }
    double smooth[NB];
    for (int b = 0; b < NB; b++)
        smooth[b] = hist[(b + NB - 1) % NB] + 2 * hist[b] + hist[(b + 1) % NB];
    int b1 = (int)(std::max_element(smooth, smooth + NB) - smooth);
    // second peak: the highest local maximum at least 25 degrees from the first (a shoulder of
    // the first peak is no second edge)
    int b2 = -1;
    for (int b = 0; b < NB; b++)
    {
        int d = std::abs(b - b1); d = std::min(d, NB - d);
        if (d < 5) continue;
        if (smooth[b] < smooth[(b + NB - 1) % NB] || smooth[b] < smooth[(b + 1) % NB]) continue;
        if (b2 < 0 || smooth[b] > smooth[b2]) b2 = b;
    }
    if (!(smooth[b1] > 0) || b2 < 0 || smooth[b2] < 0.08 * smooth[b1])
        return false;  // a single edge or no structure
    // refine each peak by the weighted circular mean (doubled angles) of the orientations within
    // two bins of it
    double sc[2] = {0, 0}, ss2[2] = {0, 0};
    for (int q = 0; q < 2; q++)
        for (int d = -2; d <= 2; d++)
        {
            const int bin = ((q == 0 ? b1 : b2) + d + NB) % NB;
            sc[q] += binC[bin]; ss2[q] += binS[bin];
        }
    // an edge with normal angle phi has inclination phi + pi/2; order alpha < beta < alpha + pi
    double alpha = 0.5 * std::atan2(ss2[0], sc[0]) + 0.5 * kPi, beta = 0.5 * std::atan2(ss2[1], sc[1]) + 0.5 * kPi;
    alpha -= kPi * std::floor(alpha / kPi);
    beta -= kPi * std::floor(beta / kPi);
    if (beta < alpha) beta += kPi;

    // 3. gain and offset: regression of the pixels far from both edges on sgn(chi_a) sgn(chi_b)
    const float sa = (float)std::sin(alpha), ca = (float)std::cos(alpha), sb = (float)std::sin(beta), cb = (float)std::cos(beta);
    const float cx = (float)offset.x, cy = (float)offset.y;  // the refined starting corner
    double s1 = 0, ss = 0, sv = 0, ssv = 0, svv = 0;
    float margin = 2.f;
    for (int pass = 0; pass < 2 && s1 < 10; pass++)
    {
        margin = pass == 0 ? 2.f : 0.f;
        // per-row partial sums in float (at most a window row of gray levels), the total in double
        s1 = ss = sv = ssv = svv = 0;
        for (int m0 = 0; m0 < count; m0 += 64)
        {
            float f1 = 0, fs = 0, fv = 0, fsv = 0, fvv = 0;
            const int m1 = std::min(count, m0 + 64);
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
    if (s1 < 10 || !(std::abs(det) > 1e-9 * s1 * s1))
        return false;
    const double lambda = (s1 * ssv - ss * sv) / det;
    const double kappa = (sv - lambda * ss) / s1;

    p[P_X] = offset.x; p[P_Y] = offset.y;
    p[P_ALPHA] = alpha; p[P_BETA] = beta;
    p[P_SIGMA] = initialSigma > 0 ? initialSigma : 1.0;
    if (!(initialSigma > 0))
    {
        // 4. blur from the gradient profile: across a blurred step of height 2 lambda the
        //    derivative is 2 lambda phi(x/sigma)/sigma, so sum|g| / sum|g|^2 = sqrt(pi) sigma / lambda
        //    (sums over the gradients above the noise, taper-weighted, from step 2; the Sobel
        //    kernel's own smoothing adds about 0.4 px^2 to sigma^2)
        if (s2g > 0)
        {
            const double se = std::abs(lambda) * s1g / (std::sqrt(kPi) * s2g);
            const double maxSigma = std::max(0.25 * std::max(w.halfW, w.halfH), 0.5);
            p[P_SIGMA] = std::min(std::max(std::sqrt(std::max(se * se - 0.4, 0.0)), 0.5), maxSigma);
        }
    }
    p[P_GAIN] = lambda; p[P_OFFSET] = kappa;
    p[P_CURV_A] = p[P_CURV_B] = 0;
    {
        // noisy orientations can start the edges closer than the model allows (|cos| > 0.925):
        // open them symmetrically to |cos| = 0.9 and let the fit find the angle
        const double mid = 0.5 * (p[P_ALPHA] + p[P_BETA]);
        double d = p[P_BETA] - p[P_ALPHA];
        if (std::cos(d) > 0.9) d = std::acos(0.9);
        else if (std::cos(d) < -0.9) d = kPi - std::acos(0.9);
        p[P_ALPHA] = mid - 0.5 * d; p[P_BETA] = mid + 0.5 * d;
    }
    // the frame of the gray-level regression, for the L-corner's initial values (wedgeInit)
    out.x0 = cx; out.y0 = cy; out.alpha0 = alpha; out.beta0 = beta; out.margin = margin;
    // the X-corner's two levels explain the far pixels (RMS about them within kSaddleLevelsFit of
    // the gain): no need to look at the L-corner first; otherwise compare the two by their levels
    const double sse = svv - kappa * sv - lambda * ssv;  // least squares: sum g^2 - beta^T X^T g
    out.preferL = false;
    out.wedgeDone = false;
    // (in windows smaller than 11 x 11 levels that had to include the blurred pixels, margin 0,
    // tell neither: the X-corner first, the drop-in's usual case; see kMinLevelsHalfWindow)
    const bool levelsTell = margin > 0 || std::min(w.halfW, w.halfH) >= kMinLevelsHalfWindow;
    if (levelsTell && !(sse <= s1 * (kSaddleLevelsFit * lambda) * (kSaddleLevelsFit * lambda)))
        wedgeInit(w, out);
    return true;
}

void quadrantLevels(const WindowData& w, double x0, double y0, double alpha, double beta, double margin,
                    double n[4], double sum[4], bool fitFrame, double* su, double* sv)
{
    const bool coarse = w.cu.size() >= kSparseGridPixels;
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

//! the pixels one stage of the fit uses (pointers into the WindowData) and the fit's scratch buffers
struct StageData
{
    const float* u = 0;
    const float* v = 0;
    const float* val = 0;
    int n = 0;
    CensoredSet x = kNoCensoredPixels;  // the censored pixels (WindowData::censor)
    // the quadrature path's pixel averages, and the kernels' scratch
    std::vector<float> C, dC[NGEOM];
    BatchWorkspace ws;

    //! all pixels of the window, or the coarse grid
    void select(const WindowData& w, bool coarse)
    {
        const PixelSet px = w.fitPixels(coarse);
        u = px.u; v = px.v; val = px.g; n = px.n;
        x = w.censoredPixels(coarse);
    }
};

namespace {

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

//! the quadrature's points and weights as the kernels take them (at most 16); their count
inline int quadPoints(const PixelQuadrature& quad, float* qx, float* qy, float* qw)
{
    const int nq = (int)std::min(quad.weights.size(), (size_t)16);
    for (int q = 0; q < nq; q++)
    {
        qx[q] = (float)quad.offsets[q].x; qy[q] = (float)quad.offsets[q].y; qw[q] = (float)quad.weights[q];
    }
    return nq;
}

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

/** Adds the censored pixels' terms to ne (a Tobit likelihood, Tobin 1958). A pixel at the upper
clipping level observes only that the gray level mu + noise is above it: likelihood Phi(t),
t = (mu - high) / s (at the lower level t = (low - mu) / s), s the noise sigma. In the units of the
cost (sum r^2 = -2 s^2 log-likelihood + const) its term is -2 s^2 log Phi(t); its gradient is that
of a residual r = -+ s m(t) (m = phi / Phi: the expected excess of the true gray level over the
level), its Gauss–Newton weight the curvature m (m + t), in (0, 1). The fit is then the
maximum-likelihood one of clipped data: far beyond the level a pixel adds nothing, a model on the
wrong side of it a residual to the level. Columns as the kernel's: (Lambda dC, C, 1, u, v, u C, v C). */
void accumulateCensored(const CornerFrame& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, int ng, bool planes)
{
    const CensoredSet& x = sd.x;
    const int n = x.n;
    const KernelScratch scratch = sd.ws.get(n, true);
    float qx[16], qy[16], qw[16];
    const int nq = quadPoints(quad, qx, qy, qw);
    sd.C.resize(std::max(sd.C.size(), (size_t)n));
    float* dC[NGEOM];
    for (int i = 0; i < NGEOM; i++) { sd.dC[i].resize(sd.C.size()); dC[i] = sd.dC[i].data(); }
    modelKernel().pixelAverage(f, x.u, x.v, n, qx, qy, qw, nq, sd.C.data(), dC, scratch);
    const double* p = f.p;
    const double s = x.noise;
    int cols[NPARAMS], m = 0;  // the parameters the columns belong to
    for (int a = 0; a < ng; a++) cols[m++] = a;
    for (int l = P_GAIN; l < (planes ? (int)NPARAMS : (int)P_OFFSET_U); l++) cols[m++] = l;
    for (int i = 0; i < n; i++)
    {
        const double u = x.u[i], v = x.v[i], C = sd.C[i];
        const double Lambda = p[P_GAIN] + p[P_GAIN_U] * u + p[P_GAIN_V] * v;
        const double mu = p[P_OFFSET] + p[P_OFFSET_U] * u + p[P_OFFSET_V] * v + Lambda * C;
        const bool upper = x.side[i] > 0;
        const double t = upper ? (mu - x.high) / s : (x.low - mu) / s;
        double logPhi, mills;
        logPhiMills(t, logPhi, mills);
        const double r = upper ? -s * mills : s * mills;
        const double wt = std::min(std::max(mills * (mills + t), 0.0), 1.0);
        double J[NPARAMS];
        int k = 0;
        for (int a = 0; a < ng; a++) J[k++] = Lambda * dC[a][i];
        J[k++] = C; J[k++] = 1;
        if (planes) { J[k++] = u; J[k++] = v; J[k++] = u * C; J[k++] = v * C; }
        for (int a = 0; a < m; a++)
        {
            ne.g[cols[a]] += r * J[a];
            for (int b = 0; b < m; b++) ne.A(cols[a], cols[b]) += wt * J[a] * J[b];
        }
        ne.cost -= 2 * s * s * logPhi;
    }
}

/** normal equations of the model at f over the stage's pixels (the kernel chosen for this CPU):
the curvature columns when curved, those of the illumination planes when planes */
void accumulate(const CornerFrame& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, bool curved, bool planes)
{
    const ModelKernel& kernel = modelKernel();
    const int n = sd.n;
    // with straight edges the curvature columns are not needed (those parameters are held at 0)
    const int ng = curved ? (int)NGEOM : (int)P_CURV_A;
    NormalSums sums;
    const KernelScratch scratch = sd.ws.get(n, quad.weights.size() > 1);
    if (quad.weights.size() == 1)
        kernel.normalEquations(f, sd.u, sd.v, sd.val, n, ng, planes, sums, scratch);
    else
    {
        // area average of C_f over each pixel: weighted sum over the quadrature points
        float qx[16], qy[16], qw[16];
        const int nq = quadPoints(quad, qx, qy, qw);
        sd.C.resize(n);
        float* dC[NGEOM];
        for (int i = 0; i < NGEOM; i++) { sd.dC[i].resize(n); dC[i] = sd.dC[i].data(); }
        kernel.pixelAverage(f, sd.u, sd.v, n, qx, qy, qw, nq, sd.C.data(), dC, scratch);
        kernel.normalFromColumns(f, sd.u, sd.v, sd.C.data(), dC, sd.val, n, ng, planes, sums);
    }
    for (int i = 0; i < NPARAMS; i++)
    {
        ne.g[i] = sums.g[i];
        for (int j = 0; j < NPARAMS; j++) ne.A(i, j) = sums.A[i][j];
    }
    ne.cost = ne.rss = sums.cost;
    ne.n = n;
    if (sd.x.n > 0) accumulateCensored(f, quad, sd, ne, ng, planes);
}

inline void accumulate(const CornerFrame& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, unsigned free)
{
    accumulate(f, quad, sd, ne, (free & FREE_CURVED) != 0, (free & FREE_PLANES) != 0);
}

//! holds the parameters that are not free at their value: identity rows and columns, zero right-hand side
void holdParams(MatP& M, VecP& rhs, unsigned free)
{
    for (int i = 0; i < NPARAMS; i++)
        if (!((free >> i) & 1))
        {
            M.row(i).setZero(); M.col(i).setZero(); M(i, i) = 1; rhs[i] = 0;
        }
}

/** Cholesky factorisation M = L L^T of the block of the free parameters of a symmetric matrix;
ok = false when that block is not positive definite. */
struct FreeCholesky
{
    int n = 0;
    int idx[NPARAMS];
    double L[NPARAMS][NPARAMS];
    bool ok = false;

    //! of M + mu diag(M) (diagonal entries at least 1e-12 for the damping)
    FreeCholesky(const MatP& M, unsigned free, double mu = 0)
    {
        for (int i = 0; i < NPARAMS; i++)
            if ((free >> i) & 1) idx[n++] = i;
        for (int j = 0; j < n; j++)
        {
            const double mjj = M(idx[j], idx[j]);
            double d = mjj + mu * std::max(mjj, 1e-12);
            for (int k = 0; k < j; k++) d -= L[j][k] * L[j][k];
            if (!(d > 0)) return;  // also NaN
            L[j][j] = std::sqrt(d);
            const double inv = 1 / L[j][j];
            for (int i = j + 1; i < n; i++)
            {
                double s = M(idx[i], idx[j]);
                for (int k = 0; k < j; k++) s -= L[i][k] * L[j][k];
                L[i][j] = s * inv;
            }
        }
        ok = true;
    }
    //! x = M^-1 b on the free parameters, 0 on the held ones
    VecP solve(const VecP& b) const
    {
        double y[NPARAMS];
        for (int i = 0; i < n; i++)
        {
            double s = b[idx[i]];
            for (int k = 0; k < i; k++) s -= L[i][k] * y[k];
            y[i] = s / L[i][i];
        }
        VecP x = VecP::Zero();
        for (int i = n - 1; i >= 0; i--)
        {
            double s = y[i];
            for (int k = i + 1; k < n; k++) s -= L[k][i] * x[idx[k]];
            x[idx[i]] = s / L[i][i];
        }
        return x;
    }
};

//! damped Gauss–Newton step (A + mu diag(A)) delta = -g on the free parameters
VecP dampedStep(const Normal& ne, double mu, unsigned free)
{
    const FreeCholesky chol(ne.A, free, mu);
    if (chol.ok)
        return chol.solve(-ne.g);
    // not positive definite (rank-deficient Jacobian): the pivoting LDLT, which stays finite or
    // gives a non-finite step that the caller rejects
    MatP M = ne.A;
    for (int i = 0; i < NPARAMS; i++) M(i, i) += mu * std::max(ne.A(i, i), 1e-12);
    VecP rhs = -ne.g;
    holdParams(M, rhs, free);
    return M.ldlt().solve(rhs);
}

//! the change of the cost the linearised model predicts for the step delta (0 on the held
//! parameters): 2 g^T delta + delta^T A delta
double linearisedChange(const Normal& ne, const VecP& delta)
{
    double q = 0;
    for (int i = 0; i < NPARAMS; i++)
    {
        if (delta[i] == 0) continue;
        double r = 0;
        for (int j = 0; j < NPARAMS; j++) r += ne.A(i, j) * delta[j];
        q += delta[i] * (2 * ne.g[i] + r);
    }
    return q;
}

/** The illumination planes the window shows (CORNER_LIGHT_AUTO), from the normal equations ne
(with the planes' rows) near the fit with the parameters free: the offset plane, then the gain
plane, each freed when the decrease of the cost it adds to a Gauss–Newton step is significant
(a score test: chi^2 with 2 degrees of freedom in units of the residual variance). The decrease
g_M^T A_MM^-1 g_M of a leading set M of parameters is |L_M^-1 g_M|^2 with the Cholesky factor of
all of them, whose order is the free ones, the offset plane, the gain plane (P_*): one factorisation. */
unsigned lightPlanes(const Normal& ne, unsigned free)
{
    const FreeCholesky chol(ne.A, free | FREE_PLANES);
    if (!chol.ok) return free;
    const int nf = chol.n - 4;  // the free parameters come first, then P_OFFSET_U, P_OFFSET_V, P_GAIN_U, P_GAIN_V
    double y[NPARAMS], dec[3] = {0, 0, 0};  // decrease with the free ones, + offset plane, + both planes
    for (int i = 0; i < chol.n; i++)
    {
        double s = ne.g[chol.idx[i]];
        for (int k = 0; k < i; k++) s -= chol.L[i][k] * y[k];
        y[i] = s / chol.L[i][i];
        for (int m = i < nf ? 0 : i < nf + 2 ? 1 : 2; m < 3; m++) dec[m] += y[i] * y[i];
    }
    const double var = std::max(ne.rss - dec[2], 0.0) / std::max(1, ne.n - chol.n);
    if (!(var > 0)) return free;
    const double t = kLightPlaneChi2 * var;
    if (!(dec[1] - dec[0] > t)) return free;
    return free | FREE_OFFSET_PLANE | (dec[2] - dec[1] > t ? (unsigned)FREE_GAIN_PLANE : 0u);
}

struct Stage
{
    int status = CORNER_MAX_ITER;
    int iterations = 0;
};

/** Levenberg–Marquardt on the pixels idx, from p (updated in place) for at most maxIters steps,
stopping when the corner moves by less than eps, the parameters free. ne receives the normal equations at the final p. */
Stage lmStage(const WindowData& w, StageData& sd, const FitSettings& s, int shape, const PixelQuadrature& quad,
              Point2d offset, int maxIters, double eps, double* p, Normal& ne, unsigned free)
{
    Stage st;
    CornerFrame f;
    if (!f.set(s.params.model, p, s.params.tanhRho, shape)) { st.status = CORNER_DEGENERATE; return st; }
    accumulate(f, quad, sd, ne, free);
    st.iterations = 1;
    const double maxSigma = std::max(w.halfW, w.halfH);
    double mu = s.params.lmDamping;
    int rejects = 0;
    Normal trial;
    for (int it = 0; it < maxIters; it++)
    {
        const VecP delta = dampedStep(ne, mu, free);
        double pn[NPARAMS];
        for (int i = 0; i < NPARAMS; i++) pn[i] = p[i] + delta[i];
        const double step2 = delta[P_X] * delta[P_X] + delta[P_Y] * delta[P_Y];
        const double dx = pn[P_X] - offset.x, dy = pn[P_Y] - offset.y;
        const bool inBound = dx * dx + dy * dy <= s.maxShift * s.maxShift;
        if (step2 <= eps * eps && inBound && f.set(s.params.model, pn, s.params.tanhRho, shape))
        {
            // converged: a step below eps is taken without evaluating the model again (as
            // cv::cornerSubPix does); ne stays that of the previous point
            for (int i = 0; i < NPARAMS; i++) p[i] = pn[i];
            st.status = CORNER_CONVERGED;
            return st;
        }
        bool accepted = false;
        if (delta.allFinite() && inBound && pn[P_SIGMA] > 0.1 && pn[P_SIGMA] < maxSigma &&
            f.set(s.params.model, pn, s.params.tanhRho, shape))
        {
            accumulate(f, quad, sd, trial, free);
            st.iterations++;
            // the cost is summed from float residuals: changes below 1e-6 of it are rounding
            accepted = std::isfinite(trial.cost) && trial.cost <= ne.cost * (1 + 1e-6);
        }
        if (!accepted)
        {
            if (inBound && step2 <= 100 * eps * eps)
            {
                // a step within 10 eps that does not lower the cost: at the minimum
                st.status = CORNER_CONVERGED;
                return st;
            }
            mu *= 10;
            if (++rejects > s.params.lmMaxRejects)
            {
                // no step lowers the cost: at a minimum, unless the steps kept leaving the window
                st.status = inBound ? CORNER_CONVERGED : CORNER_DIVERGED;
                return st;
            }
            continue;
        }
        rejects = 0;
        // damping by the gain ratio (Nielsen 1999): the actual over the predicted decrease of the
        // cost; a poor ratio (a step that overshoots along a curved valley) raises the damping
        const double predicted = -linearisedChange(ne, delta);
        const double ratio = predicted > 0 ? (ne.cost - trial.cost) / predicted : 0.0;
        mu = std::max(mu * std::max(1.0 / 3, 1 - std::pow(2 * ratio - 1, 3)), 1e-10);
        for (int i = 0; i < NPARAMS; i++) p[i] = pn[i];
        ne = trial;
        if (step2 <= eps * eps)
        {
            st.status = CORNER_CONVERGED;
            return st;
        }
    }
    return st;
}

//! Reduces alpha to [0, pi) and beta to [alpha, alpha + pi); each half-turn of one edge flips
//! the sign of sgn(chi_a) sgn(chi_b), which the sign of lambda absorbs, and of that edge's curvature.
void canonicalAngles(double& alpha, double& beta, double& lambda, double& ca, double& cb)
{
    const double m = std::floor(alpha / kPi);
    alpha -= m * kPi;
    if (std::fmod(std::abs(m), 2.0) == 1.0) { lambda = -lambda; ca = -ca; }
    const double n = std::floor((beta - alpha) / kPi);
    beta -= n * kPi;
    if (std::fmod(std::abs(n), 2.0) == 1.0) { lambda = -lambda; cb = -cb; }
}

} // namespace

//! the coarse stage (a quarter of the pixels) runs until the corner moves by less than this (px)
static const double kCoarseEps = 0.005;
//! the coarse stage runs on every other row and column when those hold at least this many pixels
//! (those of a 15 x 15 window are 49, of a 17 x 17 one 81), else on all pixels
static const size_t kCoarseGridPixels = 50;
//! the final step from the coarse solution is taken on the linearised model up to this size (px);
//! a larger one runs the Levenberg–Marquardt iterations on the fine pixels
static const double kFinalStep = 0.25;

//! the fit's schedule for one corner type from the initial parameters p0 (coarse stage, final step, curved edges, covariance)
static void fitModel(const WindowData& w, Point2d offset, const FitSettings& s, int shape, const double* p0, CornerFit& out,
                     StageData& scratch)
{
    out = CornerFit();
    out.type = shape;
    double p[NPARAMS];
    std::copy(p0, p0 + NPARAMS, p);
    PixelQuadrature quad;
    quad.set(s.params.pixelQuadrature);
    Normal ne;
    int status;
    // coarse stage on a quarter of the pixels (every other row and column) until the corner
    // moves by less than kCoarseEps, then the fine stage on all pixels (those beyond
    // CornerFrame::kTail sigmas of both edges enter the normal equations as the ideal step)
    // Small windows (a coarse grid below kCoarseGridPixels) run the coarse stage on all pixels: its
    // last step, below kCoarseEps, is the final step (taken without evaluating the model again).
    StageData& sd = scratch;
    const bool sparse = (size_t)w.fitPixels(true).n >= kCoarseGridPixels;
    // the illumination planes: free throughout (CORNER_LIGHT_PLANES), or freed by the score test
    // at the final step of large windows (CORNER_LIGHT_AUTO; see lightPlanes)
    unsigned free = s.params.illumination == CORNER_LIGHT_PLANES ? (unsigned)(FREE_STRAIGHT | FREE_PLANES) : (unsigned)FREE_STRAIGHT;
    // (not in a lens-straightened frame: its pixels are not a uniform grid and the image's blur
    // varies across it, which the planes' columns partly take up: + lens at k1 = -5 went from
    // 0.99x to 1.20x its bound with the test, distortion.md)
    const bool testLight = s.params.illumination == CORNER_LIGHT_AUTO && sparse && !w.straight;
    Stage coarse, fine;
    if (s.maxIters > 1 || !sparse)
    {
        sd.select(w, sparse);
        coarse = lmStage(w, sd, s, shape, quad, offset, sparse ? s.maxIters - 1 : s.maxIters, std::max(s.eps, kCoarseEps), p, ne, free);
        if (coarse.status == CORNER_DIVERGED || coarse.status == CORNER_DEGENERATE)
        {
            out.status = coarse.status; out.iterations = coarse.iterations;
            return;
        }
    }
    const int fineIters = std::max(1, s.maxIters - std::max(0, coarse.iterations - 1));
    CornerFrame f0;
    const bool coarseDone = sparse && coarse.status == CORNER_CONVERGED && f0.set(s.params.model, p, s.params.tanhRho, shape);
    sd.select(w, false);
    bool stepped = !sparse;
    if (!sparse) { fine = coarse; coarse = Stage(); }
    if (coarseDone)
    {
        // the coarse solution is within a few hundredths of a pixel of the optimum over the fine
        // pixels: one Gauss–Newton step there on the linearised model, without evaluating the
        // model again (as cv::cornerSubPix takes its last step); the cost is the linearised one.
        // The same normal equations tell whether the window shows uneven light (testLight).
        accumulate(f0, quad, sd, ne, false, testLight || (free & FREE_PLANES));
        if (testLight) free = lightPlanes(ne, free);
        const VecP delta = dampedStep(ne, 1e-9, free);
        double pn[NPARAMS];
        for (int i = 0; i < NPARAMS; i++) pn[i] = p[i] + delta[i];
        const double dx = pn[P_X] - offset.x, dy = pn[P_Y] - offset.y;
        CornerFrame fn;
        if (delta.allFinite() && std::hypot(delta[P_X], delta[P_Y]) <= kFinalStep &&
            dx * dx + dy * dy <= s.maxShift * s.maxShift && pn[P_SIGMA] > 0.1 &&
            fn.set(s.params.model, pn, s.params.tanhRho, shape))
        {
            const double change = linearisedChange(ne, delta);
            ne.cost = std::max(ne.cost + change, 0.0);
            ne.rss = std::max(ne.rss + change, 0.0);  // (with censored pixels: near enough)
            std::copy(pn, pn + NPARAMS, p);
            fine.status = CORNER_CONVERGED;
            fine.iterations = 1;
            stepped = true;
        }
    }
    if (!stepped)
        fine = lmStage(w, sd, s, shape, quad, offset, fineIters, s.eps, p, ne, free);
    status = fine.status;
    out.iterations = coarse.iterations + fine.iterations;
    const int nFit = sd.n;  // pixels in the cost
    if (s.params.curvedEdges && status != CORNER_DIVERGED && status != CORNER_DEGENERATE)
    {
        // curved edges from the straight solution, kept when the two curvatures lower the cost
        // significantly: chi^2(2) at p = 0.001 (13.8) in units of the residual variance
        double pc[NPARAMS];
        std::copy(p, p + NPARAMS, pc);
        Normal nc;
        const Stage cs = lmStage(w, sd, s, shape, quad, offset, fineIters, s.eps, pc, nc, free | FREE_CURVED);
        out.iterations += cs.iterations;
        const double var = ne.variance(freeCount(free | FREE_CURVED));
        if ((cs.status == CORNER_CONVERGED || cs.status == CORNER_MAX_ITER) && ne.cost - nc.cost > 13.8 * var)
        {
            std::copy(pc, pc + NPARAMS, p);
            ne = nc; status = cs.status; free |= FREE_CURVED;
        }
    }
    CornerFrame f;
    if (status == CORNER_DEGENERATE || !f.set(s.params.model, p, s.params.tanhRho, shape))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }

    const int N = nFit;
    const double sigma2 = ne.variance(freeCount(free));
    if (status == CORNER_DIVERGED)
    {
        out.status = status;
        return;
    }
    // degenerate geometry: shear below ~26 degrees (or above ~154)
    if (std::abs(f.rho) > 0.9)
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    // the gain and offset at the corner (the planes are in window coordinates)
    const double gain0 = p[P_GAIN] + p[P_GAIN_U] * p[P_X] + p[P_GAIN_V] * p[P_Y];
    const double offset0 = p[P_OFFSET] + p[P_OFFSET_U] * p[P_X] + p[P_OFFSET_V] * p[P_Y];
    if (std::abs(gain0) < s.minContrast || std::abs(gain0) < s.params.minSNR * std::sqrt(sigma2))
    {
        // the model check tells a low contrast (the residual is the window's noise) from a misfit
        out.status = CORNER_LOW_CONTRAST;
        out.rmse = std::sqrt(ne.rss / std::max(1, N));
        out.gain = gain0;
        out.pixels = N;
        return;
    }
    // position block of sigma^2 (J^T J)^-1: two solves with the Cholesky factor
    const FreeCholesky chol(ne.A, free);
    MatP cov = MatP::Zero();
    if (chol.ok)
    {
        const VecP cx = chol.solve(VecP::Unit(P_X)) * sigma2, cy = chol.solve(VecP::Unit(P_Y)) * sigma2;
        cov(0, 0) = cx[P_X]; cov(0, 1) = cov(1, 0) = cx[P_Y]; cov(1, 1) = cy[P_Y];
    }
    else
        cov.setConstant(std::numeric_limits<double>::quiet_NaN());  // singular: degenerate
    if (!cov.allFinite() || !(cov(0, 0) >= 0) || !(cov(1, 1) >= 0))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    // canonical form: lambda > 0, 0 <= alpha < pi, alpha < beta < alpha + pi (X); angles in
    // [0, 2 pi) and lambda of either sign (L: a half-turn of an edge moves the wedge)
    double alpha = p[P_ALPHA], beta = p[P_BETA], lambda = gain0, ca = p[P_CURV_A], cb = p[P_CURV_B];
    if (shape == CORNER_TYPE_L)
    {
        alpha -= 2 * kPi * std::floor(alpha / (2 * kPi));
        beta -= 2 * kPi * std::floor(beta / (2 * kPi));
    }
    else
        canonicalAngles(alpha, beta, lambda, ca, cb);
    if (lambda < 0 && shape != CORNER_TYPE_L)
    {
        // the other quadrant is the bright one: the same corner with the roles of the edges swapped
        std::swap(alpha, beta); std::swap(ca, cb);
        canonicalAngles(alpha, beta, lambda, ca, cb);
    }
    const double gainSign = lambda * gain0 < 0 ? -1.0 : 1.0;  // the gain plane turns with the gain
    out.status = (status == CORNER_CONVERGED && w.clipped) ? CORNER_CLIPPED : status;
    out.x = p[P_X]; out.y = p[P_Y];
    out.rmse = std::sqrt(ne.rss / std::max(1, N));
    out.sigma = p[P_SIGMA];
    out.alpha = alpha; out.beta = beta;
    out.gain = lambda; out.offset = offset0;
    out.offsetU = p[P_OFFSET_U]; out.offsetV = p[P_OFFSET_V];
    out.gainU = gainSign * p[P_GAIN_U]; out.gainV = gainSign * p[P_GAIN_V];
    out.curvA = ca; out.curvB = cb;
    out.covXX = cov(0, 0); out.covXY = cov(0, 1); out.covYY = cov(1, 1);
    out.pixels = N;
    out.shift = std::hypot(p[P_X] - offset.x, p[P_Y] - offset.y);
}

double windowNoise(const WindowData& w)
{
    // Immerkaer's operator, the product of the second differences along x and y: flat and
    // linear gray levels give 0, blurred edges little (a fourth derivative), white noise of
    // variance s^2 a response of variance 36 s^2. The median of |response| is robust to the
    // pixels near the apex: s = median / (0.6745 * 6). On every other pixel of large windows.
    static thread_local std::vector<float> resp;
    // (not where a pixel of the 3 x 3 neighbourhood is at a clipping level: a clipped plateau is flat)
    const bool clip = w.clipLow > -std::numeric_limits<float>::infinity() || w.clipHigh < std::numeric_limits<float>::infinity();
    const float lo = w.clipLow + kClipTolerance, hi = w.clipHigh - kClipTolerance;
    auto clippedAround = [lo, hi](const float* a, const float* b, const float* c) {
        const float mn = std::min({a[-1], a[0], a[1], b[-1], b[0], b[1], c[-1], c[0], c[1]});
        const float mx = std::max({a[-1], a[0], a[1], b[-1], b[0], b[1], c[-1], c[0], c[1]});
        return mn <= lo || mx >= hi;
    };
    const int step = (2 * w.halfW + 1) * (2 * w.halfH + 1) >= kNoiseSparsePixels ? 2 : 1;
    resp.clear();
    for (int j = -w.halfH; j <= w.halfH; j += step)
    {
        const float* r0 = w.row(j - 1); const float* r1 = w.row(j); const float* r2 = w.row(j + 1);
        for (int i = -w.halfW; i <= w.halfW; i += step)
        {
            const float a = r0[i - 1] - 2 * r0[i] + r0[i + 1], b = r1[i - 1] - 2 * r1[i] + r1[i + 1],
                        c = r2[i - 1] - 2 * r2[i] + r2[i + 1];
            const float x = a - 2 * b + c;
            if (std::isfinite(x) && !(clip && clippedAround(r0 + i, r1 + i, r2 + i))) resp.push_back(std::abs(x));
        }
    }
    if (resp.empty()) return 0;
    std::nth_element(resp.begin(), resp.begin() + resp.size() / 2, resp.end());
    return resp[resp.size() / 2] / (0.6745 * 6);
}

//! the fit's RMSE is what the window's noise explains (or below kResidualFloor of the gain)
static bool residualExplained(const CornerFit& fit, const WindowData& w, const FitSettings& s, double& noise)
{
    // (of the gain, or of the window's own contrast when the gain is larger: a misfit can push
    // the gain far beyond the gray levels there are)
    if (fit.rmse <= kResidualFloor * std::min(std::abs(fit.gain), w.halfRange))
        return true;
    if (!(noise > 0)) noise = windowNoise(w);
    const double tau = kResidualNoiseRatio + kResidualNoiseSpread / std::sqrt((double)std::max(fit.pixels, 1));
    const double level = std::max(std::max(noise, s.quantNoise), kNoiseFloorShare * 2 * std::abs(fit.gain));
    return fit.rmse <= tau * level;
}

//! the gray levels where the fitted model is flat (farther than kFlatMargin sigmas, at least 1.5 px,
//! from both edges) are the model's K +- Lambda (the planes at the quadrant's mean pixel), quadrant
//! by quadrant, within kLevelTolerance |lambda|
static bool levelsExplained(const CornerFit& fit, const WindowData& w)
{
    double n[4], sum[4], su[4] = {0, 0, 0, 0}, sv[4] = {0, 0, 0, 0};
    // (the quadrants' mean pixels only matter when the planes were freed)
    const bool planes = fit.offsetU != 0 || fit.offsetV != 0 || fit.gainU != 0 || fit.gainV != 0;
    quadrantLevels(w, fit.x, fit.y, fit.alpha, fit.beta, std::max(kFlatMargin * fit.sigma, 1.5), n, sum, true,
                   planes ? su : 0, planes ? sv : 0);
    int tested = 0;
    bool ok = true;
    for (int q = 0; q < 4; q++)
    {
        if (n[q] < kMinFlatPixels) continue;
        const double s = fit.type == CORNER_TYPE_L ? (q == 3 ? 1.0 : -1.0) : (q == 0 || q == 3 ? 1.0 : -1.0);
        const double du = planes ? su[q] / n[q] - fit.x : 0.0, dv = planes ? sv[q] / n[q] - fit.y : 0.0;
        const double K = fit.offset + fit.offsetU * du + fit.offsetV * dv, L = fit.gain + fit.gainU * du + fit.gainV * dv;
        tested++;
        ok = ok && std::abs(sum[q] / n[q] - (K + s * L)) <= kLevelTolerance * std::abs(fit.gain);
    }
    return ok || tested < 3;  // too few flat parts to tell: the residual tests decide
}

int modelCheck(const CornerFit& fit, const WindowData& w, const FitSettings& s, double& noise)
{
    if (fit.status == CORNER_LOW_CONTRAST)  // low contrast, or a gain that a misfit drove down
        return residualExplained(fit, w, s, noise) ? (int)CORNER_LOW_CONTRAST : (int)CORNER_MODEL_MISMATCH;
    if (fit.status >= CORNER_FAILED)
        return fit.status;
    // a sampled image is never sharper than its pixel box (sigma 0.29 px): a blur below
    // kMinSampledSigma means the fit collapsed onto a few pixels
    if (s.params.pixelQuadrature <= 1 && fit.sigma < kMinSampledSigma)
        return CORNER_MODEL_MISMATCH;
    // a fit held back by the maxShift boundary found no corner inside the window
    if (fit.shift >= kBoundaryShare * s.maxShift)
        return CORNER_MODEL_MISMATCH;
    // the fitted levels are gray levels the window has: a misfit can fake another corner type
    // with a blur of the window's size and a gain far beyond the window's range
    if (std::abs(fit.gain) > kMaxGainOverRange * w.halfRange || fit.offset < w.minValue || fit.offset > w.maxValue)
        return CORNER_MODEL_MISMATCH;
    // the gain plane changes the gain within the window by less than kMaxGainVariation of it
    if (std::abs(fit.gainU) * w.halfW + std::abs(fit.gainV) * w.halfH > kMaxGainVariation * std::abs(fit.gain))
        return CORNER_MODEL_MISMATCH;
    // the levels of the fitted corner type where it is flat (a wedge fitted as a saddle, a T-junction)
    if (!levelsExplained(fit, w))
        return CORNER_MODEL_MISMATCH;
    // residual: explained if below kResidualFloor of the gain whatever the noise (the model's
    // own approximations, compression), else if within tau(N) of the window's noise level
    return residualExplained(fit, w, s, noise) ? fit.status : (int)CORNER_MODEL_MISMATCH;
}

void fitCorner(const WindowData& w, Point2d offset, const FitSettings& s, int type, CornerFit& out, StageData& scratch)
{
    out = CornerFit();
    InitialValues init;
    if (!initialiseCorner(w, offset, s.params.initialSigma, init))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    // the type the gray levels far from the edges suggest, unless one is asked for
    if (type == CORNER_TYPE_AUTO) type = init.preferL ? CORNER_TYPE_L : CORNER_TYPE_X;
    if (type == CORNER_TYPE_L && !init.wedgeDone) wedgeInit(w, init);
    double* p0 = type == CORNER_TYPE_L ? init.pL : init.p;
    if (w.straight)
    {
        // initial values come from the pixel grid: the corner moves to the straightened frame
        // (the edge angles agree with the grid's at the window centre)
        const Point2d c = w.toFit(Point2d(p0[P_X], p0[P_Y]));
        p0[P_X] = c.x; p0[P_Y] = c.y;
        offset = w.toFit(offset);
    }
    fitModel(w, offset, s, type, p0, out, scratch);
    double noise = 0;
    out.status = modelCheck(out, w, s, noise);
    out.noise = noise;
}

bool hasGradientCorner(const WindowData& w)
{
    // structure tensor of the central differences over the window: a corner for the gradient
    // method when its smaller eigenvalue is not negligible (a single edge, or a flat patch, has none)
    double gxx = 0, gxy = 0, gyy = 0;
    for (int j = -w.halfH; j <= w.halfH; j++)
    {
        const float* r = w.row(j); const float* ru = w.row(j - 1); const float* rd = w.row(j + 1);
        for (int i = -w.halfW; i <= w.halfW; i++)
        {
            const double gx = 0.5 * (r[i + 1] - r[i - 1]), gy = 0.5 * (rd[i] - ru[i]);
            if (!std::isfinite(gx) || !std::isfinite(gy)) continue;
            gxx += gx * gx; gxy += gx * gy; gyy += gy * gy;
        }
    }
    const double disc = std::sqrt(0.25 * (gxx - gyy) * (gxx - gyy) + gxy * gxy);
    const double lmin = 0.5 * (gxx + gyy) - disc, lmax = 0.5 * (gxx + gyy) + disc;
    return lmax > 0 && lmin > kMinTensorRatio * lmax;
}

//! the window of the corner c0 (and its straightened frame when the lens is known)
static bool loadWindow(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w)
{
    if (!w.load(img, c0, win, zeroZone) || (s.lens && !w.straighten(*s.lens))) return false;
    w.censor(s.clipLow, s.clipHigh, s.quantNoise > 0 ? 0.5 : 0.0, std::max(s.quantNoise, kMinCensorNoise * w.halfRange));
    return true;
}

//! the fitted corner in image coordinates, c1 (and with a lens, its covariance there: J C J^T with
//! J = d(image) / d(frame)); CORNER_DIVERGED (c1 = c0) when the frame's corner has no image or is
//! farther than maxShift from c0 in the image
static void fitToImage(const WindowData& w, Point2d c0, double maxShift, CornerFit& fit, Point2d& c1)
{
    if (!w.straight)
    {
        c1 = Point2d(w.center.x + fit.x, w.center.y + fit.y);
        return;
    }
    Matx22d J;
    if (!w.frame.toImage(Point2d(fit.x, fit.y), c1) || !w.frame.jacobianToImage(Point2d(fit.x, fit.y), J) ||
        !(std::hypot(c1.x - c0.x, c1.y - c0.y) <= maxShift))
    {
        // (the fit kept the corner within maxShift in the frame, whose scale is the image's at
        // the window centre only)
        CornerFit failed;
        failed.status = CORNER_DIVERGED;
        failed.type = fit.type; failed.iterations = fit.iterations; failed.noise = fit.noise;
        fit = failed;
        c1 = c0;
        return;
    }
    const Matx22d C = J * Matx22d(fit.covXX, fit.covXY, fit.covXY, fit.covYY) * J.t();
    fit.covXX = C(0, 0); fit.covXY = 0.5 * (C(0, 1) + C(1, 0)); fit.covYY = C(1, 1);
}

CornerFit refineCorner(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                       StageData& scratch, Point2d& c1)
{
    CornerFit fit;
    c1 = c0;
    if (!(std::isfinite(c0.x) && std::isfinite(c0.y)) || c0.x < 0 || c0.y < 0 || c0.x > img.cols - 1 ||
        c0.y > img.rows - 1 || !loadWindow(img, c0, win, zeroZone, s, w))
        return fit;  // CORNER_OUTSIDE
    // the type the window suggests (or the one asked for) on the caller's window
    fitCorner(w, Point2d(c0.x - w.center.x, c0.y - w.center.y), s, s.params.cornerType, fit, scratch);
    if (fit.status < CORNER_FAILED)
    {
        fitToImage(w, c0, s.maxShift, fit, c1);
        if (fit.status < CORNER_FAILED) return fit;  // (else moved too far in the image: the tries below)
    }
    if (fit.status == CORNER_LOW_CONTRAST)
        return fit;
    int iterations = fit.iterations;
    // then, while no fit explains its window: the same type on the central half of the window
    // (a neighbouring corner, curved edges or uneven light at the rim), and the other type on the
    // whole window and on its half; the first failure is the one reported
    const Size half(std::max(2, win.width / 2), std::max(2, win.height / 2));
    const Size zzHalf(std::min(zeroZone.width, half.width - 1), std::min(zeroZone.height, half.height - 1));
    const bool autoType = s.params.cornerType == CORNER_TYPE_AUTO;
    const int first = fit.type >= 0 ? fit.type : (int)s.params.cornerType;  // -1: no start (init failed)
    const int other = first == CORNER_TYPE_X ? (int)CORNER_TYPE_L : first == CORNER_TYPE_L ? (int)CORNER_TYPE_X : -2;
    const struct { int type; bool half; } tries[] = {{first, true}, {other, false}, {other, true}};
    const int ntries = autoType && other != -2 ? 3 : 1;
    for (int t = 0; t < ntries; t++)
    {
        if (tries[t].half && half == win) continue;
        if (!loadWindow(img, c0, tries[t].half ? half : win, tries[t].half ? zzHalf : zeroZone, s, w)) continue;
        CornerFit next;
        fitCorner(w, Point2d(c0.x - w.center.x, c0.y - w.center.y), s, tries[t].type, next, scratch);
        iterations += next.iterations;
        if (next.status < CORNER_FAILED) fitToImage(w, c0, s.maxShift, next, c1);
        if (next.status < CORNER_FAILED)
        {
            fit = next;
            fit.iterations = iterations;
            return fit;
        }
    }
    w.load(img, c0, win, zeroZone);  // back to the caller's window (the gradient test is on the pixel grid)
    // no model explains the window: the gradient method of cv::cornerSubPix, where the
    // gradients show a corner (not one edge, not noise). It keeps its own limit (a point that
    // moves by more than winSize is reset to the input, which counts as no result) unless
    // CornerModelParams::maxShift is given.
    Point2d g;
    if (s.params.gradientFallback && hasGradientCorner(w) &&
        gradientCorner(img, c0, win, zeroZone, s.criteria, g) && g != c0 &&
        (s.params.maxShift <= 0 || std::hypot(g.x - c0.x, g.y - c0.y) <= s.params.maxShift))
    {
        const double noise = fit.noise;
        fit = CornerFit();
        fit.status = CORNER_GRADIENT;
        fit.type = CORNER_TYPE_GRADIENT;
        fit.noise = noise;
        c1 = g;
    }
    fit.iterations = iterations;
    return fit;
}

}} // namespace cv::subpix

namespace cv {

namespace {

class CornerRefineBody : public ParallelLoopBody
{
public:
    CornerRefineBody(const Mat& img, Point2d* pts, double* res, const subpix::FitSettings& s,
                     Size win, Size zz)
        : img_(img), pts_(pts), res_(res), s_(s), win_(win), zz_(zz) {}

    void operator()(const Range& range) const CV_OVERRIDE
    {
        // scratch buffers of this thread, kept between calls (every buffer is rewritten before it
        // is read: the results do not depend on what a previous call left in them)
        static thread_local subpix::WindowData w;
        static thread_local subpix::StageData scratch;
        for (int n = range.start; n < range.end; n++)
        {
            const Point2d c0 = pts_[n];
            double* row = res_ + (size_t)n * CORNER_RESULT_COLS;
            std::fill(row, row + CORNER_RESULT_COLS, 0.0);
            row[CORNER_COL_RMSE] = -1;
            Point2d c1;
            const subpix::CornerFit fit = subpix::refineCorner(img_, c0, win_, zz_, s_, w, scratch, c1);
            row[CORNER_COL_STATUS] = fit.status;
            row[CORNER_COL_ITERATIONS] = fit.iterations;
            row[CORNER_COL_TYPE] = fit.status >= CORNER_FAILED ? -1 : fit.type;
            row[CORNER_COL_NOISE] = fit.noise;
            if (fit.status >= CORNER_FAILED)
                continue;  // input position kept
            pts_[n] = c1;
            row[CORNER_COL_SHIFT] = std::sqrt((c1.x - c0.x) * (c1.x - c0.x) + (c1.y - c0.y) * (c1.y - c0.y));
            if (fit.status == CORNER_GRADIENT)
                continue;  // no model columns
            row[CORNER_COL_RMSE] = fit.rmse;
            row[CORNER_COL_SIGMA] = fit.sigma;
            row[CORNER_COL_ALPHA] = fit.alpha;
            row[CORNER_COL_BETA] = fit.beta;
            row[CORNER_COL_GAIN] = fit.gain;
            row[CORNER_COL_OFFSET] = fit.offset;
            row[CORNER_COL_CURV_A] = fit.curvA;
            row[CORNER_COL_CURV_B] = fit.curvB;
            row[CORNER_COL_COV_XX] = fit.covXX;
            row[CORNER_COL_COV_XY] = fit.covXY;
            row[CORNER_COL_COV_YY] = fit.covYY;
            row[CORNER_COL_OFFSET_U] = fit.offsetU;
            row[CORNER_COL_OFFSET_V] = fit.offsetV;
            row[CORNER_COL_GAIN_U] = fit.gainU;
            row[CORNER_COL_GAIN_V] = fit.gainV;
        }
    }

private:
    const Mat& img_;
    Point2d* pts_;
    double* res_;
    const subpix::FitSettings& s_;
    Size win_, zz_;
};

} // namespace

void cornerSubPixModelEx(InputArray _image, InputOutputArray _corners, Size winSize, Size zeroZone,
                         TermCriteria criteria, OutputArray _results, const CornerModelParams& params)
{
    CV_INSTRUMENT_REGION();

    // validate once, up front
    Mat img = _image.getMat();
    if (img.empty())
        CV_Error(Error::StsBadArg, "cornerSubPixModel: the image is empty");
    const int depth = img.depth(), cn = img.channels();
    CV_CheckType(img.type(), (depth == CV_8U || depth == CV_16U || depth == CV_32F || depth == CV_64F) &&
                 (cn == 1 || cn == 3 || cn == 4),
                 "cornerSubPixModel: the image must be 8U, 16U, 32F or 64F with 1, 3 or 4 channels");
    CV_CheckGE(winSize.width, 2, "cornerSubPixModel: winSize.width must be at least 2");
    CV_CheckGE(winSize.height, 2, "cornerSubPixModel: winSize.height must be at least 2");
    CV_CheckLE(winSize.width * 2 + 1, img.cols, "cornerSubPixModel: the window is wider than the image");
    CV_CheckLE(winSize.height * 2 + 1, img.rows, "cornerSubPixModel: the window is taller than the image");
    CV_CheckLT(zeroZone.width, winSize.width, "cornerSubPixModel: zeroZone must be smaller than winSize");
    CV_CheckLT(zeroZone.height, winSize.height, "cornerSubPixModel: zeroZone must be smaller than winSize");
    CV_Check(params.model, params.model == CORNER_MODEL_EXACT || params.model == CORNER_MODEL_TANH,
             "cornerSubPixModel: unknown CornerModelParams::model");
    CV_Check(params.cornerType, params.cornerType >= CORNER_TYPE_AUTO && params.cornerType <= CORNER_TYPE_L,
             "cornerSubPixModel: CornerModelParams::cornerType must be CORNER_TYPE_AUTO, CORNER_TYPE_X or CORNER_TYPE_L");
    CV_Check(params.model, !params.curvedEdges || params.model == CORNER_MODEL_EXACT,
             "cornerSubPixModel: CornerModelParams::curvedEdges needs CORNER_MODEL_EXACT");
    CV_Check(params.pixelQuadrature, params.pixelQuadrature >= 1 && params.pixelQuadrature <= 4,
             "cornerSubPixModel: CornerModelParams::pixelQuadrature must be 1..4");
    CV_Check(params.initialSigma, params.initialSigma <= 0 || (params.initialSigma > 0.1 && params.initialSigma < std::max(winSize.width, winSize.height)),
             "cornerSubPixModel: CornerModelParams::initialSigma must be <= 0 (estimated) or in (0.1, winSize)");
    CV_Check(params.tanhRho, params.tanhRho > 0 && params.tanhRho < 10, "cornerSubPixModel: CornerModelParams::tanhRho must be in (0, 10)");
    CV_Check(params.lmDamping, params.lmDamping >= 0 && params.lmDamping < 1e6, "cornerSubPixModel: CornerModelParams::lmDamping must be in [0, 1e6)");
    CV_Check(params.illumination, params.illumination >= CORNER_LIGHT_UNIFORM && params.illumination <= CORNER_LIGHT_PLANES,
             "cornerSubPixModel: CornerModelParams::illumination must be CORNER_LIGHT_UNIFORM, CORNER_LIGHT_AUTO or CORNER_LIGHT_PLANES");
    CV_Check(params.clipLow, std::isfinite(params.clipLow) && std::isfinite(params.clipHigh) &&
             (params.clipLow < params.clipHigh || (params.clipLow == 0 && params.clipHigh == 0)),
             "cornerSubPixModel: CornerModelParams::clipLow must be below clipHigh (or both 0: the depth's limits)");
    CV_Check(params.minSNR, std::isfinite(params.minSNR) && std::isfinite(params.minContrast) && std::isfinite(params.maxShift),
             "cornerSubPixModel: CornerModelParams::minSNR, minContrast and maxShift must be finite");

    Mat cm = _corners.getMat();
    int count = cm.empty() ? 0 : cm.checkVector(2, CV_32F);
    const bool isDouble = count < 0;
    if (isDouble)
        count = cm.checkVector(2, CV_64F);
    CV_Check(count, count >= 0, "cornerSubPixModel: corners must be std::vector<Point2f> or an N×1 / 1×N CV_32FC2 / CV_64FC2 matrix");

    subpix::FitSettings s;
    s.params = params;
    s.criteria = criteria;
    s.maxIters = (criteria.type & TermCriteria::COUNT) ? std::min(std::max(criteria.maxCount, 1), 100) : 100;
    s.eps = (criteria.type & TermCriteria::EPS) ? std::max(criteria.epsilon, 0.0) : 0.0;
    if (!std::isfinite(s.eps)) s.eps = 0;
    s.maxShift = params.maxShift > 0 ? params.maxShift : std::max(2.0, 0.5 * std::min(winSize.width, winSize.height));
    s.quantNoise = depth == CV_8U || depth == CV_16U ? std::sqrt(1.0 / 12) : 0.0;
    s.minContrast = params.minContrast > 0 ? params.minContrast
                  : depth == CV_8U ? 0.01 * 255 : depth == CV_16U ? 0.01 * 65535 : 0.0;
    s.params.lmMaxRejects = std::max(0, std::min(params.lmMaxRejects, 100));
    if (params.censorClipped)
    {
        // the clipping levels: the caller's, or the limits of integer depths
        const bool given = params.clipLow != 0 || params.clipHigh != 0;
        if (given) { s.clipLow = (float)params.clipLow; s.clipHigh = (float)params.clipHigh; }
        else if (depth == CV_8U) { s.clipLow = 0.f; s.clipHigh = 255.f; }
        else if (depth == CV_16U) { s.clipLow = 0.f; s.clipHigh = 65535.f; }
    }
    // the calibrated lens: only a distorting one changes the fit (a pinhole's lines are straight)
    if (params.cameraMatrix.empty() && (!params.distCoeffs.empty() || params.fisheye))
        CV_Error(Error::StsBadArg, "cornerSubPixModel: CornerModelParams::distCoeffs and fisheye need CornerModelParams::cameraMatrix");
    std::unique_ptr<subpix::Lens> lens;
    if (!params.cameraMatrix.empty())
    {
        lens.reset(new subpix::Lens(params.cameraMatrix, params.distCoeffs, params.fisheye, "cornerSubPixModel"));
        if (lens->distorted()) s.lens = lens.get();
    }

    std::vector<Point2d> pts(count);
    for (int n = 0; n < count; n++)
        pts[n] = isDouble ? cm.ptr<Point2d>()[n] : Point2d(cm.ptr<Point2f>()[n]);

    // N x CORNER_RESULT_COLS also for N = 0
    Mat results;
    if (_results.needed())
    {
        _results.create(count, CORNER_RESULT_COLS, CV_64F);
        results = _results.getMat();
    }
    const bool copyBack = _results.needed() && !results.isContinuous();  // a caller's ROI
    if (!_results.needed() || copyBack)
        results = Mat(count, CORNER_RESULT_COLS, CV_64F);
    if (count > 0)
    {
        CornerRefineBody body(img, pts.data(), results.ptr<double>(), s, winSize, zeroZone);
        if (params.useThreads)
            parallel_for_(Range(0, count), body);
        else
            body(Range(0, count));
    }
    for (int n = 0; n < count; n++)
    {
        if (isDouble) cm.ptr<Point2d>()[n] = pts[n];
        else cm.ptr<Point2f>()[n] = Point2f((float)pts[n].x, (float)pts[n].y);
    }
    if (copyBack)
        results.copyTo(_results.getMat());
}

void cornerSubPixModel(InputArray image, InputOutputArray corners, Size winSize, Size zeroZone,
                       TermCriteria criteria)
{
    CV_INSTRUMENT_REGION();
    cornerSubPixModelEx(image, corners, winSize, zeroZone, criteria, noArray(), CornerModelParams());
}

} // namespace cv

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The window of one corner: its gray values (WindowData::load), the lens-straightened frame
// (straighten), the censored pixels at the clipping levels (censor) and its noise level (windowNoise).
#include "precomp.hpp"
#include "corner_fit.hpp"
#include "model_kernel.hpp"
#include "gray.hpp"

namespace cv { namespace subpix {

//! windows of at least this many pixels estimate their noise on every other pixel
constexpr int kNoiseSparsePixels = 225;

namespace {

//! fills buf with the gray values (gray.hpp) of the rows/columns that are inside the image
void fillGray(const Mat& img, Point c, int halfW, int halfH, int stride, float* buf)
{
    for (int j = -halfH - 1; j <= halfH + 1; j++)
    {
        const int y = c.y + j;
        if (y < 0 || y >= img.rows) continue;
        const int i0 = std::max(-halfW - 1, -c.x), i1 = std::min(halfW + 1, img.cols - 1 - c.x);
        if (i1 >= i0) grayRow(img, y, c.x + i0, i1 - i0 + 1, buf + (size_t)(j + halfH + 1) * stride + (i0 + halfW + 1));
    }
}

} // namespace

bool WindowData::load(const Mat& img, Point2d corner, Size win, Size zeroZone, const CornerCell* cell)
{
    center = Point(cvRound(corner.x), cvRound(corner.y));
    halfW = win.width; halfH = win.height;
    stride = 2 * halfW + 3;
    // gray values of the window plus a one-pixel rim for the gradients; NaN outside the image (and
    // in the slack the gradients' whole chunks read past them)
    buf.assign((size_t)stride * (2 * halfH + 3) + kGradientSlack, std::numeric_limits<float>::quiet_NaN());
    int expected = 0;
    fillGray(img, center, halfW, halfH, stride, buf.data());
    // the pixels outside the corner's cell (the rim too: no gradient reaches across its border)
    int outsideCell = 0;
    for (int j = -halfH - 1; cell && cell->n > 0 && j <= halfH + 1; j++)
    {
        float* r = row(j);
        for (int i = -halfW - 1; i <= halfW + 1; i++)
        {
            if (cell->contains(i, j)) continue;
            const bool zero = std::abs(i) <= zeroZone.width && std::abs(j) <= zeroZone.height;
            outsideCell += std::abs(i) <= halfW && std::abs(j) <= halfH && !zero && std::isfinite(r[i]);
            r[i] = std::numeric_limits<float>::quiet_NaN();
        }
    }
    straight = false;
    censored = censoredHigh = censoredLow = false;
    clipLow = -std::numeric_limits<float>::infinity(); clipHigh = std::numeric_limits<float>::infinity();
    // a window of integer gray levels inside the image, without a zero zone or a cell: all its
    // pixels, whose coordinates the last such window of its size has left in image
    const bool whole = (img.depth() == CV_8U || img.depth() == CV_16U) && !(cell && cell->n > 0) &&
                       (zeroZone.width < 0 || zeroZone.height < 0) && center.x - halfW >= 0 && center.y - halfH >= 0 &&
                       center.x + halfW < img.cols && center.y + halfH < img.rows;
    if (whole)
    {
        loadWhole();
        return image.all.size() >= 25;
    }
    grid = Size(-1, -1);
    // the usable pixels, written through pointers into buffers of the largest size
    const size_t maxN = (size_t)(2 * halfW + 1) * (2 * halfH + 1);
    PixelVectors &all = image.all, &coarse = image.coarse;
    all.resize(maxN);
    coarse.resize(maxN / 2 + halfW + halfH + 2);
    float *pu = all.u.data(), *pv = all.v.data(), *pg = all.g.data();
    float *qu = coarse.u.data(), *qv = coarse.v.data(), *qg = coarse.g.data();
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
    all.resize(n); coarse.resize(nc);
    expected -= outsideCell;
    minValue = n > 0 ? lo : 0.f;
    maxValue = n > 0 ? hi : 0.f;
    halfRange = 0.5 * ((double)maxValue - (double)minValue);
    clipped = all.size() < expected;
    return all.size() >= std::max(25, expected / 2);
}

void WindowData::loadWhole()
{
    const int W = 2 * halfW + 1, H = 2 * halfH + 1;
    if (grid != Size(halfW, halfH))
    {
        for (PixelVectors* p : {&image.all, &image.coarse}) { p->u.clear(); p->v.clear(); }
        for (int j = -halfH; j <= halfH; j++)
            for (int i = -halfW; i <= halfW; i++)
            {
                image.all.u.push_back((float)i); image.all.v.push_back((float)j);
                if (!(i & 1) && !(j & 1)) { image.coarse.u.push_back((float)i); image.coarse.v.push_back((float)j); }
            }
        grid = Size(halfW, halfH);
    }
    // the gray values row by row (those of the coarse grid: even rows and columns), their range
    image.all.g.resize((size_t)W * H); image.coarse.g.resize(image.coarse.u.size());
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    float* pg = image.all.g.data();
    float* qg = image.coarse.g.data();
    for (int j = -halfH; j <= halfH; j++, pg += W)
    {
        const float* r = row(j) - halfW;
        for (int i = 0; i < W; i++)
        {
            pg[i] = r[i];
            lo = std::min(lo, r[i]); hi = std::max(hi, r[i]);
        }
        if (j & 1) continue;
        for (int i = halfW & 1; i < W; i += 2) *qg++ = r[i];
    }
    minValue = lo; maxValue = hi;
    halfRange = 0.5 * ((double)maxValue - (double)minValue);
    clipped = false;
}

bool WindowData::straighten(const Lens& lens)
{
    straight = false;
    if (!frame.set(lens, Point2d(center))) return false;
    // the frame coordinates of the window's grid (interpolated between exact ones), or, where some
    // of those have no ray (near the fold of a strong distortion), each pixel's own
    static thread_local std::vector<Point2d> frameGrid;
    const bool onGrid = frame.gridToFrame(halfW, halfH, frameGrid);
    const int W = 2 * halfW + 1;
    const PixelVectors& px = image.all;
    PixelVectors &all = straightened.all, &coarse = straightened.coarse;
    const size_t n = px.u.size();
    all.resize(n);
    coarse.clear();
    size_t m = 0;
    Vec3d near(0, 0, 0);  // the previous pixel's ray, where the lens inversion starts (none yet)
    for (size_t k = 0; k < n; k++)
    {
        const int i = (int)px.u[k], j = (int)px.v[k];
        Point2d s;
        if (onGrid) s = frameGrid[(size_t)(j + halfH) * W + i + halfW];
        else if (!frame.toFrame(Point2d(center.x + i, center.y + j), s, &near))
        {
            near = Vec3d(0, 0, 0);
            if (2 * (k + 1 - m) > n) return false;  // more than half of the pixels have no ray
            continue;
        }
        all.u[m] = (float)s.x; all.v[m] = (float)s.y; all.g[m] = px.g[k]; m++;
        if ((i & 1) == 0 && (j & 1) == 0) coarse.push((float)s.x, (float)s.y, px.g[k]);
    }
    all.resize(m);
    if (m < n) clipped = true;
    straight = true;
    return 2 * m >= n;
}

void WindowData::censor(float lo, float hi, double rounding, double noiseFloor)
{
    censored = censoredHigh = censoredLow = false;
    if (!(lo > -std::numeric_limits<float>::infinity()) && !(hi < std::numeric_limits<float>::infinity())) return;
    if (minValue > lo + kClipTolerance && maxValue < hi - kClipTolerance) return;  // no pixel at a clipping level
    clipLow = lo; clipHigh = hi;  // (windowNoise leaves the clipped pixels out)
    const PixelSet all = fitPixels(false), coarse = fitPixels(true);
    auto side = [this](float g) { return clipSide(g); };
    int n = 0;
    for (int m = 0; m < all.n; m++) n += side(all.g[m]) == 0;
    if (!censorable(n, all.n)) return;
    // (kept and censoredSet from the fit's pixels: the straightened frame's where there is one)
    auto split = [&](const PixelSet& px, PixelVectors& k, PixelVectors& x) {
        k.clear(); x.clear();
        for (int m = 0; m < px.n; m++)
        {
            const float sd = side(px.g[m]);
            if (sd == 0) k.push(px.u[m], px.v[m], px.g[m]);
            else x.push(px.u[m], px.v[m], sd);
        }
    };
    split(all, kept.all, censoredSet.all);
    split(coarse, kept.coarse, censoredSet.coarse);
    censorLow = lo + rounding; censorHigh = hi - rounding;
    // the likelihood's noise: the window's, where no pixel is clipped (a clipped plateau has none)
    censorNoise = std::max(windowNoise(*this), noiseFloor);
    censored = censorNoise > 0 && std::isfinite(censorNoise);  // (else fitted as it reads)
    for (float sd : censoredSet.all.g) (sd > 0 ? censoredHigh : censoredLow) = censored;
}

float WindowData::clipSide(float g) const
{
    return (float)subpix::clipSide(g, clipLow, clipHigh);
}

bool WindowData::fitGrid(std::vector<int>& idx) const
{
    // fitPixels(false) is image's pixels (or their straightened coordinates: the same pixels where
    // all have a ray), less the censored ones, in their order
    idx.clear();
    const PixelVectors& px = image.all;
    if (straight && straightened.all.size() != px.size()) return false;
    const int W = 2 * halfW + 1;
    for (int k = 0; k < px.size(); k++)
        if (!censored || clipSide(px.g[k]) == 0)
            idx.push_back(((int)px.v[k] + halfH) * W + (int)px.u[k] + halfW);
    return (int)idx.size() == fitPixels(false).n;
}

double windowNoise(const WindowData& w)
{
    // Immerkaer's operator (immerkaerResponse) and the median of |response| (noiseFromResponses),
    // on every other pixel of large windows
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
            const float x = immerkaerResponse(r0 + i, r1 + i, r2 + i);
            if (std::isfinite(x) && !(clip && clippedAround(r0 + i, r1 + i, r2 + i))) resp.push_back(std::abs(x));
        }
    }
    return noiseFromResponses(resp);
}

double noiseFromResponses(std::vector<float>& resp)
{
    if (resp.empty()) return 0;
    std::nth_element(resp.begin(), resp.begin() + resp.size() / 2, resp.end());
    return resp[resp.size() / 2] / (0.6745 * 6);
}

}} // namespace cv::subpix

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// One corner of cornerSubPixModelEx: the window, the fit of the suggested type (startCorner), then
// the fit on the cell the neighbours bound, the retries (central half, other type) and the gradient
// fallback (finishCorner).
#include "precomp.hpp"
#include "corner_stage.hpp"

namespace cv { namespace subpix {

/** p1: the initial values p0 with the level of the clipped side raised beyond the clipping level
(kRaisedLevelShare of the step to the other level), when the censored window w has pixels clipped on
one side only and the fit left that level at it or beyond it by at most kClippedLevelShare of that step,
or farther beyond it with a residual above the window's noise (residualWithinNoise; noise: the
window's, estimated when 0 and needed) */
static bool raisedStart(const WindowData& w, const FitSettings& s, const CornerFit& fit, const double* p0, double* p1,
                        double& noise)
{
    if (w.clippedSide() == 0) return false;  // (none, or both sides)
    const bool upper = w.clippedSide() > 0;
    const double fitHigh = fit.highLevel(), fitLow = fit.lowLevel();
    // (a level below the clipping level is the flat pixels')
    if (upper ? fitHigh < w.censorHigh : fitLow > w.censorLow) return false;
    // one far beyond it is the edges', unless the fit does not explain the window within its noise
    // (a Tobit minimum of lower gain and blur: a marker's corner on a ground of 4x the clip, 1.86 px
    // off, its RMSE 2.3x the noise, passed by the residual floor)
    const bool atClip = upper ? fitHigh <= w.censorHigh + kClippedLevelShare * (w.censorHigh - fitLow)
                              : fitLow >= w.censorLow - kClippedLevelShare * (fitHigh - w.censorLow);
    if (!atClip && residualWithinNoise(fit, w, s, noise)) return false;
    double hi = p0[P_OFFSET] + std::abs(p0[P_GAIN]), lo = p0[P_OFFSET] - std::abs(p0[P_GAIN]);
    if (upper) hi = w.censorHigh + kRaisedLevelShare * (w.censorHigh - lo);
    else lo = w.censorLow - kRaisedLevelShare * (hi - w.censorLow);
    std::copy(p0, p0 + NPARAMS, p1);
    p1[P_OFFSET] = 0.5 * (hi + lo);
    p1[P_GAIN] = (p0[P_GAIN] < 0 ? -0.5 : 0.5) * (hi - lo);
    return hi > lo;
}

void fitCorner(const WindowData& w, Point2d offset, const FitSettings& s, int type, CornerFit& out, StageData& scratch,
               const Point2d* start)
{
    out = CornerFit();
    InitialValues init;
    if (!initialiseCorner(w, start ? *start : offset, s.params.initialSigma, init))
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
    double p1[NPARAMS], noise = 0;  // (the window's noise level: of the window, not of the fit)
    if (out.status < CORNER_FAILED && raisedStart(w, s, out, p0, p1, noise))
    {
        CornerFit raised;
        fitModel(w, offset, s, type, p1, raised, scratch);
        raised.iterations += out.iterations;  // (of both)
        if (raised.status < CORNER_FAILED && raised.cost < out.cost) out = raised;
        else out.iterations = raised.iterations;
    }
    out.initAlpha = p0[P_ALPHA]; out.initBeta = p0[P_BETA]; out.initSigma = p0[P_SIGMA];
    out.status = modelCheck(out, w, s, noise);
    out.noise = noise;
}

//! the window of the corner c0 (and its straightened frame when the lens is known)
static bool loadWindow(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                       const CornerCell* cell = 0)
{
    if (!w.load(img, c0, win, zeroZone, cell) || (s.lens && !w.straighten(*s.lens))) return false;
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

//! the larger eigenvalue of a fit's position covariance (px^2)
static double positionVariance(const CornerFit& f)
{
    const double m = 0.5 * (f.covXX + f.covYY), d = 0.5 * (f.covXX - f.covYY);
    return m + std::sqrt(d * d + f.covXY * f.covXY);
}

//! the fit of the window w, checked and mapped to the image (st.fit, st.at, st.c1);
//! start: where the initial values are taken (window coordinates; the bound stays about c0)
static void fitStart(Point2d c0, const FitSettings& s, const WindowData& w, StageData& scratch, int type,
                     const Point2d* start, CornerStart& st)
{
    const Point2d offset0(c0.x - w.center.x, c0.y - w.center.y);
    CornerFit& fit = st.fit;
    fitCorner(w, offset0, s, type, fit, scratch, start);
    // the fitted corner in window coordinates (in a lens-straightened frame it maps back to the
    // image; the edges' angles there are the image's at the window centre), else the input
    Point2d at(fit.x, fit.y), image;
    if (w.straight) at = w.frame.toImage(at, image) ? image - Point2d(w.center) : offset0;
    const Point2d moved = at - offset0;
    st.at = fit.status < CORNER_FAILED && moved.x * moved.x + moved.y * moved.y <= s.maxShift * s.maxShift ? at : offset0;
    st.c1 = c0;
    if (fit.status < CORNER_FAILED) fitToImage(w, c0, s.maxShift, fit, st.c1);  // (may find it too far: failed)
}

/** A fit that explains its window with an uncertain position (kRecentreDeviation), nearer another
window centre than that of the window w it was fitted on: the same type again, from it, on the window of
size win centred there; st (fit, centre, at, c1) becomes that fit when it explains its window with a
smaller position variance. Not on a neighbours' cell (its lines are in the caller's window). */
static void recentre(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                     StageData& scratch, CornerStart& st)
{
    const double var = st.fit.status < CORNER_FAILED ? positionVariance(st.fit) : 0.0;
    const Point near(cvRound(st.c1.x), cvRound(st.c1.y));
    if (!(var > kRecentreDeviation * kRecentreDeviation) || near == st.center || near.x < 0 || near.y < 0 ||
        near.x >= img.cols || near.y >= img.rows || !loadWindow(img, st.c1, win, zeroZone, s, w))
        return;
    CornerStart next = st;
    next.center = w.center;
    const Point2d start(st.c1.x - w.center.x, st.c1.y - w.center.y);
    fitStart(c0, s, w, scratch, st.fit.type, &start, next);
    const int iterations = st.fit.iterations + next.fit.iterations;  // (of both)
    if (next.fit.status < CORNER_FAILED && positionVariance(next.fit) < var) st = next;
    st.fit.iterations = iterations;
}

CornerStart startCorner(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                        StageData& scratch)
{
    CornerStart st;
    st.c1 = c0;
    if (!(std::isfinite(c0.x) && std::isfinite(c0.y)) || c0.x < 0 || c0.y < 0 || c0.x > img.cols - 1 ||
        c0.y > img.rows - 1 || !loadWindow(img, c0, win, zeroZone, s, w))
        return st;  // CORNER_OUTSIDE
    st.loaded = true;
    st.center = w.center;
    // the type the window suggests (or the one asked for) on the caller's window
    fitStart(c0, s, w, scratch, s.params.cornerType, 0, st);
    recentre(img, c0, win, zeroZone, s, w, scratch, st);
    return st;
}

//! a fit of finishCorner on the window w, recentred (recentre: without a cell); c1 its corner
static CornerFit recentred(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                           StageData& scratch, const CornerCell* cell, const CornerFit& fit, Point2d& c1)
{
    if (cell) return fit;
    CornerStart st;
    st.fit = fit; st.loaded = true; st.center = w.center; st.c1 = c1;
    recentre(img, c0, win, zeroZone, s, w, scratch, st);
    c1 = st.c1;
    return st.fit;
}

//! no model explains the window w, or its contrast is within its noise (fit: the failure reported
//! if this fails too; cell: the corner's cell or 0): the gradient method of cv::cornerSubPix; c1 its corner
static CornerFit gradientFallback(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                                  StageData& scratch, const CornerStart& start, const CornerCell* cell, CornerFit fit,
                                  int iterations, Point2d& c1)
{
    w.load(img, c0, win, zeroZone);  // back to the caller's window (the gradient test is on the pixel grid)
    // the gradient method of cv::cornerSubPix, where the gradients show a corner (not one edge,
    // not noise). It keeps its own limit (a point that moves by more than winSize is reset to the
    // input, which counts as no result) unless CornerModelParams::maxShift is given.
    Point2d g;
    if (s.params.gradientFallback && hasGradientCorner(w) &&
        gradientCorner(img, c0, win, zeroZone, s.criteria, g) && g != c0 &&
        (s.params.maxShift <= 0 || std::hypot(g.x - c0.x, g.y - c0.y) <= s.params.maxShift))
    {
        // where the caller's window gave no initial values (a strongly blurred L-corner whose apex
        // is off the window's centre: one broad peak of orientations), the gradient corner as the
        // start of one more fit, on the window centred there; within maxShift of the caller's corner
        if (start.fit.type < 0 && loadWindow(img, g, win, zeroZone, s, w, cell))
        {
            CornerFit next;
            fitCorner(w, Point2d(g.x - w.center.x, g.y - w.center.y), s, s.params.cornerType, next, scratch);
            iterations += next.iterations;
            Point2d cg = c0;
            if (next.status < CORNER_FAILED) fitToImage(w, c0, s.maxShift, next, cg);
            // (the fit's own bound is about the gradient corner)
            if (next.status < CORNER_FAILED && std::hypot(cg.x - c0.x, cg.y - c0.y) <= s.maxShift)
            {
                fit = next;
                fit.iterations = iterations;
                c1 = cg;
                return recentred(img, c0, win, zeroZone, s, w, scratch, cell, fit, c1);
            }
        }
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

CornerFit finishCorner(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                       StageData& scratch, const CornerStart& start, const std::vector<Neighbour>& neighbours, Point2d& c1)
{
    CornerFit fit = start.fit;
    c1 = start.c1;
    if (!start.loaded) return fit;  // CORNER_OUTSIDE
    // a contrast within the window's noise (or below minContrast): no other model or window will
    // show more; where the gradients show a corner, cv::cornerSubPix would still move it
    if (fit.status == CORNER_LOW_CONTRAST)
        return gradientFallback(img, c0, win, zeroZone, s, w, scratch, start, 0, fit, fit.iterations, c1);
    // where the lines through neighbours on the fitted edges cross the window, the fit again on
    // the corner's cell
    CornerCell cellData;
    const CornerCell* cell = 0;
    if (s.params.neighbourCells && cornerCell(fit, start.center, win, start.at, neighbours, cellData))
    {
        if (loadWindow(img, c0, win, zeroZone, s, w, &cellData))
        {
            cell = &cellData;
            fitCorner(w, Point2d(c0.x - w.center.x, c0.y - w.center.y), s, s.params.cornerType, fit, scratch);
            fit.iterations += start.fit.iterations;
            c1 = c0;
            if (fit.status < CORNER_FAILED) fitToImage(w, c0, s.maxShift, fit, c1);
        }
    }
    if (fit.status < CORNER_FAILED) return fit;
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
        if (!loadWindow(img, c0, tries[t].half ? half : win, tries[t].half ? zzHalf : zeroZone, s, w, cell)) continue;
        CornerFit next;
        fitCorner(w, Point2d(c0.x - w.center.x, c0.y - w.center.y), s, tries[t].type, next, scratch);
        iterations += next.iterations;
        if (next.status < CORNER_FAILED) fitToImage(w, c0, s.maxShift, next, c1);
        if (next.status < CORNER_FAILED)
        {
            fit = next;
            fit.iterations = iterations;
            return recentred(img, c0, win, zeroZone, s, w, scratch, cell, fit, c1);
        }
    }
    if (cell && start.fit.status < CORNER_FAILED)
    {
        // no fit on the cell: the caller's window explained, if biased by the neighbours' edges
        fit = start.fit;
        fit.iterations = iterations;
        c1 = start.c1;
        return fit;
    }
    return gradientFallback(img, c0, win, zeroZone, s, w, scratch, start, cell, fit, iterations, c1);
}

}} // namespace cv::subpix

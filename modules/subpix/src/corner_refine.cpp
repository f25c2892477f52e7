// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// One corner of cornerSubPixModelEx (CornerRefinement): the window, the fit of the suggested type
// (start), then the decision procedure of finish: the fit on the cell the neighbours bound, the
// retries (central half, other type) and the gradient fallback, an ordered list of attempts.
#include "precomp.hpp"
#include "corner_stage.hpp"
#include "ablation.hpp"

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
    // (the Tobit likelihood's other minimum, of lower gain and blur: thresholds.md, kClippedLevelShare)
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
    const Matx22d R = J * Matx22d(fit.repXX, fit.repXY, fit.repXY, fit.repYY) * J.t();
    fit.repXX = R(0, 0); fit.repXY = 0.5 * (R(0, 1) + R(1, 0)); fit.repYY = R(1, 1);
}

//! the larger eigenvalue of a fit's position covariance (px^2)
static double positionVariance(const CornerFit& f)
{
    const double m = 0.5 * (f.covXX + f.covYY), d = 0.5 * (f.covXX - f.covYY);
    return m + std::sqrt(d * d + f.covXY * f.covXY);
}

// ---- the decision procedure: finish()'s attempts, in order, walked by one loop (finish). Each runs
// when the ones before it left the corner undecided; the first that decides it gives the result.
//   attempt               runs when                                     kept when
//   low contrast          the first fit's contrast is within its noise  always: the gradient method's
//                                                                       result, else the first fit's status
//   neighbours' cell      neighbourCells, and lines through neighbours  never by itself: the fit on the cell
//                         on the fitted edges cross the window          replaces the first fit
//   explained             always                                        the fit (the first, or the cell's)
//                                                                       explains its window
//   central half          the window is larger than 5x5                 it explains its window (recentred)
//   other type            CORNER_TYPE_AUTO, the first fit had a type    it explains its window (recentred)
//   other type, half      as both above                                 it explains its window (recentred)
//   gradient method       always                                        always (gradientFallback's rules)
// start() is the first fit (the suggested type on the caller's window, recentred when its position
// is uncertain); inside a fit, a censored window whose clipped level the fit left at the clip is
// fitted again from a raised level (raisedStart), the lower cost kept.
// What each buys, turned off in turn: doc/results/ablation.md (its row named after each comment).
const CornerRefinement::Attempt CornerRefinement::kFinishAttempts[] = {
    {"low contrast", &CornerRefinement::lowContrast},        // else retries claim corners in noise (skip0)
    {"neighbours' cell", &CornerRefinement::neighboursCell},  // small squares: error of the bound (skip1)
    {"explained", &CornerRefinement::explained},              // (the first fit, or the cell's, is the result)
    {"central half", &CornerRefinement::centralHalf},         // a neighbour or clipped ground in the rim (skip2)
    {"other type", &CornerRefinement::otherType},             // an L-corner the levels read as X (skip3)
    {"other type, central half", &CornerRefinement::otherTypeHalf},  // both, on boards (skip4)
    {"gradient method", &CornerRefinement::gradientMethod},   // the drop-in's contract (skip5)
};

//! the attempts the ablation study turns off (ablation.hpp: none outside a SUBPIX_ABLATION build), as
//! a mask over kFinishAttempts; an attempt turned off tries nothing and decides nothing
static unsigned skippedAttempts()
{
    static const unsigned mask = [] {
        unsigned m = 0;
        int i = 0;
        for (const char* a : CornerRefinement::attemptNames()) m |= (attemptSkipped(a) ? 1u : 0u) << i++;
        return m;
    }();
    return mask;
}

std::vector<const char*> CornerRefinement::attemptNames()
{
    std::vector<const char*> names;
    for (const Attempt& a : kFinishAttempts) names.push_back(a.name);
    return names;
}

CornerFit CornerRefinement::finish(const CornerStart& first, const std::vector<Neighbour>& neighbours, Point2d& c1)
{
    start_ = &first; neighbours_ = &neighbours;
    fit_ = first.fit; c1_ = first.c1; cell_ = 0;
    const unsigned skipped = skippedAttempts();
    if (first.loaded)  // (else CORNER_OUTSIDE)
        for (size_t i = 0; i < sizeof(kFinishAttempts) / sizeof(kFinishAttempts[0]); i++)
            if (!((skipped >> i) & 1) && (this->*kFinishAttempts[i].decide)()) break;
    c1 = c1_;
    return fit_;
}

bool CornerRefinement::load(Point2d at, Size win, Size zeroZone, const CornerCell* cell)
{
    if (!w_.load(img_, at, win, zeroZone, cell) || (s_.lens && !w_.straighten(*s_.lens))) return false;
    w_.censor(s_.clipLow, s_.clipHigh, s_.censorRounding(), s_.censorNoiseFloor(w_.halfRange));
    return true;
}

void CornerRefinement::fitStart(int type, const Point2d* from, CornerStart& st)
{
    const Point2d offset0(c0_.x - w_.center.x, c0_.y - w_.center.y);
    CornerFit& fit = st.fit;
    fitCorner(w_, offset0, s_, type, fit, scratch_, from);
    // the fitted corner in window coordinates (in a lens-straightened frame it maps back to the
    // image; the edges' angles there are the image's at the window centre), else the input
    Point2d at(fit.x, fit.y), image;
    if (w_.straight) at = w_.frame.toImage(at, image) ? image - Point2d(w_.center) : offset0;
    const Point2d moved = at - offset0;
    st.at = fit.status < CORNER_FAILED && moved.x * moved.x + moved.y * moved.y <= s_.maxShift * s_.maxShift ? at : offset0;
    st.c1 = c0_;
    if (fit.status < CORNER_FAILED) fitToImage(w_, c0_, s_.maxShift, fit, st.c1);  // (may find it too far: failed)
}

void CornerRefinement::recentre(CornerStart& st)
{
    const double var = st.fit.status < CORNER_FAILED ? positionVariance(st.fit) : 0.0;
    const Point near(cvRound(st.c1.x), cvRound(st.c1.y));
    if (!(var > kRecentreDeviation * kRecentreDeviation) || near == st.center || near.x < 0 || near.y < 0 ||
        near.x >= img_.cols || near.y >= img_.rows || !load(st.c1, win_, zeroZone_))
        return;
    CornerStart next = st;
    next.center = w_.center;
    const Point2d from(st.c1.x - w_.center.x, st.c1.y - w_.center.y);
    fitStart(st.fit.type, &from, next);
    const int iterations = st.fit.iterations + next.fit.iterations;  // (of both)
    if (next.fit.status < CORNER_FAILED && positionVariance(next.fit) < var) st = next;
    st.fit.iterations = iterations;
}

CornerStart CornerRefinement::start()
{
    CornerStart st;
    st.c1 = c0_;
    if (!(std::isfinite(c0_.x) && std::isfinite(c0_.y)) || c0_.x < 0 || c0_.y < 0 || c0_.x > img_.cols - 1 ||
        c0_.y > img_.rows - 1 || !load(c0_, win_, zeroZone_))
        return st;  // CORNER_OUTSIDE
    st.loaded = true;
    st.center = w_.center;
    // the type the window suggests (or the one asked for) on the caller's window
    fitStart(s_.params.cornerType, 0, st);
    recentre(st);
    return st;
}

bool CornerRefinement::keep(const CornerFit& next, const Point2d& c1)
{
    fit_ = next;
    fit_.iterations = iterations_;
    c1_ = c1;
    if (!cell_)  // (recentre: a neighbours' cell's lines are in the caller's window)
    {
        CornerStart st;
        st.fit = fit_; st.loaded = true; st.center = w_.center; st.c1 = c1_;
        recentre(st);
        fit_ = st.fit; c1_ = st.c1;
    }
    return true;
}

bool CornerRefinement::windowFit(Size win, Size zeroZone, int type)
{
    if (!load(c0_, win, zeroZone, cell_)) return false;
    CornerFit next;
    fitCorner(w_, Point2d(c0_.x - w_.center.x, c0_.y - w_.center.y), s_, type, next, scratch_);
    iterations_ += next.iterations;
    if (next.status < CORNER_FAILED) fitToImage(w_, c0_, s_.maxShift, next, c1_);
    return next.status < CORNER_FAILED && keep(next, c1_);
}

Size CornerRefinement::halfWindow() const { return Size(std::max(2, win_.width / 2), std::max(2, win_.height / 2)); }

int CornerRefinement::otherTypeOf() const
{
    // the first fit's type (-1: it had no start, the initial values failed); -2: none to try
    if (s_.params.cornerType != CORNER_TYPE_AUTO) return -2;
    const int first = fit0Type_;
    return first == CORNER_TYPE_X ? (int)CORNER_TYPE_L : first == CORNER_TYPE_L ? (int)CORNER_TYPE_X : -2;
}

bool CornerRefinement::lowContrast()
{
    // a contrast within the window's noise (or below minContrast): no other model or window will
    // show more; where the gradients show a corner, cv::cornerSubPix would still move it
    if (fit_.status != CORNER_LOW_CONTRAST) return false;
    iterations_ = fit_.iterations;
    gradientFallback();
    return true;
}

bool CornerRefinement::neighboursCell()
{
    // where the lines through neighbours on the fitted edges cross the window, the fit again on
    // the corner's cell
    if (s_.params.neighbourCells && cornerCell(fit_, start_->center, win_, start_->at, *neighbours_, cellData_) &&
        load(c0_, win_, zeroZone_, &cellData_))
    {
        cell_ = &cellData_;
        fitCorner(w_, Point2d(c0_.x - w_.center.x, c0_.y - w_.center.y), s_, s_.params.cornerType, fit_, scratch_);
        fit_.iterations += start_->fit.iterations;
        c1_ = c0_;
        if (fit_.status < CORNER_FAILED) fitToImage(w_, c0_, s_.maxShift, fit_, c1_);
    }
    return false;  // (explained decides)
}

bool CornerRefinement::explained()
{
    iterations_ = fit_.iterations;
    // (the retries' type: the first fit's, or the one asked for where it had no start)
    fit0Type_ = fit_.type >= 0 ? fit_.type : (int)s_.params.cornerType;
    return fit_.status < CORNER_FAILED;
}

bool CornerRefinement::centralHalf()
{
    // a neighbouring corner, curved edges or uneven light at the rim
    const Size half = halfWindow();
    return half != win_ && windowFit(half, halfZeroZone(), fit0Type_);
}

bool CornerRefinement::otherType()
{
    const int other = otherTypeOf();
    return other != -2 && windowFit(win_, zeroZone_, other);
}

bool CornerRefinement::otherTypeHalf()
{
    const int other = otherTypeOf();
    const Size half = halfWindow();
    return other != -2 && half != win_ && windowFit(half, halfZeroZone(), other);
}

Size CornerRefinement::halfZeroZone() const
{
    const Size half = halfWindow();
    return Size(std::min(zeroZone_.width, half.width - 1), std::min(zeroZone_.height, half.height - 1));
}

bool CornerRefinement::gradientMethod()
{
    gradientFallback();
    return true;
}

void CornerRefinement::gradientFallback()
{
    w_.load(img_, c0_, win_, zeroZone_);  // back to the caller's window (the gradient test is on the pixel grid)
    fit_.iterations = iterations_;
    // the gradient method of cv::cornerSubPix, where the gradients show a corner (not one edge,
    // not noise)
    Point2d g;
    if (!(s_.params.gradientFallback && hasGradientCorner(w_) &&
          gradientCorner(img_, c0_, win_, zeroZone_, s_.criteria, g) && g != c0_))
        return;
    // its point must stay in the window: inside the ellipse inscribed in it, or within
    // CornerModelParams::maxShift when given (cv::cornerSubPix resets a point only beyond winSize
    // on an axis, and returns a drift to the window's corners); farther, the input is kept
    const double dx = g.x - c0_.x, dy = g.y - c0_.y;
    const bool inWindow = s_.params.maxShift > 0 ? std::hypot(dx, dy) <= s_.params.maxShift
                                                 : (dx * dx) / (win_.width * win_.width) + (dy * dy) / (win_.height * win_.height) <= 1;
    // where the caller's window gave no initial values (a strongly blurred L-corner whose apex
    // is off the window's centre: one broad peak of orientations), the gradient corner as the
    // start of one more fit, on the window centred there; within maxShift of the caller's corner
    if (inWindow && start_->fit.type < 0 && load(g, win_, zeroZone_, cell_))
    {
        CornerFit next;
        fitCorner(w_, Point2d(g.x - w_.center.x, g.y - w_.center.y), s_, s_.params.cornerType, next, scratch_);
        iterations_ += next.iterations;
        Point2d cg = c0_;
        if (next.status < CORNER_FAILED) fitToImage(w_, c0_, s_.maxShift, next, cg);
        // (the fit's own bound is about the gradient corner)
        if (next.status < CORNER_FAILED && std::hypot(cg.x - c0_.x, cg.y - c0_.y) <= s_.maxShift)
        {
            keep(next, cg);
            return;
        }
    }
    const double noise = fit_.noise;
    fit_ = CornerFit();
    fit_.status = inWindow ? CORNER_GRADIENT : CORNER_DIVERGED;
    fit_.type = CORNER_TYPE_GRADIENT;
    fit_.noise = noise;
    fit_.iterations = iterations_;
    c1_ = inWindow ? g : c0_;
}

}} // namespace cv::subpix

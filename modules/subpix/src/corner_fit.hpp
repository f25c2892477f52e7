// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Internal interface of the corner fit (its stages: src/README.md; used by the corner_*.cpp files and the module tests).
#ifndef OPENCV_SUBPIX_CORNER_FIT_HPP
#define OPENCV_SUBPIX_CORNER_FIT_HPP

#include <limits>
#include <vector>
#include "corner_model.hpp"
#include "ablation.hpp"
#include "lens.hpp"

namespace cv { namespace subpix {

//! pixels of a window: coordinates and gray values (pointers into a WindowData)
struct PixelSet
{
    const float* u;
    const float* v;
    const float* g;
    int n;
};

//! a set of a window's pixels held by the WindowData: coordinates (window coordinates, or the
//! straightened frame's) and one value each (the gray level; for the censored pixels their side)
struct PixelVectors
{
    std::vector<float> u, v, g;
    int size() const { return (int)u.size(); }
    void resize(size_t n) { u.resize(n); v.resize(n); g.resize(n); }
    void clear() { u.clear(); v.clear(); g.clear(); }
    void push(float pu, float pv, float pg) { u.push_back(pu); v.push_back(pv); g.push_back(pg); }
    PixelSet set() const { return PixelSet{u.data(), v.data(), g.data(), size()}; }
};

//! one set on all the window's pixels and on its coarse grid (those with even u and v in window
//! coordinates: the coarse stage)
struct GridPixels
{
    PixelVectors all, coarse;
    const PixelVectors& of(bool onCoarse) const { return onCoarse ? coarse : all; }
};

//! the censored pixels of a window (WindowData::censor) and their likelihood's levels and noise
struct CensoredSet
{
    const float* u;
    const float* v;
    const float* side;  // +1: at the upper clipping level, -1: at the lower one
    int n;
    double low, high, noise;
};
const CensoredSet kNoCensoredPixels = {0, 0, 0, 0, 0, 0, 1};

/** The cell of a corner among the other corners of the call (corner_cell.cpp): a chessboard's
neighbouring corners, a marker's or a polygon's other corners lie on the corner's edges, and the
edges through them cross the window once it is wider than about half the spacing. The cell keeps
the pixels on the corner's side of the lines through those neighbours, a margin of the blur away:
the half-planes nx u + ny v <= c (window coordinates), at most one per neighbour found. */
struct CornerCell
{
    int n = 0;
    double nx[4] = {0}, ny[4] = {0}, c[4] = {0};
    bool contains(double u, double v) const
    {
        bool in = true;
        for (int k = 0; k < n; k++) in = in && nx[k] * u + ny[k] * v <= c[k];
        return in;
    }
};

//! Gray values of one window; pixel coordinates relative to the window centre (an image pixel).
struct CV_EXPORTS WindowData  // (exported for the tests)
{
    Point center;
    int halfW = 0, halfH = 0, stride = 0;
    std::vector<float> buf;           // (2w+3)x(2h+3) gray values incl. a 1-pixel rim, NaN outside
    //! the window's pixels, in the order of the fit's sets (each made from this one's): image, those
    //! the fit can use; straightened, their lens-straightened coordinates (straighten); kept and
    //! censoredSet, of those the uncensored and the censored (censor), g the side of the latter
    GridPixels image, straightened, kept, censoredSet;
    Size grid = Size(-1, -1);         // image's coordinates are all pixels of a window of this half-size
    bool clipped = false;             // some pixels were outside the image or not finite
    float minValue = 0, maxValue = 0; // range of the gray values
    double halfRange = 0;             // (maxValue - minValue) / 2

    //! false when too few pixels are usable (less than half of the window or 25 pixels); with a
    //! cell, the pixels outside it are left out (NaN in buf, not counted as outside the image)
    bool load(const Mat& img, Point2d corner, Size win, Size zeroZone, const CornerCell* cell = 0);
    //! load's pixels of a window inside the image, of integer gray levels (none is NaN)
    void loadWhole();
    //! the coarse grid (every other row and column) or all the pixels the fit uses
    PixelSet pixels(bool coarse) const { return image.of(coarse).set(); }
    //! with a known lens (straighten()): the frame the model is fitted in and the fit's pixels
    //! there (the same pixels, but those without a ray, at their frame coordinates)
    bool straight = false;
    StraightFrame frame;
    //! maps the pixels to the lens-straightened frame about the window centre; false when the
    //! centre has no ray or fewer than half of the pixels do
    bool straighten(const Lens& lens);
    //! the pixels at the clipping levels (gray levels <= lo or >= hi) are censored observations:
    //! out of the fit's pixels (fitPixels), in censoredPixels, unless fewer than
    //! kMinUncensoredShare of the pixels (or 25) would be left. rounding: the quantisation's
    //! half step (0.5 for integer depths: 255 is any gray level from 254.5 up)
    bool censored = false;
    bool censoredHigh = false, censoredLow = false;          // censored pixels at the upper / lower level
    //! the side of the only clipping level with censored pixels: +1 upper, -1 lower, 0 for none or both
    int clippedSide() const { return censoredHigh == censoredLow ? 0 : censoredHigh ? 1 : -1; }
    float clipLow = -std::numeric_limits<float>::infinity(); // the clipping levels censor() was given
    float clipHigh = std::numeric_limits<float>::infinity();
    double censorLow = 0, censorHigh = 0;  // the true gray level is below / above these (gray levels)
    double censorNoise = 0;                // the noise sigma of the censored likelihood
    void censor(float lo, float hi, double rounding, double noiseFloor);
    //! the clipping level a gray level is at (censor's clipLow, clipHigh): -1 lower, +1 upper, 0 none
    float clipSide(float g) const;
    //! for each pixel of fitPixels(false), its place (j + halfH) (2 halfW + 1) + i + halfW on the
    //! window's grid; false when that is not known (pixels of a straightened frame without a ray)
    bool fitGrid(std::vector<int>& idx) const;
    //! pixels at a clipping level, none censored (too few would be left): fitted as they read
    bool clippedAsRead() const
    {
        return !censored && (clipLow > -std::numeric_limits<float>::infinity() || clipHigh < std::numeric_limits<float>::infinity());
    }
    CensoredSet censoredPixels(bool coarse) const
    {
        if (!censored) return kNoCensoredPixels;
        const PixelVectors& x = censoredSet.of(coarse);
        return CensoredSet{x.u.data(), x.v.data(), x.g.data(), x.size(), censorLow, censorHigh, censorNoise};
    }
    //! the pixels in the coordinates of the fit: the straightened frame when there is one, less
    //! the censored ones
    PixelSet fitPixels(bool coarse) const
    {
        return (censored ? kept : straight ? straightened : image).of(coarse).set();
    }
    //! a point in window coordinates (pixel offsets from the centre) in the fit's coordinates
    Point2d toFit(Point2d p) const
    {
        Point2d s;
        return straight && frame.toFrame(Point2d(center) + p, s) ? s : p;
    }
    //! gray value at (i, j), |i| <= halfW + 1, |j| <= halfH + 1
    const float* row(int j) const { return buf.data() + (size_t)(j + halfH + 1) * stride + (halfW + 1); }
    float* row(int j) { return buf.data() + (size_t)(j + halfH + 1) * stride + (halfW + 1); }
    float at(int i, int j) const { return row(j)[i]; }
};

//! Points and weights of the quadrature over a pixel's area (one point at the centre when n = 1).
struct PixelQuadrature
{
    std::vector<Point2d> offsets;
    std::vector<double> weights;
    void set(int n);
};

//! censoring leaves at least this share of the window's pixels to the fit (else none is censored)
constexpr double kMinUncensoredShare = 0.1;
//! a censored window's fit that leaves its clipped level within this share of the step to the
//! other level beyond the clipping level is repeated from the initial values with that level
//! raised beyond the clipping level by kRaisedLevelShare of the step, the lower cost kept: from the
//! levels as read the Tobit likelihood has a minimum with the clipped side's edges moved outwards
//! (ablation.md row kClippedLevelShare)
SUBPIX_THRESHOLD(double, kClippedLevelShare, 0.1);
constexpr double kRaisedLevelShare = 0.5;
//! a gray level within this of a clipping level is at it (gray levels converted from 3 or 4
//! clipped channels are the limit up to float rounding)
constexpr float kClipTolerance = 1e-3f;
//! the censored likelihood's noise sigma is at least this share of half the window's range (float
//! images without noise), and at least the quantisation's
constexpr double kMinCensorNoise = 1e-3;

//! the fit keeps the blur above this (px): below it the model has collapsed onto the pixel grid
//! (a step that goes there is rejected; the model check's kMinSampledSigma rejects below 0.2 px)
constexpr double kMinSigma = 0.1;
//! ... and above this (px) on the coarse grid (every other pixel of every other row): a sharper
//! edge falls between its samples, and the grid's cost has minima the window's has not
//! (ablation.md row kCoarseMinSigma); the fine stage frees it down to kMinSigma
SUBPIX_THRESHOLD(double, kCoarseMinSigma, 0.5);

struct FitSettings
{
    CornerModelParams params;
    TermCriteria criteria;  // as the caller gave it (the gradient fallback)
    int maxIters = 100;
    double eps = 0;
    double maxShift = 7.5;
    double minContrast = 0;
    double quantNoise = 0;  // rounding noise of integer depths, 1/sqrt(12) gray levels
    const Lens* lens = 0;   // the calibrated lens (CornerModelParams::cameraMatrix), 0 for none
    bool correlatedNoise = false;  // CornerModelParams::correlatedNoise, with results asked for (CornerFit::repXX)
    float clipLow = -std::numeric_limits<float>::infinity();  // censored gray levels: <= clipLow, >= clipHigh
    float clipHigh = std::numeric_limits<float>::infinity();
    //! the censored likelihood's levels are the clipping levels moved inwards by this (integer
    //! depths: the quantisation's half step)
    double censorRounding() const { return quantNoise > 0 ? 0.5 : 0.0; }
    //! its noise sigma is at least this: the quantisation's, and kMinCensorNoise of half the range
    double censorNoiseFloor(double halfRange) const { return std::max(quantNoise, kMinCensorNoise * halfRange); }
};

// ---- what both fits (cornerSubPixModelEx, cornerSubPixQuad) share: fit_settings.cpp

//! the fit's settings from the caller's (the depth's defaults where none is given); the corner's
//! shift limit defaultShift unless CornerModelParams::maxShift is given
FitSettings fitSettings(int depth, TermCriteria criteria, double defaultShift, const CornerModelParams& params);
//! the checks both APIs make of the image and the common parameters (fn: the API's name in the
//! messages): a cv::Exception for each bad one
void checkImageAndParams(const Mat& img, const CornerModelParams& params, const char* fn);
//! the caller's corners (std::vector<Point2f>, N x 1 / 1 x N CV_32FC2 / CV_64FC2) as Point2d, and
//! written back in the caller's type; count < 0 when they are none of those
struct CallerCorners
{
    explicit CallerCorners(InputOutputArray corners);
    void writeBack(const std::vector<Point2d>& refined);
    Mat m;
    bool isDouble = false;
    int count = 0;
    std::vector<Point2d> pts;
};

//! the clipping level a gray level is at (within kClipTolerance of lo or hi): -1 lower, +1 upper, 0 none
inline int clipSide(float g, float lo, float hi)
{
    return g <= lo + kClipTolerance ? -1 : g >= hi - kClipTolerance ? 1 : 0;
}
//! the clipped pixels are censored when some of the n pixels are clipped and at least
//! kMinUncensoredShare of them (and 25) are not
inline bool censorable(int uncensored, int n)
{
    return uncensored < n && uncensored >= std::max(25, (int)(kMinUncensoredShare * n));
}

//! the clipping levels of CornerModelParams::censorClipped in s (clipLow, clipHigh): the caller's,
//! or the limits of integer depths (none for float images, or without censorClipped)
inline void setClipLevels(const CornerModelParams& params, int depth, FitSettings& s)
{
    if (!params.censorClipped) return;
    const bool given = params.clipLow != 0 || params.clipHigh != 0;
    if (given) { s.clipLow = (float)params.clipLow; s.clipHigh = (float)params.clipHigh; }
    else if (depth == CV_8U) { s.clipLow = 0.f; s.clipHigh = 255.f; }
    else if (depth == CV_16U) { s.clipLow = 0.f; s.clipHigh = 65535.f; }
}

struct CornerFit
{
    int status = CORNER_OUTSIDE;
    int type = -1;          // CornerType fitted, -1 for none
    int iterations = 0;
    int pixels = 0;         // pixels in the cost
    double shift = 0;       // distance from the starting corner (px)
    double noise = 0;       // the window's noise level, 0 when the check did not need it
    double x = 0, y = 0;  // refined corner, in the fit's coordinates (WindowData::fitPixels)
    double rmse = -1, sigma = 0, alpha = 0, beta = 0, gain = 0, offset = 0;
    double covXX = 0, covXY = 0, covYY = 0;  // position covariance, the noise white (the fit's decisions)
    //! the reported one: with the noise's correlation between neighbouring pixels where the residual
    //! shows it (FitSettings::correlatedNoise, NoiseLags), else cov
    double repXX = 0, repXY = 0, repYY = 0;
    double curvA = 0, curvB = 0;
    double offsetU = 0, offsetV = 0, gainU = 0, gainV = 0;  // slopes of the illumination planes (fit coordinates)
    double initAlpha = 0, initBeta = 0, initSigma = 0;       // the initial edges and blur (0: no start)
    double cost = 0;        // the fit's final cost (sum r^2, with censored pixels their Tobit terms)
    //! the fitted corner's two gray levels, kappa +- |lambda| (at the corner)
    double highLevel() const { return offset + std::abs(gain); }
    double lowLevel() const { return offset - std::abs(gain); }
};


//! initial values of the fit
struct InitialValues
{
    double p[NPARAMS] = {0};   // X-corner
    double pL[NPARAMS] = {0};  // L-corner: the same edges turned so that the wedge is the odd quadrant
    bool preferL = false;      // the gray levels far from the edges look like a wedge, not a saddle
    bool wedgeDone = false;    // pL and preferL are set (wedgeInit)
    // the frame of the initial gray-level regression: corner, edge angles, distance from the edges
    double x0 = 0, y0 = 0, alpha0 = 0, beta0 = 0, margin = 0;
};

//! initial parameters (paper Sec. 3.2): corner from the gradients near offset (cornerSubPix's
//! normal equations, one step), edge angles from the gradient orientations, sigma given,
//! gain/offset from the gray levels (per corner type); false for no two edge directions
bool initialiseCorner(const WindowData& w, Point2d offset, double initialSigma, InitialValues& out);
//! two edges through a corner (x0, y0) with inclinations alpha, beta (window or fit coordinates)
struct CornerLines
{
    double x0, y0, alpha, beta;
};
//! per quadrant q = 2 (chi_a > 0) + (chi_b > 0): the count n[q] and sum[q] of the gray levels, and
//! (quadrantLevels' coordinates) the sums su[q], sv[q] of the pixels' coordinates, else 0
struct QuadrantStats
{
    double n[4], sum[4], su[4] = {0, 0, 0, 0}, sv[4] = {0, 0, 0, 0};
};
//! the QuadrantStats of the pixels farther than margin from both lines (coarse grid when large), in
//! window coordinates or (fitFrame) in the fit's
void quadrantLevels(const WindowData& w, const CornerLines& lines, double margin, QuadrantStats& q,
                    bool fitFrame = false, bool coordinates = false);
//! the L-corner's initial values (pL, preferL) from the four quadrants' gray levels
void wedgeInit(const WindowData& w, InitialValues& out);
//! the L-corner's initial values and the preferred type from the four quadrants' statistics
//! (counts and sums of the gray levels far from both edges; index 2 (chi_a > 0) + (chi_b > 0))
void wedgeFromQuadrants(const double* qn, const double* qs, InitialValues& out);

struct StageData;  // scratch buffers of the fit (corner_stage.hpp)

//! Levenberg–Marquardt fit of one window, corner starting at offset (window coordinates), of the
//! given CornerType (CORNER_TYPE_AUTO: the one the window's gray levels suggest), checked by modelCheck();
//! with start, the initial values are taken about that point instead (the bound stays about offset)
void fitCorner(const WindowData& w, Point2d offset, const FitSettings& s, int type, CornerFit& out, StageData& scratch,
               const Point2d* start = 0);

//! the initial values, the coarse stage and the model check use the coarse grid (every other row
//! and column) when it has at least this many pixels, else all of them (a square window's grid has
//! 49 pixels at 15 x 15, 81 at 17 x 17: it is used from 17 x 17; a sparser grid misses the edges of
//! sharp corners: ablation.md row kCoarseGridPixels)
SUBPIX_THRESHOLD(size_t, kCoarseGridPixels, 50);

// ---- the model check: does the fit explain its window? (the thresholds the quad fit shares)
//! smallest blur of a fit on pixel centres (the pixel box alone has sigma = 1/sqrt(12) = 0.29 px)
constexpr double kMinSampledSigma = 0.2;
//! a fit that ends beyond this share of maxShift from its start is held by the boundary
constexpr double kBoundaryShare = 0.95;
//! an RMSE below this share of the gain |lambda| (or of half the window's gray-level range, when
//! smaller) is explained whatever the noise level: what real blur, JPEG and uneven light leave in
//! good fits of photos stays below it (ablation.md row kResidualFloor)
SUBPIX_THRESHOLD(double, kResidualFloor, 0.2);
//! the fitted gain may exceed half the window's gray-level range by this factor (a blur as wide as
//! the window hides part of the contrast, by 20 % for sigma = 3 px in an 11 x 11 window)
constexpr double kMaxGainOverRange = 2.0;
//! otherwise the RMSE may exceed the window's noise level by the factor
//! kResidualNoiseRatio + kResidualNoiseSpread / sqrt(N) (N pixels): the chi-square spread of the
//! RMSE and the spread of the median-based noise estimate, with a wide margin
constexpr double kResidualNoiseRatio = 1.4;
constexpr double kResidualNoiseSpread = 3.0;
//! the noise level assumed at least this share of the window's gray-level range (noise-free images)
constexpr double kNoiseFloorShare = 1e-3;

//! the window's gradients point in more than one direction (corner_check.cpp: kMinTensorRatio)
bool hasGradientCorner(const WindowData& w);
//! cv::cornerSubPix of one corner (on the image when it is 8UC1 or 32FC1, else on a 32F gray
//! patch around it); false when it cannot run or gives a non-finite point
bool gradientCorner(const Mat& img, Point2d c0, Size win, Size zeroZone, const TermCriteria& crit, Point2d& out);
//! a fit whose position's larger standard deviation exceeds this (px) may have converged in a
//! minimum of a window whose centre is far from the corner: the fit is then repeated on the window
//! centred at it, from it (ablation.md row kRecentreDeviation)
SUBPIX_THRESHOLD(double, kRecentreDeviation, 0.5);
//! the first fit of a corner of cornerSubPixModelEx, on the caller's window (CornerRefinement::start)
struct CornerStart
{
    CornerFit fit;         // its status CORNER_OUTSIDE when the corner has no window
    bool loaded = false;   // the window was loaded (else fit is the result)
    Point center;          // the window's centre pixel
    Point2d at;            // the fitted corner in window coordinates (the input where the fit failed)
    Point2d c1;            // the fitted corner in the image (the input where the fit failed)
};
//! a neighbour of a corner: its position (image) and how far from it the true corner may be (px)
struct Neighbour
{
    Point2d p;
    double slack;
};
/** One corner of cornerSubPixModelEx (corner_refine.cpp): the caller's image, corner c0 and window,
the settings, and the window and scratch buffers its fits reuse (one pair per thread). start(): the
suggested type on the caller's window (and when its position is uncertain, kRecentreDeviation, on the
window centred at it: the more certain of the two). finish(): the rest of the decision procedure, the
ordered attempts of kFinishAttempts (the neighbours' cell, the central half, the other type, the
gradient fallback) walked by one loop; c1 the result (image coordinates). */
class CornerRefinement
{
public:
    CornerRefinement(const Mat& img, Point2d c0, Size win, Size zeroZone, const FitSettings& s, WindowData& w,
                     StageData& scratch)
        : img_(img), c0_(c0), win_(win), zeroZone_(zeroZone), s_(s), w_(w), scratch_(scratch) {}
    CornerStart start();
    //! first: start()'s result; neighbours: the other corners of the call near c0
    CornerFit finish(const CornerStart& first, const std::vector<Neighbour>& neighbours, Point2d& c1);

private:
    //! one attempt of finish(): true when it decided the corner (fit_, c1_)
    struct Attempt
    {
        const char* name;
        bool (CornerRefinement::*decide)();
    };
    static const Attempt kFinishAttempts[];
public:
    //! kFinishAttempts' names, in order
    static std::vector<const char*> attemptNames();
private:
    bool lowContrast();
    bool neighboursCell();
    bool explained();
    bool centralHalf();
    bool otherType();
    bool otherTypeHalf();
    bool gradientMethod();

    //! the window about `at` (and its straightened frame when the lens is known), censored
    bool load(Point2d at, Size win, Size zeroZone, const CornerCell* cell = 0);
    //! the fit of the loaded window, checked and mapped to the image (st.fit, st.at, st.c1); from:
    //! where the initial values are taken (window coordinates; the bound stays about c0)
    void fitStart(int type, const Point2d* from, CornerStart& st);
    //! a fit that explains its window with an uncertain position (kRecentreDeviation), nearer another
    //! window centre: the same type again on the window centred at it; st becomes that fit when it
    //! explains its window with a smaller position variance
    void recentre(CornerStart& st);
    //! a retry that explains its window becomes the result (recentred, without a cell)
    bool keep(const CornerFit& next, const Point2d& c1);
    //! a retry of the given type on the window of that size about c0 (the cell's pixels, with a cell)
    bool windowFit(Size win, Size zeroZone, int type);
    Size halfWindow() const;
    Size halfZeroZone() const;
    //! the other type to try (CORNER_TYPE_AUTO only), -2 for none
    int otherTypeOf() const;
    //! no model explains the window or its contrast is within its noise: the gradient method of
    //! cv::cornerSubPix (fit_ stays the failure reported if it fails too)
    void gradientFallback();

    const Mat& img_;
    const Point2d c0_;
    const Size win_, zeroZone_;
    const FitSettings& s_;
    WindowData& w_;
    StageData& scratch_;
    // finish()'s state: the first fit, the neighbours, the fit so far and its corner, the iterations
    // of every fit, the retries' type, the cell
    const CornerStart* start_ = 0;
    const std::vector<Neighbour>* neighbours_ = 0;
    CornerFit fit_;
    Point2d c1_;
    int iterations_ = 0;
    int fit0Type_ = -1;
    CornerCell cellData_;
    const CornerCell* cell_ = 0;
};

//! The input corners of one call, in buckets, for the neighbours of each (corner_cell.cpp).
class CornerIndex
{
public:
    //! the finite points of pts; queries reach up to radius
    CornerIndex(const std::vector<Point2d>& pts, double radius);
    //! the indices of the points within radius of pts[self], other than itself
    void near(int self, std::vector<int>& out) const;
private:
    const std::vector<Point2d>& pts_;
    double radius_ = 0, cell_ = 1, x0_ = 0, y0_ = 0;
    int gx_ = 0, gy_ = 0;
    std::vector<int> start_, order_;  // bucket b holds order_[start_[b] .. start_[b + 1])
};
//! and from a caller's corner that was not fitted: detectors give corners within 1 px
constexpr double kInputSlack = 1.0;
//! how far (px) the neighbours of a corner are looked for in a window of half-size (halfW, halfH):
//! lines through neighbours beyond it cannot reach the window (edges at least 26 degrees apart)
double neighbourRadius(int halfW, int halfH);
//! the cell of the corner at c (window coordinates: offsets from the window's centre pixel) with
//! the edges and blur of fit (its initial ones where it failed), bounded by the lines through the
//! neighbours nb along its edges; true when one of them comes near enough to the window (half-size
//! win) to leave pixels out
bool cornerCell(const CornerFit& fit, Point center, Size win, Point2d c, const std::vector<Neighbour>& nb, CornerCell& cell);

//! the window's noise level (gray levels) from the high-pass residual of its pixels
double windowNoise(const WindowData& w);
//! Immerkaer's operator at a pixel (r0, r1, r2: the pixel in the rows above, at and below it), the
//! product of the second differences along x and y: flat and linear gray levels give 0, blurred
//! edges little (a fourth derivative), white noise of variance s^2 a response of variance 36 s^2
inline float immerkaerResponse(const float* r0, const float* r1, const float* r2)
{
    const float a = r0[-1] - 2 * r0[0] + r0[1], b = r1[-1] - 2 * r1[0] + r1[1], c = r2[-1] - 2 * r2[0] + r2[1];
    return a - 2 * b + c;
}
//! the noise level s from the |responses| of Immerkaer's operator: median / (0.6745 * 6), robust to
//! the pixels near an apex (0 for none; reorders resp)
double noiseFromResponses(std::vector<float>& resp);
//! the residual test of both fits: an RMSE below kResidualFloor of the contrast (|gain|, or half
//! the gray-level range when smaller) is explained whatever the noise level
inline bool residualBelowFloor(double rmse, double gain, double halfRange)
{
    return rmse <= kResidualFloor * std::min(std::abs(gain), halfRange);
}
//! otherwise an RMSE of N pixels within kResidualNoiseRatio + kResidualNoiseSpread / sqrt(N) of
//! the noise level (at least the quantisation's, and kNoiseFloorShare of the contrast 2 |gain|)
inline bool residualWithinNoiseLevel(double rmse, int pixels, double noise, double quantNoise, double gain)
{
    const double tau = kResidualNoiseRatio + kResidualNoiseSpread / std::sqrt((double)std::max(pixels, 1));
    return rmse <= tau * std::max(std::max(noise, quantNoise), kNoiseFloorShare * 2 * std::abs(gain));
}
//! residualWithinNoiseLevel for a corner fit, with the window's noise level (windowNoise) when
//! noise is 0
bool residualWithinNoise(const CornerFit& fit, const WindowData& w, const FitSettings& s, double& noise);
//! fit.status, or CORNER_MODEL_MISMATCH when the fit does not explain the window; noise is
//! estimated (windowNoise) when 0 and needed
int modelCheck(const CornerFit& fit, const WindowData& w, const FitSettings& s, double& noise);

inline void PixelQuadrature::set(int n)
{
    n = std::max(1, std::min(n, 4));
    offsets.clear(); weights.clear();
    if (n == 1)
    {
        offsets.push_back(Point2d(0, 0)); weights.push_back(1.0);
        return;
    }
    const double* x; const double* wt;
    gaussLegendre(n, x, wt);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
        {
            offsets.push_back(Point2d(0.5 * x[i], 0.5 * x[j]));
            weights.push_back(0.25 * wt[i] * wt[j]);
        }
}

//! model value K + Lambda C at pixel (u, v) of parameters p, from the pixel's average C of C_f and
//! dC[0..NGEOM) of its derivatives (the offset and gain planes K, Lambda at the pixel centre), and
//! its Jacobian J[0..NPARAMS) (parameter order P_*)
template<typename T> inline double modelFromAverage(const double* p, double u, double v, double C, const T* dC, double* J)
{
    const double Lambda = p[P_GAIN] + p[P_GAIN_U] * u + p[P_GAIN_V] * v;
    for (int i = 0; i < NGEOM; i++) J[i] = Lambda * dC[i];
    const double lin[NLINEAR] = {C, 1, u, v, u * C, v * C};
    for (int i = 0; i < NLINEAR; i++) J[P_GAIN + i] = lin[i];
    return p[P_OFFSET] + p[P_OFFSET_U] * u + p[P_OFFSET_V] * v + Lambda * C;
}

//! model value K + Lambda C_f at pixel (u, v) (the offset and gain planes K, Lambda at the pixel
//! centre) and its Jacobian J[0..NPARAMS) (parameter order P_*)
inline double modelAt(const CornerModel& f, const PixelQuadrature& quad, double u, double v, double* J)
{
    // pixel value = K + Lambda * (area average of C_f over the pixel)
    double C = 0, dC[NGEOM] = {0};
    for (size_t q = 0; q < quad.weights.size(); q++)
    {
        double d[NGEOM];
        const double w = quad.weights[q];
        C += w * f.eval(u + quad.offsets[q].x, v + quad.offsets[q].y, d);
        for (int i = 0; i < NGEOM; i++) dC[i] += w * d[i];
    }
    return modelFromAverage(f.p, u, v, C, dC, J);
}

}} // namespace cv::subpix

#endif

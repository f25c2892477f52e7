// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The model check: does the fit explain its window (residual, levels, blur, boundary)? And the
// gradient fallback's test for a gradient corner.
#include "precomp.hpp"
#include "corner_fit.hpp"

namespace cv { namespace subpix {

//! the fitted gain plane may change the gain by at most this share of it within the window (the
//! bright and dark levels do not swap: vignetting and oblique light change it by 5-20 %)
constexpr double kMaxGainVariation = 0.5;
//! in a censored window each quadrant whose fitted level is on the visible side of the clip shows
//! at least kMinVisiblePixels uncensored pixels kVisibleMargin (px) inside both its edges (on the grid
//! the model check uses): a quadrant with none is the fit's invention, hidden on the clipped ground
//! (ablation.md row kMinVisiblePixels)
SUBPIX_THRESHOLD(int, kMinVisiblePixels, 2);
constexpr double kVisibleMargin = 0.5;
//! the flat parts of the model (for the level test) begin this many sigmas from the edges
constexpr double kFlatMargin = 2.0;
//! a quadrant's flat part is tested when it holds at least this many pixels
constexpr int kMinFlatPixels = 4;
//! its mean gray level may differ from the model's kappa +- lambda by this share of |lambda|
//! (blur tails at 2 sigma: 5 %; a brightness ramp of 30 % of the contrast over the window: 30 %)
constexpr double kLevelTolerance = 0.35;
//! the gradient fallback needs the structure tensor's smaller eigenvalue above this share of the
//! larger one: a straight edge (even sampled on the pixel grid) or a flat patch has no gradient corner
constexpr double kMinTensorRatio = 0.01;

bool residualWithinNoise(const CornerFit& fit, const WindowData& w, const FitSettings& s, double& noise)
{
    if (!(noise > 0)) noise = windowNoise(w);
    return residualWithinNoiseLevel(fit.rmse, fit.pixels, noise, s.quantNoise, fit.gain);
}

//! the fit's RMSE is what the window's noise explains (or below kResidualFloor of the gain)
static bool residualExplained(const CornerFit& fit, const WindowData& w, const FitSettings& s, double& noise)
{
    // (of the gain, or of the window's own contrast when the gain is larger: a misfit can push
    // the gain far beyond the gray levels there are)
    // (not in a window with clipped pixels fitted as they read, too few left uncensored: the
    // clipped levels bias an L-corner's edges by far more than the noise shows)
    if (!w.clippedAsRead() && residualBelowFloor(fit.rmse, fit.gain, w.halfRange))
        return true;
    return residualWithinNoise(fit, w, s, noise);
}

//! +1 for the quadrants q (quadrantLevels) at the model's level kappa + lambda, -1 for those at kappa - lambda
static double quadrantSign(const CornerFit& fit, int q)
{
    return fit.type == CORNER_TYPE_L ? (q == 3 ? 1.0 : -1.0) : (q == 0 || q == 3 ? 1.0 : -1.0);
}

//! the gray levels where the fitted model is flat (farther than kFlatMargin sigmas, at least 1.5 px,
//! from both edges) are the model's K +- Lambda (the planes at the quadrant's mean pixel), quadrant
//! by quadrant, within kLevelTolerance |lambda|
static bool levelsExplained(const CornerFit& fit, const WindowData& w)
{
    QuadrantStats qs;
    // (the quadrants' mean pixels only matter when the planes were freed)
    const bool planes = fit.offsetU != 0 || fit.offsetV != 0 || fit.gainU != 0 || fit.gainV != 0;
    quadrantLevels(w, CornerLines{fit.x, fit.y, fit.alpha, fit.beta}, std::max(kFlatMargin * fit.sigma, 1.5), qs, true, planes);
    const double *n = qs.n, *sum = qs.sum, *su = qs.su, *sv = qs.sv;
    int tested = 0;
    bool ok = true;
    for (int q = 0; q < 4; q++)
    {
        if (n[q] < kMinFlatPixels) continue;
        const double s = quadrantSign(fit, q);
        const double du = planes ? su[q] / n[q] - fit.x : 0.0, dv = planes ? sv[q] / n[q] - fit.y : 0.0;
        const double K = fit.offset + fit.offsetU * du + fit.offsetV * dv, L = fit.gain + fit.gainU * du + fit.gainV * dv;
        // (beyond a censored clipping level the window reads the clipping level)
        double level = K + s * L;
        if (w.censoredHigh) level = std::min(level, (double)w.clipHigh);
        if (w.censoredLow) level = std::max(level, (double)w.clipLow);
        tested++;
        ok = ok && std::abs(sum[q] / n[q] - level) <= kLevelTolerance * std::abs(fit.gain);
    }
    return ok || tested < 3;  // too few flat parts to tell: the residual tests decide
}

//! in a censored window, every quadrant whose fitted level lies on the visible side of the clipping
//! levels shows at least kMinVisiblePixels uncensored pixels kVisibleMargin inside both its edges
static bool quadrantsVisible(const CornerFit& fit, const WindowData& w)
{
    if (!w.censored) return true;
    QuadrantStats qs;
    quadrantLevels(w, CornerLines{fit.x, fit.y, fit.alpha, fit.beta}, kVisibleMargin, qs, true);
    const double* n = qs.n;
    for (int q = 0; q < 4; q++)
    {
        const double level = fit.offset + quadrantSign(fit, q) * fit.gain;
        const bool beyondClip = (w.censoredHigh && level >= w.clipHigh) || (w.censoredLow && level <= w.clipLow);
        if (!beyondClip && n[q] < kMinVisiblePixels) return false;
    }
    return true;
}

//! the window has pixels at a clipping level, none censored, and the fit's level on that side is
//! within kClippedLevelShare of the step from it
static bool clippedLevel(const CornerFit& fit, const WindowData& w)
{
    if (!w.clippedAsRead()) return false;
    const double high = fit.highLevel(), low = fit.lowLevel(), tol = kClippedLevelShare * (high - low);
    return (w.maxValue >= w.clipHigh - kClipTolerance && high >= w.clipHigh - tol) ||
           (w.minValue <= w.clipLow + kClipTolerance && low <= w.clipLow + tol);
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
    // (a censored side's level is any level beyond its clipping level)
    const double high = w.censoredHigh ? std::max((double)w.maxValue, fit.highLevel()) : w.maxValue;
    const double low = w.censoredLow ? std::min((double)w.minValue, fit.lowLevel()) : w.minValue;
    if (std::abs(fit.gain) > kMaxGainOverRange * 0.5 * (high - low) || fit.offset < low || fit.offset > high)
        return CORNER_MODEL_MISMATCH;
    // a window clipped beyond what censoring can take (too few pixels left uncensored), fitted as it
    // reads: a fitted level at the clipping level is the clipping's, not the corner's (an L-corner's
    // edges move by a pixel and more toward the ground's side)
    if (clippedLevel(fit, w))
        return CORNER_MODEL_MISMATCH;
    // a censored window shows every quadrant whose level it could show: a misfit can put one where
    // the window reads only the clip (an X-corner whose second dark quadrant is the clipped ground)
    if (!quadrantsVisible(fit, w))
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

}} // namespace cv::subpix

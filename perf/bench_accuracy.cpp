// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The accuracy studies: the paper's protocol (Sec. 4.1), robustness, radial distortion, fisheye.
#include "bench_common.hpp"

namespace bench {

std::string accuracy(int trials)
{
    const double psfs[] = {0.5, 1, 1.5, 2, 2.5, 3};
    const double noises[] = {2, 5, 10, 20};
    std::ostringstream o;
    o << header("Accuracy vs the Cramér–Rao bound (paper Sec. 4.1 protocol)", "subpix_bench accuracy --trials " + std::to_string(trials));
    o << "Pinhole f = 7000 px, principal point (1296, 972), 2592×1944, 10×8 board of 20 mm squares, poses and gray levels "
         "from Table 1 (shear limited to 30°..150°), rendered exactly (16×16 supersampling, Gaussian PSF σ_f, pixel "
         "integration), Gaussian noise σ_n in gray levels (the paper's \"σ_n = 0.2\" has no unit), 8-bit quantisation; "
         "window 31×31, initial corner = truth + U(−1, 1) px, " << trials << " trials per cell, the same images for every method; "
         "cornerSubPix with eps 1e-4 and 100 iterations. RMS and p95 of the radial error in px (failures, error > 0.5 px or "
         "a reported failure, are counted and left out); CRLB: exact model with pixel integration, all 7 parameters unknown, "
         "noise variance σ_n² + 1/12; ratio = RMS / CRLB.\n\n";
    o << "| σ_f | σ_n | CRLB | " ;
    for (int m = 0; m < M_COUNT; m++) o << kMethodName[m] << " RMS | p95 | ×CRLB | fail | ";
    o << "\n|---|---|---|";
    for (int m = 0; m < M_COUNT; m++) o << "---|---|---|---|";
    o << "\n";
    RNG rng(20181101);
    for (double psf : psfs)
        for (double noise : noises)
        {
            Stats st[M_COUNT]; double cr;
            runCell(rng, trials, psf, noise, Mat(), 0, st, cr);
            char buf[128];
            snprintf(buf, sizeof(buf), "| %.1f | %.0f | %.4f | ", psf, noise, cr);
            o << buf;
            for (int m = 0; m < M_COUNT; m++)
            {
                snprintf(buf, sizeof(buf), "%.4f | %.4f | %.2f | %d | ", st[m].rms(), st[m].p95(), st[m].rms() / cr, st[m].failures);
                o << buf;
            }
            o << "\n";
            std::cerr << "." << std::flush;
        }
    std::cerr << "\n";
    return o.str();
}

//! the robustness study: the Sec. 4.1 protocol (sigma_f 1.5, sigma_n 5, 31x31) under uneven light,
//! clipping, compression and other PSFs
std::string robustness(int trials)
{
    const double psf = 1.5, noise = 5;
    const Condition conds[] = {{"ideal corner", C_IDEAL, 0},
                               {"additive ramp 5 % / 31 px", C_RAMP, 0.05}, {"additive ramp 10 % / 31 px", C_RAMP, 0.10},
                               {"additive ramp 30 % / 31 px", C_RAMP, 0.30}, {"falloff 10 % / 31 px", C_FALLOFF, 0.10},
                               {"falloff 20 % / 31 px", C_FALLOFF, 0.20}, {"clipped, bright 25 % over", C_CLIP, 0.25},
                               {"clipped, bright 50 % over", C_CLIP, 0.50}, {"JPEG quality 75", C_JPEG, 75},
                               {"JPEG quality 50", C_JPEG, 50}, {"defocus, disk r = 2 px", C_DEFOCUS, 2},
                               {"motion blur, 3 px line", C_MOTION, 3}};
    struct Variant { const char* name; int light; bool censor; };
    const Variant vars[] = {{"cornerSubPixModel (default)", CORNER_LIGHT_AUTO, true},
                            {"CORNER_LIGHT_UNIFORM, no censoring (the paper's model)", CORNER_LIGHT_UNIFORM, false},
                            {"CORNER_LIGHT_PLANES", CORNER_LIGHT_PLANES, true}};
    const int NV = 3;
    std::ostringstream o;
    o << header("Robustness: uneven light, clipping, compression, other PSFs", "subpix_bench robustness --trials " + std::to_string(trials));
    o << "The Sec. 4.1 protocol of accuracy.md (poses and gray levels of Table 1, σ_f = 1.5 px, σ_n = 5, window 31×31, initial "
         "corner = truth ± U(−1, 1) px, " << trials << " trials per row, the same images for every method) with one condition "
         "each. Ramp: an additive plane through the corner in a random direction, the given share of the contrast "
         "(bright − dark) per 31 px; falloff: the gray levels × (1 + share · t / 31 px) (vignetting); both with the levels then mapped "
         "affinely into 0..255 where they left it. Clipped: the bright level past 255 by the share of the visible contrast "
         "(255 − dark). JPEG: cv::imencode at that quality. Defocus: a uniform disk instead of the Gaussian PSF (σ_f = 1.5 px "
         "Gaussian on top), motion: a 3 px segment in a random direction (same Gaussian on top), both rendered at 4× the "
         "resolution, blurred and pixel-integrated (the corner of a point-symmetric PSF stays the geometric corner). "
         "CRLB: the ideal corner's bound (7 parameters, accuracy.md); CRLB 11: the bound with the four slopes of the "
         "illumination planes also unknown (the price of not knowing the light); CRLB 8-bit: the ideal corner's bound for the "
         "8-bit data the trial is, its pixels' levels below 0.5 or above 254.5 censored (the Fisher information of a "
         "censored observation, cv::cornerPositionCRLB with clipLow, clipHigh): the bound of the clipped rows' data, "
         "about the ideal one elsewhere. RMS of the radial error in px over the "
         "trials without failure (error > 0.5 px or a reported failure), ratio = RMS / CRLB (and / CRLB 8-bit).\n\n";
    o << "| condition | CRLB | CRLB 11 | CRLB 8-bit | cv::cornerSubPix RMS | ×CRLB | fail | ";
    for (int v = 0; v < NV; v++) o << vars[v].name << " RMS | ×CRLB | ×CRLB 8-bit | fail | ";
    o << "\n|---|---|---|---|---|---|---|";
    for (int v = 0; v < NV; v++) o << "---|---|---|---|";
    o << "\n";
    RNG rng(20181102);
    for (const Condition& cond : conds)
    {
        Stats sc, sv[NV];
        double c2 = 0, c11 = 0, c8 = 0;
        for (int k = 0; k < trials; k++)
        {
            const Trial tr = makeTrial(rng, psf, noise, Mat(), 0, false, &cond);
            const double b = crlb(tr, psf, noise), b11 = crlb(tr, psf, noise, false, kWin, true);
            const double b8 = crlb(tr, psf, noise, false, kWin, false, true);
            c2 += b * b; c11 += b11 * b11; c8 += b8 * b8;
            auto score = [&](Stats& st, bool ok, Point2d r) {
                const double e = std::hypot(r.x - tr.truth.x, r.y - tr.truth.y);
                if (!ok || e > 0.5) st.failures++; else st.err.push_back(e);
            };
            Point2d r;
            score(sc, refine(M_CORNERSUBPIX, tr, r), r);
            for (int v = 0; v < NV; v++)
            {
                CornerModelParams prm;
                prm.illumination = vars[v].light;
                prm.censorClipped = vars[v].censor;
                score(sv[v], refineWith(tr, prm, r), r);
            }
        }
        const double cr = std::sqrt(c2 / trials), cr11 = std::sqrt(c11 / trials), cr8 = std::sqrt(c8 / trials);
        o << format("| %s | %.4f | %.4f | %.4f | %.4f | %.2f | %d | ", cond.name, cr, cr11, cr8, sc.rms(), sc.rms() / cr, sc.failures);
        for (int v = 0; v < NV; v++)
            o << format("%.4f | %.2f | %.2f | %d | ", sv[v].rms(), sv[v].rms() / cr, sv[v].rms() / cr8, sv[v].failures);
        o << "\n";
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

//! the coverage study: the corner covariance of cornerSubPixModelEx (result columns COV_XX..YY)
//! against the errors it describes, under camera noise that is not white, and the accuracy beside it
std::string coverage(int trials)
{
    // the sensor's noise drawn this many times on each rendered scene (the renders are the cost)
    const int kCoverageDraws = 10;
    const double psf = 1.5, noise = 5;
    const Condition conds[] = {{"ideal corner", C_IDEAL, 0}, {"additive ramp 10 % / 31 px", C_RAMP, 0.10},
                               {"falloff 20 % / 31 px", C_FALLOFF, 0.20}, {"clipped, bright 25 % over", C_CLIP, 0.25},
                               {"defocus, disk r = 2 px", C_DEFOCUS, 2}, {"JPEG quality 95", C_JPEG, 95},
                               {"JPEG quality 75", C_JPEG, 75}, {"JPEG quality 50", C_JPEG, 50},
                               {"Poisson + read noise (read 40 %)", C_POISSON, 0.4},
                               {"Bayer BGGR, demosaiced", C_BAYER, 0}, {"Bayer BGGR, demosaiced, JPEG 90", C_BAYER, 90},
                               {"unsharp mask 0.8, 1 px", C_SHARPEN, 0.8}};
    std::ostringstream o;
    o << header("Coverage of the corner covariance under camera noise", "subpix_bench coverage --trials " + std::to_string(trials));
    o << "The Sec. 4.1 protocol of accuracy.md and robustness.md (σ_f = 1.5 px, σ_n = 5, window 31×31; " << trials
      << " rendered scenes per row, the sensor's noise and processing drawn " << kCoverageDraws << " times on each: "
      << trials * kCoverageDraws << " trials, the same images for both methods). d² = eᵀC⁻¹e with e the error of cornerSubPixModelEx (the default parameters and correlatedNoise) and C its "
         "reported position covariance (CORNER_COL_COV_XX, XY, YY; CornerModelParams::correlatedNoise: the noise's "
         "autocovariance at lags within 4 px, those within 2 px each with its own covariance and those beyond with one per ring (max norm 3 and 4), "
         "estimated from the residual's with the fit's projection taken out (its low-frequency density s from the lags within 2 px) and the pixels within 2 noise sigmas "
         "of a censored level left out (their readings are truncated), times 1 + the relative sampling variance of the position's noise density, "
         "that density floored at one standard deviation of the estimate; it also puts the illumination planes' score test in units of s): χ² with 2 degrees of "
         "freedom when C is right, mean 2 (target 2 ± 15 %), 1 % beyond its 99 % point 9.21. Before that term (white noise "
         "assumed) the means were 2.25, 2.00, 2.09, 1.92, 2.22, 2.12, 4.55, 6.08, 1.90, 8.84, 9.48 and 0.90 in the rows' order "
         "(commit 15c00c8); with the residual's plain autocorrelation where a Box–Pierce test found it (commit 2e2dd1d) 2.16, "
         "2.00, 2.04, 1.85, 2.20, 2.12, 2.76, 2.58, 1.86, 2.82, 2.91 and 1.34; with the projection taken out and the light "
         "test for white noise (commit be3dec9) 2.11, 2.01, 1.87, 1.96, 2.10, 2.12, 2.50, 2.30, 1.97, 2.42, 2.52 and 1.56 (those at 200 "
         "trials, one noise draw per scene); without the truncated readings left out and the sampling term (commit 0dbd69e, these 2000 trials) 1.95, 2.15, 1.72, 2.10, 2.07, 1.97, 2.55, 2.35, 2.17, 2.12, "
         "2.15 and 1.65 (in the sharpened windows with a censored level the truncated readings inflated the estimate of s); "
         "with the lags within 2 px (commit 6b0bde1) 1.97, 2.04, 1.93, 2.00, 2.10, 2.01, 2.41, 2.23, 2.24, 1.99, 2.03 and 1.89 (JPEG 75's "
         "correlation reaches across its 8×8 blocks, beyond 2 px). "
         "Tried and left out: an edge scale (the residual's variance weighted by each pixel's squared influence on the "
         "position over the window's) brought JPEG 75 to 2.30 but JPEG 50 to 1.68, and on OpenCV's left*.jpg it read the "
         "model's misfit at the edges as noise (it predicted some views' corners noisier than their calibration residual). Poisson: variance r² + k g (g the gray level) with the noise σ_n at "
         "g = 128 and the read noise r 40 % of it. Bayer: a BGGR mosaic of the scene (channel sensitivities B 0.6, G 1, R 0.75), "
         "the noise on each mosaic pixel, 8 bits, cv::cvtColor demosaicing, white balance, gray (0.114 B + 0.587 G + 0.299 R). "
         "Unsharp mask: g + 0.8 (g − G₁ₚₓ ∗ g) on the 8-bit image. CRLB: the ideal corner's bound (white noise σ_n); ratio = RMS / "
         "CRLB over the trials without failure (error > 0.5 px or a reported failure).\n\n";
    o << "| condition | mean d² ± its standard error over the scenes | beyond the 99 % point | RMS px | ×CRLB | fail | cv::cornerSubPix RMS | ×CRLB | fail |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    RNG rng(20261222);
    for (const Condition& cond : conds)
    {
        Stats sc, sm;
        std::vector<double> d2;
        double c2 = 0;
        Trial tr;
        double b = 0;
        std::vector<double> sceneSum(trials, 0.0);
        std::vector<int> sceneCount(trials, 0);
        for (int k = 0; k < trials * kCoverageDraws; k++)
        {
            // a scene every kCoverageDraws trials, the sensor's noise drawn anew on each
            if (k % kCoverageDraws == 0)
            {
                tr = makeTrial(rng, psf, noise, Mat(), 0, false, &cond);
                b = crlb(tr, psf, noise);
            }
            else sensorImage(rng, tr.scene, noise, &cond, tr.image);
            c2 += b * b;
            Point2d r;
            const bool okc = refine(M_CORNERSUBPIX, tr, r);
            const double ec = std::hypot(r.x - tr.truth.x, r.y - tr.truth.y);
            if (!okc || ec > 0.5) sc.failures++; else sc.err.push_back(ec);
            std::vector<Point2f> c(1, Point2f((float)tr.init.x, (float)tr.init.y));
            Mat res;
            CornerModelParams prm;
            prm.correlatedNoise = true;
            cornerSubPixModelEx(tr.image, c, Size(kWin, kWin), Size(-1, -1), kCrit, res, prm);
            const Point2d e(c[0].x - tr.truth.x, c[0].y - tr.truth.y);
            const double xx = res.at<double>(0, CORNER_COL_COV_XX), xy = res.at<double>(0, CORNER_COL_COV_XY), yy = res.at<double>(0, CORNER_COL_COV_YY);
            const double det = xx * yy - xy * xy;
            if (res.at<double>(0, CORNER_COL_STATUS) >= CORNER_FAILED || std::hypot(e.x, e.y) > 0.5 || !(det > 0)) { sm.failures++; continue; }
            sm.err.push_back(std::hypot(e.x, e.y));
            d2.push_back((yy * e.x * e.x - 2 * xy * e.x * e.y + xx * e.y * e.y) / det);
            sceneSum[k / kCoverageDraws] += d2.back(); sceneCount[k / kCoverageDraws]++;
        }
        double mean = 0; int beyond = 0;
        for (double d : d2) { mean += d / std::max<size_t>(1, d2.size()); beyond += d > 9.2103; }
        // the mean's standard error over the scenes (the draws of one scene are not independent)
        double ss = 0; int scenes = 0;
        for (int j = 0; j < trials; j++)
            if (sceneCount[j] > 0) { const double dm = sceneSum[j] / sceneCount[j] - mean; ss += dm * dm; scenes++; }
        const double se = scenes > 1 ? std::sqrt(ss / (scenes - 1) / scenes) : 0.0;
        const double cr = std::sqrt(c2 / (trials * kCoverageDraws));
        o << format("| %s | %.2f ± %.2f | %.1f %% | %.4f | %.2f | %d | %.4f | %.2f | %d |\n", cond.name, mean, se,
                    100.0 * beyond / std::max<size_t>(1, d2.size()), sm.rms(), sm.rms() / cr, sm.failures, sc.rms(), sc.rms() / cr, sc.failures);
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

//! one row of a lens sweep: the methods' RMS and failures, the lens fit against CRLB 7 and the curved fit against CRLB 9
std::string lensRow(const std::string& label, const Stats* st, double cr, double cr9)
{
    char buf[128];
    snprintf(buf, sizeof(buf), "| %s | %.4f | %.4f | ", label.c_str(), cr, cr9);
    std::string o = buf;
    for (int m = 0; m < M_WITH_LENS; m++)
    {
        snprintf(buf, sizeof(buf), "%.4f | %d | ", st[m].rms(), st[m].failures);
        o += buf;
    }
    snprintf(buf, sizeof(buf), "%.2f | %.2f |\n", st[M_CURVED].rms() / cr9, st[M_LENS].rms() / cr);
    return o + buf;
}

std::string lensHeader(const char* first)
{
    std::string o = std::string("| ") + first + " | CRLB 7 | CRLB 9 | ";
    for (int m = 0; m < M_WITH_LENS; m++) o += std::string(kMethodName[m]) + " RMS | fail | ";
    o += "curvedEdges ÷ CRLB 9 | lens ÷ CRLB 7 |\n|---|---|---|";
    for (int m = 0; m < M_WITH_LENS; m++) o += "---|---|";
    return o + "---|---|\n";
}

std::string distortion(int trials)
{
    std::ostringstream o;
    o << header("Radial distortion sweep (paper Fig. 9)", "subpix_bench distortion --trials " + std::to_string(trials));
    o << "σ_f = 1.5, σ_n = 2 gray levels, board centre at t = (115, 80, 1000) mm, other settings as above; k1 from −5 to 5 "
         "(first-order radial distortion on normalised coordinates). RMS radial error in px over " << trials << " trials. "
         "CRLB 7: straight edges at the true tangent directions (it ignores the curvature of the distorted edges); "
         "CRLB 9: the two edge curvatures also unknown, the bound of any unbiased estimator from the window that does "
         "not know the distortion (EXACT + curvedEdges fits those 9 parameters). \"+ lens\": the default call given "
         "the lens (CornerModelParams::cameraMatrix and distCoeffs), which fits straight edges in the straightened frame: "
         "its bound is CRLB 7.\n\n";
    o << lensHeader("k1");
    RNG rng(9);
    const Vec3d t(115, 80, 1000);
    for (int k1 = -5; k1 <= 5; k1++)
    {
        const Mat dist = (Mat_<double>(1, 5) << k1, 0, 0, 0, 0);
        Stats st[M_WITH_LENS]; double cr, cr9;
        runCell(rng, trials, 1.5, 2, dist, &t, st, cr, &cr9, M_WITH_LENS);
        o << lensRow(std::to_string(k1), st, cr, cr9);
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

std::string fisheyeSweep(int trials)
{
    std::ostringstream o;
    o << header("Fisheye sweep (cv::fisheye lens, field angle of the corner)", "subpix_bench fisheye --trials " + std::to_string(trials));
    o << "A 180° lens of cv::fisheye's model: f = " << kFisheyeF << " px, k = (" << kFisheyeK[0] << ", " << kFisheyeK[1] << ", "
      << kFisheyeK[2] << ", " << kFisheyeK[3] << "), the image circle of radius 3190 px. The 10×8 board of 20 mm squares "
         "with its centre " << kFisheyeDistance << " mm away at field angle θ (random azimuth), facing the camera and turned "
         "by the protocol's yaw, pitch and roll (±45°); σ_f = 1.5, σ_n = 2 gray levels, window 31×31, other settings as "
         "above (16×16 supersampled renders through the lens, " << trials << " trials per row). CRLB 7 and 9 as in the "
         "distortion sweep; \"+ lens\": the default call given the lens (CornerModelParams::fisheye).\n\n";
    o << lensHeader("θ (°)");
    RNG rng(180);
    for (int deg : {0, 20, 40, 60, 70, 80})
    {
        Stats st[M_WITH_LENS]; double cr, cr9;
        const double theta = deg * CV_PI / 180;
        runTrials(trials, 1.5, 2, M_WITH_LENS, [&]() { return makeFisheyeTrial(rng, 1.5, 2, theta); }, st, cr, &cr9);
        o << lensRow(std::to_string(deg), st, cr, cr9);
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

} // namespace bench

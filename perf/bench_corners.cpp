// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Corners that are not X-corners: the L-corner protocol and general features on photos.
#include "bench_common.hpp"

namespace bench {

// ---- corners that are not X-corners: the L-corner protocol and general features on photos
std::string lcorners(int trials)
{
    std::ostringstream o;
    o << header("L-corners: accuracy vs the L-model's Cramér–Rao bound", "subpix_bench lcorner --trials " + std::to_string(trials));
    o << "The protocol above with a single 20 mm square (one dark square on a bright ground, a 1×1 board) and one of its "
         "four corners per trial: same camera, poses, gray levels, renders (16×16 supersampling, PSF σ_f, pixel integration), "
         "noise and 8-bit quantisation, initial corner = truth + U(−1, 1) px, " << trials << " trials per cell, windows "
         "11×11 (winSize 5) and 31×31 (winSize 15). CRLB: the exact L-model (2Φ₂(h, k; ρ) − 1) with pixel integration, 7 "
         "parameters unknown, noise variance σ_n² + 1/12, over the same window. cornerSubPixModel is the default call "
         "(CORNER_TYPE_AUTO); \"as L\" counts the trials it fitted with the L-model, \"grad\" those it handed to the "
         "gradient fallback. Failures: error > 0.5 px or a reported failure, left out of the RMS.\n\n";
    o << "\"fail at CRLB\" is the number of failures an unbiased estimator at the bound would have: the sum over the "
         "trials of P(|e| > 0.5 px) for a Gaussian error e with the trial's own bound as its covariance (the poses and gray "
         "levels of a cell give each trial its own bound, and the failures come from the larger ones). The bound limits the "
         "variance, not the tail: where it predicts failures, no estimator has none. \"(95 %)\": the bootstrap interval "
         "of the ratio over the cell's trials (2000 resamples: one trial with a large bound moves a cell of 300 trials by 5 %). \"all "
         "fits\": the RMS of every trial the model refined, its errors > 0.5 px included, ÷ the CRLB (the estimator's "
         "efficiency with its tail). \"reported\": failures the model reported itself (input kept). \"d² > 13.8\": "
         "converged model fits whose error lies outside the 99.9 % ellipse of their own reported covariance "
         "(CORNER_COL_COV_*; χ² with 2 degrees of freedom), the fits that claim more than they have: a covariance that "
         "tells the error has 0.1 % of the trials there.\n\n";
    o << "| win | σ_f | σ_n | CRLB | fail at CRLB | cv::cornerSubPix RMS | ×CRLB | fail | cornerSubPixModel RMS | p95 | ×CRLB (95 %) | all fits ×CRLB | fail | reported | d² > 13.8 | as L | grad |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    RNG rng(20260102);
    for (int win : {5, 15})
        for (double psf : {0.5, 1.0, 1.5, 2.0, 3.0})
            for (double noise : {2.0, 5.0, 10.0, 20.0})
            {
                Stats sg, sm;
                std::vector<double> b2(trials), em2(trials, -1.0);  // em2: the model's squared error, -1 when it failed
                double failAtBound = 0, all2 = 0;
                int asL = 0, grad = 0, overconfident = 0, reported = 0, refined = 0;
                for (int k = 0; k < trials; k++)
                {
                    const Trial tr = makeTrial(rng, psf, noise, Mat(), 0, true);
                    Matx22d cb;
                    const double b = crlb(tr, psf, noise, false, win, false, false, &cb);
                    b2[k] = b * b;
                    failAtBound += gaussianTail(cb, 0.5);
                    std::vector<Point2f> c(1, Point2f((float)tr.init.x, (float)tr.init.y)), g = c;
                    cornerSubPix(tr.image, g, Size(win, win), Size(-1, -1), kCrit);
                    Mat res;
                    cornerSubPixModelEx(tr.image, c, Size(win, win), Size(-1, -1), kCrit, res);
                    const int st = (int)res.at<double>(0, CORNER_COL_STATUS), type = (int)res.at<double>(0, CORNER_COL_TYPE);
                    asL += type == CORNER_TYPE_L; grad += st == CORNER_GRADIENT;
                    const double eg = std::hypot(g[0].x - tr.truth.x, g[0].y - tr.truth.y);
                    const double em = std::hypot(c[0].x - tr.truth.x, c[0].y - tr.truth.y);
                    if (eg > 0.5) sg.failures++; else sg.err.push_back(eg);
                    if (st >= CORNER_FAILED) reported++;
                    else { all2 += em * em; refined++; }
                    if (st >= CORNER_FAILED || em > 0.5) sm.failures++; else { sm.err.push_back(em); em2[k] = em * em; }
                    if (st < CORNER_FAILED && st != CORNER_GRADIENT)
                        overconfident += mahalanobis2(res, Point2d(c[0].x - tr.truth.x, c[0].y - tr.truth.y)) > 13.8;
                }
                double c2 = 0;
                for (double v : b2) c2 += v;
                const double cr = std::sqrt(c2 / trials);
                // the ratio of the kept errors' RMS to the bound's RMS over a resample of the trials
                const Vec2d ci = bootstrap95(trials, [&](const std::vector<int>& idx) {
                    double e = 0, bb = 0; int n = 0;
                    for (int i : idx) { bb += b2[i]; if (em2[i] >= 0) { e += em2[i]; n++; } }
                    return n ? std::sqrt(e / n) / std::sqrt(bb / idx.size()) : 0.0;
                });
                char buf[400];
                snprintf(buf, sizeof(buf), "| %d | %.1f | %.0f | %.4f | %.1f | %.4f | %.2f | %d | %.4f | %.4f | %.2f (%.2f–%.2f) | %.2f | %d | %d | %d | %d | %d |\n",
                         win, psf, noise, cr, failAtBound, sg.rms(), sg.rms() / cr, sg.failures, sm.rms(), sm.p95(),
                         sm.rms() / cr, ci[0], ci[1], refined ? std::sqrt(all2 / refined) / cr : 0.0, sm.failures, reported,
                         overconfident, asL, grad);
                o << buf;
                std::cerr << "." << std::flush;
            }
    std::cerr << "\n";
    return o.str();
}

std::string features(const std::string& dataDir)
{
    std::ostringstream o;
    o << header("General corners on photos (goodFeaturesToTrack, as before optical flow)", "subpix_bench features --data <opencv>/samples/data");
    o << "goodFeaturesToTrack(gray, 200, 0.01, 10) on OpenCV's sample photos, then cv::cornerSubPix and the default "
         "cornerSubPixModel with the same corners, window and criteria (eps 1e-4, 100 iterations). No ground truth: the "
         "table says what each does. \"moved\": corners whose position changed by more than 1e-3 px; X / L / grad: "
         "corners the model refined as X-corners, as L-corners, or by the gradient fallback (exactly cv::cornerSubPix's "
         "point); kept: failure statuses (input kept), of which \"moved by cSP\" are corners cv::cornerSubPix moved; "
         "beyond the window: corners moved farther than winSize (cv::cornerSubPix resets a point only beyond winSize on "
         "an axis; the model keeps the input of a point its fallback moved there, status CORNER_DIVERGED).\n\n";
    o << "| photo | win | corners | cornerSubPix moved | median / max shift | model refined | X | L | grad | kept | kept, moved by cSP | model median / max shift | beyond the window: cSP / model |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const char* name : {"building.jpg", "blox.jpg", "pic3.png", "home.jpg"})
    {
        const Mat gray = imread(dataDir + "/" + name, IMREAD_GRAYSCALE);
        if (gray.empty()) { std::cerr << "cannot read " << dataDir << "/" << name << "\n"; continue; }
        std::vector<Point2f> c0;
        goodFeaturesToTrack(gray, c0, 200, 0.01, 10);
        for (int win : {5, 10})
        {
            std::vector<Point2f> g = c0, m = c0;
            cornerSubPix(gray, g, Size(win, win), Size(-1, -1), kCrit);
            Mat res;
            cornerSubPixModelEx(gray, m, Size(win, win), Size(-1, -1), kCrit, res);
            int moved = 0, nx = 0, nl = 0, ng = 0, kept = 0, keptFar = 0, beyondG = 0, beyondM = 0;
            std::vector<double> sg, sm;
            for (size_t i = 0; i < c0.size(); i++)
            {
                const double dg = cv::norm(g[i] - c0[i]), dm = cv::norm(m[i] - c0[i]);
                if (dg > 1e-3) { moved++; sg.push_back(dg); }
                beyondG += dg > win; beyondM += dm > win;
                const int st = (int)res.at<double>((int)i, CORNER_COL_STATUS), type = (int)res.at<double>((int)i, CORNER_COL_TYPE);
                if (st >= CORNER_FAILED) { kept++; keptFar += dg > 1e-3; continue; }
                sm.push_back(dm);
                nx += type == CORNER_TYPE_X; nl += type == CORNER_TYPE_L; ng += type == CORNER_TYPE_GRADIENT;
            }
            const auto mm = [](std::vector<double> v) {
                if (v.empty()) return std::string("–");
                return format("%.2f / %.2f", medianOf(v), *std::max_element(v.begin(), v.end()));
            };
            const int n = (int)c0.size();
            o << "| " << name << " | " << win << " | " << n << " | " << moved << " | " << mm(sg) << " | " << (n - kept) << " | "
              << nx << " | " << nl << " | " << ng << " | " << kept << " | " << keptFar << " | " << mm(sm) << " | "
              << beyondG << " / " << beyondM << " |\n";
        }
    }
    // windows that hold no corner: a flat gray level under noise
    o << "\n#### Windows without a corner\n\nA flat 640×480 image (gray level 128, Gaussian noise σ_n, 8 bits; seeded), "
         "a corner suggested every 20 px on a grid (23 × 31 windows), the same calls. Every model fit there (X or L, a status "
         "below CORNER_GRADIENT) is a corner the model claims where there is none; grad: the gradient fallback "
         "(cv::cornerSubPix's point, as the drop-in gives it); kept: failure statuses (input kept).\n\n"
         "| σ_n | win | windows | cornerSubPix moved | model fits | grad | kept |\n|---|---|---|---|---|---|---|\n";
    RNG rng(20261224);
    for (double sn : {1.0, 2.0, 5.0})
    {
        Mat f(480, 640, CV_32F), img;
        rng.fill(f, RNG::NORMAL, 128, sn);
        f.convertTo(img, CV_8U);
        std::vector<Point2f> c0;
        for (int y = 20; y < img.rows; y += 20)
            for (int x = 20; x < img.cols; x += 20) c0.push_back(Point2f(x + 0.3f, y + 0.2f));
        for (int win : {5, 10})
        {
            std::vector<Point2f> g = c0, m = c0;
            cornerSubPix(img, g, Size(win, win), Size(-1, -1), kCrit);
            Mat res;
            cornerSubPixModelEx(img, m, Size(win, win), Size(-1, -1), kCrit, res);
            int moved = 0, fits = 0, ng = 0, kept = 0;
            for (size_t i = 0; i < c0.size(); i++)
            {
                moved += cv::norm(g[i] - c0[i]) > 1e-3;
                const int st = (int)res.at<double>((int)i, CORNER_COL_STATUS);
                kept += st >= CORNER_FAILED; ng += st == CORNER_GRADIENT; fits += st < CORNER_GRADIENT;
            }
            o << format("| %g | %d | %d | %d | %d | %d | %d |\n", sn, win, (int)c0.size(), moved, fits, ng, kept);
        }
    }
    return o.str();
}

} // namespace bench

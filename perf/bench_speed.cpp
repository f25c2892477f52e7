// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Speed relative to cv::cornerSubPix: the protocol's corners, full boards, the window sizes callers pass.
#include "bench_common.hpp"
#include "perf_scenes.hpp"  // boards shared with opencv_perf_subpix

namespace bench {

using subpix_scenes::BoardScene;
using subpix_scenes::boardScene;

//! 9 alternating runs; time per corner and RMS error
std::string windowSpeed()
{
    std::ostringstream o;
    o << "\nWindow sizes callers pass (OpenCV's calibrate.py 5, stereo_calib 11, lkdemo 10): one call on all corners of a "
         "20×15-corner board (64 px squares, mild perspective, σ_f = 1.5, σ_n = 5, 8 bit, initial corners truth + U(−1, 1) px), "
         "single thread, eps 1e-4 and 100 iterations, time per corner = median of 9 runs alternating between the methods (3 for find4QuadCornerSubpix); "
         "\"min ratio\": the ratio of the two methods' fastest runs (the one least disturbed by the rest of the machine); "
         "RMS error against the exact corners (find4QuadCornerSubpix shifted by −0.5 px to OpenCV's pixel-centre convention; "
         "its region is winSize).\n\n"
         "| winSize | window | cv::cornerSubPix µs | cornerSubPixModel µs | ratio | min ratio | find4QuadCornerSubpix µs | "
         "cornerSubPix RMS px | model RMS px | find4Quad RMS px | model failures |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    const int prevThreads = getNumThreads();
    setNumThreads(1);
    RNG rng(300);
    const BoardScene b = boardScene(Size(20, 15), 64, 1.5, 5, rng);
    const int n = (int)b.init.size();
    struct Passes { int win; double mean, cspMicros; };
    std::vector<Passes> passes;
    for (int win : {2, 3, 5, 7, 11, 15})
    {
        std::vector<double> reps[3];
        std::vector<Point2f> out[3];
        Mat res;
        for (int r = 0; r < 9; r++)
            for (int m = 0; m < 3; m++)
            {
                if (m == 2 && r >= 3) continue;  // find4QuadCornerSubpix: ms per corner, 3 runs
                std::vector<Point2f> c = b.init;
                const auto t0 = std::chrono::steady_clock::now();
                if (m == 0) cornerSubPix(b.image, c, Size(win, win), Size(-1, -1), kCrit);
                else if (m == 1) cornerSubPixModelEx(b.image, c, Size(win, win), Size(-1, -1), kCrit, res);
                else find4QuadCornerSubpix(b.image, c, Size(win, win));
                reps[m].push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n);
                out[m] = c;
            }
        int fails = 0;
        double iters = 0;
        for (int i = 0; i < n; i++)
        {
            fails += res.at<double>(i, CORNER_COL_STATUS) >= CORNER_FAILED;
            iters += res.at<double>(i, CORNER_COL_ITERATIONS);
        }
        const double t[3] = {medianOf(reps[0]), medianOf(reps[1]), medianOf(reps[2])};
        const double fastest[2] = {*std::min_element(reps[0].begin(), reps[0].end()),
                                   *std::min_element(reps[1].begin(), reps[1].end())};
        char buf[256];
        snprintf(buf, sizeof(buf), "| %d | %d×%d | %.1f | %.1f | %.2f× | %.2f× | %.1f | %.4f | %.4f | %.4f | %d |\n", win,
                 2 * win + 1, 2 * win + 1, t[0], t[1], t[1] / t[0], fastest[1] / fastest[0], t[2], rmsError(out[0], b.truth),
                 rmsError(out[1], b.truth),
                 rmsError(out[2], b.truth, Point2f(-0.5f, -0.5f)), fails);
        o << buf;
        passes.push_back({win, iters / n, t[0]});
    }
    // the floor: one kernel pass per window, and the passes a fit takes (the iterations column:
    // one pass each, those of the coarse stage on every other row and column of windows from 17 x 17)
    o << "\nThe floor: one pass of the model kernel (" << kernelName() << ": values, Jacobian and normal "
         "equations of all pixels of the window; σ = 1.5 px, the corner at the centre) and the passes the default call "
         "takes per corner on the board above (mean of the iterations column; windows from 17×17 run their coarse stage "
         "on every other row and column, a quarter of the pixels).\n\n"
         "| winSize | pixels | exact pass µs | tanh pass µs | passes per corner | cv::cornerSubPix µs per corner |\n|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < passes.size(); k++)
        o << format("| %d | %d | %.2f | %.2f | %.2f | %.1f |\n", passes[k].win, (2 * passes[k].win + 1) * (2 * passes[k].win + 1),
                    kernelPassMicros(passes[k].win, CORNER_MODEL_EXACT), kernelPassMicros(passes[k].win, CORNER_MODEL_TANH),
                    passes[k].mean, passes[k].cspMicros);
    // the detector with its own refinement, for scale
    std::vector<double> reps;
    std::vector<Point2f> sb;
    for (int r = 0; r < 3; r++)
    {
        const auto t0 = std::chrono::steady_clock::now();
        findChessboardCornersSB(b.image, Size(20, 15), sb, CALIB_CB_ACCURACY);
        reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n);
    }
    o << "\nfindChessboardCornersSB(CALIB_CB_ACCURACY) on the same image (detection and refinement): "
      << format("%.1f µs per corner", medianOf(reps)) << (sb.size() == b.truth.size() ? "" : " (board not found)") << ".\n";
    setNumThreads(prevThreads);
    return o.str();
}

std::string speed(int trials)
{
    std::ostringstream o;
    o << header("Speed relative to cv::cornerSubPix", "subpix_bench speed --trials " + std::to_string(trials));
    o << "Single thread (cv::setNumThreads(1), CornerModelParams::useThreads = false), window 31×31, the same " << trials
      << " corners (σ_f = 1.5, σ_n = 5, protocol above) for every method, eps 1e-4, 100 iterations; time per corner = median "
         "over 7 repetitions of the mean over all corners.\n\n";
    const int prevThreads = getNumThreads();
    setNumThreads(1);
    RNG rng(77);
    std::vector<Trial> set;
    for (int k = 0; k < trials; k++) set.push_back(makeTrial(rng, 1.5, 5, Mat()));
    double us[M_COUNT];
    for (int m = 0; m < M_COUNT; m++)
    {
        std::vector<double> reps;
        for (int r = 0; r < 7; r++)
        {
            const auto t0 = std::chrono::steady_clock::now();
            for (const Trial& tr : set) { Point2d p; refine((Method)m, tr, p); }
            reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / set.size());
        }
        us[m] = medianOf(reps);
    }
    // the covariance's correlated-noise term: cornerSubPixModelEx with its results, without and with it
    double usEx[2];
    for (int k = 0; k < 2; k++)
    {
        CornerModelParams prm;
        prm.useThreads = false;
        prm.correlatedNoise = k == 1;
        std::vector<double> reps;
        for (int r = 0; r < 7; r++)
        {
            const auto t0 = std::chrono::steady_clock::now();
            for (const Trial& tr : set) { Point2d p; refineWith(tr, prm, p); }
            reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / set.size());
        }
        usEx[k] = medianOf(reps);
    }
    setNumThreads(prevThreads);
    o << "| method | µs per corner | ratio to cv::cornerSubPix |\n|---|---|---|\n";
    for (int m = 0; m < M_COUNT; m++)
        o << format("| %s | %.1f | %.2f× |\n", kMethodName[m], us[m], us[m] / us[M_CORNERSUBPIX]);
    o << format("| cornerSubPixModelEx (EXACT, results) | %.1f | %.2f× |\n", usEx[0], usEx[0] / us[M_CORNERSUBPIX]);
    o << format("| cornerSubPixModelEx, correlatedNoise | %.1f | %.2f× |\n", usEx[1], usEx[1] / us[M_CORNERSUBPIX]);

    // multi-thread speed-up on full boards
    o << "\nFull boards (exact model, default parameters), " << getNumberOfCPUs() << " CPUs: wall time of one "
         "cornerSubPixModel call on all corners, 1 thread vs all threads (median of 5).\n\n"
         "| board (inner corners) | image | 1 thread ms | all threads ms | speed-up |\n|---|---|---|---|---|\n";
    const Size boards[] = {Size(9, 6), Size(20, 15)};
    for (Size inner : boards)
    {
        const BoardScene b = boardScene(inner, 40, 1.2, 3, rng);
        const std::vector<Point2f>& c0 = b.init;
        const Mat& img = b.image;
        const Size imgSize = img.size();
        double ms[2];
        for (int th = 0; th < 2; th++)
        {
            setNumThreads(th == 0 ? 1 : prevThreads);
            std::vector<double> reps;
            for (int r = 0; r < 5; r++)
            {
                std::vector<Point2f> c = c0;
                const auto t0 = std::chrono::steady_clock::now();
                cornerSubPixModel(img, c, Size(kWin, kWin), Size(-1, -1), kCrit);
                reps.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            }
            ms[th] = medianOf(reps);
        }
        setNumThreads(prevThreads);
        char buf[160];
        snprintf(buf, sizeof(buf), "| %d×%d | %d×%d | %.2f | %.2f | %.2f× |\n", inner.width, inner.height, imgSize.width,
                 imgSize.height, ms[0], ms[1], ms[0] / ms[1]);
        o << buf;
    }
    o << windowSpeed();
    return o.str();
}

} // namespace bench

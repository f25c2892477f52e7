// libFuzzer target: solvePnPWeighted(Ex), cornerWeights, renderChessboard, renderPlanarTarget and projectChessboardCorners
// on structured random inputs. Properties: no crash or sanitizer report, a cv::Exception or false
// for bad input, a finite pose when it reports success; boxplot weights are 0 or 1; renders of the
// requested size with values between the gray levels (or an exception).
#include "fuzz_common.hpp"
#include <opencv2/subpix.hpp>

using namespace cv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fuzzInit();
    FuzzedDataProvider fdp(data, size);
    const int n = fdp.ConsumeIntegralInRange<int>(0, 60);
    const bool planar = fdp.ConsumeBool();
    std::vector<Point3d> obj;
    std::vector<Point2d> img;
    for (int i = 0; i < n; i++)
    {
        obj.push_back(Point3d(fuzzDouble(fdp, -1, 1), fuzzDouble(fdp, -1, 1), planar ? 0.0 : fuzzDouble(fdp, -1, 1)));
        img.push_back(Point2d(fuzzDouble(fdp, -100, 800), fuzzDouble(fdp, -100, 600)));
    }
    if (fdp.ConsumeBool() && n > 0) img.pop_back();  // mismatched counts
    Matx33d K(fuzzDouble(fdp, -1000, 1000), fuzzDouble(fdp, -10, 10), fuzzDouble(fdp, 0, 640),
              0, fuzzDouble(fdp, -1000, 1000), fuzzDouble(fdp, 0, 480), 0, 0, fdp.ConsumeBool() ? 1.0 : fuzzDouble(fdp, -2, 2));
    Mat dist;
    const int nd = fdp.ConsumeIntegralInRange<int>(0, 3);
    if (nd > 0) { dist = Mat(1, nd == 1 ? 4 : nd == 2 ? 5 : 3, CV_64F); for (int i = 0; i < (int)dist.total(); i++) dist.at<double>(i) = fuzzDouble(fdp, -1, 1); }
    Mat weights;
    const int wm = fdp.ConsumeIntegralInRange<int>(0, 3);
    if (wm == 1) { weights = Mat(n, 1, CV_64F); for (int i = 0; i < n; i++) weights.at<double>(i) = fuzzDouble(fdp, -1, 3); }
    if (wm == 2) { weights = Mat(n, 4, CV_64F); for (int i = 0; i < 4 * n; i++) weights.at<double>(i / 4, i % 4) = fuzzDouble(fdp, -1, 5); }
    if (wm == 3) { weights = Mat(fdp.ConsumeIntegralInRange<int>(0, 70), 1, CV_64F, Scalar(1)); }
    Mat rvec, tvec;
    const bool guess = fdp.ConsumeBool();
    if (guess) { rvec = (Mat_<double>(3, 1) << fuzzDouble(fdp, -4, 4), 0.1, 0.2); tvec = (Mat_<double>(3, 1) << 0, 0, fuzzDouble(fdp, -2, 5)); }
    const TermCriteria crit(fdp.ConsumeIntegralInRange<int>(0, 3), fdp.ConsumeIntegralInRange<int>(-5, 200), fuzzDouble(fdp, -1, 1));
    try
    {
        Mat r2 = rvec.clone(), t2 = tvec.clone(), C;
        double factor = -1;
        if (solvePnPWeighted(obj, img, K, dist, weights, rvec, tvec, guess, crit))
            FUZZ_CHECK(rvec.total() == 3 && tvec.total() == 3 && checkRange(rvec) && checkRange(tvec), "success with a non-finite pose");
        // the same pose with its covariance: 6x6, finite, symmetric; a finite, non-negative variance factor
        if (solvePnPWeightedEx(obj, img, K, dist, weights, r2, t2, C, factor, guess, crit))
            FUZZ_CHECK(C.rows == 6 && C.cols == 6 && checkRange(C) && norm(C, C.t(), NORM_INF) == 0 &&
                       std::isfinite(factor) && factor >= 0 && checkRange(r2) && checkRange(t2), "success with a bad covariance");
    }
    catch (const cv::Exception& e)
    {
        FUZZ_CHECK(!e.msg.empty(), "exception without message");
    }
    // cornerWeights on random RMSE values
    std::vector<double> rmse;
    for (int i = fdp.ConsumeIntegralInRange<int>(0, 60); i > 0; i--) rmse.push_back(fuzzDouble(fdp, 0, 50));
    try
    {
        Mat w;
        cornerWeights(rmse, w, CORNER_WEIGHTS_BOXPLOT, fdp.ConsumeBool() ? 1.5 : fuzzDouble(fdp, -1, 5));
        for (int i = 0; i < (int)w.total(); i++) FUZZ_CHECK(w.at<double>(i) == 0 || w.at<double>(i) == 1, "boxplot weight not 0/1");
    }
    catch (const cv::Exception& e)
    {
        FUZZ_CHECK(!e.msg.empty(), "exception without message");
    }
    // the synthetic renderer and its ground truth (small rois keep it fast)
    try
    {
        const Rect roi(fdp.ConsumeIntegralInRange<int>(-50, 50), fdp.ConsumeIntegralInRange<int>(-50, 50),
                       fdp.ConsumeIntegralInRange<int>(-2, 48), fdp.ConsumeIntegralInRange<int>(-2, 48));
        const Size sq(fdp.ConsumeIntegralInRange<int>(0, 8), fdp.ConsumeIntegralInRange<int>(0, 8));
        const double gmin = fuzzDouble(fdp, 0, 100), gmax = fuzzDouble(fdp, 100, 255);
        const bool fisheye = fdp.ConsumeBool();  // the same coefficients read as cv::fisheye's
        Mat out, pts;
        renderChessboard(out, roi, K, dist, rvec.empty() ? Mat(Vec3d(0.1, 0.2, 0.3)) : rvec, tvec.empty() ? Mat(Vec3d(0, 0, 2)) : tvec,
                         sq, fuzzDouble(fdp, -1, 1), gmin, gmax, fuzzDouble(fdp, -1, 3), fdp.ConsumeIntegralInRange<int>(-1, 4), fisheye);
        FUZZ_CHECK(out.rows == roi.height && out.cols == roi.width && out.type() == CV_32F, "render size");
        double lo, hi;
        minMaxLoc(out, &lo, &hi);
        FUZZ_CHECK(lo >= std::min(gmin, gmax) - 1e-3 * std::abs(gmax - gmin) - 1e-3 && hi <= std::max(gmin, gmax) + 1e-3 * std::abs(gmax - gmin) + 1e-3, "render outside the gray levels");
        projectChessboardCorners(pts, K, dist, rvec.empty() ? Mat(Vec3d(0.1, 0.2, 0.3)) : rvec, tvec.empty() ? Mat(Vec3d(0, 0, 2)) : tvec, sq, 0.1, fisheye);
        FUZZ_CHECK(checkRange(pts), "non-finite projected corner");
    }
    catch (const cv::Exception& e)
    {
        FUZZ_CHECK(!e.msg.empty(), "exception without message");
    }
    // the planar-target renderer: a fuzzed pattern of cells (empty, any size up to 6 x 6)
    try
    {
        const Rect roi(fdp.ConsumeIntegralInRange<int>(-50, 50), fdp.ConsumeIntegralInRange<int>(-50, 50),
                       fdp.ConsumeIntegralInRange<int>(-2, 48), fdp.ConsumeIntegralInRange<int>(-2, 48));
        Mat pattern(fdp.ConsumeIntegralInRange<int>(0, 6), fdp.ConsumeIntegralInRange<int>(0, 6), CV_8U);
        for (int i = 0; i < (int)pattern.total(); i++) pattern.data[i] = fdp.ConsumeIntegral<uchar>();
        const double gmin = fuzzDouble(fdp, 0, 100), gmax = fuzzDouble(fdp, 100, 255);
        Mat out;
        renderPlanarTarget(out, roi, K, dist, rvec.empty() ? Mat(Vec3d(0.1, 0.2, 0.3)) : rvec, tvec.empty() ? Mat(Vec3d(0, 0, 2)) : tvec,
                           pattern, fuzzDouble(fdp, -1, 1), gmin, gmax, fuzzDouble(fdp, -1, 3), fdp.ConsumeIntegralInRange<int>(-1, 4));
        FUZZ_CHECK(out.rows == roi.height && out.cols == roi.width && out.type() == CV_32F, "planar render size");
    }
    catch (const cv::Exception& e)
    {
        FUZZ_CHECK(!e.msg.empty(), "exception without message");
    }
    return 0;
}

// libFuzzer target: cornerSubPixModelEx on structured random inputs. Properties: no crash or
// sanitizer report, bounded time, and either a cv::Exception or finite outputs; refined corners
// stay within maxShift of their input, failed corners keep it exactly.
#include "fuzz_common.hpp"
#include <opencv2/subpix.hpp>

using namespace cv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fuzzInit();
    FuzzedDataProvider fdp(data, size);
    const int w = fdp.ConsumeIntegralInRange<int>(1, 200), h = fdp.ConsumeIntegralInRange<int>(1, 200);
    int depth, cn;
    fuzzFormat(fdp, depth, cn);
    Mat f(h, w, CV_64F);
    const int content = fdp.ConsumeIntegralInRange<int>(0, 5);
    const double cx = fdp.ConsumeIntegralInRange<int>(0, w), cy = fdp.ConsumeIntegralInRange<int>(0, h);
    const double a = fdp.ConsumeProbability<double>() * CV_PI, b = fdp.ConsumeProbability<double>() * CV_PI;
    RNG rng(fdp.ConsumeIntegral<uint32_t>());
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
        {
            const double u = x - cx, v = y - cy;
            const double ea = u * std::sin(a) - v * std::cos(a), eb = u * std::sin(b) - v * std::cos(b);
            double g = 0;
            switch (content)
            {
            case 0: g = 100; break;                                            // constant
            case 1: g = ea > 0 ? 200 : 50; break;                              // single edge
            case 2: g = (ea > 0) == (eb > 0) ? 200 : 50; break;                // corner
            case 3: g = ((x / 8 + y / 8) % 2) ? 220 : 30; break;               // checker
            case 4: g = rng.uniform(0.0, 255.0); break;                        // noise
            default: g = (ea > 0) == (eb > 0) ? 200 : 50; g += rng.gaussian(10); break;
            }
            f.at<double>(y, x) = g;
        }
    const Mat img = fuzzImage(fdp, f, depth, cn, rng);
    const int n = fdp.ConsumeIntegralInRange<int>(0, 50);
    std::vector<Point2f> corners;
    for (int i = 0; i < n; i++)
        corners.push_back(Point2f((float)fuzzDouble(fdp, -5, w + 5), (float)fuzzDouble(fdp, -5, h + 5)));
    const Size win(fdp.ConsumeIntegralInRange<int>(-3, 40), fdp.ConsumeIntegralInRange<int>(-3, 40));
    const Size zz(fdp.ConsumeIntegralInRange<int>(-2, 20), fdp.ConsumeIntegralInRange<int>(-2, 20));
    const TermCriteria crit(fdp.ConsumeIntegralInRange<int>(0, 3), fdp.ConsumeIntegralInRange<int>(-5, 1000), fuzzDouble(fdp, -1, 10));
    CornerModelParams prm;
    prm.model = fdp.ConsumeIntegralInRange<int>(-1, 2);
    prm.pixelQuadrature = fdp.ConsumeIntegralInRange<int>(0, 5);
    // bounded work per input: pixel quadrature multiplies the cost by up to 16, so it is fuzzed on
    // the first few corners only (every range is still covered, the fuzzer runs ~5x more inputs)
    if (prm.pixelQuadrature > 1 && corners.size() > 4) corners.resize(4);
    prm.curvedEdges = fdp.ConsumeBool();
    prm.initialSigma = fdp.ConsumeBool() ? 1.0 : fuzzDouble(fdp, -1, 20);
    prm.maxShift = fdp.ConsumeBool() ? 0.0 : fuzzDouble(fdp, -1, 20);
    prm.minSNR = fdp.ConsumeBool() ? 1.0 : fuzzDouble(fdp, -1, 10);
    prm.cornerType = fdp.ConsumeIntegralInRange<int>(-2, 3);
    prm.gradientFallback = fdp.ConsumeBool();
    if (fdp.ConsumeBool())
    {
        // a lens: camera matrices good and bad, any number of coefficients, wild distortions
        const double f = fuzzDouble(fdp, -100, 2000);
        prm.cameraMatrix = (Mat_<double>(3, 3) << f, fuzzDouble(fdp, -1, 1), fuzzDouble(fdp, -100, w + 100), 0,
                            fdp.ConsumeBool() ? f : fuzzDouble(fdp, -100, 2000), fuzzDouble(fdp, -100, h + 100), 0, 0,
                            fdp.ConsumeBool() ? 1.0 : fuzzDouble(fdp, -1, 2));
        const int counts[] = {0, 4, 5, 6, 8, 12, 14};
        const int nd = counts[fdp.ConsumeIntegralInRange<int>(0, 6)];
        if (nd > 0)
        {
            prm.distCoeffs = Mat(1, nd, CV_64F);
            for (int k = 0; k < nd; k++) prm.distCoeffs.at<double>(k) = fuzzDouble(fdp, -5, 5);
        }
        prm.fisheye = fdp.ConsumeBool();
    }
    // uneven light and clipping: the planes' modes (and invalid ones), censoring ranges (and empty ones)
    prm.illumination = fdp.ConsumeIntegralInRange<int>(-1, 3);
    fuzzCensoring(fdp, prm);
    const std::vector<Point2f> input = corners;
    const int nc = (int)corners.size();
    Mat res;
    try
    {
        cornerSubPixModelEx(img, corners, win, zz, crit, res, prm);
    }
    catch (const cv::Exception& e)
    {
        FUZZ_CHECK(!e.msg.empty(), "exception without message");
        return 0;
    }
    FUZZ_CHECK(res.rows == nc && res.cols == CORNER_RESULT_COLS, "result size");
    FUZZ_CHECK(checkRange(res), "non-finite result");
    const double maxShift = prm.maxShift > 0 ? prm.maxShift : std::max(2.0, 0.5 * std::min(win.width, win.height));
    for (int i = 0; i < nc; i++)
    {
        const int st = (int)res.at<double>(i, CORNER_COL_STATUS);
        if (st >= CORNER_FAILED)
            FUZZ_CHECK(std::memcmp(&corners[i], &input[i], sizeof(Point2f)) == 0, "failed corner moved");
        else
        {
            FUZZ_CHECK(std::isfinite(corners[i].x) && std::isfinite(corners[i].y), "non-finite refined corner");
            if (st == CORNER_GRADIENT && prm.maxShift <= 0)  // cv::cornerSubPix's own limit
                FUZZ_CHECK(std::abs(corners[i].x - input[i].x) <= win.width + 1e-3 &&
                           std::abs(corners[i].y - input[i].y) <= win.height + 1e-3, "gradient corner moved beyond winSize");
            else
                FUZZ_CHECK(norm(corners[i] - input[i]) <= maxShift + 1e-3, "refined corner moved farther than maxShift");
            FUZZ_CHECK((st == CORNER_GRADIENT) == (res.at<double>(i, CORNER_COL_TYPE) == CORNER_TYPE_GRADIENT), "type column");
        }
        // at most two corner types on the window and on its central half, each coarse + fine + curved
        FUZZ_CHECK(res.at<double>(i, CORNER_COL_ITERATIONS) <= 4 * (3 * 100 + 3), "unbounded iterations");
    }
    return 0;
}

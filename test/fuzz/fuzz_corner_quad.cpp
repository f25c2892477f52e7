// libFuzzer target: cornerSubPixQuad on structured random inputs. Properties: no crash or
// sanitizer report, bounded time, and either a cv::Exception or finite outputs; a quadrilateral's
// four rows share its status; refined corners stay within maxShift of their input, failed ones
// keep it exactly.
#include "fuzz_common.hpp"
#include <opencv2/imgproc.hpp>
#include <opencv2/subpix.hpp>

using namespace cv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    fuzzInit();
    FuzzedDataProvider fdp(data, size);
    const int w = fdp.ConsumeIntegralInRange<int>(1, 160), h = fdp.ConsumeIntegralInRange<int>(1, 160);
    int depth, cn;
    fuzzFormat(fdp, depth, cn);
    // a dark convex quadrilateral (or a bow-tie) on a bright ground, flat, noise or a checker
    std::vector<Point> poly;
    for (int i = 0; i < 4; i++) poly.push_back(Point(fdp.ConsumeIntegralInRange<int>(-20, w + 20), fdp.ConsumeIntegralInRange<int>(-20, h + 20)));
    const int content = fdp.ConsumeIntegralInRange<int>(0, 3);
    RNG rng(fdp.ConsumeIntegral<uint32_t>());
    // (a ground of 300: overexposed, clipped in the integer depths)
    Mat f(h, w, CV_64F, Scalar(content == 0 ? (fdp.ConsumeBool() ? 300 : 220) : 100));
    if (content == 0) fillPoly(f, std::vector<std::vector<Point> >(1, poly), Scalar(30));
    if (content == 1) rng.fill(f, RNG::UNIFORM, 0, 255);
    if (content == 2)
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) f.at<double>(y, x) = ((x / 8 + y / 8) % 2) ? 220 : 30;
    if (fdp.ConsumeBool()) GaussianBlur(f, f, Size(0, 0), 0.5 + 2 * fdp.ConsumeProbability<double>());
    const Mat img = fuzzImage(fdp, f, depth, cn, rng);
    // the polygon's corners moved a little (or anything), 4 per quadrilateral, sometimes a count that is not
    const int quads = fdp.ConsumeIntegralInRange<int>(0, 4);
    std::vector<Point2f> corners;
    for (int q = 0; q < quads; q++)
        for (int i = 0; i < 4; i++)
            corners.push_back(fdp.ConsumeBool() ? Point2f((float)(poly[i].x + fuzzDouble(fdp, -3, 3)), (float)(poly[i].y + fuzzDouble(fdp, -3, 3)))
                                                : Point2f((float)fuzzDouble(fdp, -5, w + 5), (float)fuzzDouble(fdp, -5, h + 5)));
    if (fdp.ConsumeIntegralInRange<int>(0, 9) == 0) corners.resize(corners.size() + 1);
    const int halfWidth = fdp.ConsumeIntegralInRange<int>(-2, 30);
    const TermCriteria crit(fdp.ConsumeIntegralInRange<int>(0, 3), fdp.ConsumeIntegralInRange<int>(-5, 1000), fuzzDouble(fdp, -1, 10));
    CornerModelParams prm;
    prm.initialSigma = fdp.ConsumeBool() ? 0.0 : fuzzDouble(fdp, -1, 20);
    prm.maxShift = fdp.ConsumeBool() ? 0.0 : fuzzDouble(fdp, -1, 20);
    prm.minContrast = fdp.ConsumeBool() ? 0.0 : fuzzDouble(fdp, -1, 100);
    prm.lmDamping = fdp.ConsumeBool() ? 1e-3 : fuzzDouble(fdp, -1, 10);
    prm.lmMaxRejects = fdp.ConsumeIntegralInRange<int>(-2, 200);
    fuzzCensoring(fdp, prm);  // (and empty or inverted clipping ranges)
    const std::vector<Point2f> input = corners;
    const int nc = (int)corners.size();
    Mat res;
    try
    {
        cornerSubPixQuad(img, corners, halfWidth, crit, res, prm);
    }
    catch (const cv::Exception& e)
    {
        FUZZ_CHECK(!e.msg.empty(), "exception without message");
        return 0;
    }
    FUZZ_CHECK(res.rows == nc && res.cols == CORNER_RESULT_COLS, "result size");
    FUZZ_CHECK(checkRange(res), "non-finite result");
    const double maxShift = prm.maxShift > 0 ? prm.maxShift : std::max(2.0, (double)halfWidth);
    for (int i = 0; i < nc; i++)
    {
        const int st = (int)res.at<double>(i, CORNER_COL_STATUS);
        FUZZ_CHECK(st == (int)res.at<double>(i / 4 * 4, CORNER_COL_STATUS), "statuses of one quadrilateral differ");
        if (st >= CORNER_FAILED)
            FUZZ_CHECK(std::memcmp(&corners[i], &input[i], sizeof(Point2f)) == 0, "failed corner moved");
        else
        {
            FUZZ_CHECK(std::isfinite(corners[i].x) && std::isfinite(corners[i].y), "non-finite refined corner");
            FUZZ_CHECK(norm(corners[i] - input[i]) <= maxShift + 1e-3, "refined corner moved farther than maxShift");
            FUZZ_CHECK(res.at<double>(i, CORNER_COL_TYPE) == CORNER_TYPE_L, "type column");
        }
        FUZZ_CHECK(res.at<double>(i, CORNER_COL_ITERATIONS) <= 2 * 101, "unbounded iterations");
    }
    return 0;
}

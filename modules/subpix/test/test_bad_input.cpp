// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"

namespace opencv_test { namespace {
using namespace subpix_test;

static const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 50, 1e-4);

static void expectAllFinite(const Mat& res)
{
    for (int i = 0; i < res.rows; i++)
        for (int j = 0; j < res.cols; j++)
            EXPECT_TRUE(std::isfinite(res.at<double>(i, j))) << i << "," << j;
}

// refine one corner; return the status and check that a failed corner kept its input
static int refineOne(const Mat& img, Point2f p, Size win = Size(10, 10), Point2f* out = 0)
{
    std::vector<Point2f> c(1, p);
    Mat res;
    cornerSubPixModelEx(img, c, win, Size(-1, -1), kCrit, res);
    EXPECT_EQ(1, res.rows);
    expectAllFinite(res);
    const int st = (int)res.at<double>(0, CORNER_COL_STATUS);
    if (st >= CORNER_FAILED)
    {
        EXPECT_TRUE(c[0] == p || (std::isnan(p.x) && std::isnan(c[0].x)) || (std::isnan(p.y) && std::isnan(c[0].y)));
        EXPECT_EQ(-1, res.at<double>(0, CORNER_COL_RMSE));
    }
    else
        EXPECT_TRUE(std::isfinite(c[0].x) && std::isfinite(c[0].y));
    if (out) *out = c[0];
    return st;
}

TEST(Subpix_BadInput, invalid_arguments_throw)
{
    CornerScene sc;
    const Mat img = sc.render();
    std::vector<Point2f> c(1, Point2f(31, 32));
    EXPECT_THROW(cornerSubPixModel(Mat(), c, Size(5, 5), Size(-1, -1), kCrit), cv::Exception);          // empty image
    EXPECT_THROW(cornerSubPixModel(Mat(64, 64, CV_8S, Scalar(0)), c, Size(5, 5), Size(-1, -1), kCrit), cv::Exception);  // depth
    EXPECT_THROW(cornerSubPixModel(Mat(64, 64, CV_8UC2, Scalar(0)), c, Size(5, 5), Size(-1, -1), kCrit), cv::Exception); // channels
    EXPECT_THROW(cornerSubPixModel(img, c, Size(1, 5), Size(-1, -1), kCrit), cv::Exception);            // winSize < 2
    EXPECT_THROW(cornerSubPixModel(img, c, Size(40, 5), Size(-1, -1), kCrit), cv::Exception);           // wider than image
    EXPECT_THROW(cornerSubPixModel(img, c, Size(5, 5), Size(5, 1), kCrit), cv::Exception);              // zeroZone too big
    Mat badCorners(1, 1, CV_32SC2, Scalar(3, 3));
    EXPECT_THROW(cornerSubPixModel(img, badCorners, Size(5, 5), Size(-1, -1), kCrit), cv::Exception);   // corner type
    CornerModelParams prm; prm.model = 7;
    Mat res;
    EXPECT_THROW(cornerSubPixModelEx(img, c, Size(5, 5), Size(-1, -1), kCrit, res, prm), cv::Exception);
    prm = CornerModelParams(); prm.pixelQuadrature = 9;
    EXPECT_THROW(cornerSubPixModelEx(img, c, Size(5, 5), Size(-1, -1), kCrit, res, prm), cv::Exception);
    prm = CornerModelParams(); prm.illumination = 3;
    EXPECT_THROW(cornerSubPixModelEx(img, c, Size(5, 5), Size(-1, -1), kCrit, res, prm), cv::Exception);
    prm = CornerModelParams(); prm.clipLow = 200; prm.clipHigh = 100;  // an empty range
    EXPECT_THROW(cornerSubPixModelEx(img, c, Size(5, 5), Size(-1, -1), kCrit, res, prm), cv::Exception);
    prm = CornerModelParams(); prm.clipHigh = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(cornerSubPixModelEx(img, c, Size(5, 5), Size(-1, -1), kCrit, res, prm), cv::Exception);
    try { cornerSubPixModel(img, c, Size(1, 5), Size(-1, -1), kCrit); }
    catch (const cv::Exception& e) { EXPECT_NE(std::string::npos, std::string(e.what()).find("winSize")); }
}

TEST(Subpix_BadInput, empty_corner_list_is_a_no_op)
{
    CornerScene sc;
    std::vector<Point2f> c;
    Mat res;
    EXPECT_NO_THROW(cornerSubPixModelEx(sc.render(), c, Size(5, 5), Size(-1, -1), kCrit, res));
    EXPECT_TRUE(c.empty());
    EXPECT_EQ(0, res.rows);
    EXPECT_EQ(CORNER_RESULT_COLS, res.cols);  // found by the fuzzer: was 0 x 0
}

TEST(Subpix_BadInput, non_finite_and_outside_corners_are_kept_and_flagged)
{
    CornerScene sc;
    const Mat img = sc.render();
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(CORNER_OUTSIDE, refineOne(img, Point2f(nan, 30)));
    EXPECT_EQ(CORNER_OUTSIDE, refineOne(img, Point2f(30, inf)));
    EXPECT_EQ(CORNER_OUTSIDE, refineOne(img, Point2f(-3, 30)));
    EXPECT_EQ(CORNER_OUTSIDE, refineOne(img, Point2f(30, 64.5f)));
    EXPECT_EQ(CORNER_OUTSIDE, refineOne(img, Point2f(0, 0)));  // 3/4 of the window outside
}

TEST(Subpix_BadInput, window_clipped_by_the_border)
{
    CornerScene sc; sc.corner = Point2d(6.3, 30.4); sc.noise = 1;
    const Point2d truth = sc.truth();
    Point2f out;
    const int st = refineOne(sc.render(), Point2f((float)truth.x + 0.5f, (float)truth.y), Size(10, 10), &out);
    EXPECT_EQ(CORNER_CLIPPED, st);
    EXPECT_LT(dist(Point2d(out), truth), 0.05);
}

TEST(Subpix_BadInput, flat_and_low_contrast_patches)
{
    Mat flat(64, 64, CV_8U, Scalar(128));
    EXPECT_EQ(CORNER_DEGENERATE, refineOne(flat, Point2f(32, 32)));  // no edge at all
    // pure noise: no model explains it; the gradient method moves the point as cv::cornerSubPix would
    Mat noise(64, 64, CV_8U);
    RNG rng(1); rng.fill(noise, RNG::NORMAL, 128, 10);
    const int stNoise = refineOne(noise, Point2f(32, 32));
    EXPECT_TRUE(stNoise == CORNER_GRADIENT || stNoise >= CORNER_FAILED) << stNoise;
    // a contrast of 3 gray levels (below minContrast, 1 % of 255): no model fit, but a corner for
    // the gradient method (cv::cornerSubPix moves it: so does the drop-in); kept without the fallback
    CornerScene sc; sc.gMin = 126; sc.gMax = 129; sc.noise = 1;
    const Mat lowc = sc.render();
    Point2f out;
    EXPECT_EQ(CORNER_GRADIENT, refineOne(lowc, Point2f(31, 33), Size(10, 10), &out));
    std::vector<Point2f> cs(1, Point2f(31, 33));
    cornerSubPix(lowc, cs, Size(10, 10), Size(-1, -1), kCrit);
    EXPECT_EQ(cs[0], out);
    EXPECT_NE(Point2f(31, 33), out);
    CornerModelParams noFallback; noFallback.gradientFallback = false;
    std::vector<Point2f> c(1, Point2f(31, 33));
    Mat res;
    cornerSubPixModelEx(lowc, c, Size(10, 10), Size(-1, -1), kCrit, res, noFallback);
    EXPECT_EQ(CORNER_LOW_CONTRAST, (int)res.at<double>(0, CORNER_COL_STATUS));
    EXPECT_EQ(Point2f(31, 33), c[0]);
    Mat fnan(64, 64, CV_32F, Scalar(std::numeric_limits<float>::quiet_NaN()));
    EXPECT_EQ(CORNER_OUTSIDE, refineOne(fnan, Point2f(32, 32)));  // no finite pixel
}

TEST(Subpix_BadInput, single_edge_is_degenerate)
{
    Mat img(64, 64, CV_32F);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            img.at<float>(y, x) = (float)(120 + 80 * std::erf((x - 31.6 + 0.3 * (y - 32)) / 1.5));
    EXPECT_EQ(CORNER_DEGENERATE, refineOne(img, Point2f(32, 32)));
}

// a neighbouring corner inside the window: refined within 0.1 px or flagged, never silently off
TEST(Subpix_BadInput, neighbouring_corner_in_the_window)
{
    // 12 px squares in a 31 x 31 window: eight neighbouring corners inside it. The corner is still
    // refined (the model on the central half of the window), and far better than cv::cornerSubPix
    CornerScene sc; sc.squarePx = 12; sc.noise = 2; sc.rotation = 0.2;
    const Point2d truth = sc.truth();
    const Mat img = sc.render();
    const Point2f start((float)truth.x + 0.7f, (float)truth.y - 0.5f);
    Point2f out;
    const int st = refineOne(img, start, Size(15, 15), &out);
    std::vector<Point2f> g(1, start);
    cornerSubPix(img, g, Size(15, 15), Size(-1, -1), TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4));
    EXPECT_LT(st, (int)CORNER_FAILED);
    EXPECT_LT(dist(Point2d(out), truth), 0.05);
    EXPECT_LE(dist(Point2d(out), truth), dist(Point2d(g[0]), truth));
}

TEST(Subpix_BadInput, nan_pixels_are_left_out)
{
    CornerScene sc; sc.depth = CV_32F; sc.noise = 1;
    Mat img = sc.render();
    img.at<float>(30, 30) = std::numeric_limits<float>::quiet_NaN();
    img.at<float>(33, 35) = std::numeric_limits<float>::infinity();
    const Point2d truth = sc.truth();
    Point2f out;
    EXPECT_EQ(CORNER_CLIPPED, refineOne(img, Point2f((float)truth.x + 0.5f, (float)truth.y), Size(10, 10), &out));
    EXPECT_LT(dist(Point2d(out), truth), 0.05);
}

// a converged step is never taken beyond maxShift, whatever epsilon (found by the fuzzer)
TEST(Subpix_BadInput, huge_epsilon_respects_max_shift)
{
    CornerScene sc;
    const Mat img = sc.render();
    const Point2d truth = sc.truth();
    for (double eps : {1e9, 5.0, 0.5})
    {
        const Point2f p0((float)truth.x + 0.8f, (float)truth.y - 0.6f);
        std::vector<Point2f> c(1, p0);
        Mat res;
        CornerModelParams prm; prm.maxShift = 0.3;
        cornerSubPixModelEx(img, c, Size(10, 10), Size(-1, -1), TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 50, eps), res, prm);
        EXPECT_LE(cv::norm(c[0] - p0), 0.3 + 1e-5) << eps;
    }
}

TEST(Subpix_BadInput, odd_termination_criteria)
{
    CornerScene sc;
    const Mat img = sc.render();
    const Point2d truth = sc.truth();
    for (const TermCriteria& tc : {TermCriteria(TermCriteria::COUNT, 0, 0), TermCriteria(TermCriteria::EPS, -5, 1e9),
                                   TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, -1, -1), TermCriteria(0, 0, 0)})
    {
        std::vector<Point2f> c(1, Point2f((float)truth.x + 0.5f, (float)truth.y - 0.5f));
        Mat res;
        EXPECT_NO_THROW(cornerSubPixModelEx(img, c, Size(10, 10), Size(-1, -1), tc, res));
        expectAllFinite(res);
        EXPECT_LE(res.at<double>(0, CORNER_COL_ITERATIONS), 2 * 100 + 2);
        // every one of them refines the corner (a count below 1 is one iteration, no COUNT flag
        // 100; an epsilon beyond the window stops after the first step)
        EXPECT_LT(res.at<double>(0, CORNER_COL_STATUS), (double)CORNER_FAILED) << tc.type << " " << tc.maxCount << " " << tc.epsilon;
        EXPECT_LT(dist(Point2d(c[0]), truth), 0.02);
    }
}

}} // namespace

namespace opencv_test { namespace {
using namespace subpix_test;

// Every bad input, its expected behaviour and what it did; written as doc/bad_inputs.md when
// SUBPIX_BAD_INPUT_TABLE names a file (scripts/regen_results.sh does).
TEST(Subpix_BadInput, table_of_behaviours)
{
    CornerScene sc;
    const Mat img = sc.render();
    const Point2d t = sc.truth();
    const Point2f good((float)t.x + 0.5f, (float)t.y - 0.4f);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 50, 1e-4);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    struct Case { std::string what; std::function<void(std::vector<Point2f>&, Mat&)> run; bool expectThrow; int expectStatus; };
    auto refine = [&](const Mat& im, Size win, Size zz, const CornerModelParams& prm) {
        return [=](std::vector<Point2f>& c, Mat& res) { cornerSubPixModelEx(im, c, win, zz, crit, res, prm); };
    };
    const CornerModelParams def;
    CornerModelParams badModel; badModel.model = 9;
    CornerModelParams badQuad; badQuad.pixelQuadrature = 7;
    CornerModelParams curvedTanh; curvedTanh.curvedEdges = true; curvedTanh.model = CORNER_MODEL_TANH;
    Mat flat(64, 64, CV_8U, Scalar(128)), lowc;
    { CornerScene s2; s2.gMin = 126; s2.gMax = 129; s2.noise = 1; lowc = s2.render(); }
    Mat edge(64, 64, CV_32F);
    for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) edge.at<float>(y, x) = (float)(120 + 80 * std::erf((x - 31.6 + 0.3 * (y - 32)) / 1.5));
    Mat nanImg(64, 64, CV_32F, Scalar(nan));
    Mat lImg = CornerScene::lCorner().render(), blob(64, 64, CV_32F);
    for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) blob.at<float>(y, x) = (float)(60 + 150 * std::exp(-((x - 31.2) * (x - 31.2) + (y - 32.7) * (y - 32.7)) / 18.0));
    CornerModelParams forceX; forceX.cornerType = CORNER_TYPE_X; forceX.gradientFallback = false;
    CornerModelParams noFallback; noFallback.gradientFallback = false;
    const Point2f lStart((float)CornerScene::lCorner().truth().x + 0.5f, (float)CornerScene::lCorner().truth().y - 0.4f);
    MarkerScene ms;
    ms.sc.noise = 2;
    const Mat marker = ms.render();
    Mat noiseImg(marker.size(), CV_8U);
    { RNG rng(3); rng.fill(noiseImg, RNG::UNIFORM, 0, 256); }
    // the marker's corners (count of them) with one change: 1 a NaN, 2 two swapped (a bow-tie),
    // 3 all outside the image, 4 all 8 px to the right
    auto quad = [&](const Mat& im, int halfWidth, int change, int count = 4) {
        return [=](std::vector<Point2f>& c, Mat& res) {
            c = ms.start(1.0, 9);
            if (change == 1) c[2].x = std::numeric_limits<float>::quiet_NaN();
            if (change == 2) std::swap(c[1], c[2]);
            for (Point2f& p : c) p.x += change == 3 ? 1000.f : change == 4 ? 8.f : 0.f;
            c.resize(count);
            cornerSubPixQuad(im, c, halfWidth, crit, res);
        };
    };
    std::vector<Case> cases = {
        {"empty image", refine(Mat(), Size(5, 5), Size(-1, -1), def), true, -1},
        {"depth CV_8S", refine(Mat(64, 64, CV_8S, Scalar(0)), Size(5, 5), Size(-1, -1), def), true, -1},
        {"2 channels", refine(Mat(64, 64, CV_8UC2, Scalar(0)), Size(5, 5), Size(-1, -1), def), true, -1},
        {"winSize 1x5", refine(img, Size(1, 5), Size(-1, -1), def), true, -1},
        {"window wider than the image", refine(img, Size(40, 5), Size(-1, -1), def), true, -1},
        {"zeroZone not smaller than winSize", refine(img, Size(5, 5), Size(5, 1), def), true, -1},
        {"unknown model", refine(img, Size(5, 5), Size(-1, -1), badModel), true, -1},
        {"pixelQuadrature 7", refine(img, Size(5, 5), Size(-1, -1), badQuad), true, -1},
        {"curvedEdges with the tanh model", refine(img, Size(5, 5), Size(-1, -1), curvedTanh), true, -1},
        {"corner (NaN, y)", [&](std::vector<Point2f>& c, Mat& r) { c[0].x = nan; refine(img, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_OUTSIDE},
        {"corner outside the image", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(-3, 30); refine(img, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_OUTSIDE},
        {"corner at (0, 0): 3/4 of the window outside", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(0, 0); refine(img, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_OUTSIDE},
        {"flat patch", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(32, 32); refine(flat, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_DEGENERATE},
        {"contrast of 3 gray levels", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(31, 33); refine(lowc, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_GRADIENT},
        {"contrast of 3 gray levels, gradientFallback = false", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(31, 33); refine(lowc, Size(10, 10), Size(-1, -1), noFallback)(c, r); }, false, CORNER_LOW_CONTRAST},
        {"single edge, no corner", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(32, 32); refine(edge, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_DEGENERATE},
        {"all pixels NaN", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(32, 32); refine(nanImg, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_OUTSIDE},
        {"L-corner with cornerType = CORNER_TYPE_X and gradientFallback = false", [&](std::vector<Point2f>& c, Mat& r) { c[0] = lStart; refine(lImg, Size(10, 10), Size(-1, -1), forceX)(c, r); }, false, CORNER_MODEL_MISMATCH},
        {"a blob: no corner model explains it", [&](std::vector<Point2f>& c, Mat& r) { c[0] = Point2f(31.6f, 32.3f); refine(blob, Size(10, 10), Size(-1, -1), def)(c, r); }, false, CORNER_GRADIENT},
        {"empty corner list", [&](std::vector<Point2f>& c, Mat& r) { c.clear(); refine(img, Size(10, 10), Size(-1, -1), def)(c, r); }, false, -1},
        // cornerSubPixQuad: a marker's four corners (c is replaced; the status is the first corner's,
        // the same for the quadrilateral's four)
        {"cornerSubPixQuad: empty image", quad(Mat(), 5, 0), true, -1},
        {"cornerSubPixQuad: 2 channels", quad(Mat(marker.size(), CV_8UC2, Scalar(0)), 5, 0), true, -1},
        {"cornerSubPixQuad: halfWidth 1", quad(marker, 1, 0), true, -1},
        {"cornerSubPixQuad: 3 points (not a multiple of 4)", quad(marker, 5, 0, 3), true, -1},
        {"cornerSubPixQuad: a corner (NaN, y)", quad(marker, 5, 1), false, CORNER_OUTSIDE},
        {"cornerSubPixQuad: a crossed quadrilateral (bow-tie)", quad(marker, 5, 2), false, CORNER_DEGENERATE},
        {"cornerSubPixQuad: the quadrilateral outside the image", quad(marker, 5, 3), false, CORNER_OUTSIDE},
        {"cornerSubPixQuad: flat image", quad(Mat(marker.size(), CV_8U, Scalar(128)), 5, 0), false, CORNER_LOW_CONTRAST},
        {"cornerSubPixQuad: uniform noise", quad(noiseImg, 5, 0), false, CORNER_MODEL_MISMATCH},
        {"cornerSubPixQuad: a band over the marker's bits (halfWidth 20)", quad(marker, 20, 0), false, CORNER_MODEL_MISMATCH},
        {"cornerSubPixQuad: corners 8 px off (beyond the shift limit)", quad(marker, 5, 4), false, CORNER_MODEL_MISMATCH},
        {"cornerSubPixQuad: empty corner list", quad(marker, 5, 0, 0), false, -1},
    };
    std::ostringstream md;
    md << "# Bad inputs and what they do\n\nGenerated by the test `Subpix_BadInput.table_of_behaviours` "
          "(`SUBPIX_BAD_INPUT_TABLE=doc/bad_inputs.md build/subpix_test --gtest_filter=*table_of_behaviours`). "
          "A status from CORNER_FAILED (16) on keeps the input corner; more cases (solvePnPWeighted, cornerWeights, "
          "fuzzing) are in the other tests and in scripts/fuzz.sh.\n\n| input | behaviour |\n|---|---|\n";
    for (Case& k : cases)
    {
        std::vector<Point2f> c(1, good);
        Mat res;
        std::string behaviour;
        try
        {
            k.run(c, res);
            EXPECT_FALSE(k.expectThrow) << k.what;
            if (res.rows == 0) behaviour = "no-op: 0 x " + std::to_string(res.cols) + " results";
            else
            {
                const int st = (int)res.at<double>(0, CORNER_COL_STATUS);
                if (k.expectStatus >= 0) { EXPECT_EQ(k.expectStatus, st) << k.what; }
                const char* names[] = {"CORNER_DIVERGED", "CORNER_LOW_CONTRAST", "CORNER_DEGENERATE", "CORNER_OUTSIDE",
                                       "CORNER_MODEL_MISMATCH"};
                behaviour = st >= CORNER_FAILED && st <= CORNER_MODEL_MISMATCH ? std::string(names[st - CORNER_FAILED]) + ", input kept"
                          : st == CORNER_GRADIENT ? std::string("CORNER_GRADIENT, refined by the gradient method of cv::cornerSubPix")
                                                  : "status " + std::to_string(st) + ", refined";
            }
        }
        catch (const cv::Exception& e)
        {
            EXPECT_TRUE(k.expectThrow) << k.what;
            // one line, markdown-safe: the message up to its first line break
            std::string msg = e.err;
            msg.erase(0, msg.find_first_not_of("> \n"));
            msg = msg.substr(0, msg.find('\n'));
            std::string esc;
            for (char ch : msg) { if (ch == '|') esc += "\\|"; else esc += ch; }
            behaviour = "cv::Exception: " + esc;
        }
        md << "| " << k.what << " | " << behaviour << " |\n";
    }
    if (const char* path = std::getenv("SUBPIX_BAD_INPUT_TABLE"))
    {
        std::ofstream f(path);
        f << md.str();
    }
}

}} // namespace

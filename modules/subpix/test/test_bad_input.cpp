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
    Mat noise(64, 64, CV_8U);
    RNG rng(1); rng.fill(noise, RNG::NORMAL, 128, 10);
    EXPECT_GE(refineOne(noise, Point2f(32, 32)), CORNER_FAILED);
    CornerScene sc; sc.gMin = 126; sc.gMax = 129; sc.noise = 1;  // contrast of 3 gray levels
    EXPECT_EQ(CORNER_LOW_CONTRAST, refineOne(sc.render(), Point2f(31, 33)));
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
    CornerScene sc; sc.squarePx = 12; sc.noise = 2; sc.rotation = 0.2;
    const Point2d truth = sc.truth();
    Point2f out;
    const int st = refineOne(sc.render(), Point2f((float)truth.x + 0.7f, (float)truth.y - 0.5f), Size(15, 15), &out);
    if (st < CORNER_FAILED)
    {
        EXPECT_LT(dist(Point2d(out), truth), 0.1);
    }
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
        EXPECT_LT(dist(Point2d(c[0]), truth), 1.0);
    }
}

}} // namespace

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "perf_precomp.hpp"

namespace opencv_test { namespace {

enum { METHOD_CORNERSUBPIX = 0, METHOD_EXACT = 1, METHOD_TANH = 2 };
CV_ENUM(RefineMethod, METHOD_CORNERSUBPIX, METHOD_EXACT, METHOD_TANH)

typedef tuple<RefineMethod, int, MatType> RefineParams;
typedef TestBaseWithParam<RefineParams> CornerRefine;

// a 9x6-corner board rendered exactly (cv::renderChessboard), noise 3, corners 1 px off
static void boardScene(int type, Mat& img, std::vector<Point2f>& init)
{
    const Size squares(10, 7);
    const double sq = 48;
    const Mat K = (Mat_<double>(3, 3) << sq, 0, sq, 0, sq, sq, 0, 0, 1);
    const Mat rvec = (Mat_<double>(3, 1) << 0.05, -0.08, 0.1), tvec = (Mat_<double>(3, 1) << 0.3, 0.2, 1.05);
    Mat f;
    renderChessboard(f, Rect(0, 0, 12 * 48, 9 * 48), K, noArray(), rvec, tvec, squares, 1.0, 30, 220, 1.2, 4);
    Mat n(f.size(), CV_32F);
    RNG rng(5);
    rng.fill(n, RNG::NORMAL, 0, 3);
    f += n;
    f.convertTo(img, type, CV_MAT_DEPTH(type) == CV_32F ? 1.0 / 255 : 1.0);
    Mat truth;
    projectChessboardCorners(truth, K, noArray(), rvec, tvec, squares, 1.0);
    init.clear();
    for (int i = 0; i < (int)truth.total(); i++)
        init.push_back(Point2f((float)truth.at<Vec2d>(i)[0] + rng.uniform(-1.f, 1.f), (float)truth.at<Vec2d>(i)[1] + rng.uniform(-1.f, 1.f)));
}

PERF_TEST_P(CornerRefine, board_9x6,
            testing::Combine(RefineMethod::all(), testing::Values(5, 10, 15), testing::Values(CV_8UC1, CV_32FC1)))
{
    const int method = get<0>(GetParam()), win = get<1>(GetParam()), type = get<2>(GetParam());
    Mat img;
    std::vector<Point2f> init, corners;
    boardScene(type, img, init);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    CornerModelParams prm;
    prm.model = method == METHOD_TANH ? CORNER_MODEL_TANH : CORNER_MODEL_EXACT;
    Mat res;
    TEST_CYCLE()
    {
        corners = init;
        if (method == METHOD_CORNERSUBPIX)
            cornerSubPix(img, corners, Size(win, win), Size(-1, -1), crit);
        else
            cornerSubPixModelEx(img, corners, Size(win, win), Size(-1, -1), crit, res, prm);
    }
    SANITY_CHECK_NOTHING();
}

}} // namespace

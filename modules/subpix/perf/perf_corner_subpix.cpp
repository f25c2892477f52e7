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
    const Mat K = Mat(Matx33d(sq, 0, sq, 0, sq, sq, 0, 0, 1));
    const Mat rvec = Mat(Vec3d(0.05, -0.08, 0.1)), tvec = Mat(Vec3d(0.3, 0.2, 1.05));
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

// the L-corners of the same board's outline (each border node touches one dark square on the
// bright surroundings), 1 px off
static void outlineScene(Mat& img, std::vector<Point2f>& init)
{
    const Size squares(10, 7);
    const double sq = 48;
    Mat K(3, 3, CV_64F, Scalar(0));
    K.at<double>(0, 0) = K.at<double>(1, 1) = sq; K.at<double>(0, 2) = K.at<double>(1, 2) = sq; K.at<double>(2, 2) = 1;
    const Vec3d rvec(0.05, -0.08, 0.1), tvec(0.3, 0.2, 1.05);
    std::vector<Point3d> obj;
    for (int i = 0; i <= squares.width; i++)
        for (int j = 0; j <= squares.height; j++)
            if (i == 0 || j == 0 || i == squares.width || j == squares.height)
            {
                // a border node whose only dark square is inside the board
                const int di = i == squares.width ? i - 1 : i, dj = j == squares.height ? j - 1 : j;
                if ((di + dj) % 2 == 0 || (i > 0 && i < squares.width) || (j > 0 && j < squares.height))
                    obj.push_back(Point3d(i, j, 0));
            }
    Mat f;
    renderChessboard(f, Rect(0, 0, 12 * 48, 9 * 48), K, noArray(), Mat(rvec), Mat(tvec), squares, 1.0, 30, 220, 1.2, 4);
    Mat n(f.size(), CV_32F);
    RNG rng(6);
    rng.fill(n, RNG::NORMAL, 0, 3);
    f += n;
    f.convertTo(img, CV_8U);
    // pinhole projection without distortion, as the renderer's
    const double th = cv::norm(rvec);  // Rodrigues: R = I + sin(th) [k]x + (1 - cos(th)) [k]x^2
    const Vec3d k = rvec * (1 / th);
    const Matx33d Kx(0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0);
    const Matx33d R = Matx33d::eye() + std::sin(th) * Kx + (1 - std::cos(th)) * (Kx * Kx);
    init.clear();
    for (const Point3d& X : obj)
    {
        const Vec3d c = R * Vec3d(X.x, X.y, X.z) + tvec;
        init.push_back(Point2f((float)(sq * c[0] / c[2] + sq + rng.uniform(-1.f, 1.f)),
                               (float)(sq * c[1] / c[2] + sq + rng.uniform(-1.f, 1.f))));
    }
}

typedef tuple<bool, int> OutlineParams;
typedef TestBaseWithParam<OutlineParams> CornerRefineL;

//! the L-corner model (chosen per corner) against cv::cornerSubPix on the outline's L-corners
PERF_TEST_P(CornerRefineL, board_outline_L, testing::Combine(testing::Bool(), testing::Values(5, 10)))
{
    const bool model = get<0>(GetParam());
    const int win = get<1>(GetParam());
    Mat img;
    std::vector<Point2f> init, corners;
    outlineScene(img, init);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    Mat res;
    TEST_CYCLE()
    {
        corners = init;
        if (model) cornerSubPixModelEx(img, corners, Size(win, win), Size(-1, -1), crit, res);
        else cornerSubPix(img, corners, Size(win, win), Size(-1, -1), crit);
    }
    SANITY_CHECK_NOTHING();
}

typedef TestBaseWithParam<int> CornerRefineFallback;

//! the longest path: no model explains the window (X-corners forced to the L model), so both
//! windows are fitted and the gradient fallback runs
PERF_TEST_P(CornerRefineFallback, fallback_path, testing::Values(5, 10))
{
    const int win = GetParam();
    Mat img;
    std::vector<Point2f> init, corners;
    boardScene(CV_8UC1, img, init);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    CornerModelParams prm;
    prm.cornerType = CORNER_TYPE_L;
    Mat res;
    TEST_CYCLE()
    {
        corners = init;
        cornerSubPixModelEx(img, corners, Size(win, win), Size(-1, -1), crit, res, prm);
    }
    SANITY_CHECK_NOTHING();
}

}} // namespace

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "perf_precomp.hpp"

namespace opencv_test { namespace {

enum { METHOD_CORNERSUBPIX = 0, METHOD_EXACT = 1, METHOD_TANH = 2 };
CV_ENUM(RefineMethod, METHOD_CORNERSUBPIX, METHOD_EXACT, METHOD_TANH)

typedef tuple<RefineMethod, int, MatType> RefineParams;
typedef TestBaseWithParam<RefineParams> CornerRefine;

// a 9x6-corner board (perf_scenes.hpp: 48 px squares, sigma 1.2, noise 3), corners 1 px off
static void boardScene(int type, Mat& img, std::vector<Point2f>& init)
{
    RNG rng(5);
    const subpix_scenes::BoardScene b = subpix_scenes::boardScene(Size(9, 6), 48, 1.2, 3, rng);
    b.image.convertTo(img, type, CV_MAT_DEPTH(type) == CV_32F ? 1.0 / 255 : 1.0);
    init = b.init;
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

//! pinhole projection without distortion, as the renderer's (focal length f, principal point (c, c))
static Point2f pinhole(double f, double c, const Vec3d& rvec, const Vec3d& tvec, const Point3d& X)
{
    const double th = cv::norm(rvec);  // Rodrigues: R = I + sin(th) [k]x + (1 - cos(th)) [k]x^2
    const Vec3d k = rvec * (1 / th);
    const Matx33d Kx(0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0);
    const Matx33d R = Matx33d::eye() + std::sin(th) * Kx + (1 - std::cos(th)) * (Kx * Kx);
    const Vec3d p = R * Vec3d(X.x, X.y, X.z) + tvec;
    return Point2f((float)(f * p[0] / p[2] + c), (float)(f * p[1] / p[2] + c));
}

//! a board rendered by the pinhole camera (f = c = sq px), noise 3, 8 bits; the points obj
//! projected, each 1 px off (seeded)
static void renderScene(Size squares, double sq, Size image, const Vec3d& rvec, const Vec3d& tvec,
                        const std::vector<Point3d>& obj, Mat& img, std::vector<Point2f>& init)
{
    Mat K(3, 3, CV_64F, Scalar(0));
    K.at<double>(0, 0) = K.at<double>(1, 1) = sq; K.at<double>(0, 2) = K.at<double>(1, 2) = sq; K.at<double>(2, 2) = 1;
    Mat f;
    renderChessboard(f, Rect(Point(), image), K, noArray(), Mat(rvec), Mat(tvec), squares, 1.0, 30, 220, 1.2, 4);
    Mat n(f.size(), CV_32F);
    RNG rng(6);
    rng.fill(n, RNG::NORMAL, 0, 3);
    f += n;
    f.convertTo(img, CV_8U);
    init.clear();
    for (const Point3d& X : obj)
    {
        const float dx = rng.uniform(-1.f, 1.f), dy = rng.uniform(-1.f, 1.f);
        init.push_back(pinhole(sq, sq, rvec, tvec, X) + Point2f(dx, dy));
    }
}

// the L-corners of the same board's outline (each border node touches one dark square on the
// bright surroundings), 1 px off
static void outlineScene(Mat& img, std::vector<Point2f>& init)
{
    const Size squares(10, 7);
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
    renderScene(squares, 48, Size(12 * 48, 9 * 48), Vec3d(0.05, -0.08, 0.1), Vec3d(0.3, 0.2, 1.05), obj, img, init);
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

//! one dark square of ~100 px (a marker's outline) in perspective: its four corners by
//! cornerSubPixQuad (halfWidth), by cornerSubPixModel and by cv::cornerSubPix (winSize = halfWidth)
enum { QUAD_CORNERSUBPIX = 0, QUAD_MODEL = 1, QUAD_EDGES = 2 };
CV_ENUM(QuadRefiner, QUAD_CORNERSUBPIX, QUAD_MODEL, QUAD_EDGES)
typedef TestBaseWithParam<tuple<QuadRefiner, int> > CornerRefineSquare;
PERF_TEST_P(CornerRefineSquare, square_outline, testing::Combine(QuadRefiner::all(), testing::Values(5, 10)))
{
    const int method = get<0>(GetParam()), win = get<1>(GetParam());
    Mat img;
    std::vector<Point2f> init, corners;
    const std::vector<Point3d> obj = {Point3d(0, 0, 0), Point3d(1, 0, 0), Point3d(1, 1, 0), Point3d(0, 1, 0)};
    renderScene(Size(1, 1), 100, Size(200, 200), Vec3d(0.2, -0.15, 0.3), Vec3d(-0.1, -0.2, 1.3), obj, img, init);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    TEST_CYCLE()
    {
        corners = init;
        if (method == QUAD_EDGES) cornerSubPixQuad(img, corners, win, crit);
        else if (method == QUAD_MODEL) cornerSubPixModel(img, corners, Size(win, win), Size(-1, -1), crit);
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

enum { REFINER_CORNERSUBPIX = 0, REFINER_MODEL = 1, REFINER_FIND4QUAD = 2 };
CV_ENUM(Refiner, REFINER_CORNERSUBPIX, REFINER_MODEL, REFINER_FIND4QUAD)

typedef tuple<Refiner, int, bool> WindowParams;  // refiner, winSize, all threads (else one)
typedef TestBaseWithParam<WindowParams> CornerRefineWindow;

//! the 20x15 inner corners of perf_scenes.hpp's board (64 px squares, sigma 1.5, noise 5)
static const subpix_scenes::BoardScene& board20x15()
{
    static const subpix_scenes::BoardScene b = [] { RNG rng(300); return subpix_scenes::boardScene(Size(20, 15), 64, 1.5, 5, rng); }();
    return b;
}

//! the windows callers pass (OpenCV's calibrate.py 5, stereo_calib 11, lkdemo 10), one call on a
//! 300-corner board, OpenCV's own refiners beside cornerSubPixModel; single-threaded rows
//! (cv::setNumThreads(1)) beside the parallel ones
PERF_TEST_P(CornerRefineWindow, board_20x15,
            testing::Combine(Refiner::all(), testing::Values(2, 3, 5, 7, 11, 15), testing::Bool()))
{
    const int refiner = get<0>(GetParam()), win = get<1>(GetParam());
    const bool parallel = get<2>(GetParam());
#ifndef SUBPIX_PERF_HAVE_CHESSBOARD
    if (refiner == REFINER_FIND4QUAD) throw SkipTestException("find4QuadCornerSubpix needs calib3d (4.x) or objdetect (5.x)");
#endif
    const subpix_scenes::BoardScene& b = board20x15();
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    const int threads = getNumThreads();
    setNumThreads(parallel ? -1 : 1);
    std::vector<Point2f> corners;
    TEST_CYCLE()
    {
        corners = b.init;
        if (refiner == REFINER_CORNERSUBPIX) cornerSubPix(b.image, corners, Size(win, win), Size(-1, -1), crit);
        else if (refiner == REFINER_MODEL) cornerSubPixModel(b.image, corners, Size(win, win), Size(-1, -1), crit);
#ifdef SUBPIX_PERF_HAVE_CHESSBOARD
        else find4QuadCornerSubpix(b.image, corners, Size(win, win));
#endif
    }
    setNumThreads(threads);
    SANITY_CHECK_NOTHING();
}

typedef TestBaseWithParam<bool> ChessboardAccuracy;

//! OpenCV's detector with its own sub-pixel refinement on the same board (all threads or one)
PERF_TEST_P(ChessboardAccuracy, board_20x15_findChessboardCornersSB, testing::Bool())
{
#ifndef SUBPIX_PERF_HAVE_CHESSBOARD
    throw SkipTestException("findChessboardCornersSB needs calib3d (4.x) or objdetect (5.x)");
#else
    const subpix_scenes::BoardScene& b = board20x15();
    const int threads = getNumThreads();
    setNumThreads(GetParam() ? -1 : 1);
    std::vector<Point2f> corners;
    bool found = false;
    TEST_CYCLE() found = findChessboardCornersSB(b.image, Size(20, 15), corners, CALIB_CB_ACCURACY);
    setNumThreads(threads);
    ASSERT_TRUE(found);
    SANITY_CHECK_NOTHING();
#endif
}

typedef TestBaseWithParam<tuple<bool, int> > CornerRefineLens;  // lens given, winSize

//! the cost of the known lens: a 9x6 board through a barrel lens (k1 = -0.3, k2 = 0.1), the
//! default call without and with CornerModelParams::cameraMatrix / distCoeffs, one thread
PERF_TEST_P(CornerRefineLens, board_9x6_barrel, testing::Combine(testing::Bool(), testing::Values(5, 11)))
{
    const bool lens = get<0>(GetParam());
    const int win = get<1>(GetParam());
    RNG rng(11);
    const subpix_scenes::BoardScene b = subpix_scenes::boardScene(Size(9, 6), 48, 1.2, 3, rng, Mat(Matx<double, 1, 5>(-0.3, 0.1, 0, 0, 0)));
    CornerModelParams prm;
    prm.useThreads = false;
    if (lens) { prm.cameraMatrix = b.K; prm.distCoeffs = b.dist; }
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    std::vector<Point2f> corners;
    TEST_CYCLE()
    {
        corners = b.init;
        cornerSubPixModelEx(b.image, corners, Size(win, win), Size(-1, -1), crit, noArray(), prm);
    }
    SANITY_CHECK_NOTHING();
}

}} // namespace

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Corners that are not chessboard X-corners: the L-corner model, the model check (honest status)
// and the gradient fallback. A drop-in for cv::cornerSubPix must never be worse than it and never
// report a fit that does not explain its window as converged.
#include "test_precomp.hpp"
#include "../perf/perf_scenes.hpp"  // the perf tests' board

namespace opencv_test { namespace {
using namespace subpix_test;

const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

struct Refined
{
    Point2f point;
    int status = -1, type = -2;
    double rmse = 0, noise = 0;
};

Refined refine(const Mat& img, Point2f p0, Size win, const CornerModelParams& prm = CornerModelParams())
{
    std::vector<Point2f> c(1, p0);
    Mat res;
    cornerSubPixModelEx(img, c, win, Size(-1, -1), kCrit, res, prm);
    EXPECT_EQ(CORNER_RESULT_COLS, res.cols);
    EXPECT_TRUE(checkRange(res));
    Refined r;
    r.point = c[0];
    r.status = (int)res.at<double>(0, CORNER_COL_STATUS);
    r.type = (int)res.at<double>(0, CORNER_COL_TYPE);
    r.rmse = res.at<double>(0, CORNER_COL_RMSE);
    r.noise = res.at<double>(0, CORNER_COL_NOISE);
    if (r.status >= CORNER_FAILED) { EXPECT_EQ(p0, c[0]); }  // input kept
    else { EXPECT_NE(-1, r.type); }
    return r;
}

Point2f cornerSubPixOne(const Mat& img, Point2f p0, Size win)
{
    std::vector<Point2f> c(1, p0);
    cornerSubPix(img, c, win, Size(-1, -1), kCrit);
    return c[0];
}

// the corner of one square, rendered exactly (sigma 1.5 px, noise 5): fitted as an L-corner,
// explained, and closer to the truth than cv::cornerSubPix at a small and a large window
TEST(Subpix_CornerTypes, L_corner_fitted_as_wedge_and_beats_cornerSubPix)
{
    for (int win : {5, 15})
    {
        RNG rng(7 + win);
        double e2Model = 0, e2Grad = 0;
        const int trials = 12;
        for (int k = 0; k < trials; k++)
        {
            CornerScene sc = CornerScene::lCorner();
            sc.psf = 1.5; sc.noise = 5; sc.rotation = rng.uniform(-CV_PI, CV_PI);
            sc.shearDeg = rng.uniform(65.0, 115.0);
            const Point2d truth = sc.truth();
            const Mat img = sc.render(100 + k);
            const Point2f p0((float)(truth.x + rng.uniform(-1.0, 1.0)), (float)(truth.y + rng.uniform(-1.0, 1.0)));
            const Refined r = refine(img, p0, Size(win, win));
            EXPECT_LT(r.status, CORNER_FAILED) << win << " " << k;
            EXPECT_EQ(CORNER_TYPE_L, r.type) << win << " " << k;
            EXPECT_LT(r.rmse, 2.0 * sc.noise) << win << " " << k;
            const double e = dist(Point2d(r.point), truth);
            EXPECT_LT(e, win <= 5 ? 0.3 : 0.15) << win << " " << k;
            e2Model += e * e;
            const double g = dist(Point2d(cornerSubPixOne(img, p0, Size(win, win))), truth);
            e2Grad += g * g;
        }
        EXPECT_LT(std::sqrt(e2Model / trials), 0.5 * std::sqrt(e2Grad / trials)) << win;
    }
}

// a dark wedge on a bright ground and a bright one on a dark ground: the sign of the gain says which
TEST(Subpix_CornerTypes, L_corner_polarity_in_the_gain)
{
    for (bool bright : {false, true})
    {
        CornerScene sc = CornerScene::lCorner();
        sc.noise = 1;
        if (bright) std::swap(sc.gMin, sc.gMax);
        const Point2d truth = sc.truth();
        std::vector<Point2f> c(1, Point2f((float)truth.x + 0.6f, (float)truth.y - 0.4f));
        Mat res;
        cornerSubPixModelEx(sc.render(), c, Size(10, 10), Size(-1, -1), kCrit, res);
        ASSERT_EQ(CORNER_TYPE_L, res.at<double>(0, CORNER_COL_TYPE));
        EXPECT_LT(dist(Point2d(c[0]), truth), 0.03);
        const double gain = res.at<double>(0, CORNER_COL_GAIN);
        EXPECT_NEAR(bright ? 85.0 : -85.0, gain, 3.0);
        EXPECT_NEAR(125.0, res.at<double>(0, CORNER_COL_OFFSET), 3.0);
    }
}

// X-corners stay X-corners (the default's path), and a forced type that does not fit is no fit
TEST(Subpix_CornerTypes, forced_type_that_does_not_fit_is_not_converged)
{
    CornerScene sc; sc.noise = 2;
    const Mat img = sc.render();
    const Point2d truth = sc.truth();
    const Point2f p0((float)truth.x + 0.5f, (float)truth.y - 0.3f);
    const Refined x = refine(img, p0, Size(10, 10));
    EXPECT_EQ(CORNER_CONVERGED, x.status);
    EXPECT_EQ(CORNER_TYPE_X, x.type);
    CornerModelParams forceL; forceL.cornerType = CORNER_TYPE_L; forceL.gradientFallback = false;
    EXPECT_EQ(CORNER_MODEL_MISMATCH, refine(img, p0, Size(10, 10), forceL).status);
    forceL.gradientFallback = true;
    const Refined g = refine(img, p0, Size(10, 10), forceL);
    EXPECT_EQ(CORNER_GRADIENT, g.status);
    EXPECT_EQ(CORNER_TYPE_GRADIENT, g.type);
    EXPECT_EQ(-1, g.rmse);
    EXPECT_EQ(cornerSubPixOne(img, p0, Size(10, 10)), g.point);  // exactly cv::cornerSubPix
    // and an L-corner forced to X
    CornerScene sl = CornerScene::lCorner(); sl.noise = 2;
    const Point2d tl = sl.truth();
    CornerModelParams forceX; forceX.cornerType = CORNER_TYPE_X; forceX.gradientFallback = false;
    EXPECT_EQ(CORNER_MODEL_MISMATCH, refine(sl.render(), Point2f((float)tl.x + 0.5f, (float)tl.y), Size(10, 10), forceX).status);
}

//! gray levels of a scene given as a function of the position, 8-bit with seeded noise
Mat drawScene(const std::function<double(double, double)>& g, double noise, uint64 seed = 5)
{
    Mat img(64, 64, CV_32F);
    for (int y = 0; y < img.rows; y++)
        for (int x = 0; x < img.cols; x++)
            img.at<float>(y, x) = (float)g(x, y);
    Mat n(img.size(), CV_32F);
    RNG rng(seed);
    rng.fill(n, RNG::NORMAL, 0, noise);
    Mat out;
    Mat(img + n).convertTo(out, CV_8U);
    return out;
}

double blurredStep(double d, double sigma) { return 0.5 * (1 + std::erf(d / (std::sqrt(2.0) * sigma))); }

// what cornerSubPix is also called on: no corner model explains these windows, so each is either
// refined by the gradient method (exactly cv::cornerSubPix's point; required for the T-junction and
// the blob) or kept with a failure status (required for the flat patch)
TEST(Subpix_CornerTypes, blurred_L_corner_in_a_small_window_is_fitted_near_the_truth)
{
    // a blurred wedge (sigma 2 px) in an 11 x 11 window: the pixels far from both edges can show
    // one sign of the X-corner's levels only, where the initialisation failed; the half-window
    // retry or an X-corner 3 px away then passed (rmse 3-4x the noise, explained by the residual
    // floor). With the levels from all pixels in that case the L-model is fitted on the window.
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    int far = 0, fitted = 0;
    for (int k = 0; k < 60; k++)
    {
        CornerScene sc = CornerScene::lCorner();
        sc.rotation = 0.1 + 0.53 * k;
        sc.shearDeg = 60 + 10 * (k % 7);
        sc.psf = 2.0;
        sc.noise = 2;
        sc.corner = Point2d(31.3 + 0.11 * (k % 5), 32.6 - 0.09 * (k % 4));
        const Mat img = sc.render(100 + k);
        const Point2d t = sc.truth();
        Mat res;
        const Point2d c = refineOne(img, Point2d(Point2f((float)(t.x + 0.9 * std::cos(1.3 * k)), (float)(t.y + 0.9 * std::sin(1.7 * k)))), 5, crit, res);
        if (!isModelFit(res)) continue;
        fitted++;
        const double e = cv::norm(c - t);
        far += e > 1.5;
        EXPECT_LT(e, 1.5) << "trial " << k << ": type " << res.at<double>(0, CORNER_COL_TYPE) << ", rmse " << res.at<double>(0, CORNER_COL_RMSE);
    }
    EXPECT_GE(fitted, 40);
    EXPECT_EQ(0, far);
}

TEST(Subpix_CornerTypes, uncertain_fit_is_repeated_on_the_window_centred_at_it)
{
    // L-corners (sigma_f 1.5 px, noise 5) in 11 x 11 windows centred 2 px from the corner: on the
    // caller's window these fits converged 1.68 / 0.79 / 1.60 px off with position deviations of
    // 1.3 / 9.0 / 0.54 px (explained windows: the corner near the rim leaves the edges' directions
    // to few pixels). Repeated from there on the window centred at the fit (kRecentreDeviation),
    // they end within 0.3 px, and their covariance is the smaller one.
    const struct { double rotation, shear, x, y, direction; int seed; } scenes[] = {
        {-0.377, 86.09, 31.188, 32.857, 3.215, 1077}, {-1.856, 95.40, 31.482, 32.877, 2.512, 1125},
        {-1.518, 98.90, 31.813, 32.544, 1.384, 1287}};
    for (const auto& c : scenes)
    {
        CornerScene sc = CornerScene::lCorner();
        sc.psf = 1.5; sc.noise = 5; sc.rotation = c.rotation; sc.shearDeg = c.shear; sc.corner = Point2d(c.x, c.y);
        const Point2d t = sc.truth();
        const Mat img = sc.render(c.seed);
        const Point2f p0((float)(t.x + 2 * std::cos(c.direction)), (float)(t.y + 2 * std::sin(c.direction)));
        std::vector<Point2f> pts(1, p0);
        Mat res;
        cornerSubPixModelEx(img, pts, Size(5, 5), Size(-1, -1), kCrit, res);
        ASSERT_LT(res.at<double>(0, CORNER_COL_STATUS), CORNER_FAILED) << c.seed;
        EXPECT_EQ(CORNER_TYPE_L, res.at<double>(0, CORNER_COL_TYPE)) << c.seed;
        EXPECT_LT(cv::norm(Point2d(pts[0]) - t), 0.3) << c.seed;
        EXPECT_LT(std::sqrt(res.at<double>(0, CORNER_COL_COV_XX) + res.at<double>(0, CORNER_COL_COV_YY)), 0.35) << c.seed;
    }
}

TEST(Subpix_CornerTypes, sharp_corners_on_the_pixel_grid_reach_the_windows_minimum)
{
    // sharp corners (sigma_f 0.5 px) with their edges within 9 degrees of the pixel grid, strong
    // noise, 31 x 31 windows: on the coarse grid (every other pixel) such an edge falls between the
    // samples, and its stage sharpened the blur to 0.41 px with the corner 0.6 px off (a minimum of
    // the grid's cost, not of the window's: RMSE 22.2 where the window's minimum has 20.1, sigma_n
    // 20), CONVERGED. With the grid's blur kept above kCoarseMinSigma every fit stays within 4
    // of its own deviations and 0.4 px.
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    int fitted = 0, off = 0;
    for (int k = 0; k < 48; k++)
    {
        CornerScene sc = k % 2 ? CornerScene::lCorner() : CornerScene();
        sc.rotation = -0.1 + 0.2 * ((k * 7) % 12) / 11.0;
        sc.shearDeg = 87 + (k % 7);
        sc.psf = 0.5;
        sc.gMin = 60; sc.gMax = 195;
        sc.noise = 20;
        sc.corner = Point2d(31.1 + 0.13 * (k % 6), 32.2 + 0.11 * (k % 5));
        const Mat img = sc.render(300 + k);
        const Point2d t = sc.truth();
        Mat res;
        const Point2d e = refineOne(img, t + Point2d(0.8 * std::cos(2.1 * k), 0.8 * std::sin(1.3 * k)), 15, crit, res) - t;
        if (!isModelFit(res)) continue;
        fitted++;
        const double sd = std::sqrt(res.at<double>(0, CORNER_COL_COV_XX) + res.at<double>(0, CORNER_COL_COV_YY));
        const bool wrong = cv::norm(e) > 0.4 || cv::norm(e) > 4 * sd;
        off += wrong;
        EXPECT_FALSE(wrong) << "scene " << k << ": " << e << " px off, deviation " << sd << ", sigma "
                            << res.at<double>(0, CORNER_COL_SIGMA) << ", rmse " << res.at<double>(0, CORNER_COL_RMSE);
    }
    EXPECT_GE(fitted, 44);
    EXPECT_EQ(0, off);
}

TEST(Subpix_CornerTypes, strongly_blurred_L_corner_is_fitted_from_the_gradient_corner)
{
    // a wedge blurred by 3 px in an 11 x 11 window, the caller's corner up to 1 px off: around an
    // apex off the window's centre the orientations make one broad peak and the initial values fail
    // on the caller's window; the window centred at the gradient corner gives them, and the model
    // is fitted there (the gradient point itself was 0.6-0.8 px off in such trials)
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    int gradient = 0;
    double sm = 0, sg = 0;
    const int n = 60;
    for (int k = 0; k < n; k++)
    {
        CornerScene sc = CornerScene::lCorner();
        sc.rotation = 0.3 + 0.71 * k;
        sc.shearDeg = 55 + 9 * (k % 8);
        sc.psf = 3.0;
        sc.noise = 2;
        sc.corner = Point2d(31.2 + 0.13 * (k % 5), 32.4 + 0.1 * (k % 4));
        const Mat img = sc.render(300 + k);
        const Point2d t = sc.truth();
        const Point2f c0((float)(t.x + std::cos(2.1 * k)), (float)(t.y + std::sin(2.9 * k)));
        std::vector<Point2f> c(1, c0), g = c;
        Mat res;
        cornerSubPixModelEx(img, c, Size(5, 5), Size(-1, -1), crit, res);
        cornerSubPix(img, g, Size(5, 5), Size(-1, -1), crit);
        const int st = (int)res.at<double>(0, CORNER_COL_STATUS);
        ASSERT_LT(st, (int)CORNER_FAILED) << "trial " << k;
        gradient += st == CORNER_GRADIENT;
        // a model fit stays within maxShift (half the window, 2.5 px) of the caller's corner
        if (st != CORNER_GRADIENT)
        {
            EXPECT_LE(cv::norm(c[0] - c0), 2.5 + 1e-4) << "trial " << k;
        }
        sm += std::pow(cv::norm(Point2d(c[0]) - t), 2);
        sg += std::pow(cv::norm(Point2d(g[0]) - t), 2);
    }
    EXPECT_EQ(0, gradient);  // (3 of 60 without the fit from the gradient corner)
    EXPECT_LT(std::sqrt(sm / n), 0.7 * std::sqrt(sg / n));
}

TEST(Subpix_CornerTypes, other_structures_are_never_reported_as_model_fits)
{
    const Point2f p0(31.6f, 32.3f);
    struct Case { const char* name; Mat img; bool gradient; };
    const Case cases[] = {
        // T-junction: a dark upper half, two levels below split at x = 31.4
        {"T-junction", drawScene([](double x, double y) {
             const double top = blurredStep(31.8 - y, 1.2);
             return 40 * top + (1 - top) * (120 + 90 * blurredStep(x - 31.4, 1.2));
         }, 3), true},
        // a Gaussian blob
        {"blob", drawScene([](double x, double y) {
             return 60 + 150 * std::exp(-((x - 31.2) * (x - 31.2) + (y - 32.7) * (y - 32.7)) / (2 * 3.0 * 3.0));
         }, 3), true},
        // a single straight edge
        {"single edge", drawScene([](double x, double y) { return 50 + 150 * blurredStep(x - 31.6 + 0.3 * (y - 32), 1.5); }, 3), false},
        // no structure at all
        {"flat", drawScene([](double, double) { return 128.0; }, 0), false},
    };
    for (const Case& k : cases)
        for (int win : {5, 10})
        {
            const Refined r = refine(k.img, p0, Size(win, win));
            EXPECT_NE(CORNER_TYPE_X, r.type) << k.name << " " << win;
            EXPECT_NE(CORNER_TYPE_L, r.type) << k.name << " " << win;
            if (k.gradient)
            {
                // exactly cv::cornerSubPix's point (it keeps its own limit on the shift)
                EXPECT_EQ(CORNER_GRADIENT, r.status) << k.name << " " << win;
                EXPECT_EQ(cornerSubPixOne(k.img, p0, Size(win, win)), r.point) << k.name << " " << win;
                // with an explicit maxShift, a gradient point beyond it is no result
                CornerModelParams tight; tight.maxShift = 0.05;
                EXPECT_GE(refine(k.img, p0, Size(win, win), tight).status, CORNER_FAILED) << k.name << " " << win;
            }
            else if (r.status == CORNER_GRADIENT)  // a noisy edge: what cv::cornerSubPix does with it
                EXPECT_EQ(cornerSubPixOne(k.img, p0, Size(win, win)), r.point) << k.name << " " << win;
            else
                EXPECT_GE(r.status, CORNER_FAILED) << k.name << " " << win;
        }
    // a texture (smoothed noise): refined by the gradients or kept, never a model fit
    Mat tex(64, 64, CV_32F);
    RNG rng(11); rng.fill(tex, RNG::NORMAL, 128, 60);
    GaussianBlur(tex, tex, Size(0, 0), 2.0);
    Mat tex8; tex.convertTo(tex8, CV_8U);
    const Refined t = refine(tex8, p0, Size(10, 10));
    EXPECT_TRUE(t.status == CORNER_GRADIENT || t.status >= CORNER_FAILED) << t.status;
}

// an X-corner whose window holds its neighbours (squares of 12 px, window 31x31): refined by the
// model (in the central part of the window when the whole is not explained), within 0.1 px
TEST(Subpix_CornerTypes, neighbouring_corners_in_the_window_stay_refined)
{
    for (double rot : {0.2, 0.7})
    {
        CornerScene sc; sc.squarePx = 12; sc.noise = 2; sc.rotation = rot;
        const Point2d truth = sc.truth();
        const Refined r = refine(sc.render(), Point2f((float)truth.x + 0.7f, (float)truth.y - 0.5f), Size(15, 15));
        EXPECT_LT(r.status, CORNER_FAILED) << rot;
        EXPECT_EQ(CORNER_TYPE_X, r.type) << rot;
        EXPECT_LT(dist(Point2d(r.point), truth), 0.1) << rot;
    }
}

// the window's own noise level (column CORNER_COL_NOISE) is what the model check compares the
// RMSE with: within 20 % of the rendered noise
TEST(Subpix_CornerTypes, noise_level_of_the_window)
{
    for (double noise : {8.0, 16.0})
    {
        // a low contrast (gain 20), so that the residual is not below the contrast floor and the check needs the noise
        CornerScene sc; sc.noise = noise; sc.psf = 1.5; sc.gMin = 110; sc.gMax = 150;
        const Point2d truth = sc.truth();
        const Refined r = refine(sc.render(3), Point2f((float)truth.x + 0.4f, (float)truth.y + 0.4f), Size(12, 12));
        EXPECT_EQ(CORNER_TYPE_X, r.type);
        EXPECT_NEAR(noise, r.noise, 0.2 * noise);
        EXPECT_NEAR(noise, r.rmse, 0.2 * noise);
    }
}

// the planar-target renderer draws a chessboard pattern exactly as renderChessboard does, and the
// corners of a marker-like pattern where the cell grid puts them
TEST(Subpix_Render, planar_target_equals_chessboard_and_places_corners)
{
    CornerScene sc;
    Mat pattern(4, 4, CV_8U);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) pattern.at<uchar>(j, i) = (i + j) % 2 == 0 ? 0 : 255;
    Mat a, b;
    renderChessboard(a, Rect(0, 0, 64, 64), sc.camera(), noArray(), sc.rvec(), sc.tvec(), Size(4, 4), 1.0, 40, 210, 1.0, 8);
    renderPlanarTarget(b, Rect(0, 0, 64, 64), sc.camera(), noArray(), sc.rvec(), sc.tvec(), pattern, 1.0, 40, 210, 1.0, 8);
    EXPECT_EQ(0, cv::norm(a, b, NORM_INF));
    // a dark 3x3-cell square with a bright centre cell, cells of 1/3: its outer corner (0, 0) is an
    // L-corner at the position sc.truth() gives for node (0, 0) of a board of unit squares
    Mat ring(3, 3, CV_8U, Scalar(0));
    ring.at<uchar>(1, 1) = 255;
    CornerScene sl = CornerScene::lCorner();
    sl.squarePx = 60;
    Mat img, img8;
    renderPlanarTarget(img, Rect(0, 0, 64, 64), sl.camera(), noArray(), sl.rvec(), sl.tvec(), ring, 1.0 / 3, 40, 210, 1.0, 8);
    img.convertTo(img8, CV_8U);
    const Point2d truth = sl.truth();
    const Refined r = refine(img8, Point2f((float)truth.x + 0.5f, (float)truth.y - 0.5f), Size(8, 8));
    EXPECT_EQ(CORNER_TYPE_L, r.type);
    EXPECT_LT(dist(Point2d(r.point), truth), 0.02);
    EXPECT_THROW(renderPlanarTarget(img, Rect(0, 0, 64, 64), sl.camera(), noArray(), sl.rvec(), sl.tvec(), Mat(), 1.0, 40, 210, 1.0, 8),
                 cv::Exception);
}

// The smallest windows callers pass (5x5 and 7x7 at sigma 1.5: the flat parts of the quadrants
// hardly show): every corner of an X-corner board is an X-corner fit or cv::cornerSubPix's own
// point, none is fitted as a wedge, no model fit ends more than 0.5 px off, and the model's RMS
// error is below cv::cornerSubPix's.
TEST(Subpix_CornerTypes, smallest_windows_fit_board_corners_as_x)
{
    RNG rng(300);
    const subpix_scenes::BoardScene b = subpix_scenes::boardScene(Size(20, 15), 64, 1.5, 5, rng);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    for (int win : {2, 3})
    {
        std::vector<Point2f> m = b.init, g = b.init;
        Mat res;
        cornerSubPixModelEx(b.image, m, Size(win, win), Size(-1, -1), crit, res);
        cornerSubPix(b.image, g, Size(win, win), Size(-1, -1), crit);
        double em = 0, eg = 0;
        for (size_t i = 0; i < m.size(); i++)
        {
            const int st = (int)res.at<double>((int)i, CORNER_COL_STATUS), type = (int)res.at<double>((int)i, CORNER_COL_TYPE);
            const double e = cv::norm(m[i] - b.truth[i]);
            EXPECT_NE(type, (int)CORNER_TYPE_L) << "win " << win << ", corner " << i;
            if (st < CORNER_FAILED && st != CORNER_GRADIENT)
            {
                EXPECT_LT(e, 0.5) << "win " << win << ", corner " << i;
            }
            const double eg1 = cv::norm(g[i] - b.truth[i]);
            em += e * e; eg += eg1 * eg1;
        }
        EXPECT_LT(em, eg) << "win " << win;
    }
}

TEST(Subpix_CornerTypes, bad_corner_type_throws)
{
    CornerScene sc;
    std::vector<Point2f> c(1, Point2f(31, 32));
    Mat res;
    CornerModelParams prm; prm.cornerType = 2;
    EXPECT_THROW(cornerSubPixModelEx(sc.render(), c, Size(5, 5), Size(-1, -1), kCrit, res, prm), cv::Exception);
}

}} // namespace

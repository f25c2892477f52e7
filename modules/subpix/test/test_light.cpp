// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Corners under real light: illumination planes (CornerModelParams::illumination) and clipped pixels
// (CornerModelParams::censorClipped).
#include "test_precomp.hpp"

namespace opencv_test { namespace {
using namespace subpix_test;

static const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

//! the scene of trial k: an X-corner turned and sheared differently each time, 31 x 31 window
static CornerScene lightScene(int k)
{
    CornerScene sc;
    sc.rotation = 0.2 + 0.37 * k;
    sc.shearDeg = 70 + 7 * (k % 6);
    sc.psf = 1.5;
    sc.noise = 2;
    sc.corner = Point2d(31.3 + 0.07 * k, 32.6 - 0.05 * k);
    return sc;
}

//! the render plus an additive ramp (ku, kv gray levels per px) and a gain falloff (gray level x (1
//! + e . (x - corner))) about the true corner, noise, 8 bits
static Mat litRender(const CornerScene& sc, Vec2d ramp, Vec2d falloff, uint64 seed)
{
    Mat f = sc.renderFloat();
    const Point2d c = sc.truth();
    for (int y = 0; y < f.rows; y++)
        for (int x = 0; x < f.cols; x++)
        {
            float& g = f.at<float>(y, x);
            const double dx = x - c.x, dy = y - c.y;
            g = (float)(g * (1 + falloff[0] * dx + falloff[1] * dy) + ramp[0] * dx + ramp[1] * dy);
        }
    Mat n(f.size(), CV_32F);
    RNG rng(seed);
    rng.fill(n, RNG::NORMAL, 0, sc.noise);
    f += n;
    Mat out;
    f.convertTo(out, CV_8U);
    return out;
}

struct LightRun { double rms = 0; int failed = 0; std::vector<Mat> results; };

static LightRun runLight(Vec2d ramp, Vec2d falloff, int illumination, int trials = 8)
{
    LightRun r;
    double s2 = 0;
    for (int k = 0; k < trials; k++)
    {
        const CornerScene sc = lightScene(k);
        const Point2d truth = sc.truth();
        std::vector<Point2f> c(1, Point2f((float)truth.x + 0.7f, (float)truth.y - 0.5f));
        CornerModelParams prm;
        prm.illumination = illumination;
        Mat res;
        cornerSubPixModelEx(litRender(sc, ramp, falloff, 100 + k), c, Size(15, 15), Size(-1, -1), kCrit, res, prm);
        if (res.at<double>(0, CORNER_COL_STATUS) >= CORNER_FAILED) r.failed++;
        const double e = dist(Point2d(c[0]), truth);
        s2 += e * e;
        r.results.push_back(res);
    }
    r.rms = std::sqrt(s2 / trials);
    return r;
}

// an additive ramp of 1.5 gray levels per px (27 % of the contrast per 31 px): the paper's model
// is biased by a tenth of a pixel, the default call frees the offset plane and measures its slope
TEST(Subpix_Light, additive_ramp_is_fitted)
{
    const Vec2d ramp(1.2, -0.9);
    const LightRun uniform = runLight(ramp, Vec2d(0, 0), CORNER_LIGHT_UNIFORM);
    const LightRun def = runLight(ramp, Vec2d(0, 0), CORNER_LIGHT_AUTO);
    EXPECT_EQ(0, def.failed);
    EXPECT_LT(def.rms, 0.02);
    EXPECT_GT(uniform.rms, 3 * def.rms) << "the ramp no longer biases the paper's model: the test shows nothing";
    for (const Mat& res : def.results)
    {
        EXPECT_NEAR(ramp[0], res.at<double>(0, CORNER_COL_OFFSET_U), 0.15);
        EXPECT_NEAR(ramp[1], res.at<double>(0, CORNER_COL_OFFSET_V), 0.15);
    }
}

// vignetting: the gray levels x (1 +- 0.6 % per px), about 19 % per 31 px
TEST(Subpix_Light, falloff_is_fitted)
{
    const Vec2d falloff(0.005, 0.0035);
    const LightRun uniform = runLight(Vec2d(0, 0), falloff, CORNER_LIGHT_UNIFORM);
    const LightRun def = runLight(Vec2d(0, 0), falloff, CORNER_LIGHT_AUTO);
    EXPECT_EQ(0, def.failed);
    EXPECT_LT(def.rms, 0.02);
    EXPECT_GT(uniform.rms, 3 * def.rms);
    // the gain plane's slope is the gain times the falloff (lambda = 85 at the corner)
    for (const Mat& res : def.results)
    {
        const double lambda = res.at<double>(0, CORNER_COL_GAIN);
        EXPECT_NEAR(falloff[0] * lambda, res.at<double>(0, CORNER_COL_GAIN_U), 0.15);
        EXPECT_NEAR(falloff[1] * lambda, res.at<double>(0, CORNER_COL_GAIN_V), 0.15);
    }
}

// even light: the planes stay out of the fit (the score test at p = 0.01) and the corner is where
// the paper's model puts it
TEST(Subpix_Light, even_light_keeps_the_paper_model)
{
    const LightRun uniform = runLight(Vec2d(0, 0), Vec2d(0, 0), CORNER_LIGHT_UNIFORM, 12);
    const LightRun def = runLight(Vec2d(0, 0), Vec2d(0, 0), CORNER_LIGHT_AUTO, 12);
    int freed = 0;
    for (const Mat& res : def.results)
        freed += res.at<double>(0, CORNER_COL_OFFSET_U) != 0 || res.at<double>(0, CORNER_COL_GAIN_U) != 0;
    EXPECT_LE(freed, 1);
    EXPECT_LT(def.rms, 1.1 * uniform.rms);
    // CORNER_LIGHT_PLANES frees them always: still refined, slopes near 0
    const LightRun planes = runLight(Vec2d(0, 0), Vec2d(0, 0), CORNER_LIGHT_PLANES, 12);
    EXPECT_EQ(0, planes.failed);
    EXPECT_LT(planes.rms, 0.03);
    for (const Mat& res : planes.results)
        EXPECT_LT(std::abs(res.at<double>(0, CORNER_COL_OFFSET_U)), 0.2);
}

// an overexposed board: the bright squares at 340 gray levels, clipped at 255; the clipped pixels
// are censored (left out of the fit)
TEST(Subpix_Light, clipped_highlights_are_censored)
{
    double s2[2] = {0, 0};
    const int trials = 8;
    for (int k = 0; k < trials; k++)
    {
        CornerScene sc = lightScene(k);
        sc.gMax = 340;
        const Mat img = sc.render(200 + k);
        const Point2d truth = sc.truth();
        for (int censor = 0; censor < 2; censor++)
        {
            std::vector<Point2f> c(1, Point2f((float)truth.x - 0.6f, (float)truth.y + 0.8f));
            CornerModelParams prm;
            prm.censorClipped = censor == 1;
            Mat res;
            cornerSubPixModelEx(img, c, Size(15, 15), Size(-1, -1), kCrit, res, prm);
            EXPECT_LT(res.at<double>(0, CORNER_COL_STATUS), CORNER_FAILED) << "trial " << k << " censor " << censor;
            const double e = dist(Point2d(c[0]), truth);
            s2[censor] += e * e;
            if (censor)  // the model's bright level is the true one, beyond the clipping level
            {
                EXPECT_NEAR(0.5 * (340 - 40), res.at<double>(0, CORNER_COL_GAIN), 15) << "trial " << k;
            }
        }
    }
    const double without = std::sqrt(s2[0] / trials), with = std::sqrt(s2[1] / trials);
    EXPECT_LT(with, 0.02);
    EXPECT_GT(without, 1.5 * with);
    // a 16-bit image: censored at its limit, 65535
    CornerScene sc = lightScene(1);
    sc.gMax = 340 * 257; sc.gMin = 40 * 257; sc.depth = CV_16U; sc.noise = 2 * 257;
    const Mat img16 = sc.render(7);  // saturated at 65535
    std::vector<Point2f> c(1, Point2f((float)sc.truth().x + 0.5f, (float)sc.truth().y));
    Mat res;
    cornerSubPixModelEx(img16, c, Size(15, 15), Size(-1, -1), kCrit, res);
    EXPECT_LT(dist(Point2d(c[0]), sc.truth()), 0.03);
    EXPECT_NEAR(0.5 * (340 - 40) * 257, res.at<double>(0, CORNER_COL_GAIN), 15 * 257);
}

// a marker's outer corners (L-corners) on an overexposed ground, 400 and 600 for a 255 clip: three
// quarters of the window read 255. Three things had each left corners 1.3-2.3 px off with status
// CONVERGED and a position deviation of 0.03-0.07 px: too few pixels left uncensored to censor any
// (fitted as read), a Tobit minimum at the levels as read (the bright level at the clip), and the
// model check's level and range tests, which compared a level beyond the clip with the 255 the
// window reads. Every corner the window fit refines is within 0.35 px now (its deviation ~0.1-0.4 px);
// at a ground of 1000 (the edges' lower fifth left) within 4 of its own deviations (0.2-0.4 px),
// and at winSize 7 within 4 of them at every ground
TEST(Subpix_Light, overexposed_ground_of_a_marker)
{
    for (int win : {7, 11})
    for (double ground : {400.0, 600.0, 1000.0})
    {
        int modelFits = 0;
        for (int k = 0; k < 4; k++)
        {
            MarkerScene ms(7 + k);
            ms.sc.noise = 2; ms.sc.gMax = ground; ms.sc.rotation = 0.3 + 0.02 * k; ms.sc.corner += Point2d(0.37 * k, 0.23 * k);
            const Mat img = ms.render(20 + k);
            const std::vector<Point2d> t = ms.truth();
            std::vector<Point2f> c = ms.start(1.0, 30 + k);
            Mat res;
            cornerSubPixModelEx(img, c, Size(win, win), Size(-1, -1), kCrit, res);
            for (int i = 0; i < 4; i++)
            {
                if (!isModelFit(res, i)) continue;
                modelFits++;
                const double e = dist(Point2d(c[i]), t[i]);
                const double sd = std::sqrt(res.at<double>(i, CORNER_COL_COV_XX) + res.at<double>(i, CORNER_COL_COV_YY));
                // (at winSize 7 the deviation grows with the clipped share: an honest one, within 4 of
                // it; ground 1000, marker 3, corner 0 was 1.86 px off at 0.29 px, a minimum of lower
                // gain and blur passed by the residual floor, RMSE 2.3x the noise: now fitted again
                // from the raised start)
                EXPECT_LT(e, win == 11 && ground < 1000 ? 0.35 : 4 * sd)
                    << "winSize " << win << " ground " << ground << " marker " << k << " corner " << i;
                EXPECT_GT(res.at<double>(i, CORNER_COL_RMSE), 1.0);  // (the noise is 2)
            }
        }
        EXPECT_GE(modelFits, 14) << "winSize " << win << " ground " << ground;  // (16 now; 15 at 7, 1000)
    }
}

// a marker's outer corners on grounds of 4x and 10x the clip, 16x16 supersampling (at 8x8 the render's
// staircase leaves 0.1-0.2 % of the contrast, which an edge seen in the tail of its step turns into
// 0.13 px without noise), 20 noise draws per scene: a clipped side's edges seen in their tail only
// leave a ridge of gain, blur and position, which the deviation must show (ridgeDeviation). Of the
// model fits at most 1 beyond 3 of their deviations (a Gaussian error: 0.3 % at worst, 1.1 of 368);
// with the covariance at the minimum only, 4
TEST(Subpix_Light, clipped_edge_deviation_covers_the_ridge)
{
    int fits = 0, beyond = 0;
    for (double ground : {1000.0, 2500.0})
        for (int k = 0; k < 4; k++)
        {
            MarkerScene ms(7 + k);
            ms.sc.gMin = 30; ms.sc.gMax = ground; ms.sc.supersample = 16;
            ms.sc.rotation = 0.3 + 0.41 * k; ms.sc.corner += Point2d(0.37 * k, 0.23 * k);
            const Mat f = ms.renderFloat();
            const std::vector<Point2d> t = ms.truth();
            for (int d = 0; d < 20; d++)
            {
                Mat n(f.size(), CV_32F), img;
                RNG rng(1000 * k + d);
                rng.fill(n, RNG::NORMAL, 0, 2.0);
                Mat(f + n).convertTo(img, CV_8U);
                std::vector<Point2f> c = ms.start(1.0, 30 + d);
                Mat res;
                cornerSubPixModelEx(img, c, Size(7, 7), Size(-1, -1), kCrit, res);
                for (int i = 0; i < 4; i++)
                {
                    if (!isModelFit(res, i))
                        continue;
                    fits++;
                    const double e = dist(Point2d(c[i]), t[i]);
                    const double sd = std::sqrt(res.at<double>(i, CORNER_COL_COV_XX) + res.at<double>(i, CORNER_COL_COV_YY));
                    EXPECT_TRUE(e < 0.5 || e < 5 * sd) << "ground " << ground << " scene " << k << " draw " << d << " corner " << i
                                                       << ": " << e << " px off, deviation " << sd;
                    beyond += e > 3 * sd;
                }
            }
        }
    EXPECT_GE(fits, 300);
    EXPECT_LE(beyond, 1) << "of " << fits << " model fits";  // (0 of 368 now)
}

// a dark square's corner on a ground of 400 and 600 (clipped at 255), 11 x 11 windows: three of the
// scenes below (k 83, 138, 277) were fitted as X-corners CONVERGED 1.4-2.5 px off (deviations
// 0.04-0.13 px), the second dark quadrant put on the clipped ground at the window's rim, where the
// window reads only the clip. Every model fit is an L-corner within 0.5 px or 4 of its deviations
TEST(Subpix_Light, clipped_L_corner_is_not_an_X_corner)
{
    std::vector<int> scenes;
    for (int k = 0; k < 40; k++) scenes.push_back(k);
    for (int k : {83, 138, 277}) scenes.push_back(k);
    for (double ground : {400.0, 600.0})
    {
        int lFits = 0;
        for (int k : scenes)
        {
            CornerScene sc = CornerScene::lCorner();
            sc.gMin = 30; sc.gMax = ground; sc.psf = 1.5; sc.noise = 2;
            sc.rotation = 0.1 + 0.37 * k; sc.shearDeg = 60 + 7 * (k % 9);
            sc.corner = Point2d(31.3 + 0.13 * (k % 5), 32.6 - 0.11 * (k % 4));
            const Mat img = sc.render(500 + k);
            const Point2d t = sc.truth();
            RNG rng(900 + k);
            const Point2f start((float)(t.x + rng.uniform(-1.0, 1.0)), (float)(t.y + rng.uniform(-1.0, 1.0)));
            Mat res;
            const Point2d c = refineOne(img, Point2d(start), 5, kCrit, res);
            if (!isModelFit(res)) continue;
            const int type = (int)res.at<double>(0, CORNER_COL_TYPE);
            EXPECT_EQ(CORNER_TYPE_L, type) << "ground " << ground << " scene " << k;
            lFits += type == CORNER_TYPE_L;
            const double e = dist(c, t);
            const double sd = std::sqrt(res.at<double>(0, CORNER_COL_COV_XX) + res.at<double>(0, CORNER_COL_COV_YY));
            EXPECT_TRUE(e < 0.5 || e < 4 * sd) << "ground " << ground << " scene " << k << ": " << e << " px off, deviation " << sd;
        }
        EXPECT_GE(lFits, 20) << "ground " << ground;
    }
}

// levels within the noise's reach of the limits (dark 2, bright 253, noise 5 gray levels): a third
// of the pixels read 0 or 255. They are censored observations (a Tobit likelihood): the fitted
// levels are the true ones; fitting them as data pulls both levels towards the middle (the
// clipped noise's mean: the gain by 1.0 gray levels here)
TEST(Subpix_Light, noise_at_the_limits_is_censored)
{
    const int trials = 8;
    double gain[2] = {0, 0}, offset[2] = {0, 0}, s2[2] = {0, 0};
    for (int k = 0; k < trials; k++)
    {
        CornerScene sc = lightScene(k);
        sc.gMin = 2; sc.gMax = 253; sc.noise = 5;
        const Mat img = sc.render(300 + k);
        for (int censor = 0; censor < 2; censor++)
        {
            std::vector<Point2f> c(1, Point2f((float)sc.truth().x + 0.4f, (float)sc.truth().y + 0.6f));
            CornerModelParams prm;
            prm.censorClipped = censor == 1;
            Mat res;
            cornerSubPixModelEx(img, c, Size(15, 15), Size(-1, -1), kCrit, res, prm);
            ASSERT_LT(res.at<double>(0, CORNER_COL_STATUS), CORNER_FAILED) << "trial " << k << " censor " << censor;
            gain[censor] += res.at<double>(0, CORNER_COL_GAIN) / trials;
            offset[censor] += res.at<double>(0, CORNER_COL_OFFSET) / trials;
            const double e = dist(Point2d(c[0]), sc.truth());
            s2[censor] += e * e / trials;
        }
    }
    const double trueGain = 0.5 * (253 - 2), trueOffset = 0.5 * (253 + 2);
    EXPECT_NEAR(trueGain, gain[1], 0.5);
    EXPECT_NEAR(trueOffset, offset[1], 0.5);
    EXPECT_GT(trueGain - gain[0], 0.6);  // the clipped noise as data: levels pulled inwards (by 1.0)
    EXPECT_LT(std::sqrt(s2[1]), 0.05);
    EXPECT_LT(std::sqrt(s2[1]), 1.2 * std::sqrt(s2[0]));  // the position no worse for it
}

}} // namespace

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"

namespace opencv_test { namespace {
using namespace subpix_test;

static const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

static int statusOf(const Mat& res, int i = 0) { return (int)res.at<double>(i, CORNER_COL_STATUS); }

TEST(Subpix_CornerSubPixModel, recovers_noise_free_corner)
{
    for (int model : {CORNER_MODEL_EXACT, CORNER_MODEL_TANH})
    {
        CornerScene sc;
        const Point2d truth = sc.truth();
        std::vector<Point2f> c(1, Point2f((float)truth.x + 0.8f, (float)truth.y - 0.6f));
        Mat res;
        CornerModelParams prm; prm.model = model;
        cornerSubPixModelEx(sc.render(), c, Size(10, 10), Size(-1, -1), kCrit, res, prm);
        EXPECT_EQ(CORNER_CONVERGED, statusOf(res));
        EXPECT_LT(dist(Point2d(c[0]), truth), 0.01) << "model " << model;
        EXPECT_NEAR(85, res.at<double>(0, CORNER_COL_GAIN), 1.0);
        EXPECT_NEAR(125, res.at<double>(0, CORNER_COL_OFFSET), 1.0);
        // fitted sigma includes the pixel box: sqrt(1 + 1/12)
        EXPECT_NEAR(std::sqrt(1 + 1.0 / 12), res.at<double>(0, CORNER_COL_SIGMA), 0.03);
        EXPECT_NEAR(0.3, res.at<double>(0, CORNER_COL_ALPHA), 0.01);
        EXPECT_NEAR(0.3 + CV_PI / 2, res.at<double>(0, CORNER_COL_BETA), 0.01);
    }
}

// the starting blur (estimated from the gradients by default, or given) changes the path of the
// fit, not its optimum; the final step on all pixels lands on the same corner
TEST(Subpix_CornerSubPixModel, same_optimum_from_any_starting_blur)
{
    for (double psf : {0.6, 1.5, 3.0})
    {
        CornerScene sc;
        sc.psf = psf; sc.noise = 3; sc.size = Size(80, 80); sc.corner = Point2d(40.2, 39.7); sc.squarePx = 50;
        const Mat img = sc.render();
        const Point2d truth = sc.truth();
        Point2d ref; double refSigma = 0;
        for (double s0 : {0.0, 1.0, 2.5})
        {
            std::vector<Point2f> c(1, Point2f((float)truth.x + 0.7f, (float)truth.y + 0.5f));
            CornerModelParams prm; prm.initialSigma = s0;
            Mat res;
            cornerSubPixModelEx(img, c, Size(15, 15), Size(-1, -1), kCrit, res, prm);
            ASSERT_LT(statusOf(res), (int)CORNER_FAILED) << "psf " << psf << " initialSigma " << s0;
            if (s0 == 0.0) { ref = Point2d(c[0]); refSigma = res.at<double>(0, CORNER_COL_SIGMA); continue; }
            EXPECT_LT(dist(Point2d(c[0]), ref), 2e-3) << "psf " << psf << " initialSigma " << s0;
            EXPECT_NEAR(refSigma, res.at<double>(0, CORNER_COL_SIGMA), 2e-3) << "psf " << psf;
        }
        EXPECT_NEAR(std::sqrt(psf * psf + 1.0 / 12), refSigma, 0.1) << "psf " << psf;
        EXPECT_LT(dist(ref, truth), 0.05) << "psf " << psf;
    }
}

// in a 7x7 window the gray levels far from the edges still show the blur: the initial gain and blur
// come from each other, and one Gauss-Newton step from them lands near both (on the board of
// subpix_bench speed at winSize 3, 0.98x the blur and 0.92x the gain on average; from the levels'
// regression alone 0.57x and 0.49x)
TEST(Subpix_CornerSubPixModel, small_window_starts_at_the_gain_and_blur)
{
    CornerScene sc;
    sc.psf = 1.5; sc.noise = 2; sc.size = Size(80, 80); sc.corner = Point2d(40.2, 39.7); sc.squarePx = 50;
    const Mat img = sc.render();
    const double sigma = std::sqrt(sc.psf * sc.psf + 1.0 / 12), gain = 0.5 * (sc.gMax - sc.gMin);
    for (Point2f d : {Point2f(0.4f, -0.3f), Point2f(-0.6f, 0.5f), Point2f(0.f, 0.7f)})
    {
        std::vector<Point2f> c(1, Point2f(sc.truth()) + d);
        Mat res;
        cornerSubPixModelEx(img, c, Size(3, 3), Size(-1, -1), TermCriteria(TermCriteria::COUNT, 1, 0), res);
        ASSERT_LT(statusOf(res), (int)CORNER_FAILED);
        EXPECT_NEAR(sigma, res.at<double>(0, CORNER_COL_SIGMA), 0.12 * sigma);
        EXPECT_NEAR(gain, std::abs(res.at<double>(0, CORNER_COL_GAIN)), 0.2 * gain);
    }
}

// from up to 2 px off, for image shears 30..150 degrees and any rotation
TEST(Subpix_CornerSubPixModel, converges_for_shear_30_to_150_from_2px)
{
    RNG rng(2024);
    int lowShear = 0, highShear = 0, cases = 0;
    for (double skewShear = 20; skewShear <= 160; skewShear += 10)
        for (int k = 0; k < 8; k++)
        {
            CornerScene sc;
            sc.shearDeg = skewShear; sc.rotation = rng.uniform(0.0, CV_PI); sc.noise = 2; sc.psf = rng.uniform(0.5, 2.5);
            sc.squarePx = 60; sc.size = Size(90, 90); sc.corner = Point2d(45.2, 44.7);
            const double shear = sc.actualShearDeg();
            if (shear < 30 || shear > 150) continue;
            cases++; lowShear += shear < 40; highShear += shear > 140;
            const Point2d truth = sc.truth();
            const double ang = rng.uniform(0.0, 2 * CV_PI);
            std::vector<Point2f> c(1, Point2f((float)(truth.x + 2 * std::cos(ang)), (float)(truth.y + 2 * std::sin(ang))));
            Mat res;
            cornerSubPixModelEx(sc.render(k + 1), c, Size(15, 15), Size(-1, -1), kCrit, res);
            EXPECT_LT(statusOf(res), CORNER_FAILED) << "shear " << shear;
            EXPECT_LT(dist(Point2d(c[0]), truth), 0.1) << "shear " << shear << " psf " << sc.psf;
        }
    EXPECT_GE(cases, 60);
    EXPECT_GE(lowShear, 3);   // the extremes were exercised
    EXPECT_GE(highShear, 3);
}

// fixed seeded set: the model fit is several times more accurate than cv::cornerSubPix
TEST(Subpix_CornerSubPixModel, beats_cornerSubPix_on_seeded_renders)
{
    RNG rng(7);
    double e2Model = 0, e2Csp = 0;
    const int n = 40;
    for (int k = 0; k < n; k++)
    {
        CornerScene sc;
        sc.rotation = rng.uniform(0.0, CV_PI); sc.shearDeg = rng.uniform(60.0, 120.0);
        sc.psf = 1.5; sc.noise = 5; sc.squarePx = 60; sc.size = Size(90, 90); sc.corner = Point2d(45.4, 44.1);
        const Point2d truth = sc.truth();
        const Mat img = sc.render(100 + k);
        std::vector<Point2f> c0(1, Point2f((float)truth.x + rng.uniform(-1.f, 1.f), (float)truth.y + rng.uniform(-1.f, 1.f)));
        std::vector<Point2f> cm = c0, cs = c0;
        cornerSubPixModel(img, cm, Size(15, 15), Size(-1, -1), kCrit);
        cornerSubPix(img, cs, Size(15, 15), Size(-1, -1), kCrit);
        e2Model += std::pow(dist(Point2d(cm[0]), truth), 2);
        e2Csp += std::pow(dist(Point2d(cs[0]), truth), 2);
    }
    const double rmsModel = std::sqrt(e2Model / n), rmsCsp = std::sqrt(e2Csp / n);
    EXPECT_LT(rmsModel, 0.5 * rmsCsp) << "model " << rmsModel << " cornerSubPix " << rmsCsp;
    EXPECT_LT(rmsModel, 0.03);
}

// the covariance reported is that of the actual scatter (within the sampling error of 60 trials)
TEST(Subpix_CornerSubPixModel, covariance_predicts_scatter)
{
    CornerScene sc;
    sc.psf = 1.2; sc.noise = 6; sc.squarePx = 60; sc.size = Size(90, 90); sc.corner = Point2d(45.4, 44.1);
    const Point2d truth = sc.truth();
    double e2 = 0, var = 0;
    const int n = 60;
    for (int k = 0; k < n; k++)
    {
        std::vector<Point2f> c(1, Point2f((float)truth.x + 0.3f, (float)truth.y - 0.4f));
        Mat res;
        cornerSubPixModelEx(sc.render(500 + k), c, Size(15, 15), Size(-1, -1), kCrit, res);
        e2 += std::pow(dist(Point2d(c[0]), truth), 2);
        var += res.at<double>(0, CORNER_COL_COV_XX) + res.at<double>(0, CORNER_COL_COV_YY);
    }
    const double ratio = std::sqrt(e2 / var);
    EXPECT_GT(ratio, 0.75); EXPECT_LT(ratio, 1.3);
}

// the mean whitened error d^2 = e^T C^-1 e of the reported covariance C (2 when C is right) over
// seeded renders of the Sec. 4.1 corner (sigma_f 1.5 px, noise 5, 31 x 31 window), the noise white
// or correlated between neighbouring pixels by a colour sensor's demosaicing: a BGGR mosaic with its
// own noise per pixel, cv::cvtColor's demosaicing, white balance, gray (without the residual's
// correlation the demosaiced corners' mean was 8.8: doc/results/coverage.md), or by in-camera
// sharpening (unsharp mask g + 0.8 (g - G_1px * g) on the 8-bit image; the dark level 10, so that the
// overshoot clips at 0 and the window has a censored level), or by JPEG (quality 75, whose
// correlation reaches across its 8x8 blocks)
enum CameraNoise { NOISE_WHITE, NOISE_DEMOSAICED, NOISE_SHARPENED, NOISE_JPEG };
static double meanWhitenedError(CameraNoise kind, int trials)
{
    double d2 = 0;
    int n = 0;
    RNG rng(2718);
    for (int k = 0; k < trials; k++)
    {
        CornerScene sc;
        sc.psf = 1.5; sc.squarePx = 40; sc.size = Size(72, 72);
        sc.corner = Point2d(35.5 + rng.uniform(0.0, 1.0), 35.5 + rng.uniform(0.0, 1.0));
        sc.rotation = rng.uniform(0.0, CV_PI / 2);
        if (kind == NOISE_SHARPENED) sc.gMin = 10;
        if (kind == NOISE_JPEG) { sc.gMin = 20; sc.gMax = 235; sc.shearDeg = rng.uniform(60.0, 120.0); }
        const Mat f = sc.renderFloat();
        Mat noise(f.size(), CV_32F), img;
        rng.fill(noise, RNG::NORMAL, 0, 5);
        if (kind != NOISE_DEMOSAICED) Mat(f + noise).convertTo(img, CV_8U);
        if (kind == NOISE_SHARPENED)
        {
            Mat g, blurred;
            img.convertTo(g, CV_32F);
            GaussianBlur(g, blurred, Size(0, 0), 1.0);
            Mat(g + 0.8 * (g - blurred)).convertTo(img, CV_8U);
        }
        if (kind == NOISE_DEMOSAICED)
        {
            const double sens[3] = {0.6, 1.0, 0.75};  // B, G, R of a gray scene
            Mat raw(f.size(), CV_8U), bgr;
            for (int y = 0; y < f.rows; y++)
                for (int x = 0; x < f.cols; x++)
                {
                    const int ch = (y % 2 == 0 && x % 2 == 0) ? 0 : (y % 2 == 1 && x % 2 == 1) ? 2 : 1;
                    raw.at<uchar>(y, x) = saturate_cast<uchar>(f.at<float>(y, x) * sens[ch] + noise.at<float>(y, x));
                }
            cvtColor(raw, bgr, COLOR_BayerRG2BGR);  // (OpenCV's code for BGGR)
            img.create(f.size(), CV_8U);
            for (int y = 0; y < f.rows; y++)
                for (int x = 0; x < f.cols; x++)
                {
                    const Vec3b p = bgr.at<Vec3b>(y, x);
                    img.at<uchar>(y, x) = saturate_cast<uchar>(0.114 * p[0] / sens[0] + 0.587 * p[1] / sens[1] + 0.299 * p[2] / sens[2]);
                }
        }
        if (kind == NOISE_JPEG)
        {
            std::vector<uchar> buf;
            imencode(".jpg", img, buf, {IMWRITE_JPEG_QUALITY, 75});
            img = imdecode(buf, IMREAD_GRAYSCALE);
        }
        const Point2d truth = sc.truth();
        std::vector<Point2f> c(1, Point2f((float)truth.x + 0.4f, (float)truth.y - 0.3f));
        Mat res;
        CornerModelParams prm;
        prm.correlatedNoise = true;
        cornerSubPixModelEx(img, c, Size(15, 15), Size(-1, -1), kCrit, res, prm);
        if (statusOf(res) >= CORNER_FAILED) continue;
        const double a = res.at<double>(0, CORNER_COL_COV_XX), b = res.at<double>(0, CORNER_COL_COV_XY),
                     cc = res.at<double>(0, CORNER_COL_COV_YY), det = a * cc - b * b;
        const double ex = c[0].x - truth.x, ey = c[0].y - truth.y;
        d2 += (cc * ex * ex - 2 * b * ex * ey + a * ey * ey) / det;
        n++;
    }
    EXPECT_EQ(trials, n);
    return d2 / std::max(n, 1);
}

TEST(Subpix_CornerSubPixModel, covariance_holds_under_white_demosaiced_sharpened_and_jpeg_noise)
{
    // 300 trials: the mean of chi^2_2 has a standard deviation of 0.12 there
    const double white = meanWhitenedError(NOISE_WHITE, 300), demosaiced = meanWhitenedError(NOISE_DEMOSAICED, 300),
                 sharpened = meanWhitenedError(NOISE_SHARPENED, 300), jpeg = meanWhitenedError(NOISE_JPEG, 300);
    std::cout << "mean d^2: white noise " << white << ", demosaiced " << demosaiced << ", sharpened " << sharpened
              << ", JPEG 75 " << jpeg << std::endl;
    // the target band 2 +- 15 % (demosaiced: 2.33 with the residual's plain autocorrelation, 2.00 with
    // the fit's projection taken out, 1.82 with the truncation and sampling terms; sharpened: 1.17
    // with the truncated readings in the moments, 1.99 without them)
    EXPECT_GT(white, 1.7); EXPECT_LT(white, 2.3);
    EXPECT_GT(demosaiced, 1.7); EXPECT_LT(demosaiced, 2.3);
    EXPECT_GT(sharpened, 1.7); EXPECT_LT(sharpened, 2.3);
    // (JPEG 75: 2.45 with kNoiseLag = 2, the correlation across its 8x8 blocks left out; the scene's
    // contrast and angles as in doc/results/coverage.md, where the means were 2.41 and 2.21)
    EXPECT_GT(jpeg, 1.7); EXPECT_LT(jpeg, 2.3);
}

TEST(Subpix_CornerSubPixModel, image_types_and_channels)
{
    CornerScene sc; sc.noise = 1;
    const Point2d truth = sc.truth();
    const Mat base = sc.render();  // 8U
    for (int depth : {CV_8U, CV_16U, CV_32F, CV_64F})
        for (int cn : {1, 3, 4})
        {
            Mat img;
            const double scale = depth == CV_16U ? 257.0 : depth == CV_8U ? 1.0 : 1.0 / 255;
            base.convertTo(img, depth, scale);
            if (cn > 1) { std::vector<Mat> ch(cn, img); merge(ch, img); }
            std::vector<Point2f> c(1, Point2f((float)truth.x + 0.5f, (float)truth.y + 0.5f));
            Mat res;
            cornerSubPixModelEx(img, c, Size(10, 10), Size(-1, -1), kCrit, res);
            EXPECT_EQ(CORNER_CONVERGED, statusOf(res)) << depth << " " << cn;
            EXPECT_LT(dist(Point2d(c[0]), truth), 0.02) << depth << " " << cn;
        }
}

TEST(Subpix_CornerSubPixModel, corner_containers)
{
    CornerScene sc;
    const Mat img = sc.render();
    const Point2d truth = sc.truth();
    const Point2f p0((float)truth.x + 0.6f, (float)truth.y - 0.4f);
    std::vector<Point2f> v(2, p0);
    cornerSubPixModel(img, v, Size(10, 10), Size(-1, -1), kCrit);
    Mat m32(2, 1, CV_32FC2, Scalar(p0.x, p0.y)), m32t(1, 2, CV_32FC2, Scalar(p0.x, p0.y));
    Mat m64(2, 1, CV_64FC2, Scalar(p0.x, p0.y));
    cornerSubPixModel(img, m32, Size(10, 10), Size(-1, -1), kCrit);
    cornerSubPixModel(img, m32t, Size(10, 10), Size(-1, -1), kCrit);
    cornerSubPixModel(img, m64, Size(10, 10), Size(-1, -1), kCrit);
    for (int i = 0; i < 2; i++)
    {
        EXPECT_LT(dist(Point2d(v[i]), truth), 0.01);
        EXPECT_EQ(v[i], m32.at<Point2f>(i));
        EXPECT_EQ(v[i], m32t.at<Point2f>(i));
        EXPECT_NEAR(v[i].x, m64.at<Point2d>(i).x, 1e-4);
        EXPECT_NEAR(v[i].y, m64.at<Point2d>(i).y, 1e-4);
    }
}

// zeroZone leaves the centre out; the fit still works from the rest of the window
TEST(Subpix_CornerSubPixModel, zero_zone)
{
    CornerScene sc; sc.noise = 1;
    const Point2d truth = sc.truth();
    std::vector<Point2f> c(1, Point2f((float)truth.x + 0.4f, (float)truth.y + 0.3f));
    Mat res;
    cornerSubPixModelEx(sc.render(), c, Size(12, 12), Size(2, 2), kCrit, res);
    EXPECT_EQ(CORNER_CONVERGED, statusOf(res));
    EXPECT_LT(dist(Point2d(c[0]), truth), 0.03);
}

// results are bit-identical whatever the number of threads, and with useThreads off
TEST(Subpix_CornerSubPixModel, deterministic_across_threads)
{
    CornerScene sc; sc.noise = 4; sc.size = Size(200, 200); sc.squarePx = 30; sc.corner = Point2d(100.2, 99.6);
    const Mat img = sc.render();
    const std::vector<Point2f> c0 = sc.allCorners(1.0);
    const int prev = getNumThreads();
    std::vector<Point2f> ref; Mat refRes;
    for (int threads : {1, 2, 8, -1})
    {
        setNumThreads(threads < 0 ? prev : threads);
        std::vector<Point2f> c = c0; Mat res;
        CornerModelParams prm; prm.useThreads = threads != -1;
        cornerSubPixModelEx(img, c, Size(8, 8), Size(-1, -1), kCrit, res, prm);
        if (ref.empty()) { ref = c; refRes = res; continue; }
        for (size_t i = 0; i < c.size(); i++) EXPECT_EQ(ref[i], c[i]) << threads;
        EXPECT_EQ(0, cv::norm(refRes, res, NORM_INF)) << threads;
    }
    setNumThreads(prev);
}

}} // namespace

namespace opencv_test { namespace {
using namespace subpix_test;

// concurrent calls on one shared read-only image give the sequential results, bit for bit
TEST(Subpix_CornerSubPixModel, concurrent_calls_match_sequential)
{
    CornerScene sc; sc.noise = 4; sc.size = Size(200, 200); sc.squarePx = 30; sc.corner = Point2d(100.2, 99.6);
    const Mat img = sc.render();
    const std::vector<Point2f> c0 = sc.allCorners(0.7, 11);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    std::vector<Point2f> ref = c0;
    Mat refRes;
    cornerSubPixModelEx(img, ref, Size(8, 8), Size(-1, -1), crit, refRes);
    const int T = 4;
    std::vector<std::vector<Point2f> > out(T, c0);
    std::vector<Mat> res(T);
    std::vector<std::thread> th;
    for (int t = 0; t < T; t++)
        th.emplace_back([&, t]() {
            for (int rep = 0; rep < 5; rep++)
            {
                out[t] = c0;
                cornerSubPixModelEx(img, out[t], Size(8, 8), Size(-1, -1), crit, res[t]);
            }
        });
    for (std::thread& x : th) x.join();
    for (int t = 0; t < T; t++)
    {
        for (size_t i = 0; i < ref.size(); i++) EXPECT_EQ(ref[i], out[t][i]) << t;
        EXPECT_EQ(0, cv::norm(refRes, res[t], NORM_INF)) << t;
    }
}

}} // namespace

namespace opencv_test { namespace {

// The coordinate convention of every function of the module: pixel (i, j) is the unit square
// centred on the integer point (i, j), as in cv::cornerSubPix. The image here is exact and made
// without the module: an orthogonal X-corner at c blurred by a Gaussian of sigma, each pixel the
// closed-form mean of I(x, y) = kappa + lambda s(x - c.x) s(y - c.y), s(t) = 2 Phi(t / sigma) - 1,
// over its square. Under the other common convention (pixel corners at integers) every answer
// would be 0.5 px off in x and in y.
static double meanOfStep(double a, double sigma)
{
    // the mean of s over [a - 1/2, a + 1/2]: G(t) = 2 (t Phi(t / sigma) + sigma phi(t / sigma)) - t
    auto G = [sigma](double t) {
        const double z = t / sigma;
        return 2 * (t * 0.5 * std::erfc(-z / std::sqrt(2.0)) + sigma * std::exp(-0.5 * z * z) / std::sqrt(2 * CV_PI)) - t;
    };
    return G(a + 0.5) - G(a - 0.5);
}

TEST(Subpix_Convention, pixel_centres_at_integer_coordinates)
{
    using namespace subpix_test;
    const Point2d c(30.37, 29.81);
    const double sigma = 1.2, kappa = 125, lambda = 85;
    Mat img(64, 64, CV_32F);
    for (int j = 0; j < img.rows; j++)
        for (int i = 0; i < img.cols; i++)
            img.at<float>(j, i) = (float)(kappa + lambda * meanOfStep(i - c.x, sigma) * meanOfStep(j - c.y, sigma));
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-6);
    for (int q : {1, 3})
    {
        std::vector<Point2f> pts(1, Point2f((float)c.x + 0.7f, (float)c.y - 0.6f));
        CornerModelParams prm;
        prm.pixelQuadrature = q;
        Mat res;
        cornerSubPixModelEx(img, pts, Size(7, 7), Size(-1, -1), crit, res, prm);
        EXPECT_LT((int)res.at<double>(0, CORNER_COL_STATUS), (int)CORNER_FAILED) << "pixelQuadrature " << q;
        EXPECT_LT(dist(Point2d(pts[0]), c), 0.005) << "pixelQuadrature " << q << ": " << pts[0];
    }
    // cv::cornerSubPix: the same convention
    std::vector<Point2f> ref(1, Point2f((float)c.x + 0.7f, (float)c.y - 0.6f));
    cornerSubPix(img, ref, Size(7, 7), Size(-1, -1), crit);
    EXPECT_LT(dist(Point2d(ref[0]), c), 0.02) << ref[0];
    // the module's renderer: the same image, its board's corner at c (squares of 40 px: their other
    // edges outside the image)
    CornerScene sc;
    sc.rotation = 0; sc.corner = c; sc.psf = sigma; sc.supersample = 16;
    sc.gMin = kappa - lambda; sc.gMax = kappa + lambda;
    Mat rendered = sc.renderFloat();
    ASSERT_EQ(img.size(), rendered.size());
    // (the polarity of the board's quadrants: whichever matches; along the pixel grid the renderer's
    // supersampling puts an edge within 1/(2 supersample) px: 3.3 gray levels here at most, where
    // half a pixel would be 27)
    Mat flipped = 2 * kappa - rendered;
    const double e = std::min(cv::norm(img, rendered, NORM_INF), cv::norm(img, flipped, NORM_INF));
    EXPECT_LT(e, 0.05 * lambda) << "the renderer's pixels against the exact ones";
    EXPECT_LT(dist(sc.truth(), c), 1e-9);
}

}} // namespace

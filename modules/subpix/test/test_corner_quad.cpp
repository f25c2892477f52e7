// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"
#include "../src/normal_cdf.hpp"
#include "../src/quad_model.hpp"
#include "../src/corner_fit.hpp"
#include "../src/gray.hpp"

namespace opencv_test { namespace {
using namespace subpix_test;

TEST(Subpix_QuadModel, edge_derivatives_match_finite_differences)
{
    RNG rng(11);
    for (int t = 0; t < 200; t++)
    {
        double v[10] = {rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0),       // p
                        rng.uniform(-20.0, 0.0), rng.uniform(-20.0, 0.0),     // a
                        rng.uniform(5.0, 25.0), rng.uniform(-10.0, 10.0),     // b
                        rng.uniform(0, 2) ? 1.0 : -1.0, rng.uniform(0.4, 3.0), // inside, sigma
                        rng.uniform(50.0, 150.0), rng.uniform(-90.0, 90.0)};  // kappa, lambda
        auto f = [&v](const double* w) { return subpix::edgeSample(w[0], w[1], subpix::EdgeLine(w[2], w[3], w[4], w[5]), w[6], w[7], w[8], w[9]); };
        const subpix::EdgeSample m = f(v);
        const double analytic[8] = {m.da[0], m.da[1], m.db[0], m.db[1], 0, m.dsigma, m.dkappa, m.dlambda};
        for (int k : {2, 3, 4, 5, 7, 8, 9})
        {
            const double h = 1e-6 * std::max(1.0, std::abs(v[k]));
            double w1[10], w2[10];
            std::copy(v, v + 10, w1); std::copy(v, v + 10, w2);
            w1[k] += h; w2[k] -= h;
            const double fd = (f(w1).value - f(w2).value) / (2 * h);
            const double an = analytic[k - 2];
            // (the value's Phi is the kernels' one-exponential form, the derivatives use the exact
            // density: they differ by up to 3e-5 of the derivative)
            EXPECT_NEAR(an, fd, 1e-4 * std::max(1.0, std::abs(fd))) << "trial " << t << ", parameter " << k;
        }
        // the value: kappa + lambda (2 Phi(s / sigma) - 1), s > 0 on the inside side
        // (Phi from the kernels' one-exponential form: 3e-7 of the contrast)
        EXPECT_NEAR(m.value, v[8] + v[9] * (2 * subpix::normCdf(m.s / v[7]) - 1), 1e-6 * std::abs(v[9]));
    }
}

// Zero residual at the truth: on a noise-free render the fit ends on the exact corners, from
// starts 1 px off, for either order of the corners.
TEST(Subpix_CornerSubPixQuad, noise_free_marker_gives_its_corners)
{
    MarkerScene ms;
    ms.sc.depth = CV_32F;
    const Mat img = ms.render();
    const std::vector<Point2d> truth = ms.truth();
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-6);
    for (bool reversed : {false, true})
    {
        std::vector<Point2f> c = ms.start(1.0, 5);
        std::vector<Point2d> t = truth;
        if (reversed) { std::reverse(c.begin(), c.end()); std::reverse(t.begin(), t.end()); }
        Mat res;
        cornerSubPixQuad(img, c, 5, crit, res);
        ASSERT_EQ(4, res.rows);
        ASSERT_EQ((int)CORNER_RESULT_COLS, res.cols);
        for (int i = 0; i < 4; i++)
        {
            EXPECT_EQ((int)CORNER_CONVERGED, (int)res.at<double>(i, CORNER_COL_STATUS)) << i;
            EXPECT_EQ((int)CORNER_TYPE_L, (int)res.at<double>(i, CORNER_COL_TYPE));
            EXPECT_LT(dist(Point2d(c[i]), t[i]), 0.002) << "corner " << i << (reversed ? " (reversed)" : "");
            // the blur with the pixel box: sqrt(1.5^2 + 1/12); a dark marker on a bright ground
            EXPECT_NEAR(std::sqrt(1.5 * 1.5 + 1.0 / 12), res.at<double>(i, CORNER_COL_SIGMA), 0.01);
            EXPECT_NEAR(-(ms.sc.gMax - ms.sc.gMin) / 2, res.at<double>(i, CORNER_COL_GAIN), 0.5);
        }
        // the corners' angles in the L-corner convention: the wedge chi(alpha) > 0, chi(beta) > 0
        // holds the marker's centre
        const Point2d centre = 0.25 * (t[0] + t[1] + t[2] + t[3]);
        for (int i = 0; i < 4; i++)
            for (int col : {(int)CORNER_COL_ALPHA, (int)CORNER_COL_BETA})
            {
                const double w = res.at<double>(i, col);
                EXPECT_GT((centre.x - t[i].x) * std::sin(w) - (centre.y - t[i].y) * std::cos(w), 0) << i << " " << col;
            }
    }
}

// With noise (8 bits, sigma_n 5) over 12 seeds: the whole edges beat both windows' fits, and the
// reported covariance tells the error (the mean Mahalanobis d^2 of 2 degrees of freedom is 2).
TEST(Subpix_CornerSubPixQuad, beats_the_window_fits_and_its_covariance_tells_the_error)
{
    MarkerScene ms;
    ms.sc.noise = 5;
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    const std::vector<Point2d> truth = ms.truth();
    double eq = 0, em = 0, eg = 0, d2 = 0;
    int n = 0;
    for (uint64 seed = 1; seed <= 12; seed++)
    {
        const Mat img = ms.render(seed);
        std::vector<Point2f> q = ms.start(1.0, 100 + seed), m = q, g = q;
        Mat res;
        cornerSubPixQuad(img, q, 5, crit, res);
        cornerSubPixModel(img, m, Size(5, 5), Size(-1, -1), crit);
        cornerSubPix(img, g, Size(5, 5), Size(-1, -1), crit);
        for (int i = 0; i < 4; i++, n++)
        {
            ASSERT_EQ((int)CORNER_CONVERGED, (int)res.at<double>(i, CORNER_COL_STATUS)) << "seed " << seed;
            const Point2d e = Point2d(q[i]) - truth[i];
            eq += e.dot(e);
            em += std::pow(dist(Point2d(m[i]), truth[i]), 2);
            eg += std::pow(dist(Point2d(g[i]), truth[i]), 2);
            const double a = res.at<double>(i, CORNER_COL_COV_XX), b = res.at<double>(i, CORNER_COL_COV_XY),
                         c = res.at<double>(i, CORNER_COL_COV_YY), det = a * c - b * b;
            ASSERT_GT(det, 0);
            d2 += (c * e.x * e.x - 2 * b * e.x * e.y + a * e.y * e.y) / det;
        }
    }
    const double rq = std::sqrt(eq / n), rm = std::sqrt(em / n), rg = std::sqrt(eg / n);
    EXPECT_LT(rq, 0.3 * rm) << "quad " << rq << ", cornerSubPixModel " << rm;
    EXPECT_LT(rq, 0.15 * rg) << "quad " << rq << ", cornerSubPix " << rg;
    EXPECT_GT(d2 / n, 1.0);
    EXPECT_LT(d2 / n, 4.0);
}

// What the model does not explain is a failure and keeps its input: a flat patch, noise, a band
// wide enough to take in the marker's bits, starts beyond the shift limit.
TEST(Subpix_CornerSubPixQuad, clipped_ground_is_censored)
{
    // an overexposed bright ground (its level 300, clipped at 255 by the 8-bit image): fitted as
    // it reads, the edge profile flattened at 255 moved the lines 0.50 px (RMS) toward the dark
    // side with every fit "converged"; the pixels at 255 as censored observations (the Tobit
    // likelihood of the corner fit) leave 0.015 px
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    double e2[2] = {0, 0};
    int n = 0;
    for (int k = 0; k < 4; k++)
    {
        MarkerScene ms(7 + k);
        ms.sc.noise = 2; ms.sc.gMax = 300; ms.sc.rotation = 0.3 + 0.02 * k; ms.sc.corner += Point2d(0.37 * k, 0.23 * k);
        const Mat img = ms.render(20 + k);
        const std::vector<Point2d> t = ms.truth();
        for (int censor = 0; censor < 2; censor++)
        {
            std::vector<Point2f> c = ms.start(1.0, 30 + k);
            Mat res;
            CornerModelParams p;
            p.censorClipped = censor == 1;
            cornerSubPixQuad(img, c, 5, crit, res, p);
            for (int i = 0; i < 4; i++)
            {
                ASSERT_LT(res.at<double>(i, CORNER_COL_STATUS), CORNER_FAILED) << k << " " << censor;
                e2[censor] += std::pow(dist(Point2d(c[i]), t[i]), 2);
            }
        }
        n += 4;
    }
    const double asRead = std::sqrt(e2[0] / n), censored = std::sqrt(e2[1] / n);
    EXPECT_LT(censored, 0.04);
    EXPECT_LT(censored, 0.2 * asRead);  // (the bias is the clipping's: 0.50 px as read)
}

TEST(Subpix_CornerSubPixQuad, what_it_cannot_fit_keeps_its_input)
{
    MarkerScene ms;
    ms.sc.noise = 2;
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    Mat noise(ms.sc.size, CV_8U);
    RNG rng(3);
    rng.fill(noise, RNG::UNIFORM, 0, 256);
    const Mat flat(ms.sc.size, CV_8U, Scalar(128)), marker = ms.render();
    struct Case { const char* what; Mat img; int halfWidth; float offset; };
    const Case cases[] = {{"flat", flat, 5, 0.f}, {"noise", noise, 5, 0.f}, {"band over the bits", marker, 20, 0.f},
                          {"starts 8 px off", marker, 5, 8.f}};  // (beyond the shift limit, halfWidth)
    for (const Case& k : cases)
    {
        std::vector<Point2f> c = ms.start(1.0, 9);
        for (Point2f& p : c) p.x += k.offset;
        const std::vector<Point2f> c0 = c;
        Mat res;
        cornerSubPixQuad(k.img, c, k.halfWidth, crit, res);
        for (int i = 0; i < 4; i++)
        {
            EXPECT_GE((int)res.at<double>(i, CORNER_COL_STATUS), (int)CORNER_FAILED) << k.what;
            EXPECT_EQ(c0[i], c[i]) << k.what;
        }
    }
}

// One gray conversion for every API: a BGR or BGRA image reaches the corner fit, the quad fit and
// the gradient fallback as 0.114 B + 0.587 G + 0.299 R, not rounded (cvtColor rounds 8-bit gray
// to integers): the corner fit's window and the patches of the others hold the same levels, and
// each API gives on a colour image exactly what it gives on that gray image.
TEST(Subpix_Gray, every_api_reads_a_colour_image_with_the_same_gray_levels)
{
    MarkerScene ms;
    const Mat g = ms.renderFloat();
    RNG rng(11);
    for (int cn : {3, 4})
        for (int depth : {CV_8U, CV_16U, CV_32F, CV_64F})
        {
            // a colour image whose channels differ (a tint and per-channel noise) and its gray by the rule
            Mat colour(g.size(), CV_MAKETYPE(depth, cn)), gray(g.size(), CV_32F);
            const double scale = depth == CV_16U ? 200.0 : 1.0;
            for (int y = 0; y < g.rows; y++)
                for (int x = 0; x < g.cols; x++)
                {
                    double ch[4];
                    for (int k = 0; k < cn; k++)
                        ch[k] = scale * std::min(255.0, std::max(0.0, g.at<float>(y, x) * (0.8 + 0.1 * k) + rng.gaussian(3.0)));
                    for (int k = 0; k < cn; k++)  // (the values the image holds)
                        ch[k] = depth == CV_8U || depth == CV_16U ? std::round(ch[k]) : (double)(float)ch[k];
                    for (int k = 0; k < cn; k++)
                    {
                        switch (depth)
                        {
                        case CV_8U:  colour.ptr<uchar>(y)[x * cn + k] = (uchar)ch[k]; break;
                        case CV_16U: colour.ptr<ushort>(y)[x * cn + k] = (ushort)ch[k]; break;
                        case CV_32F: colour.ptr<float>(y)[x * cn + k] = (float)ch[k]; break;
                        default:     colour.ptr<double>(y)[x * cn + k] = ch[k]; break;
                        }
                    }
                    gray.at<float>(y, x) = (float)(0.114 * ch[0] + 0.587 * ch[1] + 0.299 * ch[2]);
                }
            const std::string what = format("depth %d, %d channels", depth, cn);
            // the corner fit's window and the other APIs' patch
            subpix::WindowData w;
            const Point2d at(60.4, 33.2);
            ASSERT_TRUE(w.load(colour, at, Size(5, 5), Size(-1, -1))) << what;
            int compared = 0;
            for (int j = -6; j <= 6; j++)
                for (int i = -6; i <= 6; i++, compared++)
                    ASSERT_EQ(gray.at<float>(w.center.y + j, w.center.x + i), w.row(j)[i]) << what << " window " << i << "," << j;
            EXPECT_EQ(13 * 13, compared);
            const Rect roi(20, 10, 50, 40);
            EXPECT_EQ(0, cv::norm(subpix::grayPatch(colour, roi), gray(roi), NORM_INF)) << what;
            if (depth != CV_32F) continue;
            // the APIs on the colour image and on its gray: the same corners and results
            const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-6);
            std::vector<Point2f> qc = ms.start(1.0, 5), qg = qc, mc = qc, mg = qc;
            Mat qrc, qrg, mrc, mrg;
            cornerSubPixQuad(colour, qc, 5, crit, qrc);
            cornerSubPixQuad(gray, qg, 5, crit, qrg);
            EXPECT_EQ(0, cv::norm(qrc, qrg, NORM_INF)) << what;
            EXPECT_EQ(qg, qc) << what;
            cornerSubPixModelEx(colour, mc, Size(5, 5), Size(-1, -1), crit, mrc);
            cornerSubPixModelEx(gray, mg, Size(5, 5), Size(-1, -1), crit, mrg);
            EXPECT_EQ(0, cv::norm(mrc, mrg, NORM_INF)) << what;
            EXPECT_EQ(mg, mc) << what;
        }
}

TEST(Subpix_CornerSubPixQuad, bad_input)
{
    MarkerScene ms;
    const Mat img = ms.render();
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    std::vector<Point2f> c = ms.start(0.5, 1), three(c.begin(), c.begin() + 3);
    EXPECT_THROW(cornerSubPixQuad(Mat(), c, 5, crit), cv::Exception);
    EXPECT_THROW(cornerSubPixQuad(Mat(img.size(), CV_8UC2, Scalar(0)), c, 5, crit), cv::Exception);
    EXPECT_THROW(cornerSubPixQuad(img, c, 1, crit), cv::Exception);
    EXPECT_THROW(cornerSubPixQuad(img, three, 5, crit), cv::Exception);
    std::vector<Point2f> none;
    EXPECT_NO_THROW(cornerSubPixQuad(img, none, 5, crit));
    // per quadrilateral: a non-finite corner, a crossed one (bow-tie), one outside the image
    std::vector<Point2f> nan = c, bow = c, out = c;
    nan[2].x = std::numeric_limits<float>::quiet_NaN();
    std::swap(bow[1], bow[2]);
    for (Point2f& p : out) p += Point2f(1000, 0);
    std::vector<Point2f> all;
    for (const std::vector<Point2f>* q : {&nan, &bow, &out, &c}) all.insert(all.end(), q->begin(), q->end());
    const std::vector<Point2f> all0 = all;
    Mat res;
    cornerSubPixQuad(img, all, 5, crit, res);
    ASSERT_EQ(16, res.rows);
    const int expected[4] = {CORNER_OUTSIDE, CORNER_DEGENERATE, CORNER_OUTSIDE, CORNER_CONVERGED};
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 4; i++)
        {
            EXPECT_EQ(expected[k], (int)res.at<double>(4 * k + i, CORNER_COL_STATUS)) << k;
            if (k < 3 && !(k == 0 && i == 2)) { EXPECT_EQ(all0[4 * k + i], all[4 * k + i]) << k; }
            if (k < 3) { EXPECT_EQ(-1, res.at<double>(4 * k + i, CORNER_COL_RMSE)); }
        }
    EXPECT_TRUE(std::isnan(all[2].x));
    // double-precision points, and the same results for any thread count
    std::vector<Point2d> d(all0.begin(), all0.end());
    Mat resSerial;
    CornerModelParams p;
    p.useThreads = false;
    cornerSubPixQuad(img, d, 5, crit, resSerial, p);
    EXPECT_EQ(0, cv::norm(res, resSerial, NORM_INF));
    EXPECT_LT(dist(d[12], Point2d(all[12])), 1e-5);
}

}} // namespace

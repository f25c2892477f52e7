// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"
#include "../src/corner_fit.hpp"
#include "../src/model_kernel.hpp"

namespace opencv_test { namespace {
using namespace cv::subpix;

// reference upper orthant: L = int_h^inf phi(x) Phi((rho x - k)/s) dx (Simpson, libm erfc)
static double bvnReference(double h, double k, double r)
{
    const double s = std::sqrt(1 - r * r);
    const int N = 20000;
    const double a = h, b = h + 12, dx = (b - a) / N;
    double sum = 0;
    for (int i = 0; i <= N; i++)
    {
        const double x = a + i * dx, w = (i == 0 || i == N) ? 1 : (i % 2 ? 4 : 2);
        sum += w * normPdf(x) * normCdf((r * x - k) / s);
    }
    return sum * dx / 3;
}

TEST(Subpix_Model, bivariate_normal_matches_integral)
{
    BivariateNormal b;
    // (each node count at the largest |rho| it serves, both signs, and between)
    for (double r : {-0.92, -0.88, -0.6, -0.2, -0.015, 0.0, 0.015, 0.1, 0.18, 0.25, 0.42, 0.5, 0.6, 0.74, 0.8, 0.83, 0.88, 0.92})
    {
        b.setRho(r);
        for (double h = -4; h <= 4; h += 0.5)
            for (double k = -4; k <= 4; k += 0.5)
                EXPECT_NEAR(bvnReference(h, k, r), b.upper(h, k, normCdf(-h) * normCdf(-k)), 3e-8)
                    << "h=" << h << " k=" << k << " rho=" << r;
    }
}

TEST(Subpix_Model, fast_normal_cdf_accuracy)
{
    for (double x = -8; x <= 8; x += 0.01)
    {
        double pdf;
        EXPECT_NEAR(normCdf(x), mathCdfPdf(x, pdf), 1e-7) << x;
        EXPECT_NEAR(normPdf(x), pdf, 1e-15);
    }
}

// exact model against a direct numerical Gaussian convolution of the ideal corner
TEST(Subpix_Model, exact_model_equals_blurred_ideal_corner)
{
    const double params[NPARAMS] = {0.3, -0.2, 0.4, 1.5, 1.3, 0, 0, 1, 0};
    CornerModel f;
    ASSERT_TRUE(f.set(CORNER_MODEL_EXACT, params, 1.203));
    const double sa = std::sin(0.4), ca = std::cos(0.4), sb = std::sin(1.5), cb = std::cos(1.5);
    for (double u = -3; u <= 3; u += 1.5)
        for (double v = -3; v <= 3; v += 1.5)
        {
            // integrate sgn*sgn against the Gaussian on a fine grid (+-6 sigma)
            double sum = 0, wsum = 0;
            const double sg = 1.3, step = sg / 60;
            for (double y = -6 * sg; y <= 6 * sg; y += step)
                for (double x = -6 * sg; x <= 6 * sg; x += step)
                {
                    const double w = std::exp(-0.5 * (x * x + y * y) / (sg * sg));
                    const double du = u + x - 0.3, dv = v + y + 0.2;
                    const double a = du * sa - dv * ca, b = du * sb - dv * cb;
                    sum += w * (((a > 0) == (b > 0)) ? 1 : -1);
                    wsum += w;
                }
            double dC[NGEOM];
            EXPECT_NEAR(sum / wsum, f.eval(u, v, dC), 2e-3) << u << "," << v;
        }
}

// orthogonal edges: the exact model factorises into the product of two erf (the tanh model's Eq. 8
// with erf and no remainder: Delta vanishes at theta1 = pi/4)
TEST(Subpix_Model, orthogonal_corner_factorises)
{
    const double params[NPARAMS] = {0.1, 0.2, 0.3, 0.3 + CV_PI / 2, 0.9, 0, 0, 1, 0};
    CornerModel f;
    ASSERT_TRUE(f.set(CORNER_MODEL_EXACT, params, 1.203));
    for (double u = -4; u <= 4; u += 0.7)
        for (double v = -4; v <= 4; v += 0.7)
        {
            const double du = u - 0.1, dv = v - 0.2;
            const double h = (du * std::sin(0.3) - dv * std::cos(0.3)) / 0.9;
            const double k = (du * std::sin(0.3 + CV_PI / 2) - dv * std::cos(0.3 + CV_PI / 2)) / 0.9;
            double dC[NGEOM];
            const double expect = (std::abs(h) < 4 || std::abs(k) < 4) ? std::erf(h / std::sqrt(2.0)) * std::erf(k / std::sqrt(2.0))
                                                                        : ((h > 0) == (k > 0) ? 1.0 : -1.0);
            // within the documented tail error 2 Phi(-4) = 6.3e-5 (and 3e-7 of the fast erf)
            EXPECT_NEAR(expect, f.eval(u, v, dC), 6.5e-5);
        }
}

// analytic Jacobian = central finite differences, both models, with and without pixel quadrature
TEST(Subpix_Model, jacobian_matches_finite_differences)
{
    RNG rng(12345);
    for (int model : {CORNER_MODEL_EXACT, CORNER_MODEL_TANH})
        for (int quadN : {1, 3})
            for (int trial = 0; trial < 30; trial++)
            {
                const double alpha = rng.uniform(0.0, CV_PI);
                const double shear = rng.uniform(CV_PI / 6, 5 * CV_PI / 6);
                // curvatures only in the exact model (the tanh model has straight edges)
                const double cA = model == CORNER_MODEL_EXACT ? rng.uniform(-0.02, 0.02) : 0.0;
                const double cB = model == CORNER_MODEL_EXACT ? rng.uniform(-0.02, 0.02) : 0.0;
                // with uneven light: the slopes of the offset and gain planes (gray levels per px)
                double p[NPARAMS] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), alpha, alpha + shear,
                                     rng.uniform(0.6, 2.5), cA, cB, rng.uniform(20.0, 100.0), rng.uniform(50.0, 150.0),
                                     rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
                PixelQuadrature q; q.set(quadN);
                CornerModel f;
                ASSERT_TRUE(f.set(model, p, 1.203));
                const double u = rng.uniform(-4.0, 4.0), v = rng.uniform(-4.0, 4.0);
                double J[NPARAMS];
                modelAt(f, q, u, v, J);
                for (int i = 0; i < NPARAMS; i++)
                {
                    const double hstep = 1e-5;
                    double pp[NPARAMS], pm[NPARAMS], Jd[NPARAMS];
                    std::copy(p, p + NPARAMS, pp); std::copy(p, p + NPARAMS, pm);
                    pp[i] += hstep; pm[i] -= hstep;
                    CornerModel fp, fm;
                    ASSERT_TRUE(fp.set(model, pp, 1.203)); ASSERT_TRUE(fm.set(model, pm, 1.203));
                    // the exact model switches to a pure step beyond 4 sigma: skip points at that seam
                    const double fd = (modelAt(fp, q, u, v, Jd) - modelAt(fm, q, u, v, Jd)) / (2 * hstep);
                    if (std::abs(fd - J[i]) > 1e-3 * p[P_GAIN] && model == CORNER_MODEL_EXACT && std::abs(fd) > 1e3)
                        continue;
                    EXPECT_NEAR(fd, J[i], 2e-4 * p[P_GAIN] + 1e-4 * std::abs(J[i]))
                        << "model " << model << " quad " << quadN << " param " << i << " at (" << u << "," << v << ")";
                }
            }
}

//! 41x41 image of the model itself, corner frame centred on pixel (20, 20)
static Mat drawModel(const CornerModel& f)
{
    PixelQuadrature q; q.set(1);
    Mat img(41, 41, CV_64F);
    double J[NPARAMS];
    for (int y = 0; y < 41; y++)
        for (int x = 0; x < 41; x++)
            img.at<double>(y, x) = modelAt(f, q, x - 20, y - 20, J);
    return img;
}

// a window rendered from the model itself is fitted with zero residual at the true parameters
TEST(Subpix_Model, zero_residual_at_ground_truth)
{
    for (int model : {CORNER_MODEL_EXACT, CORNER_MODEL_TANH})
    {
        const double p[NPARAMS] = {0.37, -0.21, 0.5, 2.1, 1.4, 0, 0, 80, 120};
        CornerModel f;
        ASSERT_TRUE(f.set(model, p, 1.203));
        const Mat img = drawModel(f);
        std::vector<Point2d> c(1, Point2d(20 + 0.37 + 0.9, 20 - 0.21 - 0.7));
        Mat res;
        CornerModelParams prm; prm.model = model;
        cornerSubPixModelEx(img, c, Size(12, 12), Size(-1, -1), TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-9), res, prm);
        EXPECT_LT(res.at<double>(0, CORNER_COL_STATUS), CORNER_FAILED);
        EXPECT_NEAR(20.37, c[0].x, 1e-6);
        EXPECT_NEAR(19.79, c[0].y, 1e-6);
        EXPECT_LT(res.at<double>(0, CORNER_COL_RMSE), 3e-5);  // float arithmetic in the fit: 1e-7 of ~200 gray levels
        EXPECT_NEAR(1.4, res.at<double>(0, CORNER_COL_SIGMA), 1e-6);
        EXPECT_NEAR(80, res.at<double>(0, CORNER_COL_GAIN), 1e-5);
        EXPECT_NEAR(120, res.at<double>(0, CORNER_COL_OFFSET), 1e-5);
    }
}

// curved edges (CornerModelParams::curvedEdges): a window drawn with curvatures is fitted exactly,
// and the straight model explains only the central half of it
TEST(Subpix_Model, curved_edges_recovered)
{
    const double p[NPARAMS] = {0.37, -0.21, 0.5, 2.1, 1.4, 0.012, -0.008, 80, 120};
    CornerModel f;
    ASSERT_TRUE(f.set(CORNER_MODEL_EXACT, p, 1.203));
    const Mat img = drawModel(f);
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-9);
    const std::vector<Point2d> c0(1, Point2d(20 + 0.37 + 0.6, 20 - 0.21 - 0.5));
    std::vector<Point2d> c = c0, cs = c0;
    Mat res, resStraight;
    CornerModelParams prm; prm.curvedEdges = true;
    cornerSubPixModelEx(img, c, Size(15, 15), Size(-1, -1), crit, res, prm);
    EXPECT_LT(res.at<double>(0, CORNER_COL_STATUS), CORNER_FAILED);
    EXPECT_NEAR(20.37, c[0].x, 1e-5);
    EXPECT_NEAR(19.79, c[0].y, 1e-5);
    EXPECT_LT(res.at<double>(0, CORNER_COL_RMSE), 1e-4);
    // the curvatures come back up to the sign convention of the canonical angles
    EXPECT_NEAR(0.012, std::abs(res.at<double>(0, CORNER_COL_CURV_A)) + std::abs(res.at<double>(0, CORNER_COL_CURV_B)) - 0.008, 1e-4);
    // straight edges do not explain this window (edges 2.7 px off a line at its rim): the model
    // check rejects the full window; the central half (0.6 px off) is fitted instead, biased
    // by less than half a pixel (the check cannot see a bias the residual does not show)
    CornerModelParams straight; straight.gradientFallback = false;
    cornerSubPixModelEx(img, cs, Size(15, 15), Size(-1, -1), crit, resStraight, straight);
    ASSERT_LT(resStraight.at<double>(0, CORNER_COL_STATUS), CORNER_FAILED);
    EXPECT_EQ(0.0, resStraight.at<double>(0, CORNER_COL_CURV_A));
    EXPECT_GT(resStraight.at<double>(0, CORNER_COL_RMSE), 100 * res.at<double>(0, CORNER_COL_RMSE));
    EXPECT_LT(cv::norm(cs[0] - Point2d(20.37, 19.79)), 0.5);
    std::vector<Point2d> cw = c0;
    straight.cornerType = CORNER_TYPE_X;
    cornerSubPixModelEx(img, cw, Size(7, 7), Size(-1, -1), crit, resStraight, straight);  // the same fit, asked for directly
    EXPECT_EQ(cw[0], cs[0]);
    prm.model = CORNER_MODEL_TANH;
    EXPECT_THROW(cornerSubPixModelEx(img, cs, Size(15, 15), Size(-1, -1), crit, res, prm), cv::Exception);
}

}} // namespace

namespace opencv_test { namespace {
using namespace cv::subpix;

// the fit's vectorised float path (every kernel this CPU runs) evaluates the same formulas as the
// double reference, and its normal equations are the sums of the reference Jacobian
TEST(Subpix_Model, batch_float_path_matches_reference)
{
    const std::vector<const ModelKernel*> kernels = availableModelKernels();
    ASSERT_FALSE(kernels.empty());
    EXPECT_EQ(&modelKernel(), kernels.back());
    for (const ModelKernel* kernel : kernels)
    {
        SCOPED_TRACE(kernel->name);
        RNG rng(99);
        // the saddle (exact and tanh) and the wedge (exact only)
        for (int form = 0; form < 3; form++)
            for (int trial = 0; trial < 20; trial++)
            {
                const int model = form == 1 ? (int)CORNER_MODEL_TANH : (int)CORNER_MODEL_EXACT;
                const int shape = form == 2 ? (int)CORNER_TYPE_L : (int)CORNER_TYPE_X;
                const double alpha = rng.uniform(0.0, CV_PI), shear = rng.uniform(CV_PI / 6, 5 * CV_PI / 6);
                const double cA = model == CORNER_MODEL_EXACT ? rng.uniform(-0.02, 0.02) : 0.0;
                // every other trial with the illumination planes (uneven light), the others with even light
                const bool planes = trial % 2 == 1;
                const double pu = planes ? rng.uniform(-2.0, 2.0) : 0.0, pv = planes ? rng.uniform(-2.0, 2.0) : 0.0;
                const double gu = planes ? rng.uniform(-1.0, 1.0) : 0.0, gv = planes ? rng.uniform(-1.0, 1.0) : 0.0;
                const double p[NPARAMS] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), alpha, alpha + shear,
                                           rng.uniform(0.6, 2.5), cA, -cA, 80, 120, pu, pv, gu, gv};
                CornerModel f;
                ASSERT_TRUE(f.set(model, p, 1.203, shape));
                const int n = 203;  // not a multiple of the chunk size
                std::vector<float> u(n), v(n), C(n), val(n), d[NGEOM];
                float* dp[NGEOM];
                for (int i = 0; i < NGEOM; i++) { d[i].resize(n); dp[i] = d[i].data(); }
                for (int i = 0; i < n; i++)
                {
                    u[i] = rng.uniform(-8.f, 8.f); v[i] = rng.uniform(-8.f, 8.f); val[i] = rng.uniform(20.f, 220.f);
                }
                std::vector<unsigned char> tier(n);
                BatchWorkspace ws;
                kernel->evalBatch(f, u.data(), v.data(), n, C.data(), dp, tier.data(), ws.get(n));
                // reference normal equations, J = (Lambda dC, C, 1, u, v, u C, v C) (the last four
                // only with the planes)
                const int ng = model == CORNER_MODEL_EXACT ? (int)NGEOM : (int)P_CURV_A;
                double A[NPARAMS][NPARAMS] = {{0}}, g[NPARAMS] = {0}, cost = 0;
                for (int i = 0; i < n; i++)
                {
                    double dC[NGEOM]; int t;
                    const double Cref = f.eval(u[i], v[i], dC, &t);
                    EXPECT_EQ(t, model == CORNER_MODEL_EXACT ? (int)tier[i] : 1);
                    EXPECT_NEAR(Cref, C[i], 2e-5);
                    for (int q = 0; q < NGEOM; q++)
                        EXPECT_NEAR(dC[q], d[q][i], 2e-5 + 1e-4 * std::abs(dC[q])) << "model " << model << " q " << q;
                    double J[NPARAMS] = {0};
                    const double Lambda = p[P_GAIN] + gu * u[i] + gv * v[i];
                    for (int q = 0; q < ng; q++) J[q] = Lambda * dC[q];
                    J[P_GAIN] = Cref; J[P_OFFSET] = 1;
                    if (planes) { J[P_OFFSET_U] = u[i]; J[P_OFFSET_V] = v[i]; J[P_GAIN_U] = u[i] * Cref; J[P_GAIN_V] = v[i] * Cref; }
                    const double r = p[P_OFFSET] + pu * u[i] + pv * v[i] + Lambda * Cref - val[i];
                    for (int a = 0; a < NPARAMS; a++)
                    {
                        g[a] += J[a] * r;
                        for (int b = 0; b < NPARAMS; b++) A[a][b] += J[a] * J[b];
                    }
                    cost += r * r;
                }
                // pixel averages over a 3x3 Gauss-Legendre quadrature against the double reference
                PixelQuadrature quad; quad.set(3);
                std::vector<float> qx, qy, qw, Ca(n), da[NGEOM];
                for (size_t q = 0; q < quad.weights.size(); q++)
                {
                    qx.push_back((float)quad.offsets[q].x); qy.push_back((float)quad.offsets[q].y); qw.push_back((float)quad.weights[q]);
                }
                float* dap[NGEOM];
                for (int i = 0; i < NGEOM; i++) { da[i].resize(n); dap[i] = da[i].data(); }
                kernel->pixelAverage(f, u.data(), v.data(), n, qx.data(), qy.data(), qw.data(), (int)qw.size(), Ca.data(), dap, ws.get(n, true));
                for (int i = 0; i < n; i++)
                {
                    double J[NPARAMS];
                    modelAt(f, quad, u[i], v[i], J);
                    EXPECT_NEAR(J[P_GAIN], Ca[i], 2e-5);
                    const double Lambda = p[P_GAIN] + gu * u[i] + gv * v[i];
                    for (int q = 0; q < NGEOM; q++)
                        EXPECT_NEAR(J[q] / Lambda, da[q][i], 2e-5 + 1e-4 * std::abs(J[q] / Lambda)) << "quadrature, q " << q;
                }
                NormalSums fused, cols;
                kernel->normalEquations(f, u.data(), v.data(), val.data(), n, ng, planes, fused, ws.get(n));
                kernel->normalFromColumns(f, u.data(), v.data(), C.data(), dp, val.data(), n, ng, planes, cols);
                for (const NormalSums* s : {&fused, &cols})
                {
                    EXPECT_NEAR(s->cost, cost, 1e-5 * cost);
                    for (int a = 0; a < NPARAMS; a++)
                    {
                        EXPECT_NEAR(s->g[a], g[a], 1e-4 * std::sqrt(A[a][a] * cost) + 1e-9) << a;
                        for (int b = 0; b < NPARAMS; b++)
                            EXPECT_NEAR(s->A[a][b], A[a][b], 1e-4 * std::sqrt(A[a][a] * A[b][b]) + 1e-9) << a << "," << b;
                    }
                }
            }
    }
}

// the initial values' sums (every kernel this CPU runs) against a double reference: the Sobel
// gradients of a window with pixels outside the image and a zero zone, their orientation histogram
// and normal equations; the gray levels per quadrant
TEST(Subpix_Model, initial_value_sums_match_reference)
{
    const int NB = kOrientationBins;
    RNG rng(7);
    Mat img(40, 40, CV_8U);
    for (int y = 0; y < img.rows; y++)
        for (int x = 0; x < img.cols; x++)
            img.at<uchar>(y, x) = saturate_cast<uchar>(((x > 12 + 0.3 * y) == (y > 9 + 0.2 * x) ? 60 : 190) + rng.gaussian(6.0));
    for (const ModelKernel* kernel : availableModelKernels())
        for (int variant = 0; variant < 4; variant++)
        {
            SCOPED_TRACE(cv::format("%s, variant %d", kernel->name, variant));
            // a full window; one across the image's corner (NaN rim and pixels); one with a zero zone;
            // the coarse grid of a full window (the gradients on every other row)
            // (laid out as WindowData does: a one-pixel rim, NaN outside the image, the coarse grid
            // on even offsets; the pixels in row order)
            const int H = 8, S = 2 * H + 3;
            const Point c(variant == 1 ? 3 : 17, variant == 1 ? 3 : 15);
            std::vector<float> buf((size_t)S * S + kGradientSlack, std::numeric_limits<float>::quiet_NaN()), pu, pv, pg;
            auto at = [&](int i, int j) { return buf[(size_t)(j + H + 1) * S + i + H + 1]; };
            for (int j = -H - 1; j <= H + 1; j++)
                for (int i = -H - 1; i <= H + 1; i++)
                    if (Rect(0, 0, img.cols, img.rows).contains(c + Point(i, j)))
                        buf[(size_t)(j + H + 1) * S + i + H + 1] = img.at<uchar>(c + Point(i, j));
            for (int j = -H; j <= H; j++)
                for (int i = -H; i <= H; i++)
                {
                    const bool zero = variant == 2 && std::abs(i) <= 2 && std::abs(j) <= 1;
                    const bool coarse = variant == 3 && ((i & 1) || (j & 1));
                    if (zero || coarse || !std::isfinite(at(i, j))) continue;
                    pu.push_back((float)i); pv.push_back((float)j); pg.push_back(at(i, j));
                }
            const PixelSet px = {pu.data(), pv.data(), pg.data(), (int)pu.size()};
            const Point2d off(0.4, -0.7);
            GradientSums st;
            std::vector<float> scratch(gradientScratch(px.n, S * S));
            GradientInput in;
            in.buf = buf.data(); in.stride = S; in.rows = S;
            in.center = (H + 1) * S + H + 1;
            in.rowStep = variant == 3 ? 2 : 1;
            in.u = px.u; in.v = px.v; in.n = px.n;
            in.ox = (float)off.x; in.oy = (float)off.y; in.invR2 = 1.f / (float)(2 * 8 * 8);
            in.minShare = 0.01f; in.blurShare = 0.02f; in.scratch = scratch.data();
            kernel->gradientSums(in, st);
            // reference
            std::vector<double> gx(px.n), gy(px.n), m2(px.n, -1);
            double top = 0;
            for (int m = 0; m < px.n; m++)
            {
                const int i = (int)px.u[m], j = (int)px.v[m];
                auto a = [&](int di, int dj) { return (double)at(i + di, j + dj); };
                gx[m] = (a(1, -1) + 2 * a(1, 0) + a(1, 1)) - (a(-1, -1) + 2 * a(-1, 0) + a(-1, 1));
                gy[m] = (a(-1, 1) + 2 * a(0, 1) + a(1, 1)) - (a(-1, -1) + 2 * a(0, -1) + a(1, -1));
                const double q = gx[m] * gx[m] + gy[m] * gy[m];
                if (q > 0 && std::isfinite(q)) { m2[m] = q; top = std::max(top, q); }
            }
            double hist[NB] = {0}, slack[NB] = {0}, total = 0, gxx = 0, gxy = 0, gyy = 0, bx = 0, by = 0, s1 = 0, s2 = 0;
            int used = 0;
            for (int m = 0; m < px.n; m++)
            {
                const double dx = px.u[m] - off.x, dy = px.v[m] - off.y, taper = 1 - (dx * dx + dy * dy) / 128.0;
                if (!(m2[m] >= 0.01 * top) || !(taper > 0)) continue;
                used++;
                const double t2 = taper * taper, wgt = m2[m] * t2;
                double a = std::atan2(gy[m], gx[m]);
                if (a < 0) a += CV_PI;
                const double b = a * NB / CV_PI;
                const int bin = std::min(NB - 1, (int)b);
                hist[bin] += wgt; total += wgt;
                // (the kernel's atan2 is good to 1.5e-3 rad: a pixel that close to a bin's border may be in the next)
                if (std::abs(b - std::floor(b + 0.5)) < 2e-3 * NB / CV_PI)
                    for (int d = -1; d <= 1; d++) slack[(bin + d + NB) % NB] += wgt;
                gxx += t2 * gx[m] * gx[m]; gxy += t2 * gx[m] * gy[m]; gyy += t2 * gy[m] * gy[m];
                bx += t2 * (gx[m] * gx[m] * px.u[m] + gx[m] * gy[m] * px.v[m]);
                by += t2 * (gx[m] * gy[m] * px.u[m] + gy[m] * gy[m] * px.v[m]);
                if (m2[m] >= 0.02 * top) { const double d = std::sqrt(m2[m]) / 8; s1 += t2 * d; s2 += t2 * d * d; }
            }
            ASSERT_GT(used, 12);
            double ktotal = 0;
            for (int b = 0; b < NB; b++)
            {
                EXPECT_NEAR(st.hist[b], hist[b], slack[b] + 1e-5 * total) << "bin " << b;
                ktotal += st.hist[b];
            }
            EXPECT_NEAR(ktotal, total, 1e-5 * total);
            const double scale = gxx + gyy;
            EXPECT_NEAR(st.gxx, gxx, 1e-5 * scale); EXPECT_NEAR(st.gxy, gxy, 1e-5 * scale); EXPECT_NEAR(st.gyy, gyy, 1e-5 * scale);
            EXPECT_NEAR(st.bx, bx, 1e-5 * scale * 8); EXPECT_NEAR(st.by, by, 1e-5 * scale * 8);
            EXPECT_NEAR(st.s1g, s1, 1e-5 * s1); EXPECT_NEAR(st.s2g, s2, 1e-5 * s2);
            // the quadrants of two lines through (0.3, -0.2), beyond a margin of 1.5 px, less a reference level
            const double al = 0.35, be = 1.9, cx = 0.3, cy = -0.2, mg = 1.5, ref = 125;
            QuadrantSums qs, qn;  // with the sums of the positions, and without
            kernel->quadrantSums(px.u, px.v, px.g, px.n, (float)cx, (float)cy, (float)std::sin(al), (float)std::cos(al),
                                 (float)std::sin(be), (float)std::cos(be), (float)mg, (float)ref, true, qs);
            kernel->quadrantSums(px.u, px.v, px.g, px.n, (float)cx, (float)cy, (float)std::sin(al), (float)std::cos(al),
                                 (float)std::sin(be), (float)std::cos(be), (float)mg, (float)ref, false, qn);
            LevelSums ls;  // the X-corner levels' regression of the same pixels
            kernel->levelSums(px.u, px.v, px.g, px.n, (float)cx, (float)cy, (float)std::sin(al), (float)std::cos(al),
                              (float)std::sin(be), (float)std::cos(be), (float)mg, (float)ref, ls);
            double n[4] = {0}, g[4] = {0}, gg[4] = {0}, su[4] = {0}, sv[4] = {0};
            for (int m = 0; m < px.n; m++)
            {
                const double du = px.u[m] - cx, dv = px.v[m] - cy;
                const double a = du * std::sin(al) - dv * std::cos(al), b = du * std::sin(be) - dv * std::cos(be);
                if (!(std::abs(a) >= mg && std::abs(b) >= mg)) continue;
                const int q = 2 * (a > 0) + (b > 0);
                const double r = px.g[m] - ref;
                n[q] += 1; g[q] += r; gg[q] += r * r; su[q] += px.u[m]; sv[q] += px.v[m];
            }
            for (int q = 0; q < 4; q++)
            {
                EXPECT_EQ(qs.n[q], n[q]) << q;
                EXPECT_NEAR(qs.g[q], g[q], 1e-3 * (1 + n[q])) << q;
                EXPECT_NEAR(qs.u[q], su[q], 1e-4 * (1 + n[q])) << q;
                EXPECT_NEAR(qs.v[q], sv[q], 1e-4 * (1 + n[q])) << q;
                EXPECT_EQ(qn.n[q], qs.n[q]) << q; EXPECT_EQ(qn.g[q], qs.g[q]) << q;
                EXPECT_EQ(qn.u[q], 0.0) << q; EXPECT_EQ(qn.v[q], 0.0) << q;
            }
            // (s = +1 in quadrants 0 and 3)
            const double gsum = g[0] + g[1] + g[2] + g[3], ggsum = gg[0] + gg[1] + gg[2] + gg[3];
            EXPECT_EQ(ls.n, n[0] + n[1] + n[2] + n[3]);
            EXPECT_EQ(ls.s, n[0] + n[3] - n[1] - n[2]);
            EXPECT_NEAR(ls.g, gsum, 1e-3 * (1 + ls.n));
            EXPECT_NEAR(ls.sg, g[0] + g[3] - g[1] - g[2], 1e-3 * (1 + ls.n));
            EXPECT_NEAR(ls.gg, ggsum, 1e-5 * ggsum + 1e-3);
        }
}

}} // namespace

namespace opencv_test { namespace {
using namespace cv::subpix;

// the Cramér–Rao bound in a closed case: an orthogonal X-corner (alpha = 0, beta = pi/2) at the
// centre of a square window, sampled at pixel centres, is the product E(u) E(v) of two blurred
// steps E(t) = erf(t / (sqrt2 sigma)); by the parities of the Jacobian's columns the position
// decouples from the other five parameters, so var(x0) = sigma_n^2 / (lambda^2 sum E'(u)^2 E(v)^2)
TEST(Subpix_CRLB, closed_form_of_the_orthogonal_corner)
{
    for (double sigma : {0.8, 1.5, 2.5})
        for (int win : {3, 7, 15})
        {
            const double gain = 90, noise = 5;
            double s = 0;
            for (int v = -win; v <= win; v++)
                for (int u = -win; u <= win; u++)
                {
                    const double dE = std::sqrt(2 / CV_PI) / sigma * std::exp(-0.5 * u * u / (sigma * sigma));
                    const double E = std::erf(v / (std::sqrt(2.0) * sigma));
                    s += dE * dE * E * E;
                }
            const double expected = std::sqrt(2 * noise * noise / (gain * gain * s));
            Mat C;
            const double b = cornerPositionCRLB(Point2d(0, 0), 0, CV_PI / 2, sigma, gain, 120, noise, Size(win, win),
                                                CornerModelParams(), C);
            // (within the model's own approximations of erf and of the tails beyond kTail sigmas: 1e-5)
            EXPECT_NEAR(b, expected, 5e-5 * expected) << "sigma " << sigma << " win " << win;
            EXPECT_NEAR(C.at<double>(0, 0), C.at<double>(1, 1), 1e-6 * C.at<double>(0, 0));
            EXPECT_NEAR(C.at<double>(0, 1), 0, 1e-6 * C.at<double>(0, 0));
        }
}

// the bound from a Fisher information whose Jacobian is taken by central differences of the
// model's value (modelAt), for X- and L-corners, with the curvatures and the planes free
TEST(Subpix_CRLB, matches_finite_difference_fisher_information)
{
    const double p0[NPARAMS] = {0.23, -0.31, 0.4, 2.0, 1.3, 0, 0, 80, 120, 0, 0, 0, 0};
    const double noise = 4;
    const int win = 7;
    for (int shape : {(int)CORNER_TYPE_X, (int)CORNER_TYPE_L})
        for (int variant = 0; variant < 3; variant++)
        {
            CornerModelParams prm;
            prm.cornerType = shape;
            prm.pixelQuadrature = 2;
            prm.curvedEdges = variant == 1;
            prm.illumination = variant == 2 ? CORNER_LIGHT_PLANES : CORNER_LIGHT_UNIFORM;
            std::vector<int> idx = {P_X, P_Y, P_ALPHA, P_BETA, P_SIGMA, P_GAIN, P_OFFSET};
            if (variant == 1) { idx.push_back(P_CURV_A); idx.push_back(P_CURV_B); }
            if (variant == 2) for (int k : {P_OFFSET_U, P_OFFSET_V, P_GAIN_U, P_GAIN_V}) idx.push_back(k);
            const int np = (int)idx.size();
            PixelQuadrature quad;
            quad.set(prm.pixelQuadrature);
            Mat F = Mat::zeros(np, np, CV_64F);
            for (int v = -win; v <= win; v++)
                for (int u = -win; u <= win; u++)
                {
                    std::vector<double> J(np);
                    for (int i = 0; i < np; i++)
                    {
                        const double h = 1e-6;
                        double pp[NPARAMS], pm[NPARAMS], Jd[NPARAMS];
                        std::copy(p0, p0 + NPARAMS, pp); std::copy(p0, p0 + NPARAMS, pm);
                        pp[idx[i]] += h; pm[idx[i]] -= h;
                        CornerModel fp, fm;
                        ASSERT_TRUE(fp.set(CORNER_MODEL_EXACT, pp, 1.203, shape) && fm.set(CORNER_MODEL_EXACT, pm, 1.203, shape));
                        J[i] = (modelAt(fp, quad, u, v, Jd) - modelAt(fm, quad, u, v, Jd)) / (2 * h);
                    }
                    for (int i = 0; i < np; i++)
                        for (int k = 0; k < np; k++) F.at<double>(i, k) += J[i] * J[k] / (noise * noise);
                }
            const Mat Fi = F.inv(DECOMP_SVD);
            const double expected = std::sqrt(Fi.at<double>(0, 0) + Fi.at<double>(1, 1));
            Mat C;
            const double b = cornerPositionCRLB(Point2d(p0[P_X], p0[P_Y]), p0[P_ALPHA], p0[P_BETA], p0[P_SIGMA], p0[P_GAIN],
                                                p0[P_OFFSET], noise, Size(win, win), prm, C);
            EXPECT_NEAR(b, expected, 1e-4 * expected) << "shape " << shape << " variant " << variant;
            EXPECT_NEAR(C.at<double>(0, 1), Fi.at<double>(0, 1), 1e-3 * expected * expected);
        }
}

TEST(Subpix_CRLB, censored_levels_lower_the_information)
{
    // dark 68, bright 188 (gain 60, offset 128), noise 3
    const Size win(7, 7);
    const double b = cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win);
    CornerModelParams prm;
    prm.clipLow = -1000; prm.clipHigh = 1000;  // far outside the levels: as uncensored
    EXPECT_NEAR(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win, prm), b, 1e-12 * b);
    prm.censorClipped = false;  // (not censoring: the levels are unused)
    prm.clipHigh = 150;
    EXPECT_EQ(b, cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win, prm));
    // the bright level beyond the upper level, then farther beyond it: less information each time,
    // finite while the blurred edges keep levels below it
    prm.censorClipped = true;
    double last = b;
    for (double high : {190.0, 170.0, 150.0, 130.0})
    {
        prm.clipHigh = high;
        const double bc = cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win, prm);
        EXPECT_GT(bc, last) << "clipHigh " << high;
        EXPECT_TRUE(std::isfinite(bc));
        last = bc;
    }
    // both sides alike: a symmetric range gives the bound of the mirrored contrast
    prm.clipLow = 90; prm.clipHigh = 166;
    const double both = cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win, prm);
    EXPECT_NEAR(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, -60, 128, 3, win, prm), both, 1e-9 * both);
    prm.clipLow = NAN;
    EXPECT_THROW(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win, prm), cv::Exception);
}

TEST(Subpix_CRLB, scales_with_noise_and_contrast_and_rejects_bad_input)
{
    const Size win(7, 7);
    const double b = cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win);
    ASSERT_GT(b, 0);
    EXPECT_NEAR(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 6, win), 2 * b, 1e-9 * b);
    EXPECT_NEAR(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 120, 128, 3, win), 0.5 * b, 1e-9 * b);
    // the offset does not change the bound; a wider window lowers it; more unknowns raise it
    EXPECT_NEAR(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 10, 3, win), b, 1e-9 * b);
    EXPECT_LT(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, Size(15, 15)), b);
    CornerModelParams planes; planes.illumination = CORNER_LIGHT_PLANES;
    EXPECT_GT(cornerPositionCRLB(Point2d(0.1, 0.2), 0.5, 2.1, 1.2, 60, 128, 3, win, planes), b);
    // parallel edges: degenerate, 0
    EXPECT_EQ(0.0, cornerPositionCRLB(Point2d(0, 0), 0.5, 0.5, 1.2, 60, 128, 3, win));
    EXPECT_THROW(cornerPositionCRLB(Point2d(0, 0), 0.5, 2.1, 0, 60, 128, 3, win), cv::Exception);
    EXPECT_THROW(cornerPositionCRLB(Point2d(0, 0), 0.5, 2.1, 1.2, 60, 128, 0, win), cv::Exception);
    EXPECT_THROW(cornerPositionCRLB(Point2d(NAN, 0), 0.5, 2.1, 1.2, 60, 128, 3, win), cv::Exception);
}

}} // namespace

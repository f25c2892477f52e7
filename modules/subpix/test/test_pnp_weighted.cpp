// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"
#include "test_pose_views.hpp"

namespace opencv_test { namespace {

static const Matx33d kK(800, 0, 320, 0, 810, 240, 0, 0, 1);

struct PnPScene
{
    std::vector<Point3d> obj;
    std::vector<Point2d> img;
    Vec3d rvec = Vec3d(0.2, -0.3, 0.1), tvec = Vec3d(0.05, -0.02, 1.2);
    Mat dist;

    PnPScene(bool planar, int n = 54, double noise = 0, uint64 seed = 1, Mat d = Mat()) : dist(d)
    {
        RNG rng(seed);
        for (int i = 0; i < n; i++)
        {
            if (planar) obj.push_back(Point3d((i % 9) * 0.03 - 0.12, (i / 9) * 0.03 - 0.08, 0));
            else obj.push_back(Point3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.15, 0.15), rng.uniform(-0.1, 0.1)));
        }
        projectPoints(obj, rvec, tvec, kK, dist, img);
        for (Point2d& p : img) { p.x += rng.gaussian(noise); p.y += rng.gaussian(noise); }
    }
};

// the angle of Ra^T Rb from its sine and cosine parts (cv::Rodrigues of a matrix returns 0 below
// 1e-5 rad, which would make the bounds below vacuous)
static double rotErrDeg(const Vec3d& a, const Vec3d& b)
{
    Mat Ra, Rb; Rodrigues(Mat(a), Ra); Rodrigues(Mat(b), Rb);
    const Matx33d D(Mat(Ra.t() * Rb));
    const double s = 0.5 * std::sqrt(std::pow(D(2, 1) - D(1, 2), 2) + std::pow(D(0, 2) - D(2, 0), 2) + std::pow(D(1, 0) - D(0, 1), 2));
    return std::atan2(s, 0.5 * (D(0, 0) + D(1, 1) + D(2, 2) - 1)) * 180 / CV_PI;
}

TEST(Subpix_PnPWeighted, exact_pose_at_zero_noise)
{
    const Mat dist = Mat(Vec<double, 5>(-0.2, 0.05, 0.001, -0.002, 0)).t();
    for (bool planar : {true, false})
        for (const Mat& d : {Mat(), dist})
        {
            PnPScene sc(planar, 54, 0, 1, d);
            Vec3d r, t;
            ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, d, noArray(), r, t));
            EXPECT_LT(rotErrDeg(r, sc.rvec), 1e-7) << planar;
            EXPECT_LT(cv::norm(t - sc.tvec), 1e-9) << planar;
        }
}

TEST(Subpix_PnPWeighted, unit_weights_agree_with_solvePnP_iterative)
{
    // unit weights are the unweighted object-space optimum
    {
        PnPScene sc(true, 54, 0.5, 3);
        Vec3d r, t, r1, t1;
        ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), noArray(), r, t));
        ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), std::vector<double>(54, 1.0), r1, t1));
        EXPECT_EQ(r, r1); EXPECT_EQ(t, t1);
    }
    // object-space and reprojection optima agree within the noise: over 30 noisy scenes the two
    // estimators are about as accurate, and closer to each other than to the truth
    double eW = 0, eI = 0, eD = 0, tW = 0, tI = 0, tD = 0;
    for (int k = 0; k < 30; k++)
    {
        PnPScene sc(true, 54, 0.5, 100 + k);
        Vec3d r, t, r0, t0;
        ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), noArray(), r, t));
        ASSERT_TRUE(solvePnP(sc.obj, sc.img, kK, noArray(), r0, t0, false, SOLVEPNP_ITERATIVE));
        eW += std::pow(rotErrDeg(r, sc.rvec), 2); eI += std::pow(rotErrDeg(r0, sc.rvec), 2); eD += std::pow(rotErrDeg(r, r0), 2);
        tW += std::pow(cv::norm(t - sc.tvec), 2); tI += std::pow(cv::norm(t0 - sc.tvec), 2); tD += std::pow(cv::norm(t - t0), 2);
    }
    EXPECT_LT(eW, 1.5 * 1.5 * eI); EXPECT_LT(tW, 1.5 * 1.5 * tI);
    EXPECT_LT(eD, eI); EXPECT_LT(tD, tI);
}

TEST(Subpix_PnPWeighted, zero_weight_outlier_equals_removing_it)
{
    PnPScene sc(true, 54, 0.3, 4);
    sc.img[10] += Point2d(40, -25);  // gross outlier
    std::vector<double> w(sc.obj.size(), 1.0);
    w[10] = 0;
    Vec3d r, t, r2, t2, rb, tb;
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), w, r, t));
    std::vector<Point3d> o = sc.obj; std::vector<Point2d> im = sc.img;
    o.erase(o.begin() + 10); im.erase(im.begin() + 10);
    ASSERT_TRUE(solvePnPWeighted(o, im, kK, noArray(), noArray(), r2, t2));
    EXPECT_LT(cv::norm(r - r2), 1e-9);
    EXPECT_LT(cv::norm(t - t2), 1e-9);
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), noArray(), rb, tb));
    EXPECT_GT(rotErrDeg(rb, sc.rvec), 5 * rotErrDeg(r, sc.rvec));  // the outlier does hurt unweighted
}

TEST(Subpix_PnPWeighted, scaling_weights_changes_nothing)
{
    PnPScene sc(false, 40, 0.5, 5);
    RNG rng(6);
    std::vector<double> w(sc.obj.size()), w7(sc.obj.size());
    for (size_t i = 0; i < w.size(); i++) { w[i] = rng.uniform(0.2, 2.0); w7[i] = 7 * w[i]; }
    Vec3d r, t, r7, t7;
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), w, r, t));
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), w7, r7, t7));
    EXPECT_LT(cv::norm(r - r7), 1e-9);
    EXPECT_LT(cv::norm(t - t7), 1e-9);
}

TEST(Subpix_PnPWeighted, covariance_weights)
{
    // isotropic equal covariances = unit weights; exact data = exact pose
    PnPScene sc(true, 54, 0.4, 8);
    Mat cov(54, 4, CV_64F);
    for (int i = 0; i < 54; i++) { cov.at<double>(i, 0) = 0.25; cov.at<double>(i, 1) = 0; cov.at<double>(i, 2) = 0; cov.at<double>(i, 3) = 0.25; }
    Vec3d r, t, r1, t1;
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), cov, r, t));
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), noArray(), r1, t1));
    EXPECT_LT(rotErrDeg(r, r1), 0.02);
    PnPScene ex(true, 54, 0, 8);
    ASSERT_TRUE(solvePnPWeighted(ex.obj, ex.img, kK, noArray(), cov, r, t));
    EXPECT_LT(rotErrDeg(r, ex.rvec), 1e-7);
}

TEST(Subpix_PnPWeighted, bad_input)
{
    PnPScene sc(true);
    Vec3d r, t;
    std::vector<Point2d> fewer(sc.img.begin(), sc.img.end() - 1);
    EXPECT_THROW(solvePnPWeighted(sc.obj, fewer, kK, noArray(), noArray(), r, t), cv::Exception);
    std::vector<double> w(sc.obj.size(), 1.0);
    w[3] = -1;
    EXPECT_THROW(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), w, r, t), cv::Exception);
    w[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), w, r, t), cv::Exception);
    w[3] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), w, r, t), cv::Exception);
    std::vector<double> wrong(5, 1.0);
    EXPECT_THROW(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), wrong, r, t), cv::Exception);
    std::vector<Point2d> nanImg = sc.img; nanImg[2].x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(solvePnPWeighted(sc.obj, nanImg, kK, noArray(), noArray(), r, t), cv::Exception);
    EXPECT_THROW(solvePnPWeighted(sc.obj, sc.img, Matx33d::zeros(), noArray(), noArray(), r, t), cv::Exception);
    // documented false: too few weighted points, all-zero weights, collinear points
    const Vec3d r0(9, 9, 9), t0(9, 9, 9);
    r = r0; t = t0;
    std::vector<double> zeros(sc.obj.size(), 0.0);
    EXPECT_FALSE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), zeros, r, t));
    std::vector<double> three(sc.obj.size(), 0.0); three[0] = three[1] = three[2] = 1;
    EXPECT_FALSE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), three, r, t));
    std::vector<Point3d> line; std::vector<Point2d> lineImg;
    for (int i = 0; i < 9; i++) line.push_back(Point3d(i * 0.03, 0, 0));
    projectPoints(line, sc.rvec, sc.tvec, kK, noArray(), lineImg);
    EXPECT_FALSE(solvePnPWeighted(line, lineImg, kK, noArray(), noArray(), r, t));
    EXPECT_EQ(r0, r); EXPECT_EQ(t0, t);  // untouched on failure
}

// the whitened pose error d = e^T C^-1 e over views of known image noise (test_pose_views.hpp):
// chi-square with 6 degrees of freedom when C is right (mean 6; its standard error over 500 views
// 0.15); rotations up to 1.7 rad, where the Rodrigues vector's Jacobian d rvec / d omega is far from
// the identity
struct PoseCoverage
{
    double meanD2 = 0, medianFactor = 0;

    PoseCoverage(subpix_pose_views::Given given, int views, uint64 seed)
    {
        RNG rng(seed);
        std::vector<double> d2, factor;
        for (int v = 0; v < views; v++)
        {
            const subpix_pose_views::NoisyView nv = subpix_pose_views::noisyView(rng, kK, given);
            Vec3d r, t;
            Mat C;
            double f = 0;
            if (!solvePnPWeightedEx(nv.obj, nv.img, kK, noArray(), nv.cov, r, t, C, f) || C.rows != 6 || C.cols != 6 || C.type() != CV_64F)
            {
                d2.push_back(1e9);
                continue;
            }
            d2.push_back(subpix_pose_views::whitenedPoseError(r, t, nv.rvec, nv.tvec, C));
            factor.push_back(f);
        }
        for (double x : d2) meanD2 += x / views;
        std::sort(factor.begin(), factor.end());
        medianFactor = factor.empty() ? 0 : factor[factor.size() / 2];
    }
};

TEST(Subpix_PnPWeighted, pose_covariance_coverage)
{
    // right covariances: chi-square 6 on average, the residual confirms them (factor ~1)
    const PoseCoverage right(subpix_pose_views::COVARIANCES_EXACT, 500, 11);
    EXPECT_NEAR(right.meanD2, 6, 0.9);
    EXPECT_NEAR(right.medianFactor, 1, 0.1);
    // covariances nine times too small: the residual's test rejects them and scales the pose's
    const PoseCoverage small(subpix_pose_views::COVARIANCES_NINE_TIMES_TOO_SMALL, 500, 12);
    EXPECT_NEAR(small.meanD2, 6, 0.9);
    EXPECT_NEAR(small.medianFactor, 9, 1.0);
    // unit weights: the scale from the residual alone
    const PoseCoverage unit(subpix_pose_views::UNIT_WEIGHTS, 500, 13);
    EXPECT_NEAR(unit.meanD2, 6, 0.9);
    // gross errors with zero weight change nothing
    const PoseCoverage outl(subpix_pose_views::OUTLIERS_ZERO_WEIGHT, 500, 14);
    EXPECT_NEAR(outl.meanD2, 6, 0.9);
}

TEST(Subpix_PnPWeighted, pose_covariance_outputs)
{
    PnPScene sc(true, 54, 0.3, 21);
    Vec3d r, t, r1, t1;
    Mat C;
    double f = -1;
    ASSERT_TRUE(solvePnPWeightedEx(sc.obj, sc.img, kK, noArray(), noArray(), r, t, C, f));
    ASSERT_TRUE(solvePnPWeighted(sc.obj, sc.img, kK, noArray(), noArray(), r1, t1));
    EXPECT_EQ(r, r1); EXPECT_EQ(t, t1);  // the same pose
    ASSERT_EQ(C.size(), Size(6, 6)); ASSERT_EQ(C.type(), CV_64F);
    EXPECT_EQ(cv::norm(C, C.t(), NORM_INF), 0);
    Mat ev; eigen(C, ev);
    EXPECT_GT(ev.at<double>(5), 0);
    EXPECT_GT(f, 0);
    // with image covariances the factor is the whitened residual per degree of freedom: dimensionless
    Mat cov(54, 4, CV_64F, Scalar(0));
    cov.col(0).setTo(0.09); cov.col(3).setTo(0.09);
    ASSERT_TRUE(solvePnPWeightedEx(sc.obj, sc.img, kK, noArray(), cov, r, t, C, f));
    EXPECT_NEAR(f, 1, 0.35);
    // documented false: fewer than 4 weighted points for the covariance (3 suffice for the pose)
    PnPScene gen(false, 20, 0.3, 22);
    std::vector<double> three(20, 0.0); three[0] = three[5] = three[11] = 1;
    const Vec3d r0(9, 9, 9);
    r = r0;
    EXPECT_FALSE(solvePnPWeightedEx(gen.obj, gen.img, kK, noArray(), three, r, t, C, f));
    EXPECT_EQ(r, r0);
}

TEST(Subpix_PnPWeighted, input_layouts)
{
    PnPScene sc(true, 54, 0, 9);
    std::vector<Point3f> of; std::vector<Point2f> imf;
    for (size_t i = 0; i < sc.obj.size(); i++) { of.push_back(Point3f(sc.obj[i])); imf.push_back(Point2f(sc.img[i])); }
    Mat objN3 = Mat(sc.obj).reshape(1, 54), imgN2 = Mat(sc.img).reshape(1, 54);
    Vec3d r1, t1, r2, t2;
    ASSERT_TRUE(solvePnPWeighted(of, imf, kK, noArray(), noArray(), r1, t1));
    ASSERT_TRUE(solvePnPWeighted(objN3, imgN2, kK, noArray(), Mat(54, 1, CV_32F, Scalar(1)), r2, t2));
    EXPECT_LT(rotErrDeg(r1, sc.rvec), 1e-3);
    EXPECT_LT(rotErrDeg(r2, sc.rvec), 1e-7);
}

// the boxplot self-check of Eq. 12 on a hand-computed example
TEST(Subpix_CornerWeights, boxplot_hand_example)
{
    // sorted: 1 2 3 4 5 6 7 8 9 40; type-7 quartiles: Q1 = 3.25, Q3 = 7.75, IQR = 4.5
    // fences: [3.25 - 6.75, 7.75 + 6.75] = [-3.5, 14.5] -> only 40 is out
    const std::vector<double> e = {5, 1, 40, 3, 2, 9, 4, 8, 6, 7};
    Mat w;
    cornerWeights(e, w);
    ASSERT_EQ(10, w.rows);
    for (int i = 0; i < 10; i++) EXPECT_EQ(i == 2 ? 0.0 : 1.0, w.at<double>(i)) << i;
    // whisker 0.5: fences [1, 10] -> 40 out, all others in
    cornerWeights(e, w, CORNER_WEIGHTS_BOXPLOT, 0.5);
    EXPECT_EQ(0.0, w.at<double>(2)); EXPECT_EQ(1.0, w.at<double>(1));
    // whisker 0.1: fences [2.8, 8.2] -> 1, 2, 9, 40 out
    cornerWeights(e, w, CORNER_WEIGHTS_BOXPLOT, 0.1);
    const double expect[10] = {1, 0, 0, 1, 0, 0, 1, 1, 1, 1};
    for (int i = 0; i < 10; i++) EXPECT_EQ(expect[i], w.at<double>(i)) << i;
}

TEST(Subpix_CornerWeights, failed_corners_and_information_weights)
{
    Mat res(4, CORNER_RESULT_COLS, CV_64F, Scalar(0));
    const double rmse[4] = {2.0, 2.1, 1.9, -1};
    const double var[4] = {1e-4, 4e-4, 1e-4, 0};
    for (int i = 0; i < 4; i++)
    {
        res.at<double>(i, CORNER_COL_STATUS) = i == 3 ? CORNER_DEGENERATE : CORNER_CONVERGED;
        res.at<double>(i, CORNER_COL_RMSE) = rmse[i];
        res.at<double>(i, CORNER_COL_COV_XX) = res.at<double>(i, CORNER_COL_COV_YY) = var[i];
    }
    Mat w;
    cornerWeights(res, w);
    EXPECT_EQ(1.0, w.at<double>(0)); EXPECT_EQ(0.0, w.at<double>(3));
    cornerWeights(res, w, CORNER_WEIGHTS_INFORMATION);
    EXPECT_NEAR(1.0, w.at<double>(0), 1e-12);
    EXPECT_NEAR(0.5, w.at<double>(1), 1e-12);  // twice the standard deviation
    EXPECT_EQ(0.0, w.at<double>(3));
    EXPECT_THROW(cornerWeights(std::vector<double>(3, 1.0), w, CORNER_WEIGHTS_INFORMATION), cv::Exception);
    EXPECT_THROW(cornerWeights(std::vector<double>(3, 1.0), w, CORNER_WEIGHTS_BOXPLOT, -1), cv::Exception);
    EXPECT_THROW(cornerWeights(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}, w), cv::Exception);
}

}} // namespace

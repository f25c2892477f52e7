// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The known lens: the renderer's camera models against OpenCV's, and the fit in the straightened
// frame (CornerModelParams::cameraMatrix, distCoeffs, fisheye).
#include "test_precomp.hpp"

namespace opencv_test { namespace {
using subpix_test::dist;

const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

//! a 1 x n row of coefficients
Mat coeffs(std::initializer_list<double> v) { return Mat(std::vector<double>(v), true).reshape(1, 1); }

//! a 6x6-square board (20 mm squares) whose inner corner (3, 3) lies at field angle theta
//! (azimuth 0.5 rad), 160 mm away, turned by 0.35 rad about two axes from facing the camera:
//! 50 px squares at f = 400 px, where the lens bends the edges visibly inside the window
struct LensScene
{
    Mat K = Mat(Matx33d(400, 0, 640, 0, 400, 480, 0, 0, 1));
    Mat dist;
    bool fisheye = false;
    Mat rvec, tvec;
    Point2d truth;

    LensScene(const Mat& d, bool fe, double theta) : dist(d), fisheye(fe)
    {
        const Vec3d ray(std::sin(theta) * std::cos(0.5), std::sin(theta) * std::sin(0.5), std::cos(theta));
        Vec3d e1 = Vec3d(1, 0, 0) - ray[0] * ray;
        e1 *= 1.0 / cv::norm(e1);
        const Vec3d e2 = ray.cross(e1);
        Matx33d F(e1[0], e2[0], ray[0], e1[1], e2[1], ray[1], e1[2], e2[2], ray[2]), T;
        Rodrigues(Vec3d(0.35, -0.35, 0.2), T);
        const Matx33d R = F * T;
        const Vec3d t = 160 * ray - R * Vec3d(60, 60, 0);
        Rodrigues(Mat(R), rvec);
        tvec = Mat(t).clone();
        Mat c;
        projectChessboardCorners(c, K, dist, rvec, tvec, Size(6, 6), 20, fisheye);
        truth = Point2d(c.at<Vec2d>(2 * 5 + 2));  // corner (3, 3)
    }
    //! noise-free float image of the 81 x 81 pixels around the corner, and the camera of that patch
    Mat patch(Point& origin, Mat& Kp) const
    {
        origin = Point(cvRound(truth.x) - 40, cvRound(truth.y) - 40);
        Mat img;
        renderChessboard(img, Rect(origin, Size(81, 81)), K, dist, rvec, tvec, Size(6, 6), 20, 40, 210, 1.0, 16, fisheye);
        Kp = K.clone();
        Kp.at<double>(0, 2) -= origin.x; Kp.at<double>(1, 2) -= origin.y;
        return img;
    }
};

const double kFisheyeK[4] = {0.02, -0.004, 0.0005, -0.00003};

#if defined(HAVE_OPENCV_CALIB3D) || defined(HAVE_OPENCV_GEOMETRY)
TEST(Subpix_Lens, projection_matches_opencv)
{
    // the renderer's ground truth through each lens model against cv::projectPoints / cv::fisheye
    const Mat sets[] = {coeffs({-0.3, 0.08, 0.001, -0.002}),
                        coeffs({-0.3, 0.08, 0.001, -0.002, 0.01}),
                        coeffs({-0.3, 0.08, 0.001, -0.002, 0.01, 0.1, 0.01, 0.001}),
                        coeffs({-0.3, 0.08, 0.001, -0.002, 0.01, 0.1, 0.01, 0.001, 0.002, -0.001, 0.001, 0.0005}),
                        coeffs({-0.3, 0.08, 0.001, -0.002, 0.01, 0.1, 0.01, 0.001, 0.002, -0.001, 0.001, 0.0005, 0, 0}),
                        Mat(1, 4, CV_64F, (void*)kFisheyeK)};
    for (int s = 0; s < 6; s++)
    {
        const bool fe = s == 5;
        const LensScene sc(sets[s], fe, fe ? 1.2 : 0.6);
        Mat mine;
        projectChessboardCorners(mine, sc.K, sc.dist, sc.rvec, sc.tvec, Size(6, 6), 20, fe);
        std::vector<Point3d> obj;
        for (int j = 1; j < 6; j++)
            for (int i = 1; i < 6; i++) obj.push_back(Point3d(20.0 * i, 20.0 * j, 0));
        std::vector<Point2d> ref;
        if (fe) fisheye::projectPoints(obj, ref, sc.rvec, sc.tvec, sc.K, sc.dist);
        else projectPoints(obj, sc.rvec, sc.tvec, sc.K, sc.dist, ref);
        ASSERT_EQ(ref.size(), mine.total());
        double worst = 0;
        for (size_t i = 0; i < ref.size(); i++) worst = std::max(worst, dist(Point2d(mine.at<Vec2d>((int)i)), ref[i]));
        EXPECT_LT(worst, 1e-8) << "coefficients " << sc.dist;
    }
}
#endif

TEST(Subpix_Lens, fit_with_the_lens_removes_the_bending)
{
    // strong barrel distortion at a 35-degree field angle, and a fisheye at 60 degrees: without the
    // lens the straight edges cannot follow the bent ones; with it the corner is exact but for the
    // blur of a curved edge, which moves it by sigma^2 / 2R towards the centre of curvature
    // (0.003 px here, where the images of lines bend with radii of a few hundred pixels)
    struct Case { Mat dist; bool fisheye; double theta; };
    const Case cases[] = {{coeffs({-0.3, 0.08, 0, 0, 0}), false, 35 * CV_PI / 180},
                          {Mat(1, 4, CV_64F, (void*)kFisheyeK).clone(), true, 60 * CV_PI / 180}};
    for (const Case& c : cases)
    {
        const LensScene sc(c.dist, c.fisheye, c.theta);
        Point origin; Mat Kp;
        const Mat img = sc.patch(origin, Kp);
        const Point2d truth = sc.truth - Point2d(origin);
        const std::vector<Point2f> start(1, Point2f((float)truth.x + 0.6f, (float)truth.y - 0.4f));
        double err[2], covTrace = 0;
        for (int withLens = 0; withLens < 2; withLens++)
        {
            CornerModelParams prm;
            if (withLens) { prm.cameraMatrix = Kp; prm.distCoeffs = c.dist; prm.fisheye = c.fisheye; }
            std::vector<Point2f> pts = start;
            Mat res;
            cornerSubPixModelEx(img, pts, Size(12, 12), Size(-1, -1), kCrit, res, prm);
            ASSERT_EQ(CORNER_CONVERGED, (int)res.at<double>(0, CORNER_COL_STATUS)) << "fisheye " << c.fisheye << " lens " << withLens;
            err[withLens] = dist(Point2d(pts[0]), truth);
            if (withLens) covTrace = res.at<double>(0, CORNER_COL_COV_XX) + res.at<double>(0, CORNER_COL_COV_YY);
        }
        EXPECT_GT(err[0], 0.02) << "the scene must bend the edges (fisheye " << c.fisheye << ")";
        EXPECT_LT(err[1], 0.1 * err[0]) << "fisheye " << c.fisheye;
        EXPECT_LT(err[1], 0.005) << "fisheye " << c.fisheye << ", without the lens " << err[0];
        EXPECT_GT(covTrace, 0);
        EXPECT_TRUE(std::isfinite(covTrace));
    }
}

TEST(Subpix_Lens, pinhole_camera_changes_nothing)
{
    // a camera matrix without distortion: lines are straight already, the default fit runs
    const LensScene sc(Mat(), false, 0.5);
    Point origin; Mat Kp;
    const Mat img = sc.patch(origin, Kp);
    const Point2d truth = sc.truth - Point2d(origin);
    std::vector<Point2f> a(1, Point2f((float)truth.x + 0.7f, (float)truth.y + 0.3f)), b = a;
    Mat ra, rb;
    CornerModelParams prm;
    cornerSubPixModelEx(img, a, Size(12, 12), Size(-1, -1), kCrit, ra, prm);
    prm.cameraMatrix = Kp;
    cornerSubPixModelEx(img, b, Size(12, 12), Size(-1, -1), kCrit, rb, prm);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(0, cv::norm(ra, rb, NORM_INF));
    EXPECT_LT(dist(Point2d(a[0]), truth), 0.01);
    // cv::calibrateCamera's 14 coefficients with the tilt 0 are a lens like the others (all 0 here)
    prm.distCoeffs = Mat::zeros(1, 14, CV_64F);
    std::vector<Point2f> c14(1, Point2f((float)truth.x + 0.7f, (float)truth.y + 0.3f));
    Mat r14;
    cornerSubPixModelEx(img, c14, Size(12, 12), Size(-1, -1), kCrit, r14, prm);
    EXPECT_EQ(a[0], c14[0]);
}

TEST(Subpix_Lens, bad_lens_is_rejected)
{
    Mat img(64, 64, CV_8U, Scalar(128));
    std::vector<Point2f> c(1, Point2f(32, 32));
    const Mat K = Mat(Matx33d(400, 0, 32, 0, 400, 32, 0, 0, 1));
    struct Bad { Mat K, dist; bool fisheye; };
    const Bad bad[] = {
        {Mat::eye(2, 2, CV_64F), Mat(), false},                                    // not 3x3
        {Mat(Matx33d(-400, 0, 32, 0, 400, 32, 0, 0, 1)), Mat(), false},  // negative focal length
        {Mat(Matx33d(400, 0, 32, 0, 400, 32, 0, 1, 1)), Mat(), false},   // not a camera matrix
        {K, coeffs({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.01, 0}), false},         // tilted sensor
        {K, Mat::zeros(1, 6, CV_64F), false},                                      // no such model
        {K, Mat::zeros(1, 5, CV_64F), true},                                       // fisheye takes 4
        {K, coeffs({std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}), false},
        {Mat(), Mat::zeros(1, 5, CV_64F), false},                                  // distortion without a camera
        {Mat(), Mat(), true}};
    for (const Bad& b : bad)
    {
        CornerModelParams prm;
        prm.cameraMatrix = b.K; prm.distCoeffs = b.dist; prm.fisheye = b.fisheye;
        std::vector<Point2f> pts = c;
        EXPECT_THROW(cornerSubPixModelEx(img, pts, Size(5, 5), Size(-1, -1), kCrit, noArray(), prm), cv::Exception)
            << "K " << b.K << " dist " << b.dist << " fisheye " << b.fisheye;
        EXPECT_EQ(c, pts);
        Mat f;
        if (!b.K.empty())
        {
            EXPECT_THROW(renderChessboard(f, Rect(0, 0, 8, 8), b.K, b.dist, Vec3d(0, 0, 0), Vec3d(0, 0, 100), Size(2, 2), 10, 0, 255, 1, 1, b.fisheye),
                         cv::Exception);
        }
    }
}

}} // namespace

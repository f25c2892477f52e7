// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Test scenes built on the module's one renderer (cv::renderChessboard / projectChessboardCorners).
#ifndef OPENCV_SUBPIX_TEST_SYNTHETIC_HPP
#define OPENCV_SUBPIX_TEST_SYNTHETIC_HPP

namespace opencv_test { namespace subpix_test {

//! One corner of a board: rotation and shear (angle between the edges, degrees) set through the
//! pose and the camera skew; the board's corner `node` lands on `corner`. By default the inner
//! (X) corner (2, 2) of a 4x4-square board; squares = 1x1 and node = (0, 0) gives the L-corner of
//! one dark square on a bright ground.
struct CornerScene
{
    double rotation = 0.3, shearDeg = 90, squarePx = 40, psf = 1.0;
    double gMin = 40, gMax = 210, noise = 0;
    int depth = CV_8U, supersample = 8;
    Size size = Size(64, 64);
    Point2d corner = Point2d(31.3, 32.6);
    Size squares = Size(4, 4);
    Point node = Point(2, 2);

    static CornerScene lCorner()
    {
        CornerScene sc;
        sc.squares = Size(1, 1); sc.node = Point(0, 0);
        return sc;
    }

    Mat camera() const
    {
        const double f = squarePx;
        const double skew = f / std::tan(shearDeg * CV_PI / 180.0);
        // camera point of board corner `node` with R = Rz(rotation), t = (0, 0, 1)
        const double c = std::cos(rotation), s = std::sin(rotation);
        const double x = node.x * c - node.y * s, y = node.x * s + node.y * c;
        Mat K(3, 3, CV_64F, Scalar(0));
        K.at<double>(0, 0) = f; K.at<double>(0, 1) = skew; K.at<double>(0, 2) = corner.x - (f * x + skew * y);
        K.at<double>(1, 1) = f; K.at<double>(1, 2) = corner.y - f * y; K.at<double>(2, 2) = 1;
        return K;
    }
    //! angle between the two edges in the image (degrees, 0..180): the camera skew and the
    //! rotation about the optical axis combine, so shearDeg is exact only for rotation = 0
    double actualShearDeg() const
    {
        const double f = squarePx, skew = f / std::tan(shearDeg * CV_PI / 180.0);
        const double c = std::cos(rotation), s = std::sin(rotation);
        const double a1 = std::atan2(f * s, f * c + skew * s), a2 = std::atan2(f * c, -f * s + skew * c);
        double d = std::abs(a2 - a1) * 180 / CV_PI;
        if (d > 180) d = 360 - d;
        return d;
    }
    Mat rvec() const { return Mat(Vec3d(0, 0, rotation)); }
    Mat tvec() const { return Mat(Vec3d(0, 0, 1)); }

    //! the true corner: the renderer's own projection (inner corners), or the same pinhole
    //! projection of the node (board outline)
    Point2d truth() const
    {
        const bool inner = node.x > 0 && node.y > 0 && node.x < squares.width && node.y < squares.height;
        if (inner)
        {
            Mat pts;
            projectChessboardCorners(pts, camera(), noArray(), rvec(), tvec(), squares, 1.0);
            return Point2d(pts.at<Vec2d>((node.y - 1) * (squares.width - 1) + node.x - 1));
        }
        // R = Rz(rotation), t = (0, 0, 1): the camera point is (R X, 1)
        const Mat K = camera();
        const double c = std::cos(rotation), s = std::sin(rotation);
        const double x = node.x * c - node.y * s, y = node.x * s + node.y * c;
        return Point2d(K.at<double>(0, 0) * x + K.at<double>(0, 1) * y + K.at<double>(0, 2),
                       K.at<double>(1, 1) * y + K.at<double>(1, 2));
    }

    //! all 9 inner corners of the board, each moved by (dx, dy) from a seeded U(-jitter, jitter)
    std::vector<Point2f> allCorners(double jitter, uint64 seed = 3) const
    {
        Mat truthAll;
        projectChessboardCorners(truthAll, camera(), noArray(), rvec(), tvec(), squares, 1.0);
        RNG rng(seed);
        std::vector<Point2f> c;
        for (int i = 0; i < (int)truthAll.total(); i++)
            c.push_back(Point2f((float)(truthAll.at<Vec2d>(i)[0] + rng.uniform(-jitter, jitter)),
                                (float)(truthAll.at<Vec2d>(i)[1] + rng.uniform(-jitter, jitter))));
        return c;
    }

    //! noise-free float rendering
    Mat renderFloat() const
    {
        Mat img;
        renderChessboard(img, Rect(Point(0, 0), size), camera(), noArray(), rvec(), tvec(), squares, 1.0,
                         gMin, gMax, psf, supersample);
        return img;
    }

    //! rendering + Gaussian noise (seeded) + quantisation to `depth`
    Mat render(uint64 seed = 1) const
    {
        Mat img = renderFloat();
        if (noise > 0)
        {
            Mat n(img.size(), CV_32F);
            RNG rng(seed);
            rng.fill(n, RNG::NORMAL, 0, noise);
            img += n;
        }
        Mat out;
        img.convertTo(out, depth);  // integer depths: rounded and saturated
        return out;
    }
};

//! A marker-like target on the renderer: 8 x 8 cells of 1/8 unit, a bright margin of one cell, a
//! dark border ring, 4 x 4 seeded bits inside; the scene's camera (rotation, shear) puts the
//! pattern's origin at sc.corner, so the marker's outline is a parallelogram of 6/8 squarePx
struct MarkerScene
{
    CornerScene sc;
    Mat pattern;
    explicit MarkerScene(uint64 seed = 7)
    {
        sc.squarePx = 120; sc.size = Size(190, 190); sc.node = Point(0, 0); sc.corner = Point2d(50.3, 20.6); sc.psf = 1.5;
        pattern = Mat(8, 8, CV_8U, Scalar(255));
        pattern(Rect(1, 1, 6, 6)).setTo(0);
        RNG rng(seed);
        for (int j = 2; j < 6; j++)
            for (int i = 2; i < 6; i++) pattern.at<uchar>(j, i) = rng.uniform(0, 2) ? 255 : 0;
    }
    //! the scene's camera at pattern point (X, Y) (units: the pattern is 1 x 1)
    Point2d project(double X, double Y) const
    {
        const Mat K = sc.camera();
        const double c = std::cos(sc.rotation), s = std::sin(sc.rotation);
        const double x = X * c - Y * s, y = X * s + Y * c;
        return Point2d(K.at<double>(0, 0) * x + K.at<double>(0, 1) * y + K.at<double>(0, 2), K.at<double>(1, 1) * y + K.at<double>(1, 2));
    }
    //! the marker's four outer corners, in order
    std::vector<Point2d> truth() const
    {
        return {project(1 / 8.0, 1 / 8.0), project(7 / 8.0, 1 / 8.0), project(7 / 8.0, 7 / 8.0), project(1 / 8.0, 7 / 8.0)};
    }
    //! the exact rendering (CV_32F, no noise)
    Mat renderFloat() const
    {
        Mat img;
        renderPlanarTarget(img, Rect(Point(), sc.size), sc.camera(), noArray(), sc.rvec(), sc.tvec(), pattern, 1 / 8.0,
                           sc.gMin, sc.gMax, sc.psf, sc.supersample);
        return img;
    }
    //! rendering + seeded Gaussian noise, at the scene's depth
    Mat render(uint64 seed = 1) const
    {
        Mat img = renderFloat();
        if (sc.noise > 0)
        {
            Mat n(img.size(), CV_32F);
            RNG rng(seed);
            rng.fill(n, RNG::NORMAL, 0, sc.noise);
            img += n;
        }
        Mat out;
        img.convertTo(out, sc.depth);
        return out;
    }
    //! the true corners moved by a seeded U(-jitter, jitter) per coordinate
    std::vector<Point2f> start(double jitter, uint64 seed) const
    {
        RNG rng(seed);
        std::vector<Point2f> c;
        for (const Point2d& t : truth())
            c.push_back(Point2f((float)(t.x + rng.uniform(-jitter, jitter)), (float)(t.y + rng.uniform(-jitter, jitter))));
        return c;
    }
};

inline double dist(Point2d a, Point2d b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }

//! row i of a cornerSubPixModelEx result is a model fit: refined (status below CORNER_FAILED) by the
//! X- or L-model, not by the gradient fallback
inline bool isModelFit(const Mat& res, int i = 0)
{
    return res.at<double>(i, CORNER_COL_STATUS) < CORNER_FAILED && res.at<double>(i, CORNER_COL_TYPE) != CORNER_TYPE_GRADIENT;
}

//! cornerSubPixModelEx on one corner from start (default parameters); the refined corner, its result row in res
inline Point2d refineOne(const Mat& img, Point2d start, int winSize, const TermCriteria& crit, Mat& res)
{
    std::vector<Point2f> c(1, Point2f((float)start.x, (float)start.y));
    cornerSubPixModelEx(img, c, Size(winSize, winSize), Size(-1, -1), crit, res);
    return Point2d(c[0]);
}

}} // namespace

#endif

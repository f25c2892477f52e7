// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Test scenes built on the module's one renderer (cv::renderChessboard / projectChessboardCorners).
#ifndef OPENCV_SUBPIX_TEST_SYNTHETIC_HPP
#define OPENCV_SUBPIX_TEST_SYNTHETIC_HPP

namespace opencv_test { namespace subpix_test {

//! One corner of a 4x4-square board: rotation and shear (angle between the edges, degrees)
//! set through the pose and the camera skew; the board's inner corner (2, 2) lands on `corner`.
struct CornerScene
{
    double rotation = 0.3, shearDeg = 90, squarePx = 40, psf = 1.0;
    double gMin = 40, gMax = 210, noise = 0;
    int depth = CV_8U, supersample = 8;
    Size size = Size(64, 64);
    Point2d corner = Point2d(31.3, 32.6);

    Mat camera() const
    {
        const double f = squarePx;
        const double skew = f / std::tan(shearDeg * CV_PI / 180.0);
        // camera point of board corner (2, 2) with R = Rz(rotation), t = (0, 0, 1)
        const double c = std::cos(rotation), s = std::sin(rotation);
        const double x = 2 * c - 2 * s, y = 2 * s + 2 * c;
        return (Mat_<double>(3, 3) << f, skew, corner.x - (f * x + skew * y), 0, f, corner.y - f * y, 0, 0, 1);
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
    Mat rvec() const { return (Mat_<double>(3, 1) << 0, 0, rotation); }
    Mat tvec() const { return (Mat_<double>(3, 1) << 0, 0, 1); }

    //! the true corner, from the renderer's own projection
    Point2d truth() const
    {
        Mat pts;
        projectChessboardCorners(pts, camera(), noArray(), rvec(), tvec(), Size(4, 4), 1.0);
        return Point2d(pts.at<Vec2d>(4)[0], pts.at<Vec2d>(4)[1]);  // (2, 2) of the 3x3 inner corners
    }

    //! all 9 inner corners of the board, each moved by (dx, dy) from a seeded U(-jitter, jitter)
    std::vector<Point2f> allCorners(double jitter, uint64 seed = 3) const
    {
        Mat truthAll;
        projectChessboardCorners(truthAll, camera(), noArray(), rvec(), tvec(), Size(4, 4), 1.0);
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
        renderChessboard(img, Rect(Point(0, 0), size), camera(), noArray(), rvec(), tvec(), Size(4, 4), 1.0,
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
        if (depth == CV_8U || depth == CV_16U) img.convertTo(out, depth);  // rounds and saturates
        else img.convertTo(out, depth);
        return out;
    }
};

inline double dist(Point2d a, Point2d b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }

}} // namespace

#endif

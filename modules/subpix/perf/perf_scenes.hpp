// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Scenes shared by the perf tests (opencv_perf_subpix) and the repo's benchmark (subpix_bench):
// rendered with the module's exact renderer, so each comes with its true corners.
#ifndef OPENCV_SUBPIX_PERF_SCENES_HPP
#define OPENCV_SUBPIX_PERF_SCENES_HPP

#include <algorithm>
#include <vector>
#include "opencv2/core.hpp"
#include "opencv2/subpix.hpp"

namespace cv { namespace subpix_scenes {

//! A calibration board: the 8-bit image, the true inner corners and starting corners (truth + U(-1, 1) px).
struct BoardScene
{
    Mat image;
    std::vector<Point2f> truth, init;
    Mat K, dist;  // the camera it was rendered with
};

/** inner corners of a board whose centre is on the optical axis, sq px per square there, turned
by a few degrees (mild perspective); gray levels 30 and 220, Gaussian PSF psf px, noise of
standard deviation noise gray levels, lens distortion dist (cv::projectPoints' coefficients);
rng draws the noise and then the starting corners */
inline BoardScene boardScene(Size inner, double sq, double psf, double noise, RNG& rng, const Mat& dist = Mat())
{
    const Size squares(inner.width + 1, inner.height + 1);
    const Size imgSize((squares.width + 2) * (int)sq, (squares.height + 2) * (int)sq);
    const double z = 1.05 * std::max(squares.width, squares.height);  // depth of the centre, in squares
    const Matx33d K(sq * z, 0, 0.5 * imgSize.width, 0, sq * z, 0.5 * imgSize.height, 0, 0, 1);
    const Vec3d r(0.05, -0.08, 0.1);
    // t = (0, 0, z) - R c: the board's centre c on the axis (R by Rodrigues' formula)
    const double th = norm(r);
    const Vec3d k = r * (1 / th), c(0.5 * squares.width, 0.5 * squares.height, 0);
    const Vec3d Rc = c * std::cos(th) + k.cross(c) * std::sin(th) + k * (k.dot(c) * (1 - std::cos(th)));
    const Vec3d t = Vec3d(0, 0, z) - Rc;
    BoardScene b;
    Mat f, truth;
    renderChessboard(f, Rect(Point(0, 0), imgSize), Mat(K), dist, Mat(r), Mat(t), squares, 1.0, 30, 220, psf, 4);
    Mat n(f.size(), CV_32F);
    rng.fill(n, RNG::NORMAL, 0, noise);
    f += n;
    f.convertTo(b.image, CV_8U);
    projectChessboardCorners(truth, Mat(K), dist, Mat(r), Mat(t), squares, 1.0);
    b.K = Mat(K).clone();
    b.dist = dist.clone();
    for (int i = 0; i < (int)truth.total(); i++)
    {
        const Point2f p((float)truth.at<Vec2d>(i)[0], (float)truth.at<Vec2d>(i)[1]);
        b.truth.push_back(p);
        b.init.push_back(p + Point2f(rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f)));
    }
    return b;
}

}} // namespace cv::subpix_scenes

#endif

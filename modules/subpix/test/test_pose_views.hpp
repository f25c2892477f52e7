// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Views of a planar 9x6 grid with per-point anisotropic image noise of known 2x2 covariance: the
// coverage of solvePnPWeightedEx's pose covariance (test_pnp_weighted.cpp, subpix_bench posecov).
// Include after OpenCV's calib3d (4.x) or geometry (5.x) header.
#ifndef OPENCV_SUBPIX_TEST_POSE_VIEWS_HPP
#define OPENCV_SUBPIX_TEST_POSE_VIEWS_HPP

#include <vector>

namespace subpix_pose_views {

//! what the weights say of the noise: its covariances, covariances nine times too small, nothing
//! (unit weights, isotropic noise), or its covariances with every tenth point a gross error at zero weight
enum Given { COVARIANCES_EXACT = 0, COVARIANCES_NINE_TIMES_TOO_SMALL, UNIT_WEIGHTS, OUTLIERS_ZERO_WEIGHT };

struct NoisyView
{
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    cv::Mat cov;        // N x 4 (row-major 2x2), as solvePnPWeighted reads them; empty for unit weights
    cv::Vec3d rvec, tvec;
};

//! a random pose (rotations U(-1, 1) rad per axis, 0.8-1.6 m away) of the 30 mm grid, projected by K,
//! noise Rot(th) (a z1, b z2) with axes a, b ~ U(0.1, 0.6) px (0.3 px each for unit weights)
inline NoisyView noisyView(cv::RNG& rng, const cv::Matx33d& K, Given given)
{
    NoisyView v;
    v.rvec = cv::Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    v.tvec = cv::Vec3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.08, 0.08), rng.uniform(0.8, 1.6));
    for (int i = 0; i < 54; i++) v.obj.push_back(cv::Point3d((i % 9) * 0.03 - 0.12, (i / 9) * 0.03 - 0.08, 0));
    cv::projectPoints(v.obj, v.rvec, v.tvec, K, cv::noArray(), v.img);
    cv::Mat cov(54, 4, CV_64F);
    for (int i = 0; i < 54; i++)
    {
        const double a = given == UNIT_WEIGHTS ? 0.3 : rng.uniform(0.1, 0.6), b = given == UNIT_WEIGHTS ? 0.3 : rng.uniform(0.1, 0.6);
        const double th = rng.uniform(0.0, CV_PI), c = std::cos(th), s = std::sin(th);
        const double z1 = rng.gaussian(1.0), z2 = rng.gaussian(1.0);
        v.img[i] += cv::Point2d(c * a * z1 - s * b * z2, s * a * z1 + c * b * z2);
        // Sigma = Rot(th) diag(a^2, b^2) Rot(th)^T, as told
        const double k = given == COVARIANCES_NINE_TIMES_TOO_SMALL ? 1.0 / 9 : 1.0;
        cov.at<double>(i, 0) = k * (c * c * a * a + s * s * b * b);
        cov.at<double>(i, 1) = cov.at<double>(i, 2) = k * c * s * (a * a - b * b);
        cov.at<double>(i, 3) = k * (s * s * a * a + c * c * b * b);
        // the self-check's rejects: gross errors given zero weight (an all-zero covariance)
        if (given == OUTLIERS_ZERO_WEIGHT && i % 10 == 3)
        {
            v.img[i] += cv::Point2d(rng.uniform(-6.0, 6.0), rng.uniform(-6.0, 6.0));
            cov.row(i).setTo(0);
        }
    }
    if (given != UNIT_WEIGHTS) v.cov = cov;
    return v;
}

//! the whitened pose error e^T C^-1 e, e = (rvec - truth, tvec - truth)
inline double whitenedPoseError(const cv::Vec3d& r, const cv::Vec3d& t, const cv::Vec3d& rTrue, const cv::Vec3d& tTrue, const cv::Mat& C)
{
    cv::Mat e(6, 1, CV_64F);
    for (int k = 0; k < 3; k++) { e.at<double>(k) = r[k] - rTrue[k]; e.at<double>(3 + k) = t[k] - tTrue[k]; }
    return cv::Mat(e.t() * C.inv(cv::DECOMP_SVD) * e).at<double>(0);
}

} // namespace subpix_pose_views

#endif

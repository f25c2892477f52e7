// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The calibrated lens (pixel <-> ray of sight) shared by the renderer and by the lens-aware fit,
// and the straightened frame a window is fitted in when the lens is known.
#ifndef OPENCV_SUBPIX_LENS_HPP
#define OPENCV_SUBPIX_LENS_HPP

#include <vector>
#include "opencv2/core.hpp"

namespace cv { namespace subpix {

/** A camera matrix with the distortion of cv::projectPoints, k1, k2, p1, p2[, k3[, k4, k5, k6[,
s1, s2, s3, s4[, tauX = 0, tauY = 0]]]] (the rational and thin-prism terms; no tilted sensor), or of cv::fisheye, k1..k4 of
\f$\theta_d = \theta(1 + k_1\theta^2 + k_2\theta^4 + k_3\theta^6 + k_4\theta^8)\f$. The skew
element K(0,1) is honoured by both. */
class Lens
{
public:
    //! throws cv::Exception (messages start with fn) for a camera matrix that is not 3x3 upper
    //! triangular with positive focal lengths and K(2,2) = 1, or a wrong number of coefficients
    Lens(InputArray cameraMatrix, InputArray distCoeffs, bool fisheye, const char* fn);
    //! some coefficient is not 0 (a pinhole otherwise)
    bool distorted() const { return distorted_; }
    //! direction of the ray imaged at the pixel (not normalised; z = 1 for the standard model);
    //! false where no ray of the lens lands (beyond the fold of a strong distortion). start: the
    //! ray of a nearby pixel, where the inversion starts (fewer steps), or 0 (or a zero vector)
    bool ray(Point2d pixel, Vec3d& r, const Vec3d* start = 0) const;
    //! the pixel where the ray is imaged; false behind a pinhole-type lens (z <= 0) or at theta >= pi
    bool project(const Vec3d& r, Point2d& pixel) const;

private:
    //! standard model: distorted normalised point of the undistorted one, and its Jacobian
    Vec2d distort(const Vec2d& x, Matx22d* J) const;
    //! fisheye: theta_d(theta) and its derivative
    double thetaD(double theta, double* d) const;

    double fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0, skew_ = 0;
    double k_[12] = {0};  // standard: k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4; fisheye: k1..k4
    bool fisheye_ = false, distorted_ = false;
};

/** The frame a window is fitted in when the lens is known: the gnomonic (pinhole) projection about
the ray of the window's centre pixel, where the scene's straight lines are straight, mapped by an
affine map that makes it agree with the pixel grid at the centre (the frame's point (u, v) is the
pixel offset (u, v) from the centre, to first order). The blur stays the image's: at the centre the
frame's unit is the pixel. */
class StraightFrame
{
public:
    //! false when the centre pixel has no ray
    bool set(const Lens& lens, Point2d centre);
    //! frame point (relative to the centre) of an image pixel; false where the pixel has no ray.
    //! near (optional): the ray of a nearby pixel on input (see Lens::ray), this pixel's on output
    bool toFrame(Point2d pixel, Point2d& s, Vec3d* near = 0) const;
    /** frame points of the window's pixel grid, offsets (i, j) from the centre pixel, |i| <= hw,
    |j| <= hh, row by row into s: exact on every other row and column (and one beyond an odd
    window edge), the rest by cubic interpolation along the rows, then the columns (the map is
    smooth: 4e-7 px off at most where the lens bends lines with radii of a few hundred pixels,
    within the rounding of the float coordinates). false when some of those points have no ray. */
    bool gridToFrame(int hw, int hh, std::vector<Point2d>& s) const;
    //! image pixel of a frame point; false where it has no image
    bool toImage(Point2d s, Point2d& pixel) const;
    //! d(image) / d(frame) at frame point s (central differences); false where it has no image
    bool jacobianToImage(Point2d s, Matx22d& J) const;

private:
    const Lens* lens_ = 0;
    Point2d centre_;
    Matx33d R_;        // camera frame -> frame whose z axis is the centre's ray
    Matx22d A_, Ai_;   // gnomonic coordinates -> frame, and back
};

}} // namespace cv::subpix

#endif

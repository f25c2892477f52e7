// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Pieces the samples share.
#ifndef SUBPIX_SAMPLES_UTILITY_HPP
#define SUBPIX_SAMPLES_UTILITY_HPP

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/opencv_modules.hpp>
#ifdef HAVE_OPENCV_CALIB3D    // OpenCV 4.x
#  include <opencv2/calib3d.hpp>
#else                         // 5.x: calib3d split up
#  include <opencv2/geometry.hpp>   // solvePnP, projectPoints, Rodrigues
#  include <opencv2/calib.hpp>      // calibrateCamera
#  include <opencv2/objdetect.hpp>  // findChessboardCorners, drawChessboardCorners
#endif

namespace subpix_samples {

//! cv::putText, or nothing where this OpenCV has no text rendering (5.x built without HarfBuzz
//! raises StsNotImplemented): the figures then have no labels
inline void drawLabel(cv::Mat& img, const std::string& text, cv::Point org, double scale, cv::Scalar color)
{
    try { cv::putText(img, text, org, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA); }
    catch (const cv::Exception& e) { if (e.code != cv::Error::StsNotImplemented) throw; }
}

//! the refinement window (winSize) for corners spacing px apart: half the spacing minus one pixel
//! (a margin for the blur), within 2..15, so that no window reaches the next corner
inline int windowForSpacing(double spacing)
{
    return std::max(2, std::min(15, (int)std::floor(spacing / 2) - 1));
}

//! the refinement window (winSize) for chessboard views with board.width x board.height corners
//! (cv::findChessboardCorners order): half the smallest distance between neighbouring corners
//! minus one pixel (a margin for the blur), within 2..15, so that no window reaches the next corner
inline int windowFromSpacing(const std::vector<std::vector<cv::Point2f> >& views, cv::Size board)
{
    double dmin = 1e9;
    for (const std::vector<cv::Point2f>& c : views)
        for (int j = 0; j < board.height; j++)
            for (int i = 0; i < board.width; i++)
            {
                const cv::Point2f p = c[j * board.width + i];
                if (i + 1 < board.width) dmin = std::min(dmin, (double)cv::norm(p - c[j * board.width + i + 1]));
                if (j + 1 < board.height) dmin = std::min(dmin, (double)cv::norm(p - c[(j + 1) * board.width + i]));
            }
    return windowForSpacing(dmin);
}

} // namespace subpix_samples

#endif

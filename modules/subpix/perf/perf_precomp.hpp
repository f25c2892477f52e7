// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#ifndef OPENCV_SUBPIX_PERF_PRECOMP_HPP
#define OPENCV_SUBPIX_PERF_PRECOMP_HPP

#include "opencv2/ts.hpp"
#include "opencv2/imgproc.hpp"
#include "opencv2/subpix.hpp"
#include "opencv2/opencv_modules.hpp"
#if defined(HAVE_OPENCV_GEOMETRY)  // OpenCV 5.x: solvePnP, projectPoints in geometry
#  include "opencv2/geometry.hpp"
#  define SUBPIX_PERF_HAVE_PNP 1
#  ifdef HAVE_OPENCV_OBJDETECT      // find4QuadCornerSubpix, findChessboardCornersSB
#    include "opencv2/objdetect.hpp"
#    define SUBPIX_PERF_HAVE_CHESSBOARD 1
#  endif
#elif defined(HAVE_OPENCV_CALIB3D)  // OpenCV 4.x: all of them in calib3d
#  include "opencv2/calib3d.hpp"
#  define SUBPIX_PERF_HAVE_PNP 1
#  define SUBPIX_PERF_HAVE_CHESSBOARD 1
#endif
#include "perf_scenes.hpp"

namespace opencv_test {
using namespace perf;
}

#endif

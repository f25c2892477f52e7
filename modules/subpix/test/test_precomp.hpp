// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// One copy of every test, two harnesses: OpenCV's ts in-tree, plain GoogleTest standalone.
#ifndef OPENCV_SUBPIX_TEST_PRECOMP_HPP
#define OPENCV_SUBPIX_TEST_PRECOMP_HPP

#ifdef SUBPIX_STANDALONE
#  include <gtest/gtest.h>
#  include "opencv2/core.hpp"
#  include "opencv2/imgproc.hpp"
#  include "opencv2/imgcodecs.hpp"  // (in-tree, opencv2/ts.hpp brings it)
#  define CV_TEST_MAIN(resourcesubdir) \
    int main(int argc, char** argv) { ::testing::InitGoogleTest(&argc, argv); return RUN_ALL_TESTS(); }
namespace opencv_test { using namespace cv; }
#else
#  include "opencv2/ts.hpp"
#endif
#include "opencv2/opencv_modules.hpp"
#if defined(HAVE_OPENCV_GEOMETRY)   // 5.x: solvePnP, projectPoints, Rodrigues, fisheye
#  include "opencv2/geometry.hpp"
#elif defined(HAVE_OPENCV_CALIB3D)  // 4.x
#  include "opencv2/calib3d.hpp"
#endif

#include <thread>
#include <functional>
#include <fstream>
#include <sstream>
#include "opencv2/subpix.hpp"
#include "test_synthetic.hpp"

#endif

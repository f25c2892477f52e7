// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_SUBPIX_PRECOMP_HPP
#define OPENCV_SUBPIX_PRECOMP_HPP

#include "opencv2/subpix.hpp"
#include "opencv2/core/utility.hpp"
#include "opencv2/imgproc.hpp"

#ifdef __OPENCV_BUILD
#  include "opencv2/core/private.hpp"      // in-tree: CV_INSTRUMENT_REGION, HAVE_EIGEN (cvconfig.h)
#  ifndef HAVE_EIGEN
#    error "the subpix module needs Eigen 3 (apt-get install libeigen3-dev, then re-run cmake)"
#  endif
#else
#  define CV_INSTRUMENT_REGION()               // standalone build against an installed OpenCV
#endif

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#endif

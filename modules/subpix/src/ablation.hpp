// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The ablation study's switches (scripts/ablation.sh, doc/results/ablation.md). Only a library
// built with SUBPIX_ABLATION (the standalone build's cmake option of that name) reads them; in
// every other build a threshold is its constant and every attempt runs.
//   OPENCV_SUBPIX_SKIP_ATTEMPTS   names of CornerRefinement::kFinishAttempts, separated by ';'
//   OPENCV_SUBPIX_THRESHOLDS      name=value pairs of the thresholds declared with SUBPIX_THRESHOLD,
//                                 separated by ';' (e.g. "kResidualFloor=0;kRecentreDeviation=1e300")
#ifndef OPENCV_SUBPIX_ABLATION_HPP
#define OPENCV_SUBPIX_ABLATION_HPP

namespace cv { namespace subpix {

//! whether OPENCV_SUBPIX_SKIP_ATTEMPTS names the attempt (false outside a SUBPIX_ABLATION build)
bool attemptSkipped(const char* name);

#ifdef SUBPIX_ABLATION
//! the value OPENCV_SUBPIX_THRESHOLDS gives the threshold name, else value
double ablatedThreshold(const char* name, double value);
#define SUBPIX_THRESHOLD(type, name, value) \
    static const type name = static_cast<type>(::cv::subpix::ablatedThreshold(#name, value))
#else
#define SUBPIX_THRESHOLD(type, name, value) constexpr type name = value
#endif

}}  // namespace cv::subpix

#endif

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The ablation study's switches (ablation.hpp): read from the environment in a SUBPIX_ABLATION
// build only.
#include "precomp.hpp"
#include "ablation.hpp"

#include <cstdlib>
#include <sstream>
#include <string>

namespace cv { namespace subpix {

#ifdef SUBPIX_ABLATION

//! the ';'-separated entries of the environment variable var
static std::vector<std::string> entries(const char* var)
{
    std::vector<std::string> out;
    const char* env = std::getenv(var);
    if (!env) return out;
    std::stringstream list(env);
    std::string e;
    while (std::getline(list, e, ';'))
        if (!e.empty()) out.push_back(e);
    return out;
}

double ablatedThreshold(const char* name, double value)
{
    const std::string key = std::string(name) + "=";
    for (const std::string& e : entries("OPENCV_SUBPIX_THRESHOLDS"))
        if (e.compare(0, key.size(), key) == 0)
        {
            char* end = 0;
            const double v = std::strtod(e.c_str() + key.size(), &end);
            CV_Assert(end && *end == '\0' && "OPENCV_SUBPIX_THRESHOLDS: a value is not a number");
            return v;
        }
    return value;
}

bool attemptSkipped(const char* name)
{
    for (const std::string& e : entries("OPENCV_SUBPIX_SKIP_ATTEMPTS"))
        if (e == name) return true;
    return false;
}
#else
bool attemptSkipped(const char*) { return false; }
#endif

}}  // namespace cv::subpix

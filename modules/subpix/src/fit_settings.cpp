// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// What cornerSubPixModelEx and cornerSubPixQuad share before and after their fits: the checks of
// the image and the common parameters, the settings from the caller's, the corners read and
// written back in the caller's type.
#include "precomp.hpp"
#include "corner_fit.hpp"

namespace cv { namespace subpix {

FitSettings fitSettings(int depth, TermCriteria criteria, double defaultShift, const CornerModelParams& params)
{
    FitSettings s;
    s.params = params;
    s.criteria = criteria;
    // the criteria: at most 100 iterations, eps >= 0 (none when not finite)
    s.maxIters = (criteria.type & TermCriteria::COUNT) ? std::min(std::max(criteria.maxCount, 1), 100) : 100;
    s.eps = (criteria.type & TermCriteria::EPS) ? std::max(criteria.epsilon, 0.0) : 0.0;
    if (!std::isfinite(s.eps)) s.eps = 0;
    s.maxShift = params.maxShift > 0 ? params.maxShift : defaultShift;
    // integer depths: the rounding noise, a minimum contrast of 1 % of the range
    s.quantNoise = depth == CV_8U || depth == CV_16U ? std::sqrt(1.0 / 12) : 0.0;
    s.minContrast = params.minContrast > 0 ? params.minContrast
                  : depth == CV_8U ? 0.01 * 255 : depth == CV_16U ? 0.01 * 65535 : 0.0;
    s.params.lmMaxRejects = std::max(0, std::min(params.lmMaxRejects, 100));
    setClipLevels(params, depth, s);
    return s;
}

void checkImageAndParams(const Mat& img, const CornerModelParams& params, const char* fn)
{
    if (img.empty())
        CV_Error_(Error::StsBadArg, ("%s: the image is empty", fn));
    const int depth = img.depth(), cn = img.channels();
    if (!((depth == CV_8U || depth == CV_16U || depth == CV_32F || depth == CV_64F) && (cn == 1 || cn == 3 || cn == 4)))
        CV_Error_(Error::StsUnsupportedFormat, ("%s: the image must be 8U, 16U, 32F or 64F with 1, 3 or 4 channels (it is %s)",
                                                fn, typeToString(img.type()).c_str()));
    if (!(params.lmDamping >= 0 && params.lmDamping < 1e6))
        CV_Error_(Error::StsOutOfRange, ("%s: CornerModelParams::lmDamping must be in [0, 1e6) (it is %g)", fn, params.lmDamping));
    if (!(std::isfinite(params.clipLow) && std::isfinite(params.clipHigh) &&
          (params.clipLow < params.clipHigh || (params.clipLow == 0 && params.clipHigh == 0))))
        CV_Error_(Error::StsOutOfRange, ("%s: CornerModelParams::clipLow must be below clipHigh (or both 0: the depth's limits); "
                                         "they are %g, %g", fn, params.clipLow, params.clipHigh));
    if (!(std::isfinite(params.minContrast) && std::isfinite(params.maxShift)))
        CV_Error_(Error::StsOutOfRange, ("%s: CornerModelParams::minContrast and maxShift must be finite", fn));
}

CallerCorners::CallerCorners(InputOutputArray corners) : m(corners.getMat())
{
    count = m.empty() ? 0 : m.checkVector(2, CV_32F);
    isDouble = count < 0;
    if (isDouble) count = m.checkVector(2, CV_64F);
    pts.resize(std::max(count, 0));
    for (int n = 0; n < count; n++) pts[n] = isDouble ? m.ptr<Point2d>()[n] : Point2d(m.ptr<Point2f>()[n]);
}

void CallerCorners::writeBack(const std::vector<Point2d>& refined)
{
    for (int n = 0; n < count; n++)
    {
        if (isDouble) m.ptr<Point2d>()[n] = refined[n];
        else m.ptr<Point2f>()[n] = Point2f((float)refined[n].x, (float)refined[n].y);
    }
}

}} // namespace cv::subpix

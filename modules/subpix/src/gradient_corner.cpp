// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The gradient fallback: cv::cornerSubPix for the corners no model explains.
#include "precomp.hpp"
#include "corner_fit.hpp"
#include "gray.hpp"

namespace cv { namespace subpix {

bool gradientCorner(const Mat& img, Point2d c0, Size win, Size zeroZone, const TermCriteria& crit, Point2d& out)
{
    std::vector<Point2f> c(1, Point2f((float)c0.x, (float)c0.y));
    // cv::cornerSubPix needs 8UC1 or 32FC1 and an image larger than the window by a 2-pixel rim
    const auto fits = [&](const Mat& m) { return m.cols >= 2 * win.width + 5 && m.rows >= 2 * win.height + 5; };
    if (img.type() == CV_8UC1 || img.type() == CV_32FC1)
    {
        if (!fits(img)) return false;
        cornerSubPix(img, c, win, zeroZone, crit);
    }
    else
    {
        // a 32F gray patch that holds every window cornerSubPix reads: its iterations stay within
        // winSize of the start (it resets the point otherwise), plus the window and a rim
        const Point p(cvRound(c0.x), cvRound(c0.y));
        const Rect roi = Rect(p.x - 2 * win.width - 3, p.y - 2 * win.height - 3, 4 * win.width + 7, 4 * win.height + 7) &
                         Rect(0, 0, img.cols, img.rows);
        const Mat gray = grayPatch(img, roi);
        if (!fits(gray)) return false;
        c[0] -= Point2f((float)roi.x, (float)roi.y);
        cornerSubPix(gray, c, win, zeroZone, crit);
        c[0] += Point2f((float)roi.x, (float)roi.y);
    }
    out = Point2d(c[0].x, c[0].y);
    return std::isfinite(out.x) && std::isfinite(out.y);
}

}} // namespace cv::subpix

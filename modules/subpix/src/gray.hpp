// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The module's one gray conversion, for every API: the corner fit's windows, the quad fit's bands
// and the gradient fallback's patches see the same gray level at a pixel of the same image.
#ifndef OPENCV_SUBPIX_GRAY_HPP
#define OPENCV_SUBPIX_GRAY_HPP

#include "opencv2/core.hpp"

namespace cv { namespace subpix {

//! len pixels from p (cn channels: 1 gray, 3 BGR, 4 BGRA) as gray levels: the value itself, or
//! 0.114 B + 0.587 G + 0.299 R (cv::COLOR_BGR2GRAY's weights) in double, not rounded to the
//! image's depth (cvtColor rounds an 8-bit image's gray to an integer)
template<typename T> inline void grayRow(const T* p, int cn, int len, float* out)
{
    if (cn == 1)
        for (int i = 0; i < len; i++) out[i] = (float)p[i];
    else
        for (int i = 0; i < len; i++, p += cn) out[i] = (float)(0.114 * p[0] + 0.587 * p[1] + 0.299 * p[2]);
}

//! pixels x .. x + len - 1 of row y of img (depth 8U, 16U, 32F or 64F; the caller keeps them inside it)
inline void grayRow(const Mat& img, int y, int x, int len, float* out)
{
    const int cn = img.channels();
    switch (img.depth())
    {
    case CV_8U:  grayRow(img.ptr<uchar>(y) + x * cn, cn, len, out); break;
    case CV_16U: grayRow(img.ptr<ushort>(y) + x * cn, cn, len, out); break;
    case CV_32F: grayRow(img.ptr<float>(y) + x * cn, cn, len, out); break;
    default:     grayRow(img.ptr<double>(y) + x * cn, cn, len, out); break;
    }
}

//! the pixels roi of img (inside it) as a CV_32F gray patch
inline Mat grayPatch(const Mat& img, Rect roi)
{
    Mat gray(roi.size(), CV_32F);
    for (int j = 0; j < roi.height; j++) grayRow(img, roi.y + j, roi.x, roi.width, gray.ptr<float>(j));
    return gray;
}

}} // namespace cv::subpix

#endif

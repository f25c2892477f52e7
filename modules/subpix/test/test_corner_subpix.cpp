// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"

namespace opencv_test { namespace {
using namespace subpix_test;

TEST(Subpix_CornerSubPixModel, recovers_noise_free_corner)
{
    CornerScene sc;
    Mat img = sc.render();
    const Point2d truth = sc.truth();
    std::vector<Point2f> c(1, Point2f((float)truth.x + 0.8f, (float)truth.y - 0.6f));
    Mat res;
    cornerSubPixModelEx(img, c, Size(10, 10), Size(-1, -1), TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 50, 1e-4), res);
    std::cout << res << std::endl << c[0] << " truth " << truth << std::endl;
    EXPECT_EQ(CORNER_CONVERGED, (int)res.at<double>(0, CORNER_COL_STATUS));
    EXPECT_LT(dist(Point2d(c[0]), truth), 0.01);
}

}} // namespace

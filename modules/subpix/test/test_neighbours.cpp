// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Neighbouring corners inside the window (CornerModelParams::neighbourCells): the corners of one
// call bound each other's cells.
#include "test_precomp.hpp"
#include "../perf/perf_scenes.hpp"  // the perf tests' board

namespace opencv_test { namespace {

static const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

//! RMS error of the corners of b refined at winSize win (all in one call), and the failures
static double boardRms(const subpix_scenes::BoardScene& b, int win, bool cells, int& failures, Mat* results = 0)
{
    std::vector<Point2f> c = b.init;
    Mat res;
    CornerModelParams prm;
    prm.neighbourCells = cells;
    cornerSubPixModelEx(b.image, c, Size(win, win), Size(-1, -1), kCrit, res, prm);
    double s = 0;
    failures = 0;
    for (size_t i = 0; i < c.size(); i++)
    {
        failures += res.at<double>((int)i, CORNER_COL_STATUS) >= CORNER_FAILED;
        { const double e = cv::norm(c[i] - b.truth[i]); s += e * e; }
    }
    if (results) *results = res;
    return std::sqrt(s / c.size());
}

TEST(Subpix_Neighbours, small_squares_do_not_degrade_with_the_window)
{
    // 12 px squares: from winSize 9 the window reaches the neighbours' edges
    RNG rng(1212);
    const subpix_scenes::BoardScene b = subpix_scenes::boardScene(Size(20, 15), 12, 1.0, 3, rng);
    int f5 = 0, f11 = 0, fWhole = 0, f15 = 0;
    const double rms5 = boardRms(b, 5, true, f5);
    const double rms11 = boardRms(b, 11, true, f11);
    const double rms15 = boardRms(b, 15, true, f15);
    const double whole11 = boardRms(b, 11, false, fWhole);
    EXPECT_EQ(0, f5);
    EXPECT_EQ(0, f11);
    EXPECT_EQ(0, f15);
    EXPECT_LE(rms11, rms5);           // a larger window still gains (measured 0.0130 vs 0.0156)
    EXPECT_LE(rms15, 1.1 * rms5);
    EXPECT_LE(rms11, 0.5 * whole11);  // the whole window is biased by the neighbours' edges (0.043)
}

TEST(Subpix_Neighbours, a_corner_without_neighbours_in_reach_is_fitted_whole)
{
    // large squares: no neighbour's line reaches the window, so the cells change nothing
    RNG rng(2424);
    const subpix_scenes::BoardScene b = subpix_scenes::boardScene(Size(8, 6), 48, 1.2, 3, rng);
    int fa = 0, fb = 0;
    Mat ra, rb;
    boardRms(b, 7, true, fa, &ra);
    boardRms(b, 7, false, fb, &rb);
    EXPECT_EQ(0, cv::norm(ra, rb, NORM_INF));
    // and a corner passed alone is the same corner passed with the others
    for (int i : {0, 9, 20})
    {
        std::vector<Point2f> one(1, b.init[i]);
        Mat r1;
        cornerSubPixModelEx(b.image, one, Size(7, 7), Size(-1, -1), kCrit, r1);
        EXPECT_EQ(0, cv::norm(r1.row(0), ra.row(i), NORM_INF)) << "corner " << i;
    }
}

TEST(Subpix_Neighbours, cells_do_not_depend_on_order_or_threads)
{
    RNG rng(1616);
    const subpix_scenes::BoardScene b = subpix_scenes::boardScene(Size(10, 8), 14, 1.0, 3, rng);
    // the corners in reverse order, one thread, against the board's order in parallel
    std::vector<Point2f> fwd = b.init, rev(b.init.rbegin(), b.init.rend());
    Mat rf, rr;
    CornerModelParams serial;
    serial.useThreads = false;
    cornerSubPixModelEx(b.image, fwd, Size(11, 11), Size(-1, -1), kCrit, rf);
    cornerSubPixModelEx(b.image, rev, Size(11, 11), Size(-1, -1), kCrit, rr, serial);
    const int n = (int)fwd.size();
    for (int i = 0; i < n; i++)
    {
        EXPECT_EQ(fwd[i], rev[n - 1 - i]) << "corner " << i;
        EXPECT_EQ(0, cv::norm(rf.row(i), rr.row(n - 1 - i), NORM_INF)) << "corner " << i;
    }
    // a duplicate of a corner and non-finite corners are not neighbours
    std::vector<Point2f> dup = b.init;
    dup.push_back(b.init[5]);
    dup.push_back(Point2f(std::numeric_limits<float>::quiet_NaN(), 3.f));
    Mat rd;
    cornerSubPixModelEx(b.image, dup, Size(11, 11), Size(-1, -1), kCrit, rd);
    EXPECT_EQ(0, cv::norm(rd.rowRange(0, n), rf, NORM_INF));
    EXPECT_EQ(0, cv::norm(rd.row(n), rf.row(5), NORM_INF));
    EXPECT_EQ(CORNER_OUTSIDE, (int)rd.at<double>(n + 1, CORNER_COL_STATUS));
}

}} // namespace

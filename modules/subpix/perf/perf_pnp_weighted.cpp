// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "perf_precomp.hpp"

#ifdef SUBPIX_PERF_HAVE_PNP  // (solvePnPWeighted needs calib3d in 4.x, geometry in 5.x)
namespace opencv_test { namespace {

enum { PNP_WEIGHTED = 0, PNP_ITERATIVE = 1 };
CV_ENUM(PnPMethod, PNP_WEIGHTED, PNP_ITERATIVE)

typedef tuple<PnPMethod, int> PnPParams;
typedef TestBaseWithParam<PnPParams> PnPWeighted;

PERF_TEST_P(PnPWeighted, planar_points, testing::Combine(PnPMethod::all(), testing::Values(25, 54, 300)))
{
    const int method = get<0>(GetParam()), n = get<1>(GetParam());
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    const Vec3d rvec(0.2, -0.3, 0.1), tvec(0.05, -0.02, 1.2);
    RNG rng(11);
    std::vector<Point3d> obj;
    std::vector<Point2d> img;
    std::vector<double> w;
    for (int i = 0; i < n; i++)
    {
        obj.push_back(Point3d(rng.uniform(-0.15, 0.15), rng.uniform(-0.1, 0.1), 0));
        w.push_back(rng.uniform(0.5, 2.0));
    }
    projectPoints(obj, rvec, tvec, K, noArray(), img);
    for (Point2d& p : img) { p.x += rng.gaussian(0.5); p.y += rng.gaussian(0.5); }
    Mat r, t;
    TEST_CYCLE()
    {
        if (method == PNP_WEIGHTED) solvePnPWeighted(obj, img, K, noArray(), w, r, t);
        else solvePnP(obj, img, K, noArray(), r, t, false, SOLVEPNP_ITERATIVE);
    }
    SANITY_CHECK_NOTHING();
}

}} // namespace
#endif

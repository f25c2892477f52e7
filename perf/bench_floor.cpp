// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The speed study's floor: one pass of the model kernel. The one part of the benchmark that uses
// the module's private headers (the kernels are not public API).
#include "bench_common.hpp"
#include "corner_model.hpp"
#include "model_kernel.hpp"

namespace bench {

//! time of one kernel pass (model values, Jacobian and normal equations) over all pixels of a
//! (2 win + 1)^2 window, a corner of sigma 1.5 at its centre with edges 60 degrees and 150 degrees
//! (the median of 21 repetitions of 200 passes)
double kernelPassMicros(int win, int model)
{
    std::vector<float> u, v, g;
    for (int j = -win; j <= win; j++)
        for (int i = -win; i <= win; i++) { u.push_back((float)i); v.push_back((float)j); g.push_back(125.f + (i * j > 0 ? 90.f : -90.f)); }
    double p[subpix::NPARAMS] = {0.3, -0.2, CV_PI / 3, 5 * CV_PI / 6, 1.5, 0, 0, 90, 125};
    subpix::CornerModel f;
    f.set(model, p, 1.203);
    subpix::BatchWorkspace ws;
    const subpix::KernelScratch sc = ws.get((int)u.size());
    subpix::NormalSums sums;
    const subpix::ModelKernel& k = subpix::modelKernel();
    std::vector<double> reps;
    for (int r = 0; r < 21; r++)
    {
        const auto t0 = std::chrono::steady_clock::now();
        for (int q = 0; q < 200; q++) k.normalEquations(f, u.data(), v.data(), g.data(), (int)u.size(), subpix::P_CURV_A, false, sums, sc);
        reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / 200);
    }
    return medianOf(reps);
}

//! the window-size table: one call on a 300-corner board per method, single thread, median of

const char* kernelName() { return subpix::modelKernel().name; }

} // namespace bench

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The fit's inner loop: the model and its Jacobian at many pixels (float, 16 pixels at a time) and
// the normal equations they give. Compiled once per instruction set (model_kernel*.cpp, the
// implementation in model_kernel.simd.hpp) and chosen at run time: the best one the CPU supports.
#ifndef OPENCV_SUBPIX_MODEL_KERNEL_HPP
#define OPENCV_SUBPIX_MODEL_KERNEL_HPP

#include <vector>
#include "corner_model.hpp"

namespace cv { namespace subpix {

//! buffers of a kernel call, reused between calls
struct BatchWorkspace
{
    std::vector<int> idx1, idx2;
};

//! sums of the normal equations over pixels: J^T J, J^T r (r = model - data) and sum r^2
struct NormalSums
{
    double A[NPARAMS][NPARAMS];
    double g[NPARAMS];
    double cost;
};

struct ModelKernel
{
    const char* name;
    /** C_f[i] and dC[j][i] (j < NGEOM) at the n points (u, v), and the tier of each point (0: far
    from both edges, C = +-1, dC = 0; 1: near one edge; 2: near the apex; 1 for the tanh model). */
    void (*evalBatch)(const CornerFrame& f, const float* u, const float* v, int n, float* C,
                      float* const* dC, unsigned char* tier, BatchWorkspace& ws);
    /** normal equations of the model at f (pixel centres, no quadrature) over the n pixels
    (u, v, val): J = (lambda dC[0..ng), 0.., C, 1), ng = NGEOM with curved edges, P_CURV_A without */
    void (*normalEquations)(const CornerFrame& f, const float* u, const float* v, const float* val, int n,
                            int ng, NormalSums& out, BatchWorkspace& ws);
    /** the same from values and Jacobian columns already computed (the quadrature path) */
    void (*normalFromColumns)(const CornerFrame& f, const float* C, const float* const* dC, const float* val,
                              int n, int ng, NormalSums& out);
};

//! the kernels compiled into the library that this CPU can run, the baseline first
CV_EXPORTS std::vector<const ModelKernel*> availableModelKernels();
//! the fastest of availableModelKernels() (chosen once)
CV_EXPORTS const ModelKernel& modelKernel();

//! evalBatch of the chosen kernel
inline void evalBatch(const CornerFrame& f, const float* u, const float* v, int n, float* C, float* const* dC,
                      unsigned char* tier, BatchWorkspace& ws)
{
    modelKernel().evalBatch(f, u, v, n, C, dC, tier, ws);
}

}} // namespace cv::subpix

#endif

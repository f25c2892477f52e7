// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The fit's inner loop: the model and its Jacobian at many pixels (float, 32 pixels at a time) and
// the normal equations they give; and the sums of the initial values over the window's pixels (its
// gradients, its gray levels per quadrant). Compiled once per instruction set (model_kernel*.cpp, the
// implementation in model_kernel.simd.hpp) and chosen at run time: the best one the CPU supports.
#ifndef OPENCV_SUBPIX_MODEL_KERNEL_HPP
#define OPENCV_SUBPIX_MODEL_KERNEL_HPP

#include <algorithm>
#include <vector>
#include "corner_model.hpp"

namespace cv { namespace subpix {

/** Scratch of a kernel call: raw buffers of at least n elements each. The kernels use no
std::vector (nor other out-of-line library code) so that nothing compiled for one instruction set
can be shared with another through the linker. */
struct KernelScratch
{
    int* idx0 = 0;                  // points far from both edges (the illumination path)
    int* idx1 = 0;                  // points near one edge
    int* idx2 = 0;                  // points near the apex
    float* far0 = 0;                // and their C_f = +-1
    float* uq = 0;                  // quadrature: the points of one quadrature node
    float* vq = 0;
    float* Cq = 0;                  // and the model there
    float* dCq[NGEOM] = {0};
    unsigned char* tierq = 0;
};

//! owner of the scratch buffers (baseline code), reused between calls
struct BatchWorkspace
{
    std::vector<int> ibuf;
    std::vector<float> fbuf, sbuf;
    std::vector<unsigned char> tbuf;

    //! buffers for n points (the quadrature ones only when asked for); they only grow, so that
    //! alternating sizes cost no re-initialisation
    KernelScratch get(int n, bool quadrature = false)
    {
        const size_t m = (size_t)std::max(n, 1);
        if (ibuf.size() < 3 * m) ibuf.resize(3 * m);
        if (sbuf.size() < m) sbuf.resize(m);
        KernelScratch s;
        s.idx1 = ibuf.data(); s.idx2 = ibuf.data() + m; s.idx0 = ibuf.data() + 2 * m;
        s.far0 = sbuf.data();
        if (quadrature)
        {
            if (fbuf.size() < (3 + NGEOM) * m) fbuf.resize((3 + NGEOM) * m);
            if (tbuf.size() < m) tbuf.resize(m);
            s.uq = fbuf.data(); s.vq = s.uq + m; s.Cq = s.vq + m;
            for (int i = 0; i < NGEOM; i++) s.dCq[i] = s.Cq + (i + 1) * m;
            s.tierq = tbuf.data();
        }
        return s;
    }
};

//! sums of the normal equations over pixels: J^T J, J^T r (r = model - data) and sum r^2
struct NormalSums
{
    double A[NPARAMS][NPARAMS];
    double g[NPARAMS];
    double cost;
};

//! the orientation histogram of the initial values has bins of 5 degrees (mod pi)
static const int kOrientationBins = 36;

/** What a window's Sobel gradients tell the initial values (gradientSums): the orientation
histogram (weights and the doubled-angle vectors per bin), the gradient corner's normal equations
and the sums of the blur estimate. */
struct GradientSums
{
    double hist[kOrientationBins], binC[kOrientationBins], binS[kOrientationBins];
    double gxx, gxy, gyy, bx, by;  // Foerstner / cornerSubPix normal equations
    double s1g, s2g;               // sum |g|, sum |g|^2 (blur)
};

//! the gradients are computed a whole chunk of floats at a time: the buffer and each plane of the
//! scratch have this many readable (and, in the scratch, writable) floats after their values
static const int kGradientSlack = 64;

//! the gradients' input: the pixels (u, v) of a window whose gray value at (i, j) is
//! buf[center + j * stride + i] (rows x stride values, a rim of one pixel around the pixels, and
//! kGradientSlack more)
struct GradientInput
{
    const float* buf;
    int stride, rows, center;
    int rowStep;               // the pixels are on every rowStep-th row (2: the coarse grid)
    const float* u;            // (in row order)
    const float* v;
    int n;
    float ox, oy, invR2;       // taper 1 - |(u, v) - (ox, oy)|^2 invR2
    float minShare, blurShare; // of the largest squared gradient: the histogram's and the blur's
    float* scratch;            // at least gradientScratch(n, stride * rows) floats
};
inline size_t gradientScratch(int n, int bufSize) { return (size_t)2 * bufSize + (size_t)8 * n + 4 * kGradientSlack + 64; }

//! per quadrant q = 2 [a > 0] + [b > 0] of the pixels beyond the margin of both lines (quadrantSums):
//! count, sum of g - ref, of u, of v
struct QuadrantSums { double n[4], g[4], u[4], v[4]; };
//! the sums of the least squares of the same pixels' g - ref on s = sgn(a) sgn(b) (levelSums):
//! sum 1, s, g - ref, s (g - ref), (g - ref)^2
struct LevelSums { double n, s, g, sg, gg; };

struct ModelKernel
{
    const char* name;
    /** C_f[i] and dC[j][i] (j < NGEOM) at the n points (u, v), and the tier of each point (0: far
    from both edges, C = +-1, dC = 0; 1: near one edge; 2: near the apex; 1 for the tanh model). */
    void (*evalBatch)(const CornerModel& f, const float* u, const float* v, int n, float* C,
                      float* const* dC, unsigned char* tier, const KernelScratch& s);
    /** the average of C_f and dC over each pixel's area: the weighted sum over the nq quadrature
    points (offsets qx, qy, weights qw) around each of the n pixel centres */
    void (*pixelAverage)(const CornerModel& f, const float* u, const float* v, int n, const float* qx,
                         const float* qy, const float* qw, int nq, float* C, float* const* dC, const KernelScratch& s);
    /** normal equations of the model at f (pixel centres, no quadrature) over the n pixels
    (u, v, val): J = (lambda dC[0..ng), 0.., C, 1, 0..), ng = NGEOM with curved edges, P_CURV_A
    without; with planes, also the columns of the illumination planes, J = (Lambda dC[0..ng), 0..,
    C, 1, u, v, u C, v C) (else their slopes must be 0, and their rows of out are 0) */
    void (*normalEquations)(const CornerModel& f, const float* u, const float* v, const float* val, int n,
                            int ng, bool planes, NormalSums& out, const KernelScratch& s);
    /** the same from values and Jacobian columns already computed (the quadrature path) */
    void (*normalFromColumns)(const CornerModel& f, const float* u, const float* v, const float* C,
                              const float* const* dC, const float* val, int n, int ng, bool planes, NormalSums& out);
    /** the initial values' gradient statistics: the Sobel gradients at the pixels (those with a NaN
    or Inf in their 3 x 3 neighbourhood, or none, left out); those at least minShare of the largest
    squared one, weighted by their squared magnitude and the squared taper (where it is positive),
    give the histogram (of the orientation mod pi) and the normal equations; those at least
    blurShare of it also the blur sums */
    void (*gradientSums)(const GradientInput& in, GradientSums& out);
    /** the quadrant sums of the pixels (u, v, g) relative to the lines through (cx, cy) with
    directions (ca, sa) and (cb, sb): a = (u - cx) sa - (v - cy) ca, b likewise; pixels with
    |a| >= margin and |b| >= margin; the sums of u and v only when positions is set (else 0) */
    void (*quadrantSums)(const float* u, const float* v, const float* g, int n, float cx, float cy, float sa, float ca,
                         float sb, float cb, float margin, float ref, bool positions, QuadrantSums& out);
    /** the level sums of the same pixels (the X-corner's levels: one regression, fewer sums) */
    void (*levelSums)(const float* u, const float* v, const float* g, int n, float cx, float cy, float sa, float ca,
                      float sb, float cb, float margin, float ref, LevelSums& out);
};

//! the kernels compiled into the library that this CPU can run, the baseline first
CV_EXPORTS std::vector<const ModelKernel*> availableModelKernels();
//! the fastest of availableModelKernels() (chosen once)
CV_EXPORTS const ModelKernel& modelKernel();

}} // namespace cv::subpix

#endif

// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The baseline ModelKernel (the compiler's default instruction set) and the run-time choice among
// the kernels compiled into the library (model_kernel_avx2.cpp).
#include "opencv2/core/utility.hpp"
#define SUBPIX_SIMD_NS baseline
#define SUBPIX_SIMD_NAME "baseline"
#include "model_kernel.simd.hpp"

namespace cv { namespace subpix {

#ifdef SUBPIX_KERNELS_X86
namespace avx2 { extern const ModelKernel kKernel; }
#endif

std::vector<const ModelKernel*> availableModelKernels()
{
    std::vector<const ModelKernel*> k(1, &baseline::kKernel);
#ifdef SUBPIX_KERNELS_X86
    // checkHardwareSupport honours OPENCV_CPU_DISABLE (e.g. OPENCV_CPU_DISABLE=AVX2)
    if (checkHardwareSupport(CV_CPU_AVX2) && checkHardwareSupport(CV_CPU_FMA3))
        k.push_back(&avx2::kKernel);
#endif
    return k;
}

const ModelKernel& modelKernel()
{
    static const ModelKernel* best = availableModelKernels().back();
    return *best;
}

}} // namespace cv::subpix

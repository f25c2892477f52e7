// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The ModelKernel built for AVX2 (compile flags from cmake/subpix_kernels.cmake; empty elsewhere).
#include "opencv2/core/cvdef.h"
#ifdef SUBPIX_KERNELS_X86
#define SUBPIX_SIMD_NS avx2
#define SUBPIX_SIMD_NAME "avx2"
#include "model_kernel.simd.hpp"
#endif

// SPDX-License-Identifier: MIT
// The pixel-sampler kernels compiled for avx2 (flags: see kernels/CMakeLists.txt).
#define STRATA_KERNEL_NS avx2
#define STRATA_KERNEL_ARCH xsimd::avx2

#define STRATA_KERNEL_AVX2 1
#include "kernels/common/pixel_kernels.inl"

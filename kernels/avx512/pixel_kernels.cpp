// SPDX-License-Identifier: MIT
// The pixel-sampler kernels compiled for avx512 (flags: see kernels/CMakeLists.txt).
#define STRATA_KERNEL_NS avx512
#define STRATA_KERNEL_ARCH xsimd::avx512bw
#define STRATA_KERNEL_AVX512 1
#include "kernels/common/pixel_kernels.inl"

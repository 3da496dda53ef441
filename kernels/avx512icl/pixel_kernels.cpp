// SPDX-License-Identifier: MIT
// The pixel-sampler kernels compiled for avx512icl (flags: see kernels/CMakeLists.txt).
#define STRATA_KERNEL_NS avx512icl
#define STRATA_KERNEL_ARCH xsimd::avx512bw
#define STRATA_KERNEL_AVX512 1
#define STRATA_KERNEL_GFNI 1
#include "kernels/common/pixel_kernels.inl"

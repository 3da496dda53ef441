// SPDX-License-Identifier: MIT
// The pixel-sampler kernels compiled for sse4_2 (flags: see kernels/CMakeLists.txt).
#define STRATA_KERNEL_NS sse4_2
#define STRATA_KERNEL_ARCH xsimd::sse4_2

#include "kernels/common/pixel_kernels.inl"

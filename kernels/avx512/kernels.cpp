// SPDX-License-Identifier: MIT
// The kernels compiled for avx512 (flags: see kernels/CMakeLists.txt): the portable primitives
// and those of kernels/avx512/, under the common bodies.
#define STRATA_KERNEL_NS avx512
#define STRATA_KERNEL_ARCH xsimd::avx512bw
#define STRATA_KERNEL_TAG strata::kernels::avx512_tag
// The order is the dependency order.
// clang-format off
#include "kernels/common/vector_types.inl"
#include "kernels/common/primitives.inl"
#include "kernels/avx512/primitives.inl"
#include "kernels/common/kernels.inl"
// clang-format on

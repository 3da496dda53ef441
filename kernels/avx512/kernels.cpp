// SPDX-License-Identifier: MIT
// The kernels compiled for avx512 (flags: see kernels/CMakeLists.txt): the portable primitives
// and those of kernels/avx512/, under the common bodies.
#define STRATA_KERNEL_NS avx512
#define STRATA_KERNEL_ARCH xsimd::avx512bw
#define STRATA_KERNEL_TAG strata::kernels::avx512_tag
#define STRATA_KERNEL_PRIMITIVES "kernels/avx512/primitives.hpp"
#include "kernels/common/entry_points.hpp"
#include "kernels/common/vector_types.hpp"

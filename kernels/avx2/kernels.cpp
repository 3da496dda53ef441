// SPDX-License-Identifier: MIT
// The kernels compiled for avx2 (flags: see kernels/CMakeLists.txt): the portable primitives
// and those of kernels/avx2/, under the common bodies.
#define STRATA_KERNEL_NS avx2
#define STRATA_KERNEL_ARCH xsimd::avx2
#define STRATA_KERNEL_TAG strata::kernels::avx2_tag
#define STRATA_KERNEL_PRIMITIVES "kernels/avx2/primitives.hpp"
#include "kernels/common/entry_points.hpp"
#include "kernels/common/vector_types.hpp"

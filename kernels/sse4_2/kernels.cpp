// SPDX-License-Identifier: MIT
// The kernels compiled for sse4_2 (flags: see kernels/CMakeLists.txt): the portable primitives
// and nothing else, under the common bodies.
#define STRATA_KERNEL_NS sse4_2
#define STRATA_KERNEL_ARCH xsimd::sse4_2
#define STRATA_KERNEL_TAG strata::kernels::sse4_2_tag
#define STRATA_KERNEL_PRIMITIVES "kernels/common/portable_primitives.hpp"
#include "kernels/common/entry_points.hpp"
#include "kernels/common/vector_types.hpp"

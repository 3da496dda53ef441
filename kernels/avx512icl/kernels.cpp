// SPDX-License-Identifier: MIT
// The kernels compiled for avx512icl (flags: see kernels/CMakeLists.txt): the portable primitives
// and those of kernels/avx512/, kernels/avx512icl/, under the common bodies.
#define STRATA_KERNEL_NS avx512icl
#define STRATA_KERNEL_ARCH xsimd::avx512bw
#define STRATA_KERNEL_TAG strata::kernels::avx512icl_tag
#define STRATA_KERNEL_PRIMITIVES "kernels/avx512icl/primitives.hpp"
#include "kernels/common/entry_points.hpp"
#include "kernels/common/vector_types.hpp"

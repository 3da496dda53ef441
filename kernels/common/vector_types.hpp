// SPDX-License-Identifier: MIT
// The vectorized kernels, written once against xsimd and compiled once per ISA: the opening of
// every kernel translation unit (kernels/<isa>/kernels.cpp).  Define before including it
//   STRATA_KERNEL_NS    the namespace of that ISA (sse4_2, avx2, avx512, avx512icl),
//   STRATA_KERNEL_ARCH  the xsimd architecture,
//   STRATA_KERNEL_TAG   the ISA's tag (kernels/common/tags.hpp), which picks the primitives,
// then include the primitives the ISA has (kernels/common/primitives.inl, the portable ones,
// then those of kernels/<isa>/), then kernels/common/kernels.inl.  Everything lives in
// strata::kernels::STRATA_KERNEL_NS, so no inline function compiled with one ISA's flags can be
// merged with another's by the linker.
//
// Each function mirrors one function of src/reference/ lane by lane; the reference is the
// specification and tests/test_kernels.cpp compares every bit.
#pragma once

#if !defined(STRATA_KERNEL_NS) || !defined(STRATA_KERNEL_ARCH) || !defined(STRATA_KERNEL_TAG)
#error "a kernel translation unit names its ISA first (kernels/CMakeLists.txt generates it)"
#endif

#include "kernels/common/tags.hpp"
#include "kernels/kernel_plan.hpp"
#include "reference/purposes.hpp"

#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include <cstdint>
#include <cstring>
#include <type_traits>

/// Every helper of the hot loops is forced inline: an out-of-line call passes each 64-byte vector
/// through the stack.
#define STRATA_INLINE __attribute__((always_inline)) inline

namespace strata::kernels::STRATA_KERNEL_NS {

namespace {

using arch = STRATA_KERNEL_ARCH;
using tag = STRATA_KERNEL_TAG;
using vec = xsimd::batch<uint32_t, arch>;
using fvec = xsimd::batch<float, arch>;
using mask = xsimd::batch_bool<uint32_t, arch>;
constexpr int lanes = static_cast<int>(vec::size);

using namespace strata::reference; // purpose tags and permutation constants only

/// The vector 0, 1, ..., lanes - 1.
inline vec lane_indices() {
    alignas(64) uint32_t iota[lanes];
    for (int i = 0; i < lanes; ++i)
        iota[i] = static_cast<uint32_t>(i);
    return vec::load_aligned(iota);
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

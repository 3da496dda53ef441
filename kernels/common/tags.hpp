// SPDX-License-Identifier: MIT
// ISA tags: each derives from the ISA it extends, so a call `f(..., tag{})` picks the overload of
// the nearest ISA that has one (the way xsimd dispatches on its architectures).  A kernel
// translation unit includes only the primitives its ISA can compile: the portable ones
// (generic_tag) and those of its own folder (and of the folders it extends).
#pragma once

namespace strata::kernels {

struct generic_tag {};                ///< Portable xsimd code (kernels/common/).
struct sse4_2_tag : generic_tag {};   ///< SSE4.2: the portable code.
struct avx2_tag : sse4_2_tag {};      ///< kernels/avx2/primitives.inl.
struct avx512_tag : avx2_tag {};      ///< kernels/avx512/primitives.inl.
struct avx512icl_tag : avx512_tag {}; ///< kernels/avx512icl/primitives.inl (GFNI).

} // namespace strata::kernels

// SPDX-License-Identifier: MIT
// ISA tags: each derives from the ISA it extends (kernels/isa_list.hpp's parent), so a call
// `f(..., tag{})` picks the overload of the nearest ISA that has one (the way xsimd dispatches on
// its architectures).  A kernel translation unit includes only the primitives its ISA can
// compile: the portable ones (generic_tag) and those of its own folder.
#pragma once

namespace strata::kernels {

struct generic_tag {}; ///< Portable xsimd code (kernels/common/portable_primitives.hpp).

} // namespace strata::kernels

#include "strata_isa_tags.hpp" // generated: one tag per line of kernels/isa_list.hpp

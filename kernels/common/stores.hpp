// SPDX-License-Identifier: MIT
// The one store of every kernel: integers first, floats last, converted once.
#pragma once

#include "kernels/common/primitives.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Store the first `count` lanes of v at element `offset` of the tile's planes: as 32-bit
/// fractions, or converted to float right here (integers first, floats last, converted once).
template <bool to_float>
STRATA_INLINE void store(void* out, uint64_t offset, vec v, uint32_t count) {
    if constexpr (to_float) {
        const fvec f = unit_float(v, tag{});
        float* dst = static_cast<float*>(out) + offset;
        if (count == static_cast<uint32_t>(lanes))
            f.store_unaligned(dst);
        else
            store_tail(dst, f, count, tag{});
    } else {
        uint32_t* dst = static_cast<uint32_t*>(out) + offset;
        if (count == static_cast<uint32_t>(lanes))
            v.store_unaligned(dst);
        else
            store_tail(dst, v, count, tag{});
    }
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

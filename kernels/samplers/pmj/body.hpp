// SPDX-License-Identifier: MIT
// pmj02, lane by lane (reference: src/samplers/pmj/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/pmj/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// pmj02.  Per (pixel, dimension) one hash, whose multiples seed the scrambles; per value the
/// nested shuffle, the point from in-register nibble tables (one lookup per nibble: one for
/// up to 16 samples) and the fast Owen hash.  Both components of a 2D dimension share the
/// shuffled index.
template <class Policy>
struct pmj_body {
    using film = kernels::pmj::film;
    using column = kernels::pmj::column;
    enum slot : int { key = 0, seed_x = 1, seed_y = 2, slot_count = 3 };
    using pixel_keys = key_slots<slot_count>;
    static constexpr bool randomized = Policy::randomized;

    STRATA_INLINE void keys(const film&, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        if constexpr (!randomized) return;
        const vec dim_key = absorb(pixel.key, col.dimension_id);
        k.v[key] = dim_key;
        k.v[seed_x] = dim_key * vec(kernels::pmj::scramble_multiplier[0]);
        if (col.two_d)
            k.v[seed_y] = dim_key * vec(kernels::pmj::scramble_multiplier[1]); // 1D: unused
    }
    STRATA_INLINE void pair_keys(const film& plan, const column& cx, const pixel_lanes& pixel,
                                 pixel_keys& kx, pixel_keys& ky) const {
        keys(plan, cx, pixel, kx);
        ky = kx;
    }
    /// The (shuffled) index bit-reversed over 32 bits: the nested shuffle yields it so, and the
    /// nibble tables are indexed by its top nibbles, which saves reversing it back.
    template <class K>
    STRATA_INLINE static vec reversed_index(const column& col, const K& k, vec s) {
        const vec index = sobol_sample_of(col, s);
        if constexpr (randomized)
            if (col.shuffled) return nested_shuffle_reversed(index, col.samples, k[key]);
        return reverse_bits(index, tag{});
    }
    /// The component's point, bit-reversed: one 16-entry lookup per nibble of the index, table j
    /// read by bits 31 - 4j .. 28 - 4j of the reversed index (index bits 4j .. 4j + 3, reversed).
    STRATA_INLINE static vec reversed_point(const column& col, vec reversed) {
        vec p = lookup16(col.reversed_points, reversed >> 28, tag{});
        for (uint32_t j = 1; j < col.nibbles; ++j)
            p ^= lookup16(col.reversed_points + 16 * j, reversed >> (28 - 4 * j), tag{});
        return p;
    }
    template <class K>
    STRATA_INLINE static vec point(const column& col, const K& k, vec reversed) {
        const vec p = reversed_point(col, reversed);
        if constexpr (!randomized) return reverse_bits(p, tag{});
        const vec seed = (col.two_d && col.component == 1) ? k[seed_y] : k[seed_x];
        return reverse_bits(fast_owen_reversed(p, seed), tag{});
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        return point(col, k, reversed_index(col, k, s));
    }
    template <class K>
    STRATA_INLINE void pair(const film&, const column& cx, const column& cy, const K& kx, const K&,
                            vec s, vec& x, vec& y) const {
        const vec reversed = reversed_index(cx, kx, s);
        x = point(cx, kx, reversed);
        y = point(cy, kx, reversed);
    }
};

struct pmj_kernel {
    using policies = kernels::pmj::policies;
    template <class Policy>
    using body = pmj_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

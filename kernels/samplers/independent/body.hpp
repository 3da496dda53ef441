// SPDX-License-Identifier: MIT
// random, lane by lane (reference: src/samplers/independent/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/independent/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

template <class Policy>
struct random_body {
    using film = kernels::independent::film;
    using column = kernels::independent::column;
    enum slot : int { hash, slot_count };
    using pixel_keys = key_slots<slot_count>;
    STRATA_INLINE void keys(const film&, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        k.v[hash] = col.path_word != 0 ? absorb(pixel.key, col.path_word)
                                       : absorb(absorb(pixel.key, col.dimension_id),
                                                purpose_random + col.component);
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        return absorb(absorb(k[hash], s), col.element);
    }
    /// The ray walk's value: a path draw skips the element (plan.hpp: path_word).  Apart from
    /// value() so that the film walk, which never sees a path column, keeps its loop.
    template <class K>
    STRATA_INLINE vec ray_value(const film& f, const column& col, const K& k, vec s) const {
        return col.path_word != 0 ? absorb(k[hash], s) : value(f, col, k, s);
    }
};

struct independent_kernel {
    using policies = kernels::independent::policies;
    template <class Policy>
    using body = random_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

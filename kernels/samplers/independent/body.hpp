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
        k.v[hash] = absorb(absorb(pixel.key, col.dimension_id), purpose_random + col.component);
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        return absorb(absorb(k[hash], s), col.element);
    }
    /// The ray walk's path form: one hash for the draw's key, one for the value (plan.hpp:
    /// path_word), no element, in one step (a key pass of its own measured 1-4 % slower).
    STRATA_INLINE static no_path_key path_key(const film&, const column&, const ray_lanes&) {
        return {};
    }
    STRATA_INLINE vec path_value(const film&, const column& col, const ray_lanes& pixel, vec s,
                                 no_path_key) const {
        return absorb(
            absorb(pixel.key, kernels::independent::path_word(col.dimension_id, col.component)), s);
    }
};

struct independent_kernel {
    using policies = kernels::independent::policies;
    template <class Policy>
    using body = random_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

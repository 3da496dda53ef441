// SPDX-License-Identifier: MIT
// sobol, lane by lane (reference: src/samplers/sobol/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/sobol/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// sobol.  The global index of a pixel's sample is linear over GF(2) in (px, py, f), and so is
/// the Sobol' value (reference::sobol_pixel_grid), so the value is the XOR of three per-film
/// table entries: the pixel's two and the sample's, then the scramble.
template <class Policy>
struct sobol_body {
    using film = kernels::sobol::film;
    using column = kernels::sobol::column;
    enum slot : int { pixel_part = 0, slot_count = 1 }; ///< The pixel's two entries, XORed.
    using pixel_keys = key_slots<slot_count>;
    static constexpr sobol_randomizer R = Policy::randomizer;
    STRATA_INLINE void keys(const film& plan, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        // Lanes past a tile's last pixel may hold coordinates outside the film; their values are
        // never stored, but their table reads must stay inside the tables.
        const vec x = xsimd::min(pixel.x, vec(plan.width - 1));
        const vec y = xsimd::min(pixel.y, vec(plan.height - 1));
        k.v[pixel_part] =
            lookup(col.sobol_x, plan.width, x, tag{}) ^ lookup(col.sobol_y, plan.height, y, tag{});
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        const vec sample =
            lookup(col.sobol_f, 1u << col.sample_bits, sobol_sample_of(col, s), tag{});
        return sobol_randomize<R>(k[pixel_part] ^ sample, col);
    }
};

struct sobol_kernel {
    using policies = kernels::sobol::policies;
    template <class Policy>
    using body = sobol_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

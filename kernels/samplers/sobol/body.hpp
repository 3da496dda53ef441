// SPDX-License-Identifier: MIT
// sobol, lane by lane (reference: src/samplers/sobol/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/sobol/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// sobol.  The global index of a pixel's sample is linear over GF(2) in (px, py, f), and so is
/// the Sobol' value (reference::sobol_pixel_grid), so the value is the XOR of three linear parts,
/// the pixel's two and the sample's, then the scramble.  Each part is read by nibbles from
/// in-register tables: a ray batch derives a pixel's parts per value, and gathers would cost it
/// most of its time.
template <class Policy>
struct sobol_body : blue_noise_reader {
    using film = kernels::sobol::film;
    using column = kernels::sobol::column;
    /// The pixel's two entries, XORed; blue-noise films: the scramble seed and the rank.
    enum slot : int { pixel_part = 0, seed = 0, rank = 1 };
    static constexpr bool tables = Policy::blue_noise_tables;
    static constexpr bool reads_pixel_table = tables; ///< The blue-noise table (blue_noise_reader).
    using pixel_keys = key_slots<tables ? 2 : 1>;
    static constexpr bool reads_pixel_key = false; ///< Placed by coordinates only.
    static constexpr sobol_randomizer R = Policy::randomizer;
    STRATA_INLINE void keys(const film& plan, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        if constexpr (tables) {
            const dimension_lanes d = dimension_randomization<tables>(plan, col, pixel);
            k.v[seed] = d.key * vec(kernels::sobol::blue_noise_seed_multiplier[col.component]);
            k.v[rank] = d.rank;
            return;
        }
        // Lanes past a tile's last pixel may hold coordinates outside the film: their values are
        // never stored, and in-register tables cannot be read out of bounds.
        k.v[pixel_part] = linear_lookup(col.pixel_x.tables, col.pixel_x.nibbles, pixel.x) ^
                          linear_lookup(col.pixel_y.tables, col.pixel_y.nibbles, pixel.y);
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        if constexpr (tables) {
            const vec v = linear_lookup(col.sample.tables, col.sample.nibbles,
                                        sobol_sample_of(col, s ^ k[rank]));
            if constexpr (R == sobol_randomizer::fast_owen) return fast_owen(v, k[seed]);
            return v ^ k[seed];
        }
        const vec sample =
            linear_lookup(col.sample.tables, col.sample.nibbles, sobol_sample_of(col, s));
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

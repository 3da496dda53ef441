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
    static constexpr sobol_randomizer R = Policy::randomizer;
    /// Path draws of a scrambled film without tables are padded (reference: value): each draw's
    /// keys descend from the pixel key.  The film's own columns are placed by coordinates only.
    static constexpr bool padded_paths = Policy::padded_paths;
    static constexpr bool reads_pixel_key = padded_paths;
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
    /// The ray walk's path form.  Padded draws: the draw's dimension key, the pixel's samples
    /// nested-shuffled by it, kept bit-reversed (the shuffled index's van der Corput point), the
    /// second component the subset-XOR transform of that point, each scrambled by its own hash
    /// of the key.  Otherwise (the raw sequence, blue-noise tables) a path draw is the global or
    /// per-pixel sequence as for film columns: the column's keys, then value().
    STRATA_INLINE auto path_key(const film& plan, const column& col, const ray_lanes& pixel) const {
        if constexpr (padded_paths) {
            return absorb(pixel.key, col.dimension_id);
        } else {
            pixel_keys k;
            keys(plan, col, pixel, k);
            return k;
        }
    }
    STRATA_INLINE static vec padded_scramble(vec point, vec seed) {
        if constexpr (R == sobol_randomizer::fast_owen) return fast_owen(point, seed);
        return point ^ seed;
    }
    /// The nested shuffle's steps before its seed depend on the sample alone: taken once per ray
    /// for all its padded draws (ray_lanes::sample_term).
    STRATA_INLINE static vec ray_sample_term(const film& plan, const pixel_lanes&, vec s) {
        if constexpr (padded_paths) return nested_shuffle_start(s, plan.spp);
        return vec(0u);
    }
    STRATA_INLINE static vec padded_first(const film& plan, const ray_lanes& pixel, vec dim_key) {
        return nested_shuffle_finish(pixel.sample_term, plan.spp, dim_key);
    }
    template <class Key>
    STRATA_INLINE vec path_value(const film& plan, const column& col, const ray_lanes& pixel, vec s,
                                 const Key& key) const {
        if constexpr (padded_paths) {
            const vec first = padded_first(plan, pixel, key);
            if (col.two_d && col.component == 1)
                return padded_scramble(sobol2_of_reversed(first), absorb(key, purpose_scramble_y));
            return padded_scramble(first, absorb(key, purpose_scramble_x));
        } else {
            return value(plan, col, key, s);
        }
    }
    template <class Key>
    STRATA_INLINE void path_pair(const film& plan, const column& cx, const column& cy,
                                 const ray_lanes& pixel, vec s, const Key& key, vec& x,
                                 vec& y) const {
        if constexpr (padded_paths) {
            const vec first = padded_first(plan, pixel, key);
            y = padded_scramble(sobol2_of_reversed(first), absorb(key, purpose_scramble_y));
            x = padded_scramble(first, absorb(key, purpose_scramble_x));
        } else {
            x = value(plan, cx, key, s);
            y = value(plan, cy, path_key(plan, cy, pixel), s);
        }
    }
};

struct sobol_kernel {
    using policies = kernels::sobol::policies;
    template <class Policy>
    using body = sobol_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

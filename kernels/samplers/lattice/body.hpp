// SPDX-License-Identifier: MIT
// lattice, lane by lane (reference: src/samplers/lattice/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/lattice/plan.hpp"

#include <type_traits>

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// lattice.  Per (pixel, dimension) one key, which seeds the index scramble and, times a
/// constant, gives each component's shift; per value a bit reversal, the hash and one multiply
/// by the generator (none for component 0).  Both components of a 2D dimension share the point.
template <class Policy>
struct lattice_body : blue_noise_reader {
    using film = kernels::lattice::film;
    using column = kernels::lattice::column;
    enum slot : int { key = 0, shift_x = 1, shift_y = 2, rank = 3, slot_count = 4 };
    using pixel_keys = key_slots<slot_count>;
    static constexpr bool randomized = Policy::randomized;
    static constexpr bool tables = Policy::blue_noise_tables;
    static constexpr bool reads_pixel_table = tables; ///< The blue-noise table (blue_noise_reader).
    static constexpr bool reads_pixel_key = randomized && !tables; ///< Tables key instead.

    STRATA_INLINE void keys(const film& plan, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        if constexpr (!randomized) return;
        keys_of(col, dimension_randomization<tables>(plan, col, pixel), k);
    }
    /// The keys of a (pixel, dimension) from its key and rank.
    STRATA_INLINE static void keys_of(const column& col, const dimension_lanes& d, pixel_keys& k) {
        k.v[key] = d.key;
        k.v[rank] = d.rank;
        k.v[shift_x] = d.key * vec(kernels::lattice::shift_multiplier[0]);
        if (col.two_d)
            k.v[shift_y] = d.key * vec(kernels::lattice::shift_multiplier[1]); // 1D: unused
    }
    STRATA_INLINE void pair_keys(const film& plan, const column& cx, const pixel_lanes& pixel,
                                 pixel_keys& kx, pixel_keys& ky) const {
        keys(plan, cx, pixel, kx);
        ky = kx;
    }
    /// The point phi(j) before the generator: the reversed index, hashed unless raw or the image.
    template <class K>
    STRATA_INLINE static vec point(const column& col, const K& k, vec s) {
        if constexpr (tables) s ^= k[rank];
        const vec index = col.is_array ? s * vec(col.array_size) + vec(col.element) : s;
        const vec reversed = reverse_bits(index, tag{});
        if constexpr (!randomized) return reversed;
        return col.scrambled_index ? fast_owen_reversed(reversed, k[key]) : reversed;
    }
    template <class K>
    STRATA_INLINE static vec component_value(const column& col, const K& k, vec p) {
        if (col.two_d && col.component == 1) {
            const vec y = p * vec(kernels::lattice::generator[1]);
            if constexpr (randomized) return y + k[shift_y];
            return y;
        }
        if constexpr (randomized) return p + k[shift_x];
        return p;
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        return component_value(col, k, point(col, k, s));
    }
    template <class K>
    STRATA_INLINE void pair(const film&, const column& cx, const column& cy, const K& kx, const K&,
                            vec s, vec& x, vec& y) const {
        const vec p = point(cx, kx, s);
        x = component_value(cx, kx, p);
        y = component_value(cy, kx, p);
    }
    /// The ray walk's path form.  A path draw's index is the ray's sample itself (never an array,
    /// always scrambled), so without tables every draw of a ray starts its scramble from the same
    /// reversed sample: its reversal and the scramble's first step are taken once per ray.  That
    /// holds for every path column, so the path form tests the policy only, at compile time
    /// (measured: a test of the column per vector cost the coherent queue 11 %).
    static constexpr bool shared_sample = randomized && !tables;
    STRATA_INLINE static vec ray_sample_term(const film&, const pixel_lanes&, vec s) {
        if constexpr (shared_sample) return fast_owen_start(reverse_bits(s, tag{}));
        if constexpr (tables) return reverse_bits(s, tag{}); // path_block's reversed ranks
        return vec(0u);
    }
    /// A path draw's component from its scrambled point p and its key: x = p plus the key's
    /// first shift, y = p times generator[1] plus the second.
    STRATA_INLINE static vec path_component(bool second, vec p, vec key) {
        return second ? p * vec(kernels::lattice::generator[1]) +
                            key * vec(kernels::lattice::shift_multiplier[1])
                      : p + key * vec(kernels::lattice::shift_multiplier[0]);
    }
    /// A path draw's key is its dimension key (has_path_form; with tables path_block reads the
    /// table instead).
    STRATA_INLINE static vec path_key(const film&, const column& col, const ray_lanes& pixel) {
        if constexpr (shared_sample) return absorb(pixel.key, col.dimension_id);
        return vec(0u);
    }
    STRATA_INLINE vec path_value(const film& plan, const column& col, const ray_lanes& pixel, vec s,
                                 vec key) const {
        if constexpr (shared_sample)
            return path_component(col.two_d && col.component == 1,
                                  fast_owen_finish(pixel.sample_term, key), key);
        pixel_keys k;
        keys(plan, col, pixel, k);
        return value(plan, col, k, s);
    }
    STRATA_INLINE void path_pair(const film& plan, const column& cx, const column& cy,
                                 const ray_lanes& pixel, vec s, vec key, vec& x, vec& y) const {
        if constexpr (shared_sample) { // a 2D draw: x takes generator 1, y generator[1]
            const vec p = fast_owen_finish(pixel.sample_term, key);
            x = path_component(false, p, key);
            y = path_component(true, p, key);
            return;
        }
        pixel_keys k;
        keys(plan, cx, pixel, k);
        pair(plan, cx, cy, k, k, s, x, y);
    }
    /// With blue-noise tables, the block form: where a block gathers, every vector's (key, rank)
    /// entries first, then the values, so that scattered rays' gathers overlap one another
    /// instead of each waiting inside its vector's arithmetic (measured: scattered rays a fifth
    /// faster); where every vector reads a window (or one run) of the column's window tables,
    /// each in place.
    template <class Emit>
    STRATA_INLINE void path_block(const film& plan, const column& cx, const column& cy, bool pair_,
                                  const ray_lanes* pixel, const vec* samples, uint32_t used,
                                  Emit emit) const requires(tables) {
        dimension_lanes entry[ray_block_vectors];
        alignas(64) uint32_t gather_at[ray_block]; // the gathers' indices, lane by lane
        // Path draws are scrambled and never arrays (see the path form above), so their values
        // need none of point()'s and keys_of()'s tests per vector (measured 6 % faster coherent),
        // and their reversed index is the ray's reversed sample XOR the reversed rank
        // (film::reversed_rank_rows; measured 7 % faster coherent).
        const bool plain = cx.scrambled_index && !cx.is_array;
        if (plain) {
            // The draw's shape as a constant (2: a pair, 1: a y alone, 0: an x or a 1D value), so
            // that no vector tests it (measured: coherent rays 4 %, scattered 9 % faster).
            auto emit_values = [&](uint32_t b, const dimension_lanes& e,
                                   auto shape) STRATA_INLINE_LAMBDA {
                const vec p = fast_owen_reversed(pixel[b].sample_term ^ e.rank, e.key);
                if constexpr (decltype(shape)::value == 2)
                    emit(b, path_component(false, p, e.key), path_component(true, p, e.key));
                else
                    emit(b, path_component(decltype(shape)::value == 1, p, e.key), vec(0u));
            };
            // How the block reads its entries, as a constant too: every vector one run of the
            // column's window tables (pixels in scanline order: one load each, with no test per
            // vector; measured: coherent rays 12 % faster, 18 % with the placed tables), every
            // vector a window, each read where its values use it (measured: coherent rays 10 %
            // faster than reading them first), or gathers: every vector's indices stored first,
            // then every entry gathered by scalar loads of them, so that no lane is extracted from
            // a register and each reload reads a store long retired (gather_pairs_stored;
            // measured: scattered rays 10 % faster than gathering from the index vectors), then
            // the values, so that the gathers overlap (measured: 6 % faster).
            enum class reads { runs, windows, gathers };
            bool windows = true, runs = true;
            for (uint32_t b = 0; b < used; ++b) {
                windows &= pixel[b].table_window;
                runs &= pixel[b].table_consecutive;
            }
            auto values = [&](auto shape, auto read) STRATA_INLINE_LAMBDA {
                constexpr reads how = decltype(read)::value;
                for (uint32_t b = 0; b < used; ++b) {
                    if constexpr (how == reads::runs || how == reads::windows) {
                        dimension_lanes e;
                        if constexpr (how == reads::runs)
                            pixel_run_read(cx.window_keys, cx.window_ranks, pixel[b],
                                           cx.window_offset, blue_noise_mask, e.key, e.rank);
                        else
                            pixel_window_read(cx.window_keys, cx.window_ranks, pixel[b],
                                              cx.window_offset, blue_noise_mask, e.key, e.rank);
                        emit_values(b, e, shape);
                    } else {
                        blue_noise_pair_index(pixel[b], cx.blue_noise_offset)
                            .store_aligned(gather_at + b * lanes);
                    }
                }
                if constexpr (how == reads::gathers) {
                    for (uint32_t b = 0; b < used; ++b)
                        gather_pairs_stored(plan.reversed_table_pairs, gather_at + b * lanes,
                                            entry[b].key, entry[b].rank, tag{});
                    for (uint32_t b = 0; b < used; ++b)
                        emit_values(b, entry[b], shape);
                }
            };
            auto shaped = [&](auto read) STRATA_INLINE_LAMBDA {
                if (pair_)
                    values(std::integral_constant<int, 2>{}, read);
                else if (cx.two_d && cx.component == 1)
                    values(std::integral_constant<int, 1>{}, read);
                else
                    values(std::integral_constant<int, 0>{}, read);
            };
            if (runs)
                shaped(std::integral_constant<reads, reads::runs>{});
            else if (windows)
                shaped(std::integral_constant<reads, reads::windows>{});
            else
                shaped(std::integral_constant<reads, reads::gathers>{});
            return;
        }
        for (uint32_t b = 0; b < used; ++b)
            entry[b] = dimension_randomization<tables>(plan, cx, pixel[b]);
        for (uint32_t b = 0; b < used; ++b) {
            pixel_keys k;
            keys_of(cx, entry[b], k);
            if (pair_) {
                vec x, y;
                pair(plan, cx, cy, k, k, samples[b], x, y);
                emit(b, x, y);
            } else {
                emit(b, value(plan, cx, k, samples[b]), vec(0u));
            }
        }
    }
};

struct lattice_kernel {
    using policies = kernels::lattice::policies;
    template <class Policy>
    using body = lattice_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

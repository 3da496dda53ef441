// SPDX-License-Identifier: MIT
// zero-two, lane by lane (reference: src/samplers/zero_two/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/zero_two/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Whether every index a zero-two column uses (below spp * n) fits one in-register table.
STRATA_INLINE bool small_index_space(const kernels::zero_two::film& plan,
                                     const kernels::zero_two::column& col) {
    return uint64_t{plan.spp} * col.array_size <= register_table_entries(tag{});
}

/// Sobol' second dimension of the indices below 16 by their 4-bit reversal (the top nibble of
/// their van der Corput point).
struct reversed_sobol_table {
    alignas(64) uint32_t sobol[16];
};
constexpr reversed_sobol_table make_reversed_sobol_table() {
    reversed_sobol_table t{};
    for (uint32_t i = 0; i < 16; ++i) // vdc[i] >> 28: the 4-bit reversal of i
        t.sobol[first_points.vdc[i] >> 28] = first_points.sobol[i];
    return t;
}
constexpr reversed_sobol_table sobol_by_reversed_index = make_reversed_sobol_table();

/// zero-two.  The randomization is the policy (kernels/samplers/zero_two/plan.hpp), so that the
/// hot loops carry no test for it.
template <class Policy>
struct zero_two_body {
    using film = kernels::zero_two::film;
    using column = kernels::zero_two::column;
    /// The sample shuffle's five permutation keys (or, for a table row, the row's offset in the
    /// column's tables), the scramble, the array-block shuffle's base.
    enum slot : int { shuffle_keys = 0, scramble_key = 5, block_key = 6, slot_count = 7 };
    using pixel_keys = key_slots<slot_count>;
    static constexpr bool scrambled = Policy::scrambled;
    static constexpr bool shuffled = Policy::shuffled;
    static constexpr bool owen = Policy::owen;
    /// The scramble of one point by its key: an XOR, or the fast Owen scramble.
    STRATA_INLINE static vec scramble(vec point, vec key) {
        return owen ? fast_owen(point, key) : point ^ key;
    }
    /// Whether this column's samples are shuffled: the image's only with shuffle-all.
    STRATA_INLINE static bool shuffles(const film&, const column& col) {
        return shuffled &&
               (col.dimension_id != 0 /* dimension_id_image */ || Policy::shuffle_image);
    }
    /// Whether the sample shuffle is a table row (reference: is_small_shuffle).  shuffle_keys then
    /// holds the row's offset in the column's tables.
    STRATA_INLINE static bool small_blocks(const film& plan) {
        return plan.spp <= small_shuffle_limit;
    }
    STRATA_INLINE static vec shared_keys(const film& plan, const column& col,
                                         absorbing_key pixel_key, pixel_keys& k) {
        const vec dim_key = absorb(pixel_key, col.dimension_id);
        if (!shuffles(plan, col)) return dim_key;
        const vec shuffle_key = absorb(dim_key, purpose_shuffle);
        if (small_blocks(plan))
            k.v[shuffle_keys] = small_shuffle_offset(shuffle_key, plan.spp);
        else
            set_permutation_keys(k, shuffle_keys, shuffle_key);
        if (col.array_size > 1)
            k.v[block_key] = absorb(dim_key, purpose_shuffle_block); // arrays only
        return dim_key;
    }
    STRATA_INLINE void keys(const film& plan, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        if (!scrambled) return;
        const vec dim_key = shared_keys(plan, col, pixel.key, k);
        k.v[scramble_key] =
            absorb(dim_key, col.component == 0 ? purpose_scramble_x : purpose_scramble_y);
    }
    /// Keys of both components of a 2D dimension for pair(): the components share the dimension
    /// key and the shuffle, so only the scrambles are derived twice (pair() reads only the scramble
    /// of ky; the reference derives the same values per component).
    STRATA_INLINE void pair_keys(const film& plan, const column& cx, const pixel_lanes& pixel,
                                 pixel_keys& kx, pixel_keys& ky) const {
        if (!scrambled) return;
        const vec dim_key = shared_keys(plan, cx, pixel.key, kx);
        kx.v[scramble_key] = absorb(dim_key, purpose_scramble_x);
        ky.v[scramble_key] = absorb(dim_key, purpose_scramble_y);
    }
    /// The block (sample) a shuffled slot takes: a table row's entry, or the hash permutation.
    template <class K>
    STRATA_INLINE static vec block_of(const film& plan, const column& col, const K& k, vec s) {
        return small_blocks(plan)
                   ? small_shuffle_entry(col.sample_slots, plan.spp, k[shuffle_keys], s)
                   : permute(s, plan.spp, keys_at(k, shuffle_keys));
    }
    /// The same for a run of one pixel's samples: a table row's run is one load.
    STRATA_INLINE static vec block_of(const film& plan, const column& col, const broadcast_keys& k,
                                      sample_run s) {
        if (small_blocks(plan))
            return vec::load_unaligned(col.sample_slots + k.scalar(shuffle_keys) + s.first);
        return block_of(plan, col, k, vec(s));
    }
    /// The sequence index a sample uses (the same for both components of a 2D dimension).
    template <class K, class S>
    STRATA_INLINE static vec index_of(const film& plan, const column& col, const K& k, S samples) {
        const vec s(samples);
        if (!shuffles(plan, col))
            return col.array_size == 1 ? s : s * vec(col.array_size) + vec(col.element);
        const vec block = block_of(plan, col, k, samples);
        if (col.array_size == 1) return block; // camera dimensions: no array block
        const vec within_key = absorb(k[block_key], block);
        const vec within =
            col.array_size <= small_shuffle_limit
                ? small_shuffle_entry(col.element_slots, col.array_size,
                                      small_shuffle_offset(within_key, col.array_size),
                                      vec(col.element))
                : permute(vec(col.element), col.array_size, within_key);
        return block * vec(col.array_size) + within;
    }
    /// Camera dimensions shuffled by a table row read their points from the row's entries.
    STRATA_INLINE static bool tabulated(const film& plan, const column& col) {
        return shuffles(plan, col) && small_blocks(plan) && col.array_size == 1;
    }
    STRATA_INLINE static vec first(const film& plan, const column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.vdc, 16, index, tag{});
        return reverse_bits(index, tag{});
    }
    STRATA_INLINE static vec second(const film& plan, const column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.sobol, 16, index, tag{});
        return sobol2(index);
    }
    /// The unscrambled point of a column's samples s.
    template <class K>
    STRATA_INLINE static vec point_of(const film& plan, const column& col, const K& k, vec s) {
        if (tabulated(plan, col))
            return small_shuffle_entry(col.shuffled_points, plan.spp, k[shuffle_keys], s);
        const vec index = index_of(plan, col, k, s);
        return (col.two_d && col.component == 1) ? second(plan, col, index)
                                                 : first(plan, col, index);
    }
    /// The same for a run of one pixel's samples: a tabulated row, or the unshuffled points of a
    /// small index space, is one load.
    STRATA_INLINE static vec point_of(const film& plan, const column& col, const broadcast_keys& k,
                                      sample_run s) {
        if (tabulated(plan, col))
            return vec::load_unaligned(col.shuffled_points + k.scalar(shuffle_keys) + s.first);
        if (!shuffles(plan, col) && col.array_size == 1 && plan.spp <= 16)
            return vec::load_unaligned(
                ((col.two_d && col.component == 1) ? first_points.sobol : first_points.vdc) +
                s.first);
        const vec index = index_of(plan, col, k, s);
        return (col.two_d && col.component == 1) ? second(plan, col, index)
                                                 : first(plan, col, index);
    }
    template <class K, class S>
    STRATA_INLINE vec value(const film& plan, const column& col, const K& k, S s) const {
        const vec point = point_of(plan, col, k, s);
        return scrambled ? scramble(point, k[scramble_key]) : point;
    }
    /// Both components of a 2D dimension: one permuted index serves both (their keys differ only
    /// in the scramble).
    template <class K, class S>
    STRATA_INLINE void pair(const film& plan, const column& cx, const column& cy, const K& kx,
                            const K& ky, S s, vec& x, vec& y) const {
        if (tabulated(plan, cx) || (!shuffles(plan, cx) && cx.array_size == 1)) {
            // Tables or in-register points: each component reads its own, by the same row.
            x = point_of(plan, cx, kx, s);
            y = point_of(plan, cy, kx, s);
        } else {
            const vec index = index_of(plan, cx, kx, s);
            x = first(plan, cx, index);
            y = second(plan, cy, index);
        }
        if (scrambled) {
            x = scramble(x, kx[scramble_key]);
            y = scramble(y, ky[scramble_key]);
        }
    }
    /// Path draws (plan.hpp: one dimension key per draw, the nested shuffle), for the ray walk's
    /// path form: straight-line code without the film columns' choices.  Shuffled, the sample is
    /// kept bit-reversed (nested_shuffle_reversed), which is its first component's point itself,
    /// and the steps of the shuffle before its seed depend on the sample alone, so they are taken
    /// once per ray (ray_sample_term) for all its draws.
    STRATA_INLINE static vec ray_sample_term(const film& plan, const pixel_lanes&, vec s) {
        if constexpr (shuffled) return nested_shuffle_start(s, plan.spp);
        return vec(0u);
    }
    STRATA_INLINE static vec path_first(const film& plan, const column& col, vec dim_key,
                                        const ray_lanes& pixel, vec s) {
        if constexpr (shuffled) return nested_shuffle_finish(pixel.sample_term, plan.spp, dim_key);
        return first(plan, col, s);
    }
    /// The second component from the first's point, the reversed index: in a small index space
    /// a table read by the point's top nibble, else the subset-XOR transform of the point
    /// (sobol2_of_reversed); neither reverses it back.
    STRATA_INLINE static vec path_second(const film& plan, const column& col, vec first_point,
                                         vec s) {
        if constexpr (shuffled) {
            if (small_index_space(plan, col))
                return lookup16(sobol_by_reversed_index.sobol, first_point >> 28, tag{});
            return sobol2_of_reversed(first_point);
        }
        return second(plan, col, s);
    }
    STRATA_INLINE static vec path_scramble_x(vec dim_key) {
        if constexpr (Policy::owen) return absorb(dim_key, purpose_scramble_x);
        return dim_key * vec(kernels::zero_two::path_scramble_x_multiplier);
    }
    /// A path draw's key is its dimension key (has_path_form).
    STRATA_INLINE static vec path_key(const film&, const column& col, const ray_lanes& pixel) {
        if constexpr (!scrambled) return vec(0u);
        return absorb(pixel.key, col.dimension_id);
    }
    STRATA_INLINE vec path_value(const film& plan, const column& col, const ray_lanes& pixel, vec s,
                                 vec dim_key) const {
        if constexpr (!scrambled)
            return col.component == 1 ? second(plan, col, s) : first(plan, col, s);
        const vec x = path_first(plan, col, dim_key, pixel, s);
        if (col.component == 1)
            return scramble(path_second(plan, col, x, s), absorb(dim_key, purpose_scramble_y));
        return scramble(x, path_scramble_x(dim_key));
    }
    STRATA_INLINE void path_pair(const film& plan, const column& cx, const column& cy,
                                 const ray_lanes& pixel, vec s, vec dim_key, vec& x, vec& y) const {
        if constexpr (!scrambled) {
            x = first(plan, cx, s);
            y = second(plan, cy, s);
            return;
        }
        const vec first_point = path_first(plan, cx, dim_key, pixel, s);
        y = scramble(path_second(plan, cy, first_point, s), absorb(dim_key, purpose_scramble_y));
        x = scramble(first_point, path_scramble_x(dim_key));
    }
    /// The walk's row form: a camera column shuffled by a table row takes its points from the
    /// row (offset in shuffle_keys), an unshuffled one with at most 16 samples from the first
    /// points themselves; either way one load per sample vector, then the scramble.
    static constexpr int row_key = shuffle_keys, finish_key = scramble_key;
    struct row_run {
        const uint32_t* points; ///< nullptr: the column has no row form.
        bool per_pixel;         ///< Offset by the pixel's row_key.
    };
    STRATA_INLINE static row_run rows(const film& plan, const column& col) {
        if (tabulated(plan, col)) return {col.shuffled_points, true};
        if (!shuffles(plan, col) && col.array_size == 1 && plan.spp <= 16)
            return {col.two_d && col.component == 1 ? first_points.sobol : first_points.vdc, false};
        return {nullptr, false};
    }
    STRATA_INLINE static vec finish(vec point, vec key) {
        return scrambled ? scramble(point, key) : point;
    }
};

struct zero_two_kernel {
    using policies = kernels::zero_two::policies;
    template <class Policy>
    using body = zero_two_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

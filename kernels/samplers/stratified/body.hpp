// SPDX-License-Identifier: MIT
// stratified and lhs, lane by lane (reference: src/samplers/stratified/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/stratified/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// The point a jitter places in a stratum: low + mulhi32(jitter, span) (reference:
/// stratum_point).  `power_of_two` says, as a constant, that the column has 2^k strata, k >= 1:
/// then low = s 2^(32-k) and span = 2^(32-k) - 1 (bounds_of), so the point is
/// s 2^(32-k) + (j >> k) less one where (j << (32-k)) mod 2^32 < j, the borrow of subtracting
/// j / 2^32: shifts and a compare instead of two lookups and a 64-bit multiply (ray batches 8 %
/// faster on avx512icl).  AVX2 has no unsigned compare, and its lookups of up to 8 strata are one
/// instruction: there the shifts measured 6 % slower for stratified, so only 16 lanes take them.
template <bool power_of_two = false>
STRATA_INLINE vec stratum_value(const kernels::stratified::column& col, vec stratum, vec jitter) {
    if constexpr (power_of_two && lanes >= 16) {
        const int k = __builtin_ctz(col.strata), m = 32 - k;
        const vec point = (stratum << m) + (jitter >> k);
        return xsimd::select((jitter << m) < jitter, point - vec(1u), point);
    }
    return lookup(col.low, col.strata, stratum, tag{}) +
           mulhi32(jitter, lookup(col.span, col.strata, stratum, tag{}), tag{});
}

/// stratified and lhs differ only in which permutation picks the stratum (the policy's `latin`).
template <class Policy>
struct strata_body {
    using film = kernels::stratified::film;
    using column = kernels::stratified::column;
    /// Camera dimensions: the stratum permutation's five keys (or a rotated table row's offset)
    /// and the jitter's base; arrays: the per-sample set's base.
    enum slot : int { permutation_keys = 0, jitter_key = 5, array_set_key = 6, slot_count = 7 };
    using pixel_keys = key_slots<slot_count>;
    static constexpr bool latin = Policy::latin;
    static uint32_t permutation_tag(const column& col) {
        return latin ? purpose_strata + col.component : purpose_strata;
    }
    STRATA_INLINE void keys(const film&, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        const vec dim_key = absorb(pixel.key, col.dimension_id);
        if (col.is_array) {
            k.v[array_set_key] = absorb(dim_key, purpose_array_set);
            return;
        }
        const vec shuffle_key = absorb(dim_key, permutation_tag(col));
        if (col.sample_slots != nullptr) // a rotated table row: its offset
            k.v[permutation_keys] = doubled_small_shuffle_offset(shuffle_key, col.set_size);
        else
            set_permutation_keys(k, permutation_keys, shuffle_key);
        k.v[jitter_key] = absorb(dim_key, purpose_jitter + col.component);
    }
    /// Keys for pair(): the components share the stratum permutation (and an array's set key),
    /// so only the camera jitter is derived for y.
    STRATA_INLINE void pair_keys(const film& plan, const column& cx, const pixel_lanes& pixel,
                                 pixel_keys& kx, pixel_keys& ky) const requires(!latin) {
        keys(plan, cx, pixel, kx);
        if (!cx.is_array)
            ky.v[jitter_key] = absorb(absorb(pixel.key, cx.dimension_id), purpose_jitter + 1);
    }
    /// The stratum a sample's value falls in, and what its jitter is keyed by.  Camera
    /// dimensions stratify the pixel's samples; an array stratifies the n values of one sample,
    /// so its keys depend on the sample.
    struct slot_state {
        vec stratum, set_key, slot;
    };
    template <class K>
    STRATA_INLINE static slot_state stratum_of(const film&, const column& col, const K& k, vec s) {
        slot_state st{s, vec(0u), s};
        if (col.is_array) {
            st.set_key = absorb(k[array_set_key], s);
            st.slot = st.stratum = vec(col.element);
            if (!Policy::randomized) return st;
            const vec key = absorb(st.set_key, permutation_tag(col));
            st.stratum = col.element_slots != nullptr
                             ? doubled_small_shuffle_entry(
                                   col.element_slots, col.set_size,
                                   doubled_small_shuffle_offset(key, col.set_size), st.slot)
                             : permute(st.slot, col.set_size, key);
        } else if (Policy::randomized) {
            st.stratum = col.sample_slots != nullptr
                             ? doubled_small_shuffle_entry(col.sample_slots, col.set_size,
                                                           k[permutation_keys], s)
                             : permute(s, col.set_size, keys_at(k, permutation_keys));
        }
        return st;
    }
    /// A run of one pixel's samples of a camera column shuffled by a table row: one load.
    STRATA_INLINE static slot_state stratum_of(const film& plan, const column& col,
                                               const broadcast_keys& k, sample_run s) {
        if (col.is_array || !Policy::randomized || col.sample_slots == nullptr)
            return stratum_of(plan, col, k, vec(s));
        const vec slot(s);
        return {vec::load_unaligned(col.sample_slots + k.scalar(permutation_keys) + s.first),
                vec(0u), slot};
    }
    template <class K>
    STRATA_INLINE static vec jitter_of(const film& plan, const column& col, const K& k,
                                       const slot_state& st) {
        if (!(Policy::randomized && plan.jitter)) return vec(0x80000000u); // the stratum's centre
        return col.is_array ? absorb(absorb(st.set_key, purpose_jitter + col.component), st.slot)
                            : absorb(k[jitter_key], st.slot);
    }
    template <class K, class S>
    STRATA_INLINE vec value(const film& plan, const column& col, const K& k, S s) const {
        const slot_state st = stratum_of(plan, col, k, s);
        const vec along = (!latin && col.index_along != nullptr)
                              ? lookup(col.index_along, col.set_size, st.stratum, tag{})
                              : st.stratum;
        return stratum_value(col, along, jitter_of(plan, col, k, st));
    }
    /// stratified 2D: both components share the stratum (lhs permutes them independently, so it
    /// has no pair form).
    template <class K, class S>
    STRATA_INLINE void pair(const film& plan, const column& cx, const column& cy, const K& kx,
                            const K& ky, S s, vec& x, vec& y) const requires(!latin) {
        const slot_state st = stratum_of(plan, cx, kx, s);
        x = stratum_value(cx, lookup(cx.index_along, cx.set_size, st.stratum, tag{}),
                          jitter_of(plan, cx, kx, st));
        y = stratum_value(cy, lookup(cy.index_along, cy.set_size, st.stratum, tag{}),
                          jitter_of(plan, cy, ky, st));
    }
    /// Path draws (reference: path_shuffle in src/reference/small_shuffle.hpp), for the ray
    /// walk: the dimension key alone keys the shuffle and the jitters.  Up to 16 strata the
    /// shuffle composes two in-register lookups of row 0 of sample_slots with two offsets; more
    /// strata take the hash permutation, as films do.  How a column's strata are shuffled is one
    /// of three shapes, which path_block takes once per block as a constant.
    /// power_of_two_table: a tabulated power-of-two count whose draw has at least 2 strata along
    /// each component (stratified's 2D split of 2 is 2 x 1), so that every count is 2^k, k >= 1.
    enum class strata_shape { power_of_two_table, table, hashed };
    static strata_shape shape_of(const column& cx, const column& cy) {
        const uint32_t count = cx.set_size;
        if (cx.sample_slots == nullptr) return strata_shape::hashed;
        return count >= 2 && (count & (count - 1)) == 0 && cx.strata >= 2 && cy.strata >= 2
                   ? strata_shape::power_of_two_table
                   : strata_shape::table;
    }
    STRATA_INLINE static vec path_offset(vec dim_key, uint32_t multiplier, vec n) {
        return (((dim_key * vec(multiplier)) >> 4) * n) >> 28;
    }
    template <strata_shape shape>
    STRATA_INLINE static vec path_stratum(const column& col, vec dim_key, uint32_t c, vec s) {
        if constexpr (!Policy::randomized) {
            return s;
        } else if constexpr (shape == strata_shape::hashed) {
            return permute(s, col.set_size, absorb(dim_key, permutation_tag(col)));
        } else {
            const uint32_t m0 = reference::path_shuffle_multiplier[2 * c],
                           m1 = reference::path_shuffle_multiplier[2 * c + 1];
            // For n = 2^k the offset ((x >> 4) n) >> 28 is x >> (32 - k) (the product stays
            // below 2^32), and a sum below 2n wraps by a mask instead of a compare and select.
            constexpr bool power_of_two = shape == strata_shape::power_of_two_table;
            const uint32_t count = col.set_size;
            const int top = power_of_two ? 32 - __builtin_ctz(count) : 0;
            const vec n(count), mask(count - 1);
            auto offset = [&](uint32_t multiplier) STRATA_INLINE_LAMBDA {
                if constexpr (power_of_two) return (dim_key * vec(multiplier)) >> top;
                return path_offset(dim_key, multiplier, n);
            };
            auto wrap = [&](vec t) STRATA_INLINE_LAMBDA {
                if constexpr (power_of_two) return t & mask;
                return xsimd::select(t >= n, t - n, t);
            };
            const vec t =
                wrap(lookup16(col.sample_slots, wrap(s + offset(m0)), tag{}) + offset(m1));
            return lookup16(col.sample_slots, t, tag{});
        }
    }
    template <bool jittered>
    STRATA_INLINE static vec path_jitter(vec dim_key, uint32_t component, vec s) {
        if constexpr (!(Policy::randomized && jittered)) return vec(0x80000000u); // the centre
        return absorb(dim_key * vec(reference::path_jitter_multiplier[component]), s);
    }
    /// One component of a path draw from the draw's dimension key.
    template <strata_shape shape, bool jittered>
    STRATA_INLINE static vec path_component(const column& col, vec dim_key, vec s) {
        const vec stratum = path_stratum<shape>(col, dim_key, latin ? col.component : 0, s);
        const vec along = (!latin && col.index_along != nullptr)
                              ? lookup(col.index_along, col.set_size, stratum, tag{})
                              : stratum;
        return stratum_value<shape == strata_shape::power_of_two_table>(
            col, along, path_jitter<jittered>(dim_key, col.component, s));
    }
    /// Both components of a 2D path draw from one dimension key: lhs permutes each component's
    /// strata by its own multipliers, stratified shares the stratum.
    template <strata_shape shape, bool jittered>
    STRATA_INLINE static void path_components(const column& cx, const column& cy, vec dim_key,
                                              vec s, vec& x, vec& y) {
        if constexpr (latin) {
            x = path_component<shape, jittered>(cx, dim_key, s);
            y = path_component<shape, jittered>(cy, dim_key, s);
        } else {
            constexpr bool power_of_two = shape == strata_shape::power_of_two_table;
            const vec stratum = path_stratum<shape>(cx, dim_key, 0, s);
            x = stratum_value<power_of_two>(cx, lookup(cx.index_along, cx.set_size, stratum, tag{}),
                                            path_jitter<jittered>(dim_key, 0, s));
            y = stratum_value<power_of_two>(cy, lookup(cy.index_along, cy.set_size, stratum, tag{}),
                                            path_jitter<jittered>(dim_key, 1, s));
        }
    }
    /// Path draws for a block of rays: the strata's shape, the film's jitter and the draw's
    /// shape (a 2D pair or a 1D value: the walk pairs every 2D path draw) taken once per block
    /// as constants, so that no vector tests them, and the block's dimension keys (the draw's
    /// only key) before its values.  Raw strata are never shuffled or jittered: they take the
    /// general shape and no key.
    template <class Emit>
    STRATA_INLINE void path_block(const film& plan, const column& cx, const column& cy, bool pair_,
                                  const ray_lanes* pixel, const vec* samples, uint32_t used,
                                  Emit emit) const {
        vec dim_key[ray_block_vectors];
        for (uint32_t b = 0; b < used; ++b)
            dim_key[b] = Policy::randomized ? absorb(pixel[b].key, cx.dimension_id) : vec(0u);
        column single = cx; // an unpaired path column is a 1D draw's
        single.two_d = single.component = 0;
        auto values = [&](auto shape, auto jittered, auto paired) STRATA_INLINE_LAMBDA {
            constexpr strata_shape strata = decltype(shape)::value;
            constexpr bool jitter = decltype(jittered)::value;
            for (uint32_t b = 0; b < used; ++b) {
                if constexpr (decltype(paired)::value) {
                    vec x, y;
                    path_components<strata, jitter>(cx, cy, dim_key[b], samples[b], x, y);
                    emit(b, x, y);
                } else {
                    emit(b, path_component<strata, jitter>(single, dim_key[b], samples[b]),
                         vec(0u));
                }
            }
        };
        auto jittered = [&](auto shape) STRATA_INLINE_LAMBDA {
            auto paired = [&](auto jitter) STRATA_INLINE_LAMBDA {
                if (pair_)
                    values(shape, jitter, std::true_type{});
                else
                    values(shape, jitter, std::false_type{});
            };
            if (plan.jitter)
                paired(std::true_type{});
            else
                paired(std::false_type{});
        };
        if constexpr (!Policy::randomized) {
            jittered(std::integral_constant<strata_shape, strata_shape::hashed>{});
            return;
        }
        switch (shape_of(cx, pair_ ? cy : cx)) {
        case strata_shape::power_of_two_table:
            jittered(std::integral_constant<strata_shape, strata_shape::power_of_two_table>{});
            break;
        case strata_shape::table:
            jittered(std::integral_constant<strata_shape, strata_shape::table>{});
            break;
        case strata_shape::hashed:
            jittered(std::integral_constant<strata_shape, strata_shape::hashed>{});
            break;
        }
    }
};

struct stratified_kernel {
    using policies = kernels::stratified::policies;
    template <class Policy>
    using body = strata_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

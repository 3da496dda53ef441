// SPDX-License-Identifier: MIT
// The halton family, lane by lane (reference: src/samplers/radical_inverse/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/common/radix.hpp"
#include "kernels/samplers/radical_inverse/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// The multiplier of digit position k's map under a column's key (reference:
/// affine_digit_map_of), in [1, b).
STRATA_INLINE vec digit_multiplier(vec key, uint32_t k,
                                   const kernels::radical_inverse::column& col) {
    return vec(1u) + mulhi32(absorb(key, 2 * k + 1), vec(col.radix.base - 1), tag{});
}

/// The halton family's digit map at position k of a column's key (reference:
/// affine_digit_map_of), packed as multiplier | offset << 16 (b < 2^16).
STRATA_INLINE vec packed_digit_map(vec key, uint32_t k,
                                   const kernels::radical_inverse::column& col) {
    const vec c = mulhi32(absorb(key, 2 * k), vec(col.radix.base), tag{});
    return digit_multiplier(key, k, col) | (c << 16);
}

/// pi_k(e) = (a e + c) mod b for a packed map; a e + c < b^2 + b < 2^32.
STRATA_INLINE vec apply_digit_map(vec packed, vec e, const radix_lanes& r) {
    return modulo((packed & vec(0xffffu)) * e + (packed >> 16), r);
}

/// The radical-inverse family.  Rotated: the film's pattern plus one rotation per (pixel,
/// column).  Digit-scrambled, the affine digit scramble: the digits past the sample's, where the
/// index digit is 0, are the same for all of a pixel's samples, so keys() folds them into one
/// exact partial floor and value() finishes the sample's few digits.  With offset digits (the
/// default, reference::offset_digits_scrambled_fixed32) that floor is the offset word's
/// remainder after the sample's digits, a multiply per digit; with hashed offsets (scramble,
/// reference::affine_scrambled_fixed32) it takes a hash per digit of D(b).  Hammersley's i / N
/// column is rotated.
template <class Policy>
struct radical_inverse_body {
    using film = kernels::radical_inverse::film;
    using column = kernels::radical_inverse::column;
    /// The rotation, or the partial floor of the digits the samples share; the column's digit
    /// key; the maps of the first sample digits (the rest are derived per sample).
    /// offset_word (offset digits only): the offset word after the stored maps' digits, from
    /// which value() continues where a sample has more digits than stored_maps.
    enum slot : int { base_value = 0, digit_key = 1, first_maps = 2, offset_word = 7, slot_count = 8 };
    using pixel_keys = key_slots<slot_count>;
    static constexpr bool scrambled = Policy::digit_scrambled;
    static constexpr bool offset_digits = Policy::offset_digits;
    static constexpr int stored_maps = offset_word - first_maps;

    /// Offset digits: digit position d's packed map, its offset the next base-b digit of the word
    /// w, which moves on to the remainder (reference: offset_digits_scrambled_fixed32).
    STRATA_INLINE static vec next_offset_map(vec key, uint32_t d, vec& w, const column& col) {
        const vec c = mulhi32(w, vec(col.radix.base), tag{});
        w *= vec(col.radix.base);
        return digit_multiplier(key, d, col) | (c << 16);
    }

    STRATA_INLINE void keys(const film&, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        if (!scrambled || col.radix.base == 0) {
            k.v[base_value] = Policy::rotated
                                  ? absorb(absorb(pixel.key, purpose_rotation), col.column_index)
                                  : vec(0u);
            return;
        }
        const vec key = absorb(absorb(pixel.key, purpose_digits), col.column_index);
        if constexpr (offset_digits) {
            offset_digit_keys(key, col, k);
            return;
        }
        const radix_lanes radix(col.radix);
        vec f(0u);
        for (uint32_t d = col.scramble_digits; d-- > col.sample_digits;) {
            // The index digit is 0 here; folded, it reads d mod b.
            const vec e(col.folded ? d % col.radix.base : 0u);
            f = digit_step(apply_digit_map(packed_digit_map(key, d, col), e, radix), f, radix);
        }
        k.v[base_value] = f;
        k.v[digit_key] = key;
        for (uint32_t d = 0; d < col.sample_digits && d < stored_maps; ++d)
            k.v[first_maps + d] = packed_digit_map(key, d, col);
    }
    /// The offset digits' keys of a column from its digit key (keys(), path_key()): the maps of
    /// the first sample digits, the word after them, and the word's remainder after all of the
    /// sample's digits, R = w b^n mod 2^32, where the digit steps start.
    STRATA_INLINE static void offset_digit_keys(vec key, const column& col, pixel_keys& k) {
        vec w = absorb(key, purpose_digit_offsets);
        k.v[digit_key] = key;
        if (col.radix.base == 2) { // maps e -> e xor c: the value is the reversed index ^ w
            k.v[base_value] = w;
            return;
        }
        uint32_t d = 0;
        for (; d < col.sample_digits && d < stored_maps; ++d)
            k.v[first_maps + d] = next_offset_map(key, d, w, col);
        k.v[offset_word] = w;
        for (; d < col.sample_digits; ++d)
            w *= vec(col.radix.base);
        k.v[base_value] = w;
    }

    template <class K>
    STRATA_INLINE vec value(const film& plan, const column& col, const K& k, vec s) const {
        if (!scrambled || col.radix.base == 0)
            return lookup(col.raw, plan.spp, s, tag{}) + k[base_value];
        // Base 2: every map is e -> e xor c, so the value is the XOR of the reversed index with
        // the permuted zeros' bits, all of which keys() folded into base_value.
        if (col.radix.base == 2) return reverse_bits(s, tag{}) ^ k[base_value];
        const radix_lanes radix(col.radix);
        vec digit[32];
        for (uint32_t d = 0; d < col.sample_digits; ++d) {
            const vec q = divide(s, radix);
            digit[d] = s - q * radix.base;
            s = q;
        }
        vec f = k[base_value];
        if constexpr (offset_digits) {
            // Maps past the stored ones (spp > b^5), on from the word the keys left there.
            vec more[32];
            vec w = k[offset_word];
            for (uint32_t d = stored_maps; d < col.sample_digits; ++d)
                more[d] = next_offset_map(k[digit_key], d, w, col);
            for (uint32_t d = col.sample_digits; d-- > 0;) {
                const vec map = d < stored_maps ? k[first_maps + static_cast<int>(d)] : more[d];
                f = digit_step(apply_digit_map(map, digit[d], radix), f, radix);
            }
            return f;
        }
        for (uint32_t d = col.sample_digits; d-- > 0;) {
            vec e = digit[d];
            if (col.folded) {
                e += vec(d % col.radix.base);
                e = xsimd::select(e >= radix.base, e - radix.base, e);
            }
            const vec map = d < stored_maps ? k[first_maps + static_cast<int>(d)]
                                            : packed_digit_map(k[digit_key], d, col);
            f = digit_step(apply_digit_map(map, e, radix), f, radix);
        }
        return f;
    }
    /// The ray walk's path form, of the rotated mode and the offset digits: every path draw of a
    /// ray keys its rotation (or its digit key) by the same purpose, so the walk absorbs it once
    /// per ray (ray_lanes::purpose_key) and a draw adds one hash, not two.  The hashed offsets
    /// take the walk's general loop.
    static constexpr uint32_t ray_key_purpose = offset_digits ? purpose_digits : purpose_rotation;
    /// Offset digits: the draw's keys in a pass of their own, before the values (has_path_form).
    STRATA_INLINE static pixel_keys path_key(const film&, const column& col, const ray_lanes& pixel)
        requires(offset_digits) {
        pixel_keys k;
        if (col.radix.base == 0) { // Hammersley's s / N: rotated
            k.v[base_value] = absorb(absorb(pixel.key, purpose_rotation), col.column_index);
            return k;
        }
        offset_digit_keys(absorb(pixel.purpose_key, col.column_index), col, k);
        return k;
    }
    STRATA_INLINE vec path_value(const film& plan, const column& col, const ray_lanes&, vec s,
                                 const pixel_keys& k) const requires(offset_digits) {
        return value(plan, col, k, s);
    }
    /// In one step: a key pass of its own measured 13-20 % slower (its value is one lookup).
    STRATA_INLINE static no_path_key
    path_key(const film&, const column&, const ray_lanes&) requires(Policy::rotated && !scrambled) {
        return {};
    }
    STRATA_INLINE vec path_value(const film& plan, const column& col, const ray_lanes& pixel, vec s,
                                 no_path_key) const requires(Policy::rotated && !scrambled) {
        return lookup(col.raw, plan.spp, s, tag{}) + absorb(pixel.purpose_key, col.column_index);
    }
};

struct radical_inverse_kernel {
    using policies = kernels::radical_inverse::policies;
    template <class Policy>
    using body = radical_inverse_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

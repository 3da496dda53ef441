// SPDX-License-Identifier: MIT
// zsobol, lane by lane (reference: src/samplers/zsobol/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/zsobol/plan.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// zsobol's digit permutations (reference: permute_digit) are d -> A d + c over GF(2)^2: a
/// key's choice in [0, 24) picks the matrix A (choice / 4, one of six) and the offset c
/// (choice % 4).  Per matrix, the images A d of the digits d = 0, 1, 2, 3, 2 bits each, read by
/// one 16-entry lookup (one vpermd on AVX-512) instead of the matrix columns' arithmetic.
struct digit_matrix_images {
    alignas(64) uint32_t images[16] = {};
    constexpr digit_matrix_images() {
        constexpr uint32_t matrix_columns = 0x1 | 0x2 << 2 | 0x2 << 4 | 0x1 << 6 | 0x1 << 8 |
                                            0x3 << 10 | 0x3 << 12 | 0x1 << 14 | 0x2 << 16 |
                                            0x3 << 18 | 0x3 << 20 | 0x2 << 22;
        for (uint32_t m = 0; m < 6; ++m) {
            const uint32_t a = (matrix_columns >> (4 * m)) & 3,
                           b = (matrix_columns >> (4 * m + 2)) & 3;
            images[m] = a << 2 | b << 4 | (a ^ b) << 6;
        }
    }
};
constexpr digit_matrix_images digit_matrices{};

/// The choice in [0, 24) of `key`'s permutation.
STRATA_INLINE vec permutation_choice(vec key) {
    return ((key >> 8) * vec(24u)) >> 24;
}

/// One digit through the permutation of `key`.
STRATA_INLINE vec permute_digit(vec key, vec digit) {
    const vec choice = permutation_choice(key);
    const vec images = lookup16(digit_matrices.images, choice >> 2, tag{});
    return ((images >> (digit << 1)) & vec(3u)) ^ (choice & vec(3u));
}

/// The images of digits 0, 1, 2, 3 under the permutation of `key`, 2 bits each: the permuted
/// digit d is then (packed >> 2d) & 3.
STRATA_INLINE vec packed_digit_permutation(vec key) {
    const vec choice = permutation_choice(key);
    const vec images = lookup16(digit_matrices.images, choice >> 2, tag{});
    return images ^ ((choice & vec(3u)) * vec(0x55u)); // c in all four slots
}

/// zsobol.  Per pixel: the digit key below the pixel's digits, the pixel's part of the dimension 0
/// and 1 values (linear, so the sample's part is XORed in later), and the sample digits'
/// permutations when there are at most 4 sample bits (16 samples): the top digit's permutation,
/// packed, and the four permutations (or flip bits) of the digit below it, one per value of the
/// top digit, so that a sample needs no hash at all.  The film's index fits 32 bits
/// here (the engine runs the reference otherwise).
template <class Policy>
struct zsobol_body {
    using film = kernels::zsobol::film;
    using column = kernels::zsobol::column;
    enum slot : int {
        below_pixel = 0, ///< The digit key below the pixel's digits.
        pixel_x = 1,    ///< The pixel's part of the dimension 0 value (bit-reversed for fast Owen).
        pixel_y = 2,    ///< The same of dimension 1.
        top_digit = 3,  ///< <= 4 sample bits: the top sample digit's permutation, packed.
        next_digit = 4, ///< <= 4 sample bits: the permutations of the digit below, per top digit.
        slot_count = 5
    };
    using pixel_keys = key_slots<slot_count>;
    static constexpr bool reads_pixel_key = false; ///< Placed by coordinates only.
    static constexpr bool permuted = Policy::permuted;
    static constexpr sobol_randomizer R = Policy::randomizer;
    /// The pixel's part of keys(): the digit key below the pixel's digits and the pixel's parts
    /// of the dimension 0 and 1 values.
    STRATA_INLINE static void pixel_chain(const film& plan, const column& col,
                                          const pixel_lanes& pixel, pixel_keys& k) {
        vec key(col.digit_key), prefix(0u);
        int below = static_cast<int>(plan.extent_bits);
        if constexpr (permuted) {
            if (col.top_digits != 0) { // the top digits' chain, tabulated (one read per value)
                below -= static_cast<int>(col.top_digits);
                const uint32_t size = 1u << (2 * col.top_digits);
                // Masked: lanes past the tile may hold coordinates past the film's extent, and
                // their gather must stay inside the table (their values are never stored).
                const vec top =
                    (((pixel.y >> below) << col.top_digits) | (pixel.x >> below)) & vec(size - 1);
                key = lookup(col.top_keys, size, top, tag{});
                prefix = lookup(col.top_prefix, size, top, tag{});
            }
        }
        for (int j = below - 1; j >= 0; --j) {
            const vec digit = (((pixel.y >> j) & vec(1u)) << 1) | ((pixel.x >> j) & vec(1u));
            if constexpr (permuted) {
                prefix = (prefix << 2) | permute_digit(key, digit);
                key = absorb(key, digit);
            } else {
                prefix = (prefix << 2) | digit;
            }
        }
        const vec high = prefix << col.sample_bits;
        k.v[below_pixel] = key;
        if constexpr (R == sobol_randomizer::fast_owen) { // the bit-reversed values (see value)
            k.v[pixel_x] = high;
            k.v[pixel_y] = superset_xor(high);
        } else {
            k.v[pixel_x] = reverse_bits(high, tag{});
            k.v[pixel_y] = sobol2(high);
        }
    }
    STRATA_INLINE void keys(const film& plan, const column& col, const pixel_lanes& pixel,
                            pixel_keys& k) const {
        pixel_chain(plan, col, pixel, k);
        const vec key = k[below_pixel];
        if (!permuted || col.sample_bits > 4) return;
        switch (col.sample_bits) {
        case 1:
            k.v[top_digit] = key & vec(1u);
            break;
        case 2:
            k.v[top_digit] = packed_digit_permutation(key);
            break;
        case 3:
        case 4:
            k.v[top_digit] = packed_digit_permutation(key);
            k.v[next_digit] = vec(0u);
            for (uint32_t d = 0; d < 4; ++d) {
                const vec below = absorb(key, d);
                k.v[next_digit] |= col.sample_bits == 4 ? packed_digit_permutation(below) << (8 * d)
                                                        : (below & vec(1u)) << d;
            }
            break;
        }
    }
    STRATA_INLINE void pair_keys(const film& plan, const column& cx, const pixel_lanes& pixel,
                                 pixel_keys& kx, pixel_keys& ky) const {
        keys(plan, cx, pixel, kx);
        ky = kx;
    }
    /// The sample's digits, permuted from the top by the chain of keys below the pixel's.
    template <class K>
    STRATA_INLINE static vec sample_index(const column& col, const K& k, vec s) {
        const vec f = sobol_sample_of(col, s);
        if constexpr (!permuted) return f;
        const vec one(1u), three(3u);
        switch (col.sample_bits) { // the permutations keys() tabulated
        case 0:
            return f;
        case 1:
            return f ^ k[top_digit];
        case 2:
            return (k[top_digit] >> (f << 1)) & three;
        case 3: {
            const vec top = f >> 1;
            return (((k[top_digit] >> (top << 1)) & three) << 1) |
                   ((f ^ (k[next_digit] >> top)) & one);
        }
        case 4: {
            const vec top = f >> 2;
            return (((k[top_digit] >> (top << 1)) & three) << 2) |
                   ((k[next_digit] >> ((top << 3) | ((f & three) << 1))) & three);
        }
        default:
            break;
        }
        return chained_sample_index(col, k[below_pixel], f);
    }
    /// The sample's digits permuted one after the other down the chain of keys from `key`, the
    /// key below the pixel's digits (what keys() tabulates for at most 4 sample bits).
    STRATA_INLINE static vec chained_sample_index(const column& col, vec key, vec f) {
        const uint32_t bits = col.sample_bits, lowest = bits & 1u;
        vec out(0u);
        for (uint32_t shift = bits; shift >= lowest + 2; shift -= 2) {
            const vec digit = (f >> (shift - 2)) & vec(3u);
            out |= permute_digit(key, digit) << (shift - 2);
            if (shift > 2) key = absorb(key, digit); // the last digit's key is never used
        }
        if (lowest) out |= (f & vec(1u)) ^ (key & vec(1u));
        return out;
    }
    STRATA_INLINE static vec first(const column& col, vec index) {
        if ((1u << col.sample_bits) <= register_table_entries(tag{}))
            return lookup(first_points.vdc, 16, index, tag{});
        return reverse_bits(index, tag{});
    }
    STRATA_INLINE static vec second(const column& col, vec index) {
        if ((1u << col.sample_bits) <= register_table_entries(tag{}))
            return lookup(first_points.sobol, 16, index, tag{});
        return sobol2(index);
    }
    /// The fast Owen scramble hashes the bit-reversed value, and dimension 0 reversed is the
    /// index itself, dimension 1 reversed its superset XOR: both come reversed for free.
    template <class K>
    STRATA_INLINE static vec point_x(const column& col, const K& k, vec index) {
        if constexpr (R == sobol_randomizer::fast_owen)
            return reverse_bits(fast_owen_reversed(k[pixel_x] ^ index, vec(col.scramble_seed)),
                                tag{});
        return sobol_randomize<R>(k[pixel_x] ^ first(col, index), col);
    }
    template <class K>
    STRATA_INLINE static vec point_y(const column& col, const K& k, vec index) {
        if constexpr (R == sobol_randomizer::fast_owen)
            return reverse_bits(
                fast_owen_reversed(k[pixel_y] ^ superset_xor(index), vec(col.scramble_seed)),
                tag{});
        return sobol_randomize<R>(k[pixel_y] ^ second(col, index), col);
    }
    template <class K>
    STRATA_INLINE vec value(const film&, const column& col, const K& k, vec s) const {
        const vec index = sample_index(col, k, s);
        return (col.two_d && col.component == 1) ? point_y(col, k, index) : point_x(col, k, index);
    }
    template <class K>
    STRATA_INLINE void pair(const film&, const column& cx, const column& cy, const K& kx, const K&,
                            vec s, vec& x, vec& y) const {
        const vec index = sample_index(cx, kx, s);
        x = point_x(cx, kx, index);
        y = point_y(cy, kx, index);
    }
    /// The ray walk's path form: one sample per ray, so the sample's own digits are permuted down
    /// the key chain instead of tabulating the permutations of all of a pixel's samples.
    template <class K>
    STRATA_INLINE static vec ray_sample_index(const column& col, const K& k, vec s) {
        const vec f = sobol_sample_of(col, s);
        if constexpr (!permuted) return f;
        return chained_sample_index(col, k[below_pixel], f);
    }
    STRATA_INLINE vec path_value(const film& plan, const column& col, const ray_lanes& pixel,
                                 vec s) const {
        pixel_keys k;
        pixel_chain(plan, col, pixel, k);
        const vec index = ray_sample_index(col, k, s);
        return (col.two_d && col.component == 1) ? point_y(col, k, index) : point_x(col, k, index);
    }
    STRATA_INLINE void path_pair(const film& plan, const column& cx, const column& cy,
                                 const ray_lanes& pixel, vec s, vec& x, vec& y) const {
        pixel_keys k;
        pixel_chain(plan, cx, pixel, k);
        const vec index = ray_sample_index(cx, k, s);
        x = point_x(cx, k, index);
        y = point_y(cy, k, index);
    }
};

struct zsobol_kernel {
    using policies = kernels::zsobol::policies;
    template <class Policy>
    using body = zsobol_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

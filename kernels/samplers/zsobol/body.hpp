// SPDX-License-Identifier: MIT
// zsobol, lane by lane (reference: src/samplers/zsobol/reference.cpp).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/samplers/zsobol/plan.hpp"

#include <type_traits>

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// zsobol's digit permutations (reference: permute_digit) are d -> A d + c over GF(2)^2: a
/// key's choice in [0, 24) picks the matrix A (choice / 4, one of six) and the offset c
/// (choice % 4).  Per choice, the images of the digits 0, 1, 2, 3, 2 bits each (digit d's at bit
/// 2d), read by one 32-entry lookup (one vpermi2d on AVX-512) instead of the matrix's arithmetic;
/// with VBMI, a digit's image is one byte lookup instead (digit_image_table).
struct digit_permutations {
    alignas(64) uint32_t packed[32] = {};
    constexpr digit_permutations() {
        constexpr uint32_t matrix_columns = 0x1 | 0x2 << 2 | 0x2 << 4 | 0x1 << 6 | 0x1 << 8 |
                                            0x3 << 10 | 0x3 << 12 | 0x1 << 14 | 0x2 << 16 |
                                            0x3 << 18 | 0x3 << 20 | 0x2 << 22;
        for (uint32_t choice = 0; choice < 24; ++choice) {
            const uint32_t a = matrix_columns >> (4 * (choice >> 2));
            for (uint32_t d = 0; d < 4; ++d) {
                const uint32_t image =
                    ((d & 1) ? a & 3 : 0) ^ ((d & 2) ? (a >> 2) & 3 : 0) ^ (choice & 3);
                packed[choice] |= image << (2 * d);
            }
        }
    }
};
constexpr digit_permutations digit_images{};

/// 4 permutation_choice(key) in bits 2-6, with two more bits below it: the reference's
/// ((key >> 8) 24) >> 24 is ((key >> 8) 3) >> 21.
STRATA_INLINE vec choice_index(vec key) {
    return ((key >> 8) * vec(3u)) >> 19;
}

/// The choice in [0, 24) of `key`'s permutation (reference: digit_permutation_choice).
STRATA_INLINE vec permutation_choice(vec key) {
    return choice_index(key) >> 2;
}

/// The images of digits 0, 1, 2, 3 under the permutation of `key`, 2 bits each: the permuted
/// digit d is then (packed >> 2d) & 3.
STRATA_INLINE vec packed_digit_permutation(vec key) {
    return lookup32(digit_images.packed, permutation_choice(key), tag{});
}

/// The same images one byte each, at byte 4 choice + d, for the 128-byte lookup of VBMI: the
/// choice and the digit then make one index, and the image needs no shift and mask out of a
/// packed word.
struct digit_image_table {
    alignas(64) uint8_t bytes[128] = {};
    constexpr digit_image_table() {
        for (uint32_t choice = 0; choice < 24; ++choice)
            for (uint32_t d = 0; d < 4; ++d)
                bytes[4 * choice + d] =
                    static_cast<uint8_t>((digit_images.packed[choice] >> (2 * d)) & 3u);
    }
};
constexpr digit_image_table digit_image_bytes{};

/// Digit terms premixed (absorbing_key): entry i holds premix(word_term(i mod 4)), so that a
/// 16-entry lookup reads a digit from the low two bits of a value with any bits above them.
struct premixed_digit_terms {
    alignas(64) uint32_t terms[16] = {};
    constexpr premixed_digit_terms() {
        for (uint32_t i = 0; i < 16; ++i)
            terms[i] = premix(word_term(i & 3u));
    }
};
constexpr premixed_digit_terms digit_terms{};

/// A link of a digit chain (reference: zsobol_index): each digit goes through the permutation
/// of the link's key, which then absorbs it.  The key only ever absorbs digits, so it is kept
/// premixed (mix32_premixed_kept): an absorb is then a lookup, an XOR and mix32's middle.
struct chain_link {
    vec premixed; ///< premix(key); premix undoes itself, so the key is premix(premixed).
    vec choice;   ///< Bits 2-6: permutation_choice(key); bits 0-1 and 7 up: anything.
};

STRATA_INLINE chain_link link_of(vec key) {
    return {premix(key), choice_index(key)};
}

/// The image of the digit in bits 0-1 of `digit` (its bits above: anything) under the
/// permutation of the link's key.
STRATA_INLINE vec permuted_digit(const chain_link& link, vec digit) {
    if constexpr (has_byte_table128(tag{}))
        return lookup128_low_byte(digit_image_bytes.bytes,
                                  bit_select(vec(3u), digit, link.choice, tag{}), tag{});
    return (lookup32(digit_images.packed, link.choice >> 2, tag{}) >> ((digit & vec(3u)) << 1)) &
           vec(3u);
}

/// The premixed key of the link's key with the digit in bits 0-1 of `digit` absorbed.
STRATA_INLINE vec absorbed_premixed(vec premixed, vec digit) {
    vec term;
    if constexpr (register_table_entries(tag{}) >= 16)
        term = lookup16(digit_terms.terms, digit, tag{});
    else
        term = premix(word_term(digit & vec(3u)));
    return mix32_premixed_kept(premixed ^ term);
}

/// The next link: the digit in bits 0-1 of `digit` absorbed.
STRATA_INLINE chain_link absorbed(const chain_link& link, vec digit) {
    const vec premixed = absorbed_premixed(link.premixed, digit);
    return {premixed, choice_index(premix(premixed))};
}

/// One step down a chain: the digit of `low` at bit `shift` through the link's permutation,
/// ORed into `out` at the same bits; the link absorbs it when a digit follows (`more`).
STRATA_INLINE void chain_step(chain_link& link, vec low, uint32_t shift, bool more, vec& out) {
    const vec digit = low >> shift;
    out |= permuted_digit(link, digit) << shift;
    if (more) link = absorbed(link, digit);
}

/// An odd number's last bit, flipped by the low bit of the last link's key.
STRATA_INLINE vec chain_last_bit(const chain_link& link, vec low) {
    return (low ^ premix(link.premixed)) & vec(1u);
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
    /// The tabulated chains are read by the pixel's top digits, the same entry for every column
    /// (pixel_lanes::table_index), so whether a vector's pixels read one window is decided once.
    static constexpr bool reads_pixel_table = permuted;
    /// The entry of the pixel's top film.top_digits digits in a chain table, masked: lanes past a
    /// tile's last pixel may hold coordinates past the film's extent, and their read must stay
    /// inside the table (their values are never stored).
    STRATA_INLINE static vec pixel_table_index(const film& plan, vec x, vec y) {
        const uint32_t top = plan.top_digits, below = plan.extent_bits - top;
        return (((y >> below) << top) | (x >> below)) & vec((1u << (2 * top)) - 1);
    }
    /// The tabulated top digits' chain of the lanes' pixels: the link below them in `link`,
    /// their permuted digits in `prefix` (none tabulated: digit_key's link and 0); returns how
    /// many of the pixel's digits lie below them.  A tabulated column covers the film's top
    /// digits (the plan tabulates every column alike, or leaves it untabulated when the tables
    /// are full).  An entry's second word holds the link's choice in its low byte (plan.hpp).
    STRATA_INLINE static uint32_t top_chain(const film& plan, const column& col,
                                            const pixel_lanes& pixel, chain_link& link,
                                            vec& prefix) {
        if (!permuted || col.top_digits == 0) {
            link = link_of(vec(col.digit_key));
            prefix = vec(0u);
        } else {
            tabulated_top_chain(col, pixel, link, prefix);
        }
        return digits_below_table(plan, col);
    }
    /// top_chain of a tabulated column: the table entry of the lanes' pixels.
    STRATA_INLINE static void tabulated_top_chain(const column& col, const pixel_lanes& pixel,
                                                  chain_link& link, vec& prefix) {
        pixel_table_pairs(col.top_chain, pixel, link.premixed, link.choice);
        prefix = link.choice >> 8;
    }
    /// How many of a pixel's digits lie below the column's tabulated top digits.
    STRATA_INLINE static uint32_t digits_below_table(const film& plan, const column& col) {
        return permuted && col.top_digits != 0 ? plan.extent_bits - plan.top_digits
                                               : plan.extent_bits;
    }
    /// Base-4 digit j of the pixel's Morton index: (bit j of y, bit j of x).
    STRATA_INLINE static vec pixel_digit(const pixel_lanes& pixel, uint32_t j) {
        return (((pixel.y >> j) & vec(1u)) << 1) | ((pixel.x >> j) & vec(1u));
    }
    /// The pixel's digits, permuted from the top, and the link below them in `link`.
    STRATA_INLINE static vec pixel_prefix(const film& plan, const column& col,
                                          const pixel_lanes& pixel, chain_link& link) {
        vec prefix;
        for (uint32_t j = top_chain(plan, col, pixel, link, prefix); j-- > 0;) {
            const vec digit = pixel_digit(pixel, j);
            if constexpr (permuted) {
                prefix = (prefix << 2) | permuted_digit(link, digit);
                link = absorbed(link, digit);
            } else {
                prefix = (prefix << 2) | digit;
            }
        }
        return prefix;
    }
    /// The pixel's part of keys(): the digit key below the pixel's digits (premixed) and the
    /// pixel's parts of the dimension 0 and 1 values.
    STRATA_INLINE static void pixel_chain(const film& plan, const column& col,
                                          const pixel_lanes& pixel, pixel_keys& k) {
        chain_link link;
        const vec high = pixel_prefix(plan, col, pixel, link) << col.sample_bits;
        k.v[below_pixel] = link.premixed;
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
        if (!permuted || col.sample_bits > 4) return;
        const vec key = premix(k[below_pixel]);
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
                const vec below = // d is a constant here: its term is folded
                    premix(mix32_premixed_kept(k[below_pixel] ^ vec(premix(word_term(d)))));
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
    /// The sample's digits permuted one after the other down the chain of keys from the key
    /// below the pixel's digits, `premixed` (what keys() tabulates for at most 4 sample bits).
    STRATA_INLINE static vec chained_sample_index(const column& col, vec premixed, vec f) {
        chain_link link{premixed, choice_index(premix(premixed))};
        return chained_digits(link, f, col.sample_bits);
    }
    /// The digits of the `bits`-bit number `low`, from the top, each through the permutation of
    /// the chain's link from `link` (each digit absorbed into the link below it); an odd last bit
    /// is flipped by the last key's low bit (reference: zsobol_index).
    STRATA_INLINE static vec chained_digits(chain_link link, vec low, uint32_t bits) {
        const uint32_t lowest = bits & 1u;
        vec out(0u);
        for (uint32_t shift = bits; shift >= lowest + 2; shift -= 2)
            chain_step(link, low, shift - 2, shift > 2, out); // the last digit's key is unused
        if (lowest) out |= chain_last_bit(link, low);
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
    /// The number that goes down a ray's chain below the tabulated digits: the pixel's digits
    /// below them, then the sample's `sample_bits` bits.
    STRATA_INLINE static vec chain_low(uint32_t below, const pixel_lanes& pixel, vec sample,
                                       uint32_t sample_bits) {
        vec v(0u);
        for (uint32_t j = below; j-- > 0;)
            v = (v << 2) | pixel_digit(pixel, j);
        return (v << sample_bits) | sample;
    }
    /// A ray's path draws all take the film's spp bits, and those with tables the film's top
    /// digits: their number below the tables is the same for every draw (ray_lanes::sample_term).
    STRATA_INLINE static uint32_t path_sample_bits(const film& plan) {
        return plan.spp <= 1 ? 0u : 32u - static_cast<uint32_t>(__builtin_clz(plan.spp - 1));
    }
    STRATA_INLINE static vec ray_sample_term(const film& plan, const pixel_lanes& pixel, vec s) {
        if constexpr (!permuted) return vec(0u);
        return chain_low(plan.extent_bits - plan.top_digits, pixel, s, path_sample_bits(plan));
    }
    /// The ray walk's path form: one sample per ray, so the sample's own digits are permuted down
    /// the key chain instead of tabulating the permutations of all of a pixel's samples, and the
    /// values come from the whole Morton index at once: dimension 0 is linear in it and
    /// dimension 1 its superset XOR, so the pixel's and the sample's parts need no separate
    /// transforms.  Below the tabulated top digits, the pixel's remaining digits and the
    /// sample's are one number whose digits go down one chain.  Each step of the chain waits on
    /// the one before (a hash, then a permutation), so the block's vectors take each step in
    /// turn: their chains overlap instead of one vector's latency stalling the next.  Between
    /// passes only the premixed keys and the digits so far are stored: the first step, taken
    /// with the table read, uses the tabulated choice, and each later pass derives its choice
    /// at the step's start, which keeps the passes' loads and stores (what bounds them on Zen 5)
    /// down to three and two per vector.  (Measured on Zen 5: the same passes with the choices
    /// stored between them and the table read a pass of its own ran 13 % slower in the coherent
    /// queue; groups of 4 or 8 vectors down their whole chains in registers 9-14 % slower, and
    /// a form that also joined the last step to the values 22-32 % slower.)
    template <class Emit>
    STRATA_INLINE void path_block(const film& plan, const column& cx, const column& cy, bool pair,
                                  const ray_lanes* pixel, const vec* samples, uint32_t used,
                                  Emit emit) const {
        vec premixed[ray_block_vectors], prefix[ray_block_vectors], low[ray_block_vectors];
        const bool shared = permuted && cx.top_digits == plan.top_digits && cx.array_size == 1 &&
                            cx.sample_bits == path_sample_bits(plan);
        const uint32_t below = digits_below_table(plan, cx), bits = 2 * below + cx.sample_bits;
        const uint32_t lowest = bits & 1u;
        const bool steps = permuted && bits >= lowest + 2;
        // The usual path draw (tabulated top digits, and more than one digit below them) as a
        // constant: a table read, the ray's own digits (its sample term, read where used), and a
        // first chain step that is never the last, with no test per vector (measured, coherent
        // queue: 2.31 -> 2.54 G values/s for the first pass, 2.49 -> 2.63 for the sample term
        // read in place of a copy).
        auto passes = [&](auto usual_draw) {
            constexpr bool usual = decltype(usual_draw)::value;
            auto low_of = [&](uint32_t b) {
                if constexpr (usual)
                    return pixel[b].sample_term;
                else
                    return low[b];
            };
            if constexpr (usual) {
                for (uint32_t b = 0; b < used; ++b) {
                    chain_link link;
                    tabulated_top_chain(cx, pixel[b], link, prefix[b]);
                    prefix[b] = prefix[b] << bits;
                    chain_step(link, low_of(b), bits - 2, true, prefix[b]);
                    premixed[b] = link.premixed;
                }
            } else {
                for (uint32_t b = 0; b < used; ++b) {
                    chain_link link;
                    top_chain(plan, cx, pixel[b], link, prefix[b]);
                    low[b] = shared ? pixel[b].sample_term
                                    : chain_low(below, pixel[b], sobol_sample_of(cx, samples[b]),
                                                cx.sample_bits);
                    if (!permuted) continue;
                    prefix[b] = prefix[b] << bits;
                    if (steps) chain_step(link, low[b], bits - 2, bits > 2, prefix[b]);
                    premixed[b] = link.premixed;
                }
            }
            if (usual || steps) { // prefix << bits | chained_digits(link, low, bits), interleaved
                for (uint32_t shift = bits - 2; shift >= lowest + 2; shift -= 2)
                    for (uint32_t b = 0; b < used; ++b) {
                        chain_link link{premixed[b], choice_index(premix(premixed[b]))};
                        chain_step(link, low_of(b), shift - 2, shift > 2, prefix[b]);
                        premixed[b] = link.premixed;
                    }
            }
            if (permuted && lowest)
                for (uint32_t b = 0; b < used; ++b)
                    prefix[b] |= chain_last_bit(chain_link{premixed[b], vec(0u)}, low_of(b));
            // One loop per shape, so that no vector tests it (measured: 6 % faster).
            auto index = [&](uint32_t b) { return permuted ? prefix[b] : low_of(b); };
            if (pair) {
                for (uint32_t b = 0; b < used; ++b)
                    emit(b, index_x(cx, index(b)), index_y(cy, index(b)));
            } else if (cx.two_d && cx.component == 1) {
                for (uint32_t b = 0; b < used; ++b)
                    emit(b, index_y(cx, index(b)), vec(0u));
            } else {
                for (uint32_t b = 0; b < used; ++b)
                    emit(b, index_x(cx, index(b)), vec(0u));
            }
        };
        if (shared && cx.top_digits != 0 && bits > 2)
            passes(std::true_type{});
        else
            passes(std::false_type{});
    }
    /// Dimension 0 and 1 values of a whole index (point_x and point_y with the pixel's parts 0).
    STRATA_INLINE static vec index_x(const column& col, vec index) {
        if constexpr (R == sobol_randomizer::fast_owen)
            return reverse_bits(fast_owen_reversed(index, vec(col.scramble_seed)), tag{});
        return sobol_randomize<R>(reverse_bits(index, tag{}), col);
    }
    STRATA_INLINE static vec index_y(const column& col, vec index) {
        if constexpr (R == sobol_randomizer::fast_owen)
            return reverse_bits(fast_owen_reversed(superset_xor(index), vec(col.scramble_seed)),
                                tag{});
        return sobol_randomize<R>(sobol2(index), col);
    }
};

struct zsobol_kernel {
    using policies = kernels::zsobol::policies;
    template <class Policy>
    using body = zsobol_body<Policy>;
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

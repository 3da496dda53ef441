// SPDX-License-Identifier: MIT
// The halton family's `scramble` randomization: an independent random affine permutation of the
// base-b digits at every digit position (the specification the kernels reproduce).
//
// Why affine maps.  The variance of a randomized quadrature rule is a sum of covariances over
// pairs of points, so it depends on the scramble only through the joint law of the scrambled
// digits of two points (Owen 1997, "Monte Carlo variance of scrambled net quadrature"; Matousek
// 1998, "On the L2-discrepancy for anchored boxes", made the same argument for random linear
// scrambles).  For a prime b the maps e -> (a e + c) mod b with a in [1, b) and c in [0, b) form
// a sharply 2-transitive group: a uniform one sends two distinct digits to every ordered pair of
// distinct digits with probability 1 / (b (b - 1)), exactly as a uniform random permutation
// does, and equal digits to equal digits.  So the scrambled points have the same pair law, and
// every integrand the same variance, as under uniform random digit permutations, while a map is
// two numbers that a SIMD lane derives from a hash and applies with one multiply-add.  The
// prefixes of b^k samples stay stratified because every map is a bijection of the digits.
//
// Which digits.  The fraction keeps the D(b) digit positions of weight >= b^-D, where D(b) is
// the smallest D with b^D >= 2^32: the infinite scramble's further digits (permuted zeros) move
// the value by less than b^-D <= 2^-32, one unit of the 32-bit output.  A finite digit string
// has an exact 32-bit floor, which lets the kernels evaluate it in 32-bit lanes.
#pragma once

#include "hash.hpp"
#include "strata/sequences.hpp"

#include <cstdint>

namespace strata::reference {

/// The digit map of one digit position: e -> (multiplier e + offset) mod b.
struct affine_digit_map {
    uint32_t multiplier; ///< a in [1, b)
    uint32_t offset;     ///< c in [0, b)
};

/// The map of digit position `position` under `key`: c = reduce(absorb(key, 2 position), b) and
/// a = 1 + reduce(absorb(key, 2 position + 1), b - 1), each within n / 2^32 of uniform.
/// @pre base >= 2.
constexpr affine_digit_map affine_digit_map_of(uint32_t key, uint32_t position,
                                               uint32_t base) noexcept {
    return {1 + reduce(absorb(key, 2 * position + 1), base - 1),
            reduce(absorb(key, 2 * position), base)};
}

/// D(b): the digit positions a scrambled fraction keeps, the smallest D with b^D >= 2^32.
/// @pre base >= 2.
constexpr uint32_t affine_scramble_digits(uint32_t base) noexcept {
    uint32_t d = 0;
    for (uint64_t power = 1; power < (uint64_t{1} << 32); power *= base)
        ++d;
    return d;
}

/// The key of a pixel's scramble of one column: every digit map of that column derives from it.
constexpr uint32_t digit_scramble_key(uint32_t pixel_key, uint32_t column_index) noexcept {
    return absorb(absorb(pixel_key, purpose_digits), column_index);
}

/// floor(2^32 * sum_{k < D(b)} pi_k(e_k) b^-(k+1)): the scrambled radical inverse of `index`,
/// where e_k is digit k of the index (Zaremba-folded to (e_k + k) mod b first when `fold` says
/// so) and pi_k = affine_digit_map_of(key, k, base).  Always below 2^32, so never 1.0.
/// @pre base is a prime below 131072; index < 2^32 (every digit of it lies below D(b)).
uint32_t affine_scrambled_fixed32(uint32_t base, digit_fold fold, uint32_t key,
                                  uint64_t index) noexcept;

/// The halton family's default scramble: the same affine maps' multipliers, with the offsets c_k
/// taken as the base-b digits of one uniform 32-bit word w = absorb(key, purpose_digit_offsets)
/// (c_k = digit k + 1 after the point of w / 2^32, within b / 2^32 of uniform) instead of one
/// hash each.  Every digit position's map is still an independent uniform affine map, so the
/// pair law and the variance are those of uniform random digit permutations (see the top of
/// this file), but a digit whose index digit is 0 maps to c_k, the digit of w itself: past the
/// sample's n digits the scrambled fraction is w's own, and the value is exact in one formula,
///   floor((P 2^32 + R) / b^n),  P = sum_{k<n} pi_k(e_k) b^(n-1-k),  R = w b^n mod 2^32,
/// which is the floor of sum_{k<n} pi_k(e_k) b^-(k+1) + (w / 2^32 - its first n digits).  It is
/// the same for every n at least the index's digit count (a zero digit maps to w's digit), so it
/// depends on the index alone: n + 1 digit steps per value instead of D(b) hashes, which a ray
/// batch (no pixel to fold them for) would pay per value (docs/bench/ab-issue42.md).
/// A uniform affine map absorbs Zaremba's fold (a shift of each digit), so the folded forms take
/// this same value.  Below 2^32, never 1.0.  @pre base >= 2 prime, b^n < 2^64 for the index's n.
uint32_t offset_digits_scrambled_fixed32(uint32_t base, uint32_t key, uint64_t index) noexcept;

} // namespace strata::reference

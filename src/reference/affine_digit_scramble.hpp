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

} // namespace strata::reference

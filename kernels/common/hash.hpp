// SPDX-License-Identifier: MIT
// Hashing and hash permutations, lane by lane (reference: src/reference/hash.hpp).
#pragma once

#include "kernels/common/primitives.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// mix32's first step, x ^ x >> 16.  It is linear over XOR, so the first step of
/// mix32(key ^ term) is premix(key) ^ premix(term): a key that absorbs many words can be premixed
/// once (absorbing_key), and a constant term is premixed at compile time.
STRATA_INLINE vec premix(vec x) {
    return x ^ (x >> 16);
}
constexpr uint32_t premix(uint32_t x) {
    return x ^ (x >> 16);
}

/// mix32 after its first step, and before its last: premix(mix32(x)) when x is premixed.  mix32
/// ends with premix, which undoes itself (x ^ x >> 16 twice is x), so a key that goes on
/// absorbing words can be kept in this form and skip both (a chain of keys, chain_link).
STRATA_INLINE vec mix32_premixed_kept(vec x) {
    x *= vec(0x7feb352du);
    x ^= x >> 15;
    x *= vec(0x846ca68bu);
    return x;
}

/// mix32 after its first step.
STRATA_INLINE vec mix32_premixed(vec x) {
    return premix(mix32_premixed_kept(x));
}

STRATA_INLINE vec mix32(vec x) {
    return mix32_premixed(premix(x));
}

constexpr uint32_t word_term(uint32_t word) {
    return word * 0x9e3779b9u + 0x7f4a7c15u;
}

STRATA_INLINE vec word_term(vec word) {
    return word * vec(0x9e3779b9u) + vec(0x7f4a7c15u);
}

STRATA_INLINE vec absorb(vec key, vec word) {
    return mix32(key ^ word_term(word));
}

STRATA_INLINE vec absorb(vec key, uint32_t word) {
    return mix32(key ^ vec(word_term(word)));
}

/// A key kept premixed, for keys that absorb one word after another (a ray's pixel key absorbs
/// every draw's dimension): absorb(k, word) is then the same hash, two instructions shorter.
struct absorbing_key {
    vec premixed;
};

STRATA_INLINE absorbing_key absorbing(vec key) {
    return {premix(key)};
}

/// absorbing(absorb(key, word)) without mix32's last step and premix, which cancel.
STRATA_INLINE absorbing_key absorbing_absorb(vec key, vec word) {
    return {mix32_premixed_kept(premix(key ^ word_term(word)))};
}
STRATA_INLINE absorbing_key absorbing_absorb(absorbing_key key, uint32_t word) {
    return {mix32_premixed_kept(key.premixed ^ vec(premix(word_term(word))))};
}

STRATA_INLINE vec absorb(absorbing_key key, uint32_t word) {
    return premix(absorbing_absorb(key, word).premixed);
}

/// The round keys of one hash permutation, derived once from its key (reference: permute).
struct permutation_keys {
    vec k0, odd1, k2, k1s, odd0;
};

STRATA_INLINE permutation_keys permutation_keys_of(vec key) {
    const vec k0 = absorb(key, permute_round_0), k1 = absorb(key, permute_round_1),
              k2 = absorb(key, permute_round_2);
    return {k0, k1 | vec(1u), k2, k1 >> 7, (k0 >> 3) | vec(1u)};
}

/// Cycle-walking hash permutation of [0, n), lane by lane: lanes that land outside [0, n) walk
/// again while the others keep their result (reference: permute).
/// One pass of the keyed w-bit bijection.  The reference masks after every step; here only the
/// xorshifts need a clean value, because the low w bits of a xor, add or multiply depend only on
/// the low w bits of its operands, so the results are identical.
/// With `narrow` (w <= 16) the products are 16-bit multiplies: the mask keeps only bits their low
/// 16 bits hold (mullo16).
template <bool narrow = false>
STRATA_INLINE vec permutation_round(vec x, vec m, int half, const permutation_keys& k) {
    auto product = [](vec a, vec b) { return narrow ? mullo16(a, b, tag{}) : a * b; };
    vec y = product(x ^ k.k0, k.odd1) & m;
    y ^= y >> half;
    y = product(y + k.k2, vec(permute_multiplier)) & m;
    y ^= y >> half;
    y = product(y ^ k.k1s, k.odd0) & m;
    return y ^ (y >> half);
}

template <bool narrow>
STRATA_INLINE vec permute_walk(vec index, uint32_t n, vec m, int half, const permutation_keys& k) {
    vec x = permutation_round<narrow>(index, m, half, k);
    if ((n & (n - 1)) == 0) return x; // a power of two: already a bijection of [0, n)
    const vec limit(n);
    for (mask walking = x >= limit; xsimd::any(walking); walking = walking & (x >= limit))
        x = xsimd::select(walking, permutation_round<narrow>(x, m, half, k), x);
    return x;
}

STRATA_INLINE vec permute(vec index, uint32_t n, const permutation_keys& k) {
    if (n <= 1) return vec(0u);
    const int width = 32 - __builtin_clz(n - 1);
    const vec m(width == 32 ? ~0u : (1u << width) - 1u);
    const int half = (width + 1) / 2;
    return width <= 16 ? permute_walk<true>(index, n, m, half, k)
                       : permute_walk<false>(index, n, m, half, k);
}

/// Shuffles of at most 16 elements (reference: small_shuffle.hpp): the offset of the row a key
/// picks in a per-film table of n-entry rows, and entry `index` of the rows at `offset`.
STRATA_INLINE vec small_shuffle_offset(vec key, uint32_t n) {
    return (key >> 24) * vec(n);
}
STRATA_INLINE vec small_shuffle_entry(const uint32_t* table, uint32_t n, vec offset, vec index) {
    return lookup(table, small_shuffle_rows * n, offset + index, tag{});
}

/// balanced_shuffle (reference: small_shuffle.hpp) in a table of doubled rows, 2n entries a row
/// (each row twice): the offset of the row a key picks plus its rotation, so that slot s of the
/// rotated row is entry offset + s, s < n.
STRATA_INLINE vec doubled_small_shuffle_offset(vec key, uint32_t n) {
    return (key >> 24) * vec(2 * n) + (((key & vec(0xffffffu)) * vec(n)) >> 24);
}
STRATA_INLINE vec doubled_small_shuffle_entry(const uint32_t* table, uint32_t n, vec offset,
                                              vec index) {
    return lookup(table, small_shuffle_rows * 2 * n, offset + index, tag{});
}

STRATA_INLINE vec permute(vec index, uint32_t n, vec key) {
    if (n <= 1) return vec(0u);
    return permute(index, n, permutation_keys_of(key));
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

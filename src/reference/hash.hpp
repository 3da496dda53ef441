// SPDX-License-Identifier: MIT
// Counter-based hashing and hash permutations: the randomness of every strata sampler.
//
// Everything here is 32-bit integer arithmetic (xor, shift, 32-bit multiply, add) with no
// data-dependent table lookups, so the same functions evaluate lane by lane in a SIMD register and
// give identical bits.  Nothing carries state from one value to the next: any pixel, sample or
// dimension can be generated alone, in any order, on any thread.
#pragma once

#include "purposes.hpp"

#include <bit>
#include <cstdint>

namespace strata::reference {

/// A bijective 32-bit finalizer ("lowbias32", C. Wellons, hash-prospector 2018): two multiply /
/// xorshift rounds with a measured avalanche bias near 0.17.  mix32(0) == 0.
constexpr uint32_t mix32(uint32_t x) noexcept {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/// Absorb one more 32-bit word into a running key.  Chaining absorb() over the words of a tuple
/// gives a key for that tuple; the golden-ratio offset keeps absorb(k, 0) from being mix32(k)
/// and breaks the mix32(0) == 0 fixed point.
constexpr uint32_t absorb(uint32_t key, uint32_t word) noexcept {
    return mix32(key ^ (word * 0x9e3779b9u + 0x7f4a7c15u));
}

/// The key of a 64-bit user seed: both halves absorbed into a fixed, arbitrary start value.
constexpr uint32_t seed_key(uint64_t seed) noexcept {
    return absorb(absorb(0x243f6a88u, static_cast<uint32_t>(seed)),
                  static_cast<uint32_t>(seed >> 32));
}

/// The key of a film: its seed's key, and in frame f > 0 that key with (purpose_frame, f)
/// absorbed.  Every random choice of every sampler descends from this key, so each frame is an
/// independent randomization; frame 0 keeps the seed's key, so its bits are those of the films
/// made before frames existed.
constexpr uint32_t film_key(uint64_t seed, uint32_t frame) noexcept {
    const uint32_t key = seed_key(seed);
    return frame == 0 ? key : absorb(absorb(key, purpose_frame), frame);
}

/// A uniform integer in [0, n) from 32 random bits, by multiply-high (Lemire 2019); the bias is
/// below n / 2^32.
constexpr uint32_t reduce(uint32_t random_bits, uint32_t n) noexcept {
    return static_cast<uint32_t>((static_cast<uint64_t>(random_bits) * n) >> 32);
}

/// Element `index` of a pseudo-random permutation of {0, ..., n-1} chosen by `key`.
///
/// A keyed bijection on w-bit integers (w = bit width of n-1) is iterated until it lands below n
/// ("cycle walking", Black and Rogaway 2002; used for sampling by Kensler 2013).  Each round is a
/// composition of steps that are bijective modulo 2^w: xor with a key, multiplication by an odd
/// key, and an xorshift to the right by half the width.  Because the walk visits a cycle of the
/// w-bit bijection, the result is a bijection of [0, n); the expected number of walks is below 2.
/// The slot-to-source mapping is evaluated independently per slot, so a whole pixel's shuffle is
/// one vectorizable expression instead of a Fisher-Yates pass whose steps depend on each other.
/// @pre index < n, n >= 1.
constexpr uint32_t permute(uint32_t index, uint32_t n, uint32_t key) noexcept {
    if (n <= 1) return 0;
    const int width = std::bit_width(n - 1);
    const uint32_t mask = width == 32 ? ~0u : (1u << width) - 1u;
    const int half = (width + 1) / 2;
    const uint32_t k0 = absorb(key, permute_round_0), k1 = absorb(key, permute_round_1),
                   k2 = absorb(key, permute_round_2);
    uint32_t x = index;
    do {
        x = (x ^ k0) & mask;
        x = (x * (k1 | 1u)) & mask;
        x ^= x >> half;
        x = (x + k2) & mask;
        x = (x * permute_multiplier) & mask;
        x ^= x >> half;
        x = (x ^ (k1 >> 7)) & mask;
        x = (x * ((k0 >> 3) | 1u)) & mask;
        x ^= x >> half;
    } while (x >= n);
    return x;
}

} // namespace strata::reference

// SPDX-License-Identifier: MIT
// Sobol' points and their randomizations (the specification; strata/sequences.hpp is the API).
//
// The randomizations are small functors applied to a dimension's 32-bit value, all passed to one
// generator body, as pbrt-v4 does; their values equal pbrt-v4's NoRandomizer,
// BinaryPermuteScrambler, FastOwenScrambler and OwenScrambler bit for bit.
#pragma once

#include "hash.hpp"

#include "strata/sequences.hpp"

#include <bit>
#include <cstdint>

namespace strata::reference {

#include "sobol_matrices.inc"

/// The unscrambled 32-bit value of dimension `dim` at `index`: the XOR of the generator-matrix
/// columns that index's set bits select.  @pre dim < 1024, index < 2^52.
constexpr uint32_t sobol_unscrambled(uint64_t index, uint32_t dim) noexcept {
    uint32_t v = 0;
    for (const uint32_t* column = sobol_matrices[dim]; index != 0; index >>= 1, ++column)
        if (index & 1) v ^= *column;
    return v;
}

/// A 64-bit finalizer (D. Stafford's "Mix13"-style mixer, the one pbrt-v4 calls MixBits).
constexpr uint64_t mix64(uint64_t v) noexcept {
    v ^= v >> 31;
    v *= 0x7fb5d329728ea185ull;
    v ^= v >> 27;
    v *= 0x81dadef4bc2dd44dull;
    v ^= v >> 33;
    return v;
}

/// No randomization.
struct unscrambled {
    constexpr uint32_t operator()(uint32_t v) const noexcept { return v; }
};

/// A random digital shift in base 2: an XOR with the seed (Kollig and Keller 2002).  Keeps every
/// net a net, but not Owen scrambling's variance.
struct xor_shift {
    uint32_t seed;
    constexpr uint32_t operator()(uint32_t v) const noexcept { return v ^ seed; }
};

/// Nested uniform scrambling approximated by one hash of the bit-reversed value (Laine and
/// Karras 2011, with the constants of Vegdahl's improvement): in the reversed word a multiply
/// carries only upwards, so each bit of the result depends on the bits above it in v only, which
/// is what makes it an Owen scramble.
struct fast_owen {
    uint32_t seed;
    uint32_t operator()(uint32_t v) const noexcept {
        v = reverse_bits32(v);
        v ^= v * 0x3d20adeau;
        v += seed;
        v *= (seed >> 16) | 1u;
        v ^= v * 0x05526c56u;
        v ^= v * 0x53a22864u;
        return reverse_bits32(v);
    }
};

/// A random bijection of [0, n), n = 2^k: the nested uniform shuffle of Burley 2020 ("Practical
/// Hash-based Owen Scrambling"), an Owen scramble of the index's k digits, most significant
/// first, by the Laine-Karras hash of the k-bit reversed index.  Each of the hash's steps (x ^ x c
/// with c even, + seed, * an odd number) is a bijection modulo every 2^j whose low j bits depend
/// on the low j bits of x alone; reversed, each digit of the result depends on the digits above
/// it.  So every aligned block of 2^j indices maps onto an aligned block: samples 0 .. 2^j - 1
/// take an aligned block of a (0,2)-sequence, which is a (0,j,2)-net.  Every prefix of 2^j
/// shuffled samples is a net, and no table (nor a vector gather) is needed.
/// @pre n is a power of two, index < n.
constexpr uint32_t nested_shuffle(uint32_t index, uint32_t n, uint32_t seed) noexcept {
    if (n == 1) return 0;
    const int shift = 32 - std::countr_zero(n);
    uint32_t v = reverse_bits32(index) >> shift;
    v ^= v * 0x3d20adeau;
    v += seed;
    v *= (seed >> 16) | 1u;
    v ^= v * 0x05526c56u;
    v ^= v * 0x53a22864u;
    return reverse_bits32(v & (n - 1)) >> shift;
}

/// The (0,2)-sequence's point at `index`, component 0 (van der Corput, also 1D draws) or, with
/// `second`, component 1 (Sobol's second dimension): the pattern of padded draws (pbrt-v4's
/// PaddedSobolSampler), each draw its own (0,2)-sequence per pixel at the nested-shuffled sample.
inline uint32_t padded_point(uint32_t index, bool second) noexcept {
    return second ? sobol2_32(index) : van_der_corput32(index);
}

/// The Owen scramble seed of a padded draw's component from the draw's key: one hash each, so
/// that it is independent of the nested shuffle (seeded by the key itself) and of the other
/// component.  A multiple of the key would not be: the Laine-Karras hash flips the top j digits
/// by the low j bits of its seed, which for k times an odd constant are a function of the low j
/// bits of k, the bits the nested shuffle flips its top digits by.
constexpr uint32_t padded_scramble_seed(uint32_t key, bool second) noexcept {
    return absorb(key, second ? purpose_scramble_y : purpose_scramble_x);
}

/// Full Owen scrambling (Owen 1995): bit 31 flips with the seed's low bit; each lower bit b flips
/// by a hash of the bits above it and the seed, 31 hashes per value.
struct owen {
    uint32_t seed;
    constexpr uint32_t operator()(uint32_t v) const noexcept {
        if (seed & 1u) v ^= 1u << 31;
        for (int b = 1; b < 32; ++b) {
            const uint32_t above = ~0u << (32 - b);
            if (static_cast<uint32_t>(mix64((v & above) ^ seed)) & (1u << b)) v ^= 1u << (31 - b);
        }
        return v;
    }
};

/// The one generator body: dimension `dim` of point `index`, randomized by `scramble`.
template <class Scramble>
constexpr uint32_t sobol_sample(uint64_t index, uint32_t dim, Scramble scramble) noexcept {
    return scramble(sobol_unscrambled(index, dim));
}

/// `v` randomized by the functor `scramble` names.  @pre a valid enum.
uint32_t scrambled_value(uint32_t v, sobol_scramble scramble, uint32_t seed) noexcept;

/// sobol_sample with the functor `scramble` names.  @pre as sobol_unscrambled, a valid enum.
uint32_t sobol_scrambled(uint64_t index, uint32_t dim, sobol_scramble scramble,
                         uint32_t seed) noexcept;

} // namespace strata::reference

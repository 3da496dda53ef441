// SPDX-License-Identifier: MIT
// The portable primitives (generic_tag): plain xsimd code that every ISA can run.  The ISA
// folders overload some of them with raw intrinsics (kernels/<isa>/primitives.hpp); the
// overload for the nearest tag wins.  Bit for bit the same results on every ISA.
#pragma once

#include "kernels/common/vector_types.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Reverse the 32 bits of every lane: five swap stages.
STRATA_INLINE vec reverse_bits(vec v, generic_tag) {
    v = (v << 16) | (v >> 16);
    v = ((v & vec(0x00ff00ffu)) << 8) | ((v >> 8) & vec(0x00ff00ffu));
    v = ((v & vec(0x0f0f0f0fu)) << 4) | ((v >> 4) & vec(0x0f0f0f0fu));
    v = ((v & vec(0x33333333u)) << 2) | ((v >> 2) & vec(0x33333333u));
    v = ((v & vec(0x55555555u)) << 1) | ((v >> 1) & vec(0x55555555u));
    return v;
}

/// High 32 bits of a * b per lane: four 16 x 16-bit partial products, exact in 32 bits.
STRATA_INLINE vec mulhi32(vec a, vec b, generic_tag) {
    const vec lo16(0xffffu);
    const vec al = a & lo16, ah = a >> 16, bl = b & lo16, bh = b >> 16;
    const vec ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    const vec middle = (ll >> 16) + (lh & lo16) + (hl & lo16);
    return hh + (lh >> 16) + (hl >> 16) + (middle >> 16);
}

/// The low 16 bits of a * b in every 32-bit lane (the high 16 bits are unspecified: callers mask
/// them off).  The low bits of a product depend only on the low bits of its factors, so a 16-bit
/// multiply gives them where the ISA has one (one uop against vpmulld's two).
STRATA_INLINE vec mullo16(vec a, vec b, generic_tag) {
    return a * b;
}

/// How many entries a table may have to be read by one in-register permutation (0: none).
constexpr uint32_t register_table_entries(generic_tag) {
    return 0;
}

/// table[index] per lane.  Tables hold at least `lanes` entries (padded by the engine).
STRATA_INLINE vec lookup(const uint32_t* table, uint32_t, vec index, generic_tag) {
    alignas(64) uint32_t idx[lanes], out[lanes];
    index.store_aligned(idx);
    for (int i = 0; i < lanes; ++i)
        out[i] = table[idx[i]];
    return vec::load_aligned(out);
}

/// The bits of `if_set` where `mask` has a 1, of `if_clear` elsewhere.
STRATA_INLINE vec bit_select(vec mask, vec if_set, vec if_clear, generic_tag) {
    return (if_set & mask) | (if_clear & ~mask);
}

/// Whether lookup128_low_byte is one instruction (VBMI's two-source byte permutation); where it
/// is not, callers compute what it would read.
constexpr bool has_byte_table128(generic_tag) {
    return false;
}

/// table[index & 127] per lane, for a table of 128 bytes.  Where has_byte_table128 is false no
/// caller runs it: it is here so that their `if constexpr` branch compiles on every ISA.
STRATA_INLINE vec lookup128_low_byte(const uint8_t* table, vec index, generic_tag) {
    alignas(64) uint32_t idx[lanes], out[lanes];
    index.store_aligned(idx);
    for (int i = 0; i < lanes; ++i)
        out[i] = table[idx[i] & 127u];
    return vec::load_aligned(out);
}

/// table[index & 31] per lane, for a table of 32 entries.
STRATA_INLINE vec lookup32(const uint32_t* table, vec index, generic_tag) {
    return lookup(table, 32, index & vec(31u), generic_tag{});
}

/// The superset-XOR (zeta) transform of every lane: bit i of the result is the XOR of the bits
/// j whose positions are supersets of i's (j & i == i), in five shift/mask/XOR stages.
STRATA_INLINE vec superset_xor(vec index, generic_tag) {
    vec z = index;
    z ^= (z >> 1) & vec(0x55555555u);
    z ^= (z >> 2) & vec(0x33333333u);
    z ^= (z >> 4) & vec(0x0f0f0f0fu);
    z ^= (z >> 8) & vec(0x00ff00ffu);
    z ^= (z >> 16) & vec(0x0000ffffu);
    return z;
}

/// The subset-XOR (Moebius) transform: bit i of the result is the XOR of the bits j whose
/// positions are subsets of i's (j & i == j).  Reversing bit positions maps a position p to its
/// complement 31 - p = ~p, which turns supersets into subsets, so this is the superset-XOR
/// transform conjugated by the bit reversal: reverse(superset_xor(reverse(v))).
STRATA_INLINE vec subset_xor(vec index, generic_tag) {
    vec z = index;
    z ^= (z << 1) & vec(0xaaaaaaaau);
    z ^= (z << 2) & vec(0xccccccccu);
    z ^= (z << 4) & vec(0xf0f0f0f0u);
    z ^= (z << 8) & vec(0xff00ff00u);
    z ^= (z << 16) & vec(0xffff0000u);
    return z;
}

/// Reads of two tables at the same indices, stored interleaved as pairs (pairs[2 i] and
/// pairs[2 i + 1]) so that one read fetches both: for tables read at the entries of
/// neighbouring pixels, whose lanes often index within one vector's width of lane 0's entry.
/// window_offsets says whether they all do (and gives each lane's offset from lane 0's):
/// ISAs with in-register permutations then read that window (window_pairs) instead of gathering
/// (gather_pairs); the portable code always gathers.  Tables hold kernels::table_padding entries
/// past their end.
STRATA_INLINE bool window_offsets(vec, vec&, generic_tag) {
    return false;
}
STRATA_INLINE uint32_t first_lane(vec v, generic_tag) {
    alignas(64) uint32_t lanes_out[lanes];
    v.store_aligned(lanes_out);
    return lanes_out[0];
}
STRATA_INLINE void gather_pairs(const uint32_t* pairs, vec index, vec& first, vec& second,
                                generic_tag) {
    alignas(64) uint32_t idx[lanes], a[lanes], b[lanes];
    index.store_aligned(idx);
    for (int i = 0; i < lanes; ++i) {
        a[i] = pairs[2 * idx[i]];
        b[i] = pairs[2 * idx[i] + 1];
    }
    first = vec::load_aligned(a);
    second = vec::load_aligned(b);
}
/// gather_pairs at indices stored in memory (lanes of them, aligned).
STRATA_INLINE void gather_pairs_stored(const uint32_t* pairs, const uint32_t* lane_index,
                                       vec& first, vec& second, generic_tag) {
    gather_pairs(pairs, vec::load_aligned(lane_index), first, second, tag{});
}
STRATA_INLINE void window_pairs(const uint32_t* pairs, uint32_t first_index, vec offset, vec& first,
                                vec& second, generic_tag) {
    gather_pairs(pairs, vec(first_index) + offset, first, second, generic_tag{});
}

/// table[index & 15] per lane, for a table of 16 entries: only the low 4 bits of an index count.
STRATA_INLINE vec lookup16(const uint32_t* table, vec index, generic_tag) {
    return lookup(table, 16, index & vec(15u), generic_tag{});
}

/// to_unit_float lane by lane: the largest float <= u / 2^32 (reference:
/// include/strata/convert.hpp).  Clear the bits below the 24 most significant: smear the top bit
/// down, shift the smear past the 24 bits that stay, and mask.  The conversion of what is left
/// is then exact.
STRATA_INLINE fvec unit_float(vec u, generic_tag) {
    vec smear = u | (u >> 1);
    smear |= smear >> 2;
    smear |= smear >> 4;
    smear |= smear >> 8;
    smear |= smear >> 16;
    const vec kept = u & ~(smear >> 24);
    return xsimd::batch_cast<float>(kept) * fvec(0x1p-32f);
}

/// Store the first `count` (< lanes) lanes of v at dst: the full vector was computed by the same
/// code; only `count` lanes land.
template <class V, class T>
STRATA_INLINE void store_tail(T* dst, V v, uint32_t count, generic_tag) {
    alignas(64) T lanes_out[lanes];
    v.store_aligned(lanes_out);
    std::memcpy(dst, lanes_out, count * sizeof(T));
}

/// Interleave for a column count known at compile time: each output row of Columns values is
/// written whole, which the compiler turns into shuffles instead of Columns strided passes.
template <uint32_t Columns>
STRATA_INLINE void interleave_fixed(const uint32_t* planes, uint64_t plane_size, uint64_t count,
                                    uint32_t* dst) {
    for (uint64_t k = 0; k < count; ++k, dst += Columns)
        for (uint32_t c = 0; c < Columns; ++c)
            dst[c] = planes[c * plane_size + k];
}

/// Planes -> interleaved rows: value k of column c to dst[k * columns + c] (the registry's
/// interleave_fn).
STRATA_INLINE void interleave_planes(const uint32_t* planes, uint64_t plane_size, uint32_t columns,
                                     uint64_t count, uint32_t* dst, generic_tag) {
    switch (columns) {
    case 1:
        std::memcpy(dst, planes, count * sizeof(uint32_t));
        return;
    case 2:
        return interleave_fixed<2>(planes, plane_size, count, dst);
    case 3:
        return interleave_fixed<3>(planes, plane_size, count, dst);
    case 4:
        return interleave_fixed<4>(planes, plane_size, count, dst);
    case 5:
        return interleave_fixed<5>(planes, plane_size, count, dst);
    default:
        break;
    }
    for (uint64_t k = 0; k < count; ++k, dst += columns)
        for (uint32_t c = 0; c < columns; ++c)
            dst[c] = planes[c * plane_size + k];
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

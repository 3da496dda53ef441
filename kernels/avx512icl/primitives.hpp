// SPDX-License-Identifier: MIT
// AVX-512 + GFNI + VBMI primitives (avx512icl_tag): the bit reversal and the superset- and
// subset-XOR transforms of the base-2 sequences, by affine transforms of bytes.
#pragma once

#include "kernels/avx512/primitives.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Reverse the bits of every byte with one affine transform over GF(2), then the bytes of each
/// 32-bit lane with one shuffle: 2 instructions for 16 lanes.
STRATA_INLINE vec reverse_bits(vec v, avx512icl_tag) {
    const __m512i bytes =
        _mm512_gf2p8affine_epi64_epi8(v, _mm512_set1_epi64(0x8040201008040201), 0);
    return _mm512_shuffle_epi8(bytes,
                               _mm512_set4_epi32(0x0c0d0e0f, 0x08090a0b, 0x04050607, 0x00010203));
}

/// The superset- and subset-XOR transforms are separable over the 5 bits of a position: the 3
/// within a byte are one affine transform over GF(2) (row i, byte 7 - i of the matrix, holds the
/// bits j that are supersets of i, or subsets), the 2 across bytes the last two shift/mask/XOR
/// stages.
constexpr uint64_t position_matrix(bool subsets) {
    uint64_t m = 0;
    for (uint32_t i = 0; i < 8; ++i)
        for (uint32_t j = 0; j < 8; ++j)
            if ((j & i) == (subsets ? j : i)) m |= uint64_t{1} << (8 * (7 - i) + j);
    return m;
}

STRATA_INLINE vec superset_xor(vec index, avx512icl_tag) {
    vec z = _mm512_gf2p8affine_epi64_epi8(index, _mm512_set1_epi64(position_matrix(false)), 0);
    z ^= (z >> 8) & vec(0x00ff00ffu);
    z ^= (z >> 16) & vec(0x0000ffffu);
    return z;
}

STRATA_INLINE vec subset_xor(vec index, avx512icl_tag) {
    vec z = _mm512_gf2p8affine_epi64_epi8(index, _mm512_set1_epi64(position_matrix(true)), 0);
    z ^= (z << 8) & vec(0xff00ff00u);
    z ^= (z << 16) & vec(0xffff0000u);
    return z;
}

constexpr bool has_byte_table128(avx512icl_tag) {
    return true;
}

/// table[index & 127] per lane for a table of 128 bytes, read by each lane's low byte: one
/// vpermi2b (it reads the low 7 bits of each byte's index across two registers), zero-masked to
/// the low byte of every lane, so the other three bytes are 0 whatever their index bits.
STRATA_INLINE vec lookup128_low_byte(const uint8_t* table, vec index, avx512icl_tag) {
    return _mm512_maskz_permutex2var_epi8(0x1111111111111111ull, _mm512_loadu_si512(table), index,
                                          _mm512_loadu_si512(table + 64));
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

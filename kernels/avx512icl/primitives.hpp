// SPDX-License-Identifier: MIT
// AVX-512 + GFNI + VBMI primitives (avx512icl_tag): the bit reversal of the base-2 sequences.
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

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

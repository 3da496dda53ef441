// SPDX-License-Identifier: MIT
// AVX2 primitives (avx2_tag; also what AVX-512 builds on where it has nothing better): hardware
// gathers, vpermd tables and vpmuludq products.
#pragma once

#include "kernels/common/portable_primitives.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

STRATA_INLINE vec mulhi32(vec a, vec b, avx2_tag) {
    const __m256i even = _mm256_srli_epi64(_mm256_mul_epu32(a, b), 32);
    const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), _mm256_srli_epi64(b, 32));
    return _mm256_blend_epi32(even, odd, 0xAA);
}

STRATA_INLINE vec mullo16(vec a, vec b, avx2_tag) {
    return _mm256_mullo_epi16(a, b);
}

constexpr uint32_t register_table_entries(avx2_tag) {
    return 8;
}

/// A table of at most 8 entries is one vpermd; larger ones a hardware gather.
STRATA_INLINE vec lookup(const uint32_t* table, uint32_t size, vec index, avx2_tag) {
    if (size <= 8) return _mm256_permutevar8x32_epi32(vec::load_unaligned(table), index);
    return _mm256_i32gather_epi32(reinterpret_cast<const int*>(table), index, 4);
}

/// 16 entries: a vpermd of each half (index bits 0-2), the half chosen by bit 3 (shifted into the
/// sign bit that blendv reads), so no gather.
STRATA_INLINE vec lookup16(const uint32_t* table, vec index, avx2_tag) {
    const __m256i low = _mm256_permutevar8x32_epi32(vec::load_unaligned(table), index);
    const __m256i high = _mm256_permutevar8x32_epi32(vec::load_unaligned(table + 8), index);
    const __m256 upper = _mm256_castsi256_ps(_mm256_slli_epi32(index, 28));
    return _mm256_castps_si256(
        _mm256_blendv_ps(_mm256_castsi256_ps(low), _mm256_castsi256_ps(high), upper));
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

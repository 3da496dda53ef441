// SPDX-License-Identifier: MIT
// AVX-512 primitives (avx512_tag): masked tail stores, vpermd over 16 entries, gathers, products
// of even and odd lanes, and the conversion with an embedded rounding mode.
#pragma once

#include "kernels/common/portable_primitives.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// 32 x 32 -> 64-bit products of the even lanes, then of the odd lanes shifted down; keep the
/// high halves.
STRATA_INLINE vec mulhi32(vec a, vec b, avx512_tag) {
    const __m512i even = _mm512_srli_epi64(_mm512_mul_epu32(a, b), 32);
    const __m512i odd = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), _mm512_srli_epi64(b, 32));
    return _mm512_mask_blend_epi32(0xAAAA, even, odd);
}

STRATA_INLINE vec mullo16(vec a, vec b, avx512_tag) {
    return _mm512_mullo_epi16(a, b);
}

constexpr uint32_t register_table_entries(avx512_tag) {
    return 16;
}

STRATA_INLINE vec lookup(const uint32_t* table, uint32_t size, vec index, avx512_tag) {
    if (size <= 16) return _mm512_permutexvar_epi32(index, vec::load_unaligned(table));
    return _mm512_i32gather_epi32(index, table, 4);
}

/// vpermd reads the low 4 bits of each index: one instruction.
STRATA_INLINE vec lookup16(const uint32_t* table, vec index, avx512_tag) {
    return _mm512_permutexvar_epi32(index, vec::load_unaligned(table));
}

/// AVX-512 converts with an explicit rounding mode: toward zero is exactly the definition, and
/// the embedded mode ignores MXCSR, so FTZ/DAZ and the current rounding mode cannot interfere.
STRATA_INLINE fvec unit_float(vec u, avx512_tag) {
    return fvec(_mm512_cvt_roundepu32_ps(u, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC)) *
           fvec(0x1p-32f);
}

STRATA_INLINE void store_tail(float* dst, fvec v, uint32_t count, avx512_tag) {
    _mm512_mask_storeu_ps(dst, static_cast<__mmask16>((1u << count) - 1u), v);
}

STRATA_INLINE void store_tail(uint32_t* dst, vec v, uint32_t count, avx512_tag) {
    _mm512_mask_storeu_epi32(dst, static_cast<__mmask16>((1u << count) - 1u), v);
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

// SPDX-License-Identifier: MIT
// AVX-512 primitives (avx512_tag): masked tail stores, vpermd over 16 entries, gathers, products
// of even and odd lanes, and the conversion with an embedded rounding mode.
#pragma once

#include "kernels/common/portable_primitives.hpp"

#include <cstring>
#include <numeric>
#include <utility>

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

STRATA_INLINE uint32_t first_lane(vec v, avx512_tag) {
    return static_cast<uint32_t>(_mm_cvtsi128_si32(_mm512_castsi512_si128(v)));
}

/// Lane i's index less lane 0's, and whether every lane's lies in [0, 16) (a window of pairs).
STRATA_INLINE bool window_offsets(vec index, vec& offset, avx512_tag) {
    offset = index - vec(first_lane(index, avx512_tag{}));
    return _mm512_cmpge_epu32_mask(offset, _mm512_set1_epi32(16)) == 0;
}

/// One window of 16 pairs: two loads, then one two-source permutation each for the firsts and
/// the seconds.
STRATA_INLINE void window_pairs(const uint32_t* pairs, uint32_t first_index, vec offset, vec& first,
                                vec& second, avx512_tag) {
    const uint32_t* from = pairs + 2 * first_index;
    const __m512i low = _mm512_loadu_si512(from), high = _mm512_loadu_si512(from + 16);
    const vec even = offset + offset;
    first = _mm512_permutex2var_epi32(low, even, high);
    second = _mm512_permutex2var_epi32(low, even + vec(1u), high);
}

/// 16 (first, second) pairs in lane order, as two vectors of eight each, into the firsts and the
/// seconds: one two-source permutation each.
STRATA_INLINE void split_pairs(__m512i low, __m512i high, vec& first, vec& second) {
    const vec even(_mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30));
    first = _mm512_permutex2var_epi32(low, even, high);
    second = _mm512_permutex2var_epi32(low, even + vec(1u), high);
}

/// The 16 pairs by scalar 64-bit loads, then split_pairs.  g++ 12 keeps the lanes in
/// registers (index lanes extracted, pairs loaded and inserted), which here (Zen 5) beats two
/// vpgatherdq: scattered rays of the table-reading samplers up to 16 % faster, none slower
/// (docs/design.md).  Forcing the arrays through memory, as the portable gather_pairs does,
/// made them 1.4-2.5x slower: each vector load waits for scalar stores it cannot forward from.
/// Scalar loads for lookup()'s 16-lane gathers were slower too (up to 13 %).
STRATA_INLINE void gather_pairs(const uint32_t* pairs, vec index, vec& first, vec& second,
                                avx512_tag) {
    alignas(64) uint64_t at[lanes / 2];
    alignas(64) uint64_t entry[lanes];
    _mm512_store_si512(at, index);
    for (int l = 0; l < lanes / 2; ++l) {
        const uint64_t two = at[l];
        std::memcpy(&entry[2 * l], pairs + 2 * static_cast<uint32_t>(two), sizeof(uint64_t));
        std::memcpy(&entry[2 * l + 1], pairs + 2 * (two >> 32), sizeof(uint64_t));
    }
    split_pairs(_mm512_load_si512(entry), _mm512_load_si512(entry + lanes / 2), first, second);
}

/// The same for indices stored in memory (lane_index[0, lanes), written well before, so that
/// each scalar reload reads the cache instead of waiting on a vector store it cannot forward
/// from): no extraction of lanes from a register, each pair's address one scaled index, each
/// pair merged into its lane by a masked broadcast load (lane 0 of each half by a plain load, so
/// that the seven masks stay in k1-k7).  lattice's scattered rays with tables: 10-11 % faster
/// than gather_pairs from the index vectors (docs/design.md).
STRATA_INLINE void gather_pairs_stored(const uint32_t* pairs, const uint32_t* lane_index,
                                       vec& first, vec& second, avx512_tag) {
    auto pair_at = [&](int l) STRATA_INLINE_LAMBDA {
        return _mm_loadl_epi64(
            reinterpret_cast<const __m128i*>(pairs + 2 * uint64_t{lane_index[l]}));
    };
    __m512i low = _mm512_castsi128_si512(pair_at(0));
    __m512i high = _mm512_castsi128_si512(pair_at(lanes / 2));
    for (int l = 1; l < lanes / 2; ++l) {
        const auto lane_mask = static_cast<__mmask8>(1u << l);
        low = _mm512_mask_broadcastq_epi64(low, lane_mask, pair_at(l));
        high = _mm512_mask_broadcastq_epi64(high, lane_mask, pair_at(lanes / 2 + l));
    }
    split_pairs(low, high, first, second);
}

/// One vpternlogd: 0xca is the truth table of "mask ? if_set : if_clear" bit by bit.
STRATA_INLINE vec bit_select(vec mask, vec if_set, vec if_clear, avx512_tag) {
    return _mm512_ternarylogic_epi32(mask, if_set, if_clear, 0xca);
}

/// vpermi2d reads the low 5 bits of each index across two registers: one instruction.
STRATA_INLINE vec lookup32(const uint32_t* table, vec index, avx512_tag) {
    return _mm512_permutex2var_epi32(vec::load_unaligned(table), index,
                                     vec::load_unaligned(table + 16));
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

/// Planes -> interleaved rows for Columns in [2, 16] columns, one zero-masked vpermd per (output
/// vector, column).  Output vector j of a period holds positions q = 16 j + l, each value q /
/// Columns of column q mod Columns; those indices span at most 16 consecutive values of a
/// column, so one unaligned load from the column at floor(16 j / Columns) and one permutation
/// under the column's lane mask place them, and an OR joins the columns.  The pattern repeats
/// every Columns / gcd(16, Columns) output vectors (16 / gcd(16, Columns) values of each column);
/// its index vectors and masks are computed once per call.  The column count is a template
/// argument so that the column loop unrolls and nothing goes through the stack.
template <uint32_t Columns>
STRATA_INLINE void interleave_columns(const uint32_t* planes, uint64_t plane_size, uint64_t count,
                                      uint32_t* dst) {
    constexpr uint32_t common = std::gcd(16u, Columns);
    constexpr uint32_t period_vectors = Columns / common, period_values = 16 / common;
    alignas(64) uint32_t index[period_vectors][Columns][16] = {};
    __mmask16 lane_mask[period_vectors][Columns] = {};
    uint32_t base[period_vectors];
    // Position q = 16 j + l holds value `value` of column `column`, counted without a division.
    for (uint32_t j = 0, column = 0, value = 0; j < period_vectors; ++j) {
        base[j] = value;
        for (uint32_t l = 0; l < 16; ++l) {
            index[j][column][l] = value - base[j];
            lane_mask[j][column] = static_cast<__mmask16>(lane_mask[j][column] | (1u << l));
            if (++column == Columns) {
                column = 0;
                ++value;
            }
        }
    }
    uint64_t k = 0;
    // A period's loads reach 16 values past its last base: stop while they stay in the planes.
    for (; k + period_values + 16 <= count; k += period_values) {
        uint32_t* out = dst + k * Columns;
        for (uint32_t j = 0; j < period_vectors; ++j) {
            const uint32_t* from = planes + k + base[j];
            __m512i row = _mm512_maskz_permutexvar_epi32(
                lane_mask[j][0], _mm512_load_si512(index[j][0]), _mm512_loadu_si512(from));
#pragma GCC unroll 16
            for (uint32_t c = 1; c < Columns; ++c)
                row = _mm512_or_si512(row, _mm512_maskz_permutexvar_epi32(
                                               lane_mask[j][c], _mm512_load_si512(index[j][c]),
                                               _mm512_loadu_si512(from + c * plane_size)));
            _mm512_storeu_si512(out + 16 * j, row);
        }
    }
    for (; k < count; ++k) // the last period and a half: the portable order
        for (uint32_t c = 0; c < Columns; ++c)
            dst[k * Columns + c] = planes[c * plane_size + k];
}

/// Planes -> interleaved rows (the registry's interleave_fn) by interleave_columns for 2-16
/// columns.  Above 16 a vector holds fewer values per column than there are columns, and the
/// portable loop is as good.
STRATA_INLINE void interleave_planes(const uint32_t* planes, uint64_t plane_size, uint32_t columns,
                                     uint64_t count, uint32_t* dst, avx512_tag) {
    auto run = [&]<uint32_t... D>(std::integer_sequence<uint32_t, D...>) {
        return ((columns == D + 2 &&
                 (interleave_columns<D + 2>(planes, plane_size, count, dst), true)) ||
                ...);
    };
    if (!run(std::make_integer_sequence<uint32_t, 15>{}))
        interleave_planes(planes, plane_size, columns, count, dst, generic_tag{});
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

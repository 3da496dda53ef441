// SPDX-License-Identifier: MIT
// AVX2 primitives (avx2_tag; also what AVX-512 builds on where it has nothing better): hardware
// gathers, vpermd tables and vpmuludq products.
#pragma once

#include "kernels/common/portable_primitives.hpp"

#include <cstring>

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

STRATA_INLINE uint32_t first_lane(vec v, avx2_tag) {
    return static_cast<uint32_t>(_mm256_cvtsi256_si32(v));
}

/// Lane i's index less lane 0's, and whether every lane's lies in [0, 8) (a window of pairs).
STRATA_INLINE bool window_offsets(vec index, vec& offset, avx2_tag) {
    offset = index - vec(first_lane(index, avx2_tag{}));
    const __m256i inside =
        _mm256_cmpeq_epi32(_mm256_min_epu32(offset, _mm256_set1_epi32(7)), offset);
    return _mm256_movemask_ps(_mm256_castsi256_ps(inside)) == 0xff;
}

/// Eight (first, second) pairs, as two vectors of four each, into the firsts and the seconds.
STRATA_INLINE void split_pairs(__m256i low, __m256i high, vec& first, vec& second) {
    const __m256i order = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const __m256i a = _mm256_permutevar8x32_epi32(low, order),
                  b = _mm256_permutevar8x32_epi32(high, order);
    first = _mm256_permute2x128_si256(a, b, 0x20);
    second = _mm256_permute2x128_si256(a, b, 0x31);
}

/// One window of eight pairs: two loads and the split, then a vpermd each.
STRATA_INLINE void window_pairs(const uint32_t* pairs, uint32_t first_index, vec offset, vec& first,
                                vec& second, avx2_tag) {
    const uint32_t* from = pairs + 2 * first_index;
    vec a, b;
    split_pairs(vec::load_unaligned(from), vec::load_unaligned(from + 8), a, b);
    first = _mm256_permutevar8x32_epi32(a, offset);
    second = _mm256_permutevar8x32_epi32(b, offset);
}

/// Two gathers of 64-bit pairs and the split.
STRATA_INLINE void gather_pairs(const uint32_t* pairs, vec index, vec& first, vec& second,
                                avx2_tag) {
    const auto* wide = reinterpret_cast<const long long*>(pairs);
    split_pairs(_mm256_i32gather_epi64(wide, _mm256_castsi256_si128(index), 8),
                _mm256_i32gather_epi64(wide, _mm256_extracti128_si256(index, 1), 8), first, second);
}

/// The same at indices stored in memory (gather_pairs_stored): each pair by a broadcast load
/// blended into its lane, no hardware gather.
STRATA_INLINE void gather_pairs_stored(const uint32_t* pairs, const uint32_t* lane_index,
                                       vec& first, vec& second, avx2_tag) {
    auto pair_at = [&](int l) STRATA_INLINE_LAMBDA {
        long long entry;
        std::memcpy(&entry, pairs + 2 * uint64_t{lane_index[l]}, sizeof(entry));
        return _mm256_set1_epi64x(entry);
    };
    auto half = [&](int l0) STRATA_INLINE_LAMBDA {
        __m256i h = pair_at(l0);
        h = _mm256_blend_epi32(h, pair_at(l0 + 1), 0x0c);
        h = _mm256_blend_epi32(h, pair_at(l0 + 2), 0x30);
        return _mm256_blend_epi32(h, pair_at(l0 + 3), 0xc0);
    };
    split_pairs(half(0), half(lanes / 2), first, second);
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

/// A table of at most 8 entries is one vpermd, of at most 16 two and a blend (lookup16; against
/// the hardware gather, measured: film walks reading tables of 16 entries 35 % to 4.5 times as
/// fast, ray batches 33-40 % faster); larger ones a hardware gather.
STRATA_INLINE vec lookup(const uint32_t* table, uint32_t size, vec index, avx2_tag) {
    if (size <= 8) return _mm256_permutevar8x32_epi32(vec::load_unaligned(table), index);
    if (size <= 16) return lookup16(table, index, avx2_tag{});
    return _mm256_i32gather_epi32(reinterpret_cast<const int*>(table), index, 4);
}

/// 32 entries: the 16-entry lookups of each half, the half chosen by bit 4 of the index.
STRATA_INLINE vec lookup32(const uint32_t* table, vec index, avx2_tag) {
    const __m256i low = lookup16(table, index, avx2_tag{}),
                  high = lookup16(table + 16, index, avx2_tag{});
    const __m256 upper = _mm256_castsi256_ps(_mm256_slli_epi32(index, 27));
    return _mm256_castps_si256(
        _mm256_blendv_ps(_mm256_castsi256_ps(low), _mm256_castsi256_ps(high), upper));
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

// SPDX-License-Identifier: MIT
// Exact binary expansion of a base-b digit fraction x = sum_k e_k * b^-(k+1).
//
// The radical inverse family writes a fraction digit by digit in base b.  Turning that into binary
// exactly is a base conversion: pack the digits into chunks of base B = b^j <= 2^32 and multiply
// the chunk vector by 2^32 once per output word, carrying right to left (Knuth, TAOCP vol. 2,
// 4.4, method 2a).  A finite digit string converts exactly.  An infinite one (folded or scrambled
// fractions, whose digits never stop) is truncated after M digits; the unevaluated tail lies in
// [0, b^-M), so the result is the floor of both x_M and x_M + b^-M when those agree, and M grows
// until they do.  Nothing is approximated, so the output is the exact floor of the infinite sum.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace strata::reference {

/// Output words of a conversion, most significant first; enough for 256 fractional bits.
inline constexpr int max_fraction_words = 8;
using fraction_words = std::array<uint32_t, max_fraction_words>;

namespace detail {

/// Digits per chunk: the largest j with b^j <= 2^32, and B = b^j.
struct chunking {
    uint32_t digits_per_chunk;
    uint64_t chunk_base;
};

constexpr chunking chunking_for(uint32_t base) noexcept {
    uint32_t j = 0;
    uint64_t power = 1;
    while (power * base <= (uint64_t{1} << 32)) {
        power *= base;
        ++j;
    }
    return {j, power};
}

/// Digits needed so that b^-M <= 2^-bits.
constexpr uint32_t digits_for_bits(uint32_t base, uint32_t bits) noexcept {
    const double per_digit = std::log2(static_cast<double>(base));
    return static_cast<uint32_t>(std::ceil(bits / per_digit)) + 1;
}

/// Chunk storage: up to (256 + 64 + extra) bits of digits for base 2 at 32 digits per chunk.
inline constexpr int max_chunks = 64;

/// floor(x * 2^(32 * words)) for x given by `chunks`, and whether the remainder is zero.
inline bool extract_words(uint64_t* chunks, int count, uint64_t chunk_base, int words,
                          uint32_t* out) noexcept {
    for (int w = 0; w < words; ++w) {
        uint64_t carry = 0;
        for (int i = count - 1; i >= 0; --i) {
            const uint64_t v = (chunks[i] << 32) + carry; // < chunk_base * 2^32 <= 2^64
            chunks[i] = v % chunk_base;
            carry = v / chunk_base;
        }
        out[w] = static_cast<uint32_t>(carry);
    }
    for (int i = 0; i < count; ++i)
        if (chunks[i] != 0) return false;
    return true;
}

/// Increment a multiword integer; returns false on overflow.
inline bool increment(uint32_t* words, int count) noexcept {
    for (int i = count - 1; i >= 0; --i)
        if (++words[i] != 0) return true;
    return false;
}

} // namespace detail

/// floor(x * 2^(32*words)) of x = sum_k digit(k) * b^-(k+1), exactly, as `words` 32-bit words.
///
/// @param digit       digit(k) in [0, base) for every k >= 0.
/// @param known       all digits at positions >= known are zero when `infinite` is false.
/// @param infinite    whether digits beyond `known` may be non-zero (a tail to bound).
/// @pre 1 <= words <= max_fraction_words; 2 <= base <= 2^32.
template <class DigitFn>
fraction_words fraction_floor(uint32_t base, DigitFn&& digit, uint32_t known, bool infinite,
                              int words) noexcept {
    const detail::chunking ch = detail::chunking_for(base);
    const uint32_t j = ch.digits_per_chunk;
    uint32_t m = infinite ? known + detail::digits_for_bits(base, 32u * words + 32u) : known;
    const uint32_t m_cap = known + detail::digits_for_bits(base, 32u * words + 288u);
    for (;;) {
        int count = static_cast<int>((m + j - 1) / j);
        if (count < 1) count = 1;
        if (count > detail::max_chunks) count = detail::max_chunks;
        uint64_t lower[detail::max_chunks] = {};
        for (int c = 0; c < count; ++c) {
            uint64_t chunk = 0;
            for (uint32_t t = 0; t < j; ++t) {
                const uint32_t k = static_cast<uint32_t>(c) * j + t;
                chunk = chunk * base + ((infinite || k < known) ? digit(k) : 0u);
            }
            lower[c] = chunk;
        }
        fraction_words result{};
        if (!infinite) {
            detail::extract_words(lower, count, ch.chunk_base, words, result.data());
            return result;
        }
        // Upper bound x_M + b^-M: add one unit in the last digit position.
        uint64_t upper[detail::max_chunks];
        for (int c = 0; c < count; ++c)
            upper[c] = lower[c];
        bool reaches_one = true;
        for (int c = count - 1; c >= 0; --c) {
            if (++upper[c] < ch.chunk_base) {
                reaches_one = false;
                break;
            }
            upper[c] = 0;
        }
        detail::extract_words(lower, count, ch.chunk_base, words, result.data());
        fraction_words high{};
        bool high_exact = true;
        if (reaches_one) {
            high.fill(0);
            // x < 1 = upper: the floor is the all-ones word string iff the lower bound says so.
            fraction_words ones{};
            for (int w = 0; w < words; ++w)
                ones[w] = ~0u;
            if (result == ones) return result;
        } else {
            high_exact = detail::extract_words(upper, count, ch.chunk_base, words, high.data());
            if (high == result) return result;
            fraction_words next = result;
            if (detail::increment(next.data(), words) && next == high && high_exact)
                return result; // x < x_M + b^-M, which is exactly the next boundary
        }
        if (m >= m_cap || count == detail::max_chunks)
            return result; // |x - boundary| < 2^-(32*words + 256): resolve downward
        m += m / 2 + j;
    }
}

/// x rounded toward zero to `mantissa_bits` significant bits, as a double (exact for <= 53).
/// Returns 0 for x < 2^-(32 * max_fraction_words - mantissa_bits), which no strata sequence of a
/// 64-bit index reaches.
template <class DigitFn>
double fraction_truncated(uint32_t base, DigitFn&& digit, uint32_t known, bool infinite,
                          int mantissa_bits) noexcept {
    for (int words = 2; words <= max_fraction_words; ++words) {
        const fraction_words w = fraction_floor(base, digit, known, infinite, words);
        int lead = 0;
        while (lead < words && w[lead] == 0)
            ++lead;
        if (lead == words) continue;
        const int lead_bits = std::bit_width(w[lead]);
        const int available = lead_bits + 32 * (words - lead - 1);
        if (available < mantissa_bits && words < max_fraction_words) continue;
        // Gather up to 64 bits starting at the leading one.
        uint64_t window = 0;
        int taken = 0, exponent = -32 * (lead + 1) + lead_bits; // value = 0.1xxx * 2^exponent
        for (int i = lead; i < words && taken < 64; ++i) {
            const int bits = (i == lead) ? lead_bits : 32;
            const int use = bits < 64 - taken ? bits : 64 - taken;
            window = (window << use) | (static_cast<uint64_t>(w[i]) >> (bits - use));
            taken += use;
        }
        const int keep = mantissa_bits < taken ? mantissa_bits : taken;
        const uint64_t mantissa = window >> (taken - keep);
        return std::ldexp(static_cast<double>(mantissa), exponent - keep);
    }
    return 0.0;
}

} // namespace strata::reference

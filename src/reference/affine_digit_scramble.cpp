// SPDX-License-Identifier: MIT
#include "affine_digit_scramble.hpp"

namespace strata::reference {

uint32_t affine_scrambled_fixed32(uint32_t base, digit_fold fold, uint32_t key,
                                  uint64_t index) noexcept {
    // The D scrambled digits as one integer N = sum_k pi_k(e_k) b^(D-1-k) < b^D < 2^49 (Horner,
    // digit 0 first), then floor(N 2^32 / b^D) by one exact wide division.  The kernels reach the
    // same floor digit by digit in 32 bits; this is the plain statement of it.
    const uint32_t digits = affine_scramble_digits(base);
    uint64_t n = 0, power = 1;
    for (uint32_t k = 0; k < digits; ++k) {
        uint64_t e = index % base;
        index /= base;
        if (fold == digit_fold::zaremba) e = (e + k) % base;
        const affine_digit_map map = affine_digit_map_of(key, k, base);
        n = n * base + (map.multiplier * e + map.offset) % base;
        power *= base;
    }
    return static_cast<uint32_t>((static_cast<unsigned __int128>(n) << 32) / power);
}

uint32_t offset_digits_scrambled_fixed32(uint32_t base, uint32_t key, uint64_t index) noexcept {
    uint32_t w = absorb(key, purpose_digit_offsets);
    unsigned __int128 p = 0, power = 1;
    for (uint32_t k = 0; index != 0; ++k) {
        const uint64_t e = index % base;
        index /= base;
        const uint64_t wide = uint64_t{w} * base; // digit k of w / 2^32, and the rest
        const uint64_t c = wide >> 32;
        w = static_cast<uint32_t>(wide);
        const uint64_t a = 1 + reduce(absorb(key, 2 * k + 1), base - 1);
        p = p * base + (a * e + c) % base;
        power *= base;
    }
    return static_cast<uint32_t>(((p << 32) + w) / power);
}

} // namespace strata::reference

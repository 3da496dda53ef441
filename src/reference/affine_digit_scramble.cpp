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

} // namespace strata::reference

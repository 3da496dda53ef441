// SPDX-License-Identifier: MIT
// Size arithmetic at the library's boundaries: every product of film, tile, sample and column
// counts is formed here, with overflow checks, so that a request whose size cannot be
// represented is refused (std::invalid_argument) instead of wrapping to a small number that
// passes the next check.  At the documented bounds (2^20 x 2^20 pixels, 2^24 spp, 2^18 columns)
// a whole film is 2^82 values: far beyond 64 bits.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace strata::detail {

/// The product of `factors`, or std::invalid_argument saying that `what` passes `limit`.
inline uint64_t checked_product(std::initializer_list<uint64_t> factors, std::string_view what,
                                uint64_t limit = UINT64_MAX) {
    uint64_t product = 1;
    bool overflow = false;
    for (uint64_t f : factors)
        overflow = __builtin_mul_overflow(product, f, &product) || overflow;
    if (overflow || product > limit)
        throw std::invalid_argument(
            std::string(what) + " exceeds " +
            (limit == UINT64_MAX ? std::string("2^64 - 1") : std::to_string(limit)) +
            ": the request's size cannot be represented");
    return product;
}

/// The product of `factors`, saturated at UINT64_MAX: for comparisons against a bound, where a
/// product too large for 64 bits is simply "above it".
inline uint64_t saturated_product(std::initializer_list<uint64_t> factors) {
    uint64_t product = 1;
    for (uint64_t f : factors)
        if (__builtin_mul_overflow(product, f, &product)) return UINT64_MAX;
    return product;
}

} // namespace strata::detail

// SPDX-License-Identifier: MIT
// The constants of kernels::divisor, built once per sequence or column.
#pragma once

#include "kernels/kernel_plan.hpp"

#include <cstdint>

namespace strata {

/// Division by `base` in 32-bit lanes: Granlund and Montgomery (1994), figure 4.1, with the
/// split 2^32 = quotient * base + remainder.  The division itself is exact for every base in
/// [2, 2^32) (ray batches divide flat pixel indices by film widths up to 2^20); the radical
/// inverses' digit steps need base < 65536.  @pre base >= 2.
constexpr kernels::divisor make_divisor(uint32_t base) noexcept {
    const uint32_t l = 32 - static_cast<uint32_t>(__builtin_clz(base - 1)); // ceil(log2 b)
    return {base,
            static_cast<uint32_t>(((uint64_t{1} << 32) * ((uint64_t{1} << l) - base)) / base + 1),
            l - 1, static_cast<uint32_t>((uint64_t{1} << 32) / base),
            static_cast<uint32_t>((uint64_t{1} << 32) % base)};
}

} // namespace strata

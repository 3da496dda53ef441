// SPDX-License-Identifier: MIT
// Base-b digit arithmetic in 32-bit lanes, exact for every 32-bit input and 2 <= b < 2^16: the
// radical-inverse sequences and the halton family's digit scramble share it.
#pragma once

#include "kernels/common/primitives.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// A divisor's constants, broadcast once.
struct radix_lanes {
    vec base, magic, quotient, remainder;
    int shift;
    explicit radix_lanes(const divisor& d)
        : base(d.base), magic(d.magic), quotient(d.quotient), remainder(d.remainder),
          shift(static_cast<int>(d.shift)) {}
};

/// floor(n / b), exact for every 32-bit n (Granlund and Montgomery 1994, figure 4.1).
STRATA_INLINE vec divide(vec n, const radix_lanes& r) {
    const vec t = mulhi32(r.magic, n, tag{});
    return (t + ((n - t) >> 1)) >> r.shift;
}

/// n mod b.
STRATA_INLINE vec modulo(vec n, const radix_lanes& r) {
    return n - divide(n, r) * r.base;
}

/// One digit of an exact radical-inverse floor, from the deepest digit up: F = floor((e 2^32 +
/// f) / b) for a digit e < b and the floor f < 2^32 of the digits below it (the identity
/// floor((a + floor(y)) / b) = floor((a + y) / b) makes the chain exact).  The product e 2^32 is
/// split as e (q b + r), so every intermediate stays below b^2 + b < 2^32.
STRATA_INLINE vec digit_step(vec e, vec f, const radix_lanes& r) {
    const vec f_div = divide(f, r);
    const vec f_mod = f - f_div * r.base;
    return e * r.quotient + f_div + divide(e * r.remainder + f_mod, r);
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

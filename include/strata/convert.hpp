// SPDX-License-Identifier: MIT
/// @file convert.hpp
/// The one integer-to-unit-interval conversion used by every strata sampler and sequence.
///
/// Every pattern in strata is generated as an unsigned fixed-point fraction: a `uint32_t` u stands
/// for the exact real number u / 2^32, a `uint64_t` v for v / 2^64.  Floats come last, through the
/// functions below, which return the largest float (double) that is not greater than the exact
/// fraction, i.e. they round toward zero.  Consequences, each covered by tests:
///  - the result is always in [0, 1): the largest input gives 1 - 2^-24 (1 - 2^-53 for double);
///  - the result is exact whenever the fraction has no more significant bits than the format
///    (every dyadic value with at most 24 resp. 53 significant bits, so van der Corput and
///    Sobol' points of moderate index come out exactly);
///  - it is monotone, and the error is below one ulp of the result;
///  - it never depends on the floating-point environment (rounding mode, FTZ/DAZ): the integer is
///    truncated first, so the integer-to-float conversion and the scaling by 2^-32 are both exact,
///    and the smallest non-zero result (2^-32) is a normal number.
///
/// Rationale.  The classic `float(u) * 0x1p-32f` rounds to nearest and returns exactly 1.0f for the
/// 128 inputs u >= 0xFFFFFF80 (pbrt-v1; pbrt-v3 needed an explicit clamp, commit 98dc654).  The
/// pbrt-v2 form `(u >> 8) * 2^-24` is safe but throws away all precision below 2^-24, which hurts
/// small values (a radical inverse near 0).  Rounding toward zero keeps 24 significant bits at
/// every magnitude and needs no clamp (the same choice as OpenQMC's round-down conversion).
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <string_view>

namespace strata {

/// Convert a 32-bit fixed-point fraction to float, rounding toward zero.
/// @param [in] fraction The value fraction / 2^32, any uint32_t.
/// @return The largest float <= fraction / 2^32; always in [0, 1).
constexpr float to_unit_float(uint32_t fraction) noexcept {
    // Keep the 24 most significant bits; the rest would make the conversion round.
    const int width = std::bit_width(fraction);
    const int drop = width > 24 ? width - 24 : 0;
    const uint32_t kept = fraction & ~((uint32_t{1} << drop) - 1u);
    return static_cast<float>(kept) * 0x1p-32f;
}

/// Convert a 64-bit fixed-point fraction to float, rounding toward zero.
/// @param [in] fraction The value fraction / 2^64, any uint64_t.
/// @return The largest float <= fraction / 2^64; always in [0, 1).
constexpr float to_unit_float(uint64_t fraction) noexcept {
    const int width = std::bit_width(fraction);
    const int drop = width > 24 ? width - 24 : 0;
    const uint64_t kept = fraction & ~((uint64_t{1} << drop) - 1u);
    return static_cast<float>(kept) * 0x1p-64f;
}

/// Convert a 64-bit fixed-point fraction to double, rounding toward zero.
/// @param [in] fraction The value fraction / 2^64, any uint64_t.
/// @return The largest double <= fraction / 2^64; always in [0, 1).
constexpr double to_unit_double(uint64_t fraction) noexcept {
    const int width = std::bit_width(fraction);
    const int drop = width > 53 ? width - 53 : 0;
    const uint64_t kept = fraction & ~((uint64_t{1} << drop) - 1u);
    // A signed conversion: without AVX-512 an unsigned 64-bit one branches on the top bit, which
    // is set for half of all fractions (a mispredicted branch every other value).  With the top
    // bit set, the bits kept start at bit 11 and shift down exactly.
    const int shift = static_cast<int>(fraction >> 63) * 11;
    const double scale = std::bit_cast<double>(static_cast<uint64_t>(1023 - 64 + shift) << 52);
    return static_cast<double>(static_cast<int64_t>(kept >> shift)) * scale;
}

/// Convert a 32-bit fixed-point fraction to double: exact (32 bits fit a double's 53).
/// @param [in] fraction The value fraction / 2^32, any uint32_t.
/// @return fraction / 2^32 exactly; always in [0, 1).
constexpr double to_unit_double(uint32_t fraction) noexcept {
    return static_cast<double>(fraction) * 0x1p-32;
}

/// Convert a run of 32-bit fractions to floats: out[i] = to_unit_float(fractions[i]), bit for
/// bit, on the dispatched ISA's vector conversion (see isa.hpp: list_isas).  For callers that
/// hold a library's fractions (fill_sequence_fixed32, the `_fixed` fills) and want floats at the
/// speed of the library's own stores; out may be the fractions' own memory (in place).
/// @param isa "auto" or an implementation name.
/// @throws std::invalid_argument if the sizes differ, the spans overlap other than exactly, or
///         the ISA is unknown or unsupported.
void to_unit_floats(std::span<const uint32_t> fractions, std::span<float> out,
                    std::string_view isa = "auto");

/// The largest float below 1: 1 - 2^-24 (bits 0x3f7fffff), the top of every strata output.
inline constexpr float one_minus_epsilon_float = 0x1.fffffep-1f;

/// The largest double below 1: 1 - 2^-53.
inline constexpr double one_minus_epsilon_double = 0x1.fffffffffffffp-1;

} // namespace strata

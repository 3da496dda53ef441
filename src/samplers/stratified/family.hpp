// SPDX-License-Identifier: MIT
// stratified and lhs: one value per stratum of a permuted set of strata, jittered inside it.
#pragma once

#include "kernels/samplers/stratified/plan.hpp"
#include "samplers/family.hpp"

#include <vector>

namespace strata::samplers::stratified {

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::stratified,
         .name = "stratified",
         .strata_2d = true,
         .randomize_modes =
             randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::none)},
        {.kind = sampler_kind::lhs,
         .name = "lhs",
         .randomize_modes =
             randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::none)},
    };
    static constexpr sampler_prose prose[] = {
        {.kind = sampler_kind::stratified,
         .standard = "shuffled strata + jitter",
         .raw = "none: row-major stratum centres"},
        {.kind = sampler_kind::lhs,
         .standard = "permuted rows + jitter",
         .raw = "none: centred diagonal"},
    };
    using policies = kernels::stratified::policies;

    struct plan {
        bool latin = false; ///< lhs: every component permuted over 1D strata.
        /// stratified: nx of strata_split(set size) of each column, found once per film rather
        /// than per value (a divisor search of up to sqrt(spp) steps).
        std::vector<uint32_t> column_nx;
        uint32_t camera_nx = 1; ///< nx of strata_split(spp): camera and path dimensions.
    };
    static plan make_plan(const film_basics& film);
    static uint32_t value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p);
};

/// High 32 bits of the 64-bit product a * b: the fixed-point product of two fractions of 2^32.
constexpr uint32_t mulhi32(uint32_t a, uint32_t b) noexcept {
    return static_cast<uint32_t>((uint64_t{a} * b) >> 32);
}

/// Where stratum `stratum` of n equal strata of [0, 1) may put a value: low + mulhi32(jitter,
/// span).
///
/// The stratum's ends are rounded inward to where a float can represent them: the low end up to a
/// multiple of 2^-24, and the value stays below the exclusive high end ceil((stratum+1) 2^32 / n).
/// Since every value below 2^32 converts to a float by dropping only bits below 2^-24 (see
/// convert.hpp), the converted float still lies in [stratum / n, (stratum + 1) / n): stratification
/// survives the conversion exactly, even for n that are not powers of two.  Bounds depend only on
/// (stratum, n), so vectorized kernels read them from a per-film table built with this function.
struct stratum_bounds {
    uint32_t low;  ///< Smallest value of the stratum (a multiple of 256).
    uint32_t span; ///< Values are low + mulhi32(jitter, span), all below the exclusive high end.
};

/// @pre stratum < n <= 2^24.
constexpr stratum_bounds bounds_of(uint32_t stratum, uint32_t n) noexcept {
    const uint64_t low = (((uint64_t{stratum} << 24) + n - 1) / n) << 8;
    const uint64_t high = ((uint64_t{stratum + 1} << 32) + n - 1) / n; // exclusive
    return {static_cast<uint32_t>(low), static_cast<uint32_t>(high - low - 1)};
}

/// A point of stratum `stratum` of n, placed by 32 random bits `jitter` (2^31: the centre).
/// @pre stratum < n <= 2^24.
constexpr uint32_t stratum_point(uint32_t stratum, uint32_t n, uint32_t jitter) noexcept {
    const stratum_bounds b = bounds_of(stratum, n);
    return b.low + mulhi32(jitter, b.span);
}

} // namespace strata::samplers::stratified

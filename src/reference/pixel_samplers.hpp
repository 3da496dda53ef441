// SPDX-License-Identifier: MIT
// Scalar reference of every pixel sampler: one value as a pure function of
// (film, pixel, sample, column).  This is the specification the vectorized kernels reproduce.
#pragma once

#include "sobol_samplers.hpp"
#include "strata/sampler.hpp"
#include "strata/sequences.hpp"

#include <cstdint>
#include <vector>

namespace strata::reference {

/// Per-film constants derived once from the configuration and layout.
struct film_plan {
    film_config film;
    sample_layout layout;
    const sampler_traits* sampler;     ///< The film's row of the sampler table.
    uint32_t seed_key = 0;             ///< seed_key(film.seed).
    std::vector<uint32_t> column_base; ///< halton family: the prime of each column (0 = s/N).
    /// stratified: nx of strata_split(set size) of each column, found once per film rather than
    /// per value (a divisor search of up to sqrt(spp) steps).
    std::vector<uint32_t> column_nx;
    /// sobol and zsobol: log2 of the film's power-of-two extent, bit_ceil(max(width, height)).
    uint32_t extent_bits = 0;
    /// sobol: where each pixel's samples sit in the global sequence.
    sobol_pixel_grid grid{0};
    /// sobol and zsobol: the scramble every dimension gets (randomize "default" is fast Owen).
    sobol_scramble scramble = sobol_scramble::none;

    film_plan(const film_config& f, const sample_layout& l);
};

/// The 32-bit fraction of column `column`, sample `sample` of pixel (px, py).
/// @pre px < width, py < height, sample < layout.spp, column < layout.columns.size().
uint32_t sample_fixed(const film_plan& plan, uint32_t px, uint32_t py, uint32_t sample,
                      uint32_t column) noexcept;

/// sobol and zsobol: the per-film key of a column's dimension, which seeds its scramble (and
/// zsobol's digit permutations): one key for the whole film, as pbrt-v4 seeds its Sobol' samplers.
uint32_t sobol_dimension_key(const film_plan& plan, const column& col) noexcept;

/// sobol and zsobol: the scramble seed of a column (a function of its dimension and component).
uint32_t sobol_scramble_seed(const film_plan& plan, const column& col) noexcept;

/// sobol and zsobol: which of its dimension's samples a value is, and how many bits count them:
/// camera dimensions count the pixel's spp samples; an array of n counts n x spp, sample s's
/// element k being s n + k (pbrt-v3's global samplers).
struct sobol_sample_slot {
    uint64_t f;
    uint32_t bits;
};
sobol_sample_slot sobol_slot(const film_plan& plan, const column& col, uint32_t sample) noexcept;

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

} // namespace strata::reference

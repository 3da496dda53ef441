// SPDX-License-Identifier: MIT
// Where each sampler is good at the dimensions a path tracer draws: every sampler's default on
// 2D draws past the camera, its RMSE against independent random samples and its bias, measured
// over (seed, pixel) units for the quality report (issue 42).
#pragma once

#include "strata/sampler.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace strata::quality {

/// One (sampler, dimension, spp) cell: a sampler's default on the 2D draw at `dimension`.
struct path_dimension_cell {
    sampler_kind sampler;
    uint32_t dimension;
    uint32_t spp;
    /// The largest, over the report's 2D integrands, of the RMSE of the pixel estimate divided
    /// by `random`'s over the same units, dimension and spp (1: as good as random).
    double rmse_ratio = 0;
    /// The largest, over those integrands, of |mean estimate - integral| in standard errors of
    /// the mean (near 1 for an unbiased sampler; above 5 a bias).
    double bias_z = 0;
};

/// What to measure: 2D draws at each of `dimensions`, at each of `spps`, over `seeds` films of
/// `pixels_per_seed` pixels each (films share nothing; sobol and zsobol scramble a dimension
/// once per film, so only seeds average their scramble).
struct path_dimension_options {
    std::vector<uint32_t> dimensions{5, 10, 100, 1000, max_draw_dimension - 2};
    std::vector<uint32_t> spps{1, 4, 16, 64, 256}; ///< Powers of two.
    uint32_t seeds = 16;
    uint32_t pixels_per_seed = 256;
    uint64_t first_seed = 1;
};

/// Every sampler's default (random included, whose ratio is 1 by definition) at every
/// (dimension, spp), sampler-major.  `progress` gets the fraction done, from worker threads.
/// @throws std::invalid_argument for an spp that is not a power of two in [1, 4096], a dimension
///         past max_draw_dimension - 2, or zero seeds or pixels.
std::vector<path_dimension_cell>
measure_path_dimensions(const path_dimension_options& options,
                        const std::function<void(double)>& progress = {});

} // namespace strata::quality

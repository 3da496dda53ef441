// SPDX-License-Identifier: MIT
// `strata quality`: integration error, discrepancy and generation cost of every sampler and
// randomization level, measured in one run, and the tables that answer "how much error does each
// nanosecond remove?".
#pragma once

#include "quality/path_dimensions.hpp"

#include "strata/sampler.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace strata::quality {

/// One sampler at one randomization level.
struct sampler_config {
    sampler_kind sampler;
    randomize_mode randomize;
    bool jitter;             ///< stratified / lhs only.
    std::string label;       ///< e.g. "zero-two/default", "stratified/no-jitter".
    std::string description; ///< The randomization in words ("xor + shuffle", "rotation", ...).
    bool blue_noise = false; ///< Keys and ranks from the sampler's blue-noise table.
    /// Whether each pixel gets its own image pattern (raw and centred patterns repeat in every
    /// pixel, so their RMSE over pixels is a bias that more pixels do not average away).
    bool randomized() const noexcept { return randomize != randomize_mode::none && jitter; }
};

/// Every sampler and every randomization level it offers (plus stratified without jitter, and
/// "<sampler>/blue-noise": the default level with the sampler's blue-noise table, where it has
/// one).
std::vector<sampler_config> all_configs();

/// What to measure.
struct quality_options {
    std::vector<uint32_t> spps{1, 4, 16, 64, 256, 1024, 4096}; ///< Powers of two.
    uint32_t film_side = 16; ///< Pixels per side: film_side^2 independently randomized pixels.
    uint64_t seed = 1;       ///< Film seed.
    /// spp of the one-pixel scatter patterns (the largest measured spp up to it).
    uint32_t pattern_spp = 64;
    bool measure_cost = true;    ///< Time the generation (false: ns fields stay 0, no precision).
    uint32_t spectrum_side = 64; ///< Film side of the blue-noise measure.
    std::vector<uint32_t> spectrum_spps{1, 4, 16}; ///< spp of the blue-noise measure.
    uint32_t path_max_spp = 256;                   ///< The path-traced rows: spp up to this one.
    uint32_t path_reference_spp = 4096;            ///< Their reference (zero-two, another seed).
    uint32_t error_image_spp = 4;                  ///< spp of the error images (the figure).
    /// The path-dimension map (every sampler's default against random past the camera); its
    /// spps empty: not measured.
    path_dimension_options path_dimensions;
    /// Called with the fraction done in [0, 1], possibly from worker threads concurrently.
    std::function<void(double)> progress;
};

/// One (config, spp) cell.
struct measurement {
    size_t config;                   ///< Index into quality_report::configs.
    uint32_t spp;                    ///< Effective samples per pixel.
    std::vector<double> rmse;        ///< Per integrand (integrands() order).
    std::vector<double> rmse_double; ///< The same from double values (the precision check).
    double l2_star = 0;              ///< Mean over the pixels used of the image pattern's L2-star.
    double star = -1;                ///< Mean exact 2D star discrepancy (spp <= 1024), else -1.
    uint32_t l2_pixels = 0, star_pixels = 0; ///< Pixels the discrepancies averaged.
    double ns_per_value_pinhole = 0;         ///< Generation, image only, default ISA, one thread.
    double ns_per_value_camera = 0;          ///< Generation, image + lens + time.
    /// RMSE of the path-traced Cornell box (render/path_tracer.hpp, film_side^2 pixels) against
    /// its reference (path_reference_spp of zero-two); -1 above path_max_spp.
    double path_rmse = -1;
    /// Generation time of one pixel's samples for integrand i: pinhole for the 2D integrands,
    /// camera for the 5D one.
    double ns_per_pixel(size_t integrand) const;
};

/// One row of the precision table.
struct precision_row {
    std::string what;    ///< e.g. "van der Corput, 32-bit index -> float (batch)".
    double ns_per_value; ///< Measured.
};

/// Everything one run measured.
struct quality_report {
    quality_options options;
    std::string isa; ///< The default ISA used for the timings.
    std::vector<sampler_config> configs;
    std::vector<measurement> cells; ///< configs x spps, config-major.
    std::vector<precision_row> precision;
    /// One pixel's image pattern at options.pattern_spp per config: (x, y) pairs.
    std::vector<std::vector<std::pair<double, double>>> patterns;
    double seconds = 0; ///< Wall time of the run.
    /// Per config, per options.spectrum_spps: blue_noise_ratio of its film (1 white, < 1 blue).
    std::vector<std::vector<double>> blue_noise;
    /// One error image of the figure (spectrum_side^2 pixel errors, row-major).
    struct error_image {
        std::string label;         ///< The config ("zsobol/default").
        std::vector<double> error; ///< Pixel estimate minus the exact integral.
    };
    /// random, zero-two and zsobol (their defaults) at options.error_image_spp.
    std::vector<error_image> error_images;
    /// The path-dimension map (measure_path_dimensions), sampler-major.
    std::vector<path_dimension_cell> path_dimension_cells;

    /// The slope of log RMSE against log spp for config c and integrand i (least squares over
    /// the spp with non-zero error).
    double slope(size_t config, size_t integrand) const;
    const measurement& cell(size_t config, size_t spp_index) const;
};

/// Run every measurement.  Errors and discrepancies are computed in parallel; the timings run
/// alone, one after another, on the calling thread.
quality_report run_quality(const quality_options& options);

/// The report as Markdown (what the README shows).
std::string render_markdown(const quality_report& report);
/// Every number, one per line: config,sampler,randomize,jitter,spp,metric,value.
std::string render_csv(const quality_report& report);
/// The scatter patterns: config,x,y.
std::string render_patterns_csv(const quality_report& report);
/// The error images: config,x,y,error.
std::string render_error_images_csv(const quality_report& report);

} // namespace strata::quality

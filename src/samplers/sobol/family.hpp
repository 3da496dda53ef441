// SPDX-License-Identifier: MIT
// sobol: one global Sobol' sequence over the film (pbrt-v4's SobolSampler), scrambled per
// dimension; a pixel's samples are the points whose first two dimensions fall in it.
#pragma once

#include "kernels/samplers/sobol/plan.hpp"
#include "reference/sobol_samplers.hpp"
#include "samplers/family.hpp"

namespace strata::samplers::sobol {

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::sobol,
         .name = "sobol",
         .power_of_two = true,
         .randomize_modes =
             reference::sobol_sampler_modes | randomize_bit(randomize_mode::global),
         .reference_modes = randomize_bit(randomize_mode::owen),
         .blue_noise_tables = true},
    };
    static constexpr sampler_prose prose[] = {
        {.kind = sampler_kind::sobol,
         .standard = "fast Owen scramble per dimension, path draws padded",
         .raw = "none: the unscrambled sequence",
         .fast_owen = "fast Owen scramble per dimension, path draws padded",
         .owen = "Owen scramble per dimension, path draws padded",
         .shift = "XOR (digital shift) per dimension",
         .global = "fast Owen scramble per dimension, path draws from the global sequence too"},
    };
    using policies = kernels::sobol::policies;

    struct plan {
        uint32_t extent_bits = 0;            ///< log2 of the film's power-of-two extent.
        reference::sobol_pixel_grid grid{0}; ///< Where each pixel's samples sit in the sequence.
        sobol_scramble scramble = sobol_scramble::none; ///< Of every dimension.
    };
    static plan make_plan(const film_basics& film);
    static uint32_t value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p);
    /// The blue-noise table of its row with blue_noise_tables (written by
    /// tools/regenerate_blue_noise): keys, then ranks.
    static constexpr uint32_t blue_noise_table_data[] = {
#include "samplers/sobol/blue_noise_table.inc"
    };
    static void check_layout(const sampler_traits& row, const film_config& film,
                             const sample_layout& layout) {
        reference::check_sobol_index_bits(row, film, layout);
    }
};

} // namespace strata::samplers::sobol

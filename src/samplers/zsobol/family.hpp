// SPDX-License-Identifier: MIT
// zsobol: Sobol' (0,2) points in a hierarchically permuted Morton order of the pixels (Ahmed and
// Wonka 2020; pbrt-v4's ZSobolSampler), so that pixel errors are distributed as blue noise.
#pragma once

#include "kernels/samplers/zsobol/plan.hpp"
#include "reference/sobol_samplers.hpp"
#include "samplers/family.hpp"

namespace strata::samplers::zsobol {

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::zsobol,
         .name = "zsobol",
         .power_of_two = true,
         .randomize_modes = reference::sobol_sampler_modes,
         .reference_modes = randomize_bit(randomize_mode::owen)},
    };
    static constexpr sampler_prose prose[] = {
        {.kind = sampler_kind::zsobol,
         .standard = "digit-permuted Morton order + fast Owen scramble",
         .raw = "none: plain Morton order, unscrambled",
         .fast_owen = "digit-permuted Morton order + fast Owen scramble",
         .owen = "digit-permuted Morton order + Owen scramble",
         .shift = "digit-permuted Morton order + XOR per dimension"},
    };
    using policies = kernels::zsobol::policies;

    struct plan {
        uint32_t extent_bits = 0;                       ///< log2 of the film's power-of-two extent.
        sobol_scramble scramble = sobol_scramble::none; ///< Of every dimension.
    };
    static plan make_plan(const film_basics& film);
    static uint32_t value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p);
    static void check_layout(const sampler_traits& row, const film_config& film,
                             const sample_layout& layout) {
        reference::check_sobol_index_bits(row, film, layout);
    }
};

} // namespace strata::samplers::zsobol

// SPDX-License-Identifier: MIT
// zero-two, pbrt's LD sampler: per pixel and dimension a scrambled (0,2)-sequence (van der
// Corput, and the second Sobol' dimension for the y of 2D dimensions), its samples shuffled.
#pragma once

#include "kernels/samplers/zero_two/plan.hpp"
#include "samplers/family.hpp"

namespace strata::samplers::zero_two {

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::zero_two,
         .name = "zero-two",
         .power_of_two = true,
         .randomize_modes =
             randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::none) |
             randomize_bit(randomize_mode::scramble) | randomize_bit(randomize_mode::fast_owen) |
             randomize_bit(randomize_mode::owen) | randomize_bit(randomize_mode::shuffle_all),
         .reference_modes = randomize_bit(randomize_mode::owen)},
    };
    static constexpr sampler_prose prose[] = {
        {.kind = sampler_kind::zero_two,
         .standard = "XOR scramble + shuffle against the image",
         .raw = "none: the raw pattern in every pixel",
         .scramble = "XOR scramble, unshuffled",
         .fast_owen = "fast Owen scramble + shuffle against the image",
         .owen = "Owen scramble + shuffle against the image",
         .shuffle_all = "XOR scramble + every dimension shuffled (pbrt-v2)"},
    };
    using policies = kernels::zero_two::policies;

    struct plan {};
    static plan make_plan(const film_basics&) { return {}; }
    static uint32_t value(const film_basics& film, const plan&, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan&);
};

} // namespace strata::samplers::zero_two

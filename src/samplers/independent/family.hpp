// SPDX-License-Identifier: MIT
// random: independent uniform values, a counter-based hash of (pixel, dimension, sample).
#pragma once

#include "kernels/samplers/independent/plan.hpp"
#include "samplers/family.hpp"

namespace strata::samplers::independent {

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::random,
         .name = "random",
         .randomize_modes = randomize_bit(randomize_mode::standard)},
    };
    static constexpr sampler_prose prose[] = {
        {.kind = sampler_kind::random, .standard = "independent hashed values"},
    };
    using policies = kernels::independent::policies;

    struct plan {};
    static plan make_plan(const film_basics&) { return {}; }
    static uint32_t value(const film_basics& film, const plan&, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan&);
};

} // namespace strata::samplers::independent

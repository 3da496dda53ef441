// SPDX-License-Identifier: MIT
// lattice: a rank-1 lattice made progressive by the bit-reversed index (an extensible lattice
// sequence, Hickernell et al. 2000), randomized per pixel and dimension by a nested scramble of
// the index and a toroidal shift (Cranley and Patterson 1976), as OpenQMC's lattice sampler.
#pragma once

#include "kernels/samplers/lattice/plan.hpp"
#include "samplers/family.hpp"

namespace strata::samplers::lattice {

struct family {
    static constexpr sampler_traits rows[] = {
        {.kind = sampler_kind::lattice,
         .name = "lattice",
         .randomize_modes =
             randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::none),
         .blue_noise_tables = true},
    };
    static constexpr sampler_prose prose[] = {
        {.kind = sampler_kind::lattice,
         .standard = "index scramble (but the image's) + toroidal shift per pixel and dimension",
         .raw = "none: the raw progressive lattice in every pixel"},
    };
    using policies = kernels::lattice::policies;

    struct plan {};
    static plan make_plan(const film_basics&) { return {}; }
    static uint32_t value(const film_basics& film, const plan&, uint32_t px, uint32_t py,
                          uint32_t sample, const column& col, uint32_t position) noexcept;
    static void prepare_kernel(kernel_builder& builder, const film_basics& film, const plan&);
    /// The blue-noise table of its row with blue_noise_tables (written by
    /// tools/regenerate_blue_noise): keys, then ranks.
    static constexpr uint32_t blue_noise_table_data[] = {
#include "samplers/lattice/blue_noise_table.inc"
    };
};

} // namespace strata::samplers::lattice

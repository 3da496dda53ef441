// SPDX-License-Identifier: MIT
// sobol: what its kernel body reads (plain data, shared with src/samplers/sobol/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::sobol {

struct film : film_shape {};

struct column : column_shape {
    /// The column's unscrambled value is sobol_x[px] ^ sobol_y[py] ^ sobol_f[f] (the Sobol'
    /// value is linear over GF(2) in the pixel and the sample; image columns are stored shifted
    /// to their offset inside the pixel).  width, height and spp x n entries.
    const uint32_t* sobol_x{};
    const uint32_t* sobol_y{}; ///< See sobol_x.
    const uint32_t* sobol_f{}; ///< See sobol_x.
    uint32_t scramble_seed{};  ///< The column's scramble seed.
    uint32_t sample_bits{};    ///< log2 of spp x n, the dimension's samples.
};

/// The randomizer of every dimension (randomize owen has none: it runs on the reference).
template <sobol_randomizer R, uint32_t modes_>
struct policy {
    static constexpr sobol_randomizer randomizer = R;
    static constexpr uint32_t modes = modes_;
};
using policies =
    type_list<policy<sobol_randomizer::fast_owen, randomize_bit(randomize_mode::standard) |
                                                      randomize_bit(randomize_mode::fast_owen)>,
              policy<sobol_randomizer::none, randomize_bit(randomize_mode::none)>,
              policy<sobol_randomizer::xor_shift, randomize_bit(randomize_mode::xor_shift)>>;

} // namespace strata::kernels::sobol

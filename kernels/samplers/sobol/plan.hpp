// SPDX-License-Identifier: MIT
// sobol: what its kernel body reads (plain data, shared with src/samplers/sobol/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::sobol {

struct film : film_shape {};

/// A GF(2)-linear part of a column's value, as nibble tables (see linear_lookup).
struct linear_part {
    const uint32_t* tables{}; ///< 16 entries per nibble.
    uint32_t nibbles{};       ///< At least 1.
};

struct column : column_shape {
    /// The column's unscrambled value is the XOR of three GF(2)-linear parts, of px, py and f
    /// (the Sobol' value is linear over GF(2) in the pixel and the sample; image columns are
    /// stored shifted to their offset inside the pixel).
    linear_part pixel_x{};
    linear_part pixel_y{};    ///< See pixel_x.
    linear_part sample{};     ///< See pixel_x; of f = s x n + k, below 2^sample_bits.
    uint32_t scramble_seed{}; ///< The column's scramble seed.
    uint32_t sample_bits{};   ///< log2 of spp x n, the dimension's samples.
};

/// Blue-noise films: each pixel has its own Sobol' sequence (Heitz et al. 2019), and the scramble
/// seed of component c of a dimension is its table key times blue_noise_seed_multiplier[c] (odd
/// constants, xxHash's PRIME32_1 and PRIME32_4: bijections of the key, one multiply each).
inline constexpr uint32_t blue_noise_seed_multiplier[2] = {0x9e3779b1u, 0x27d4eb2fu};

/// The randomizer of every dimension (randomize owen has none: it runs on the reference), and
/// whether the film reads a blue-noise table.
template <sobol_randomizer R, uint32_t modes_, bool tables = false, bool padded = true>
struct policy {
    static constexpr sobol_randomizer randomizer = R;
    static constexpr uint32_t modes = modes_;
    static constexpr bool blue_noise_tables = tables; ///< Per-pixel sequences, table keys.
    /// Path draws padded (every scrambled mode but `global`; never with tables).
    static constexpr bool padded_paths = padded && !tables && R != sobol_randomizer::none;
};
inline constexpr uint32_t owen_modes =
    randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::fast_owen);
using policies =
    type_list<policy<sobol_randomizer::fast_owen, owen_modes>,
              policy<sobol_randomizer::fast_owen, randomize_bit(randomize_mode::global),
                     false, false>,
              policy<sobol_randomizer::none, randomize_bit(randomize_mode::none)>,
              policy<sobol_randomizer::xor_shift, randomize_bit(randomize_mode::xor_shift)>,
              policy<sobol_randomizer::fast_owen,
                     owen_modes | randomize_bit(randomize_mode::global), true>,
              policy<sobol_randomizer::xor_shift, randomize_bit(randomize_mode::xor_shift), true>>;

} // namespace strata::kernels::sobol

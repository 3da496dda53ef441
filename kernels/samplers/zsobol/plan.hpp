// SPDX-License-Identifier: MIT
// zsobol: what its kernel body reads (plain data, shared with src/samplers/zsobol/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::zsobol {

struct film : film_shape {
    uint32_t extent_bits{}; ///< log2 of the film's power-of-two extent.
    /// The top digits a tabulated column's chain covers (column::top_digits, the same for every
    /// column with a table), 0 when none is tabulated.
    uint32_t top_digits{};
};

struct column : column_shape {
    uint32_t scramble_seed{}; ///< The column's scramble seed.
    uint32_t digit_key{};     ///< The key of the dimension's top digit.
    uint32_t sample_bits{};   ///< log2 of spp x n, the dimension's samples.
    /// The key chain through the pixel's top `top_digits` digits, tabulated per dimension by
    /// the top bits (ty << top_digits) | tx of the pixel, two words each: the key below them
    /// premixed, k ^ k >> 16 (the kernels' chain_link), and the permuted digits << 8 |
    /// digit_permutation_choice(k) << 2 (0 digits: no table, the chain starts at digit_key).
    const uint32_t* top_chain{};
    uint32_t top_digits{};
};

/// Digit-permuted Morton order (or plain, for the raw pattern) and the randomizer of every
/// dimension (randomize owen has none: it runs on the reference).
template <bool permuted_, sobol_randomizer R, uint32_t modes_>
struct policy {
    static constexpr bool permuted = permuted_;
    static constexpr sobol_randomizer randomizer = R;
    static constexpr uint32_t modes = modes_;
};
using policies = type_list<
    policy<true, sobol_randomizer::fast_owen,
           randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::fast_owen)>,
    policy<false, sobol_randomizer::none, randomize_bit(randomize_mode::none)>,
    policy<true, sobol_randomizer::xor_shift, randomize_bit(randomize_mode::xor_shift)>>;

} // namespace strata::kernels::zsobol

// SPDX-License-Identifier: MIT
// The halton family (halton, hammersley and their Zaremba forms): what its kernel body reads
// (plain data, shared with src/samplers/radical_inverse/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::radical_inverse {

struct film : film_shape {};

struct column : column_shape {
    const uint32_t* raw{}; ///< The unrotated value of each sample (the pattern every pixel shares).
    /// scramble: the column's base (radix.base 0 for Hammersley's i / N column, which is rotated
    /// instead), the digit positions the scramble keeps (D(b), see
    /// src/reference/affine_digit_scramble.hpp), those that vary with the sample (the base-b
    /// digits of spp - 1; 0 for base 2, whose scramble is an XOR), and the Zaremba fold.
    divisor radix{};
    uint32_t scramble_digits{};
    uint32_t sample_digits{};
    uint32_t folded{};
};

/// The raw pattern, the Cranley-Patterson rotation, or the affine digit scramble, whose offsets
/// are one word's digits (offset_digits: the default, reference::offset_digits_scrambled_fixed32)
/// or one hash each (scramble, reference::affine_scrambled_fixed32).
template <bool rotated_, bool digit_scrambled_, bool offset_digits_, randomize_mode mode>
struct policy {
    static constexpr bool rotated = rotated_;
    static constexpr bool digit_scrambled = digit_scrambled_;
    static constexpr bool offset_digits = offset_digits_;
    static constexpr uint32_t modes = randomize_bit(mode);
};
using policies = type_list<policy<true, true, true, randomize_mode::standard>,
                           policy<false, false, false, randomize_mode::none>,
                           policy<true, true, false, randomize_mode::scramble>,
                           policy<true, false, false, randomize_mode::rotate>>;

} // namespace strata::kernels::radical_inverse

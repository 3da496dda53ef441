// SPDX-License-Identifier: MIT
// pmj02: what its kernel body reads (plain data, shared with src/samplers/pmj/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::pmj {

/// A dimension's keys: its dimension key k (a full hash of pixel and dimension) seeds the
/// nested shuffle of its samples, and k times scramble_multiplier[c] the scramble of component
/// c: odd constants, so each seed is a bijection of k and as uniform, one multiply instead of a
/// hash each (xxHash's PRIME32_1 and PRIME32_4).  A ray batch derives them per value.
inline constexpr uint32_t scramble_multiplier[2] = {0x9e3779b1u, 0x27d4eb2fu};

struct film : film_shape {};

struct column : column_shape {
    /// The unscrambled point of the column's component, bit-reversed, tabulated by the nibbles of
    /// the bit-reversed (shuffled) index: table j, 16 entries, holds the images of index bits
    /// 4j .. 4j + 3, at their reversed value.
    const uint32_t* reversed_points{};
    uint32_t nibbles{};  ///< Nibbles of an index below spp x n (at least 1).
    uint32_t samples{};  ///< spp x n, the dimension's samples per pixel (a power of two).
    uint32_t shuffled{}; ///< 1: the samples are shuffled (every dimension but the image).
};

/// The randomization: nested shuffle and fast Owen scramble per pixel and dimension, or the raw
/// sequence (full Owen scrambling runs on the reference).
template <bool randomized_, uint32_t modes_>
struct policy {
    static constexpr bool randomized = randomized_;
    static constexpr uint32_t modes = modes_;
};
using policies = type_list<policy<true, randomize_bit(randomize_mode::standard) |
                                            randomize_bit(randomize_mode::fast_owen)>,
                           policy<false, randomize_bit(randomize_mode::none)>>;

} // namespace strata::kernels::pmj

// SPDX-License-Identifier: MIT
// zero-two: what its kernel body reads (plain data, shared with src/samplers/zero_two/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::zero_two {

struct film : film_shape {};

struct column : column_shape {
    /// Shuffles of at most 16 elements (src/reference/small_shuffle.hpp), each 256 rows of spp
    /// (or n) entries.  shuffled_points: camera dimensions, the unscrambled point of the
    /// column's component at each row's slot.  sample_slots: the block each slot of a row takes
    /// in a shuffle of a pixel's spp samples; element_slots: the same for the n elements inside
    /// an array block.  nullptr where the shuffle is larger (the hash permutation) or absent.
    const uint32_t* shuffled_points{};
    const uint32_t* sample_slots{};  ///< See shuffled_points.
    const uint32_t* element_slots{}; ///< See shuffled_points; none is used by path draws.
};

/// A path draw's keys, all from its dimension key k, a full hash of (pixel, dimension): the
/// nested shuffle's seed is k, the y scramble a hash of k, and the x scramble, for the XOR
/// modes, k times an odd constant (a bijection of k, so as uniform as k): one hash and a
/// multiply per 1D draw instead of two hashes, since a ray batch derives keys per value.  An XOR
/// flips the top digits by the product's high bits, which depend on every bit of k.  The Owen
/// scrambles (fast-owen, owen) take absorb(k, purpose_scramble_x) instead: the Laine-Karras hash
/// flips the top j digits by the low j bits of its seed, the low j bits of k m are a function of
/// those of k, and the nested shuffle flips its top digits by the same bits, so the two flips
/// would cancel and a sample's stratum would not be uniform (tests/test_statistics.cpp).
inline constexpr uint32_t path_scramble_x_multiplier = 0x85ebca77u; // xxHash's PRIME32_2

/// A randomization of the (0,2) points: scrambled (an XOR or, with `owen`, the fast Owen
/// scramble per pixel and dimension), shuffled (the samples of every dimension but the image,
/// and with `shuffle_image` the image too).
template <bool scrambled_, bool shuffled_, bool owen_, bool shuffle_image_, randomize_mode mode>
struct policy {
    static_assert(scrambled_ || !shuffled_, "the shuffle comes with the scrambles");
    static_assert(!owen_ || scrambled_, "the Owen scramble replaces the XOR");
    static constexpr bool scrambled = scrambled_;
    static constexpr bool shuffled = shuffled_;
    static constexpr bool owen = owen_;
    static constexpr bool shuffle_image = shuffle_image_;
    static constexpr uint32_t modes = randomize_bit(mode);
};
using policies = type_list<policy<true, true, false, false, randomize_mode::standard>,
                           policy<false, false, false, false, randomize_mode::none>,
                           policy<true, false, false, false, randomize_mode::scramble>,
                           policy<true, true, true, false, randomize_mode::fast_owen>,
                           policy<true, true, false, true, randomize_mode::shuffle_all>>;

} // namespace strata::kernels::zero_two

// SPDX-License-Identifier: MIT
// Purpose tags: which random choice a key feeds.  Shared by the reference and every kernel; only
// constants here, so kernel translation units include it without pulling in any inline code.
#pragma once

#include <cstdint>

namespace strata::reference {

enum purpose : uint32_t {
    purpose_shuffle = 0x1001,       ///< zero-two: order of the pixel's samples (blocks)
    purpose_shuffle_block = 0x1002, ///< zero-two: order inside one array block
    purpose_scramble_x = 0x1003,    ///< zero-two, sobol, zsobol: scramble of component 0
    purpose_scramble_y = 0x1004,    ///< zero-two, sobol, zsobol: scramble of component 1
    purpose_strata = 0x1005,    ///< stratified / lhs: stratum of each slot (+ component for lhs)
    purpose_jitter = 0x1007,    ///< stratified / lhs: jitter (+ component)
    purpose_array_set = 0x1009, ///< stratified / lhs: per-sample set of an array
    purpose_random = 0x100a,    ///< random: the value (+ component)
    purpose_rotation = 0x100c,  ///< halton family: Cranley-Patterson shift of a column
    purpose_digits = 0x100d,    ///< halton family: digit permutations of a column (scramble)
    purpose_zsobol_digits = 0x100e,  ///< zsobol: the digit permutations of a dimension's index
    purpose_small_shuffles = 0x100f, ///< the table of small shuffles (small_shuffle.hpp)
    purpose_frame = 0x1010,          ///< a film's key in frames past 0 (hash.hpp: film_key)
    purpose_blue_noise = 0x1011,     ///< where a dimension reads its blue-noise table
    purpose_digit_offsets = 0x1012,  ///< halton family: the default scramble's digit offsets
};

/// Constants of the hash permutation's round keys and multiplier (see hash.hpp: permute).
inline constexpr uint32_t permute_round_0 = 0x51ed270bu;
inline constexpr uint32_t permute_round_1 = 0xa3d4b2f1u;
inline constexpr uint32_t permute_round_2 = 0x6c8e9cf5u;
inline constexpr uint32_t permute_multiplier = 0x2c1b3c6du;

/// Shuffles of at most this many elements are rows of a table of this many rows
/// (small_shuffle.hpp).
inline constexpr uint32_t small_shuffle_limit = 16;
inline constexpr uint32_t small_shuffle_rows = 256;

/// Path draws of stratified and lhs (small_shuffle.hpp: path_shuffle): the odd multipliers whose
/// products with a draw's dimension key give component c's two shuffle offsets (entries 2c and
/// 2c + 1) and its jitter key (path_jitter_multiplier[c]).  Multiplying by an odd constant is a
/// bijection of the 32-bit key, so each product is exactly as uniform as the key.
inline constexpr uint32_t path_shuffle_multiplier[4] = {0x2545f491u, 0x9e3779b1u, 0x85ebca6bu,
                                                        0xc2b2ae35u};
inline constexpr uint32_t path_jitter_multiplier[2] = {0x27d4eb2fu, 0x165667b1u};

} // namespace strata::reference

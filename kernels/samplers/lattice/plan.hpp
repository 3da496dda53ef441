// SPDX-License-Identifier: MIT
// lattice: what its kernel body reads (plain data, shared with src/samplers/lattice/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::lattice {

/// The generator vector's first two components, of Hickernell et al.'s rank-1 lattice
/// (1, 364981, 245389, 97823) ("Weighted compound integration rules with higher order
/// convergence for all N", 2011), the vector OpenQMC's lattice sampler uses: component 0 of every
/// dimension (a 1D draw's value, a 2D draw's x) takes 1, component 1 (y) takes 364981.  Chosen
/// for every N = 2^k at once, so every power-of-two prefix of the progressive order is a good
/// lattice.
inline constexpr uint32_t generator[2] = {1u, 364981u};

/// The toroidal shift of component c is the dimension key times shift_multiplier[c]: odd
/// constants, so each shift is a bijection of the key and as uniform as it, and the two
/// components' shifts differ (xxHash's PRIME32_3 and Murmur3's fmix constant).  One multiply
/// instead of a hash: a ray batch derives the keys of every value.
inline constexpr uint32_t shift_multiplier[2] = {0xc2b2ae3du, 0x85ebca6bu};

/// With blue-noise tables, also the film's rank tables with every rank bit-reversed, in the
/// same layouts (film_shape): a path draw's reversed index, reverse(s ^ rank), is then
/// reverse(s) ^ reversed rank, and reverse(s) is taken once per ray for all its draws.
struct film : film_shape {
    const uint32_t* reversed_rank_rows{};
    const uint32_t* reversed_table_pairs{}; ///< Keys as the film's, ranks reversed.
};
struct column : column_shape {
    uint32_t
        scrambled_index{}; ///< 1: the index is scrambled per pixel (every column but the image).
    /// With blue-noise tables, where a path draw's windows read its keys and reversed ranks, in
    /// the film's doubled rows (film_shape), at window_offset from the pixels' base: for a path
    /// column, the film's rows placed at the column's offset (row r, column c holds the film's
    /// entry at row r + oy, column c + ox, mod 64), so that window_offset is 0 and 16 pixels from
    /// a multiple of 16 read one cache line of each; else (a film column, or no room left inside
    /// the builder's bound) the film's rows and the column's blue_noise_offset.
    const uint32_t* window_keys{};
    const uint32_t* window_ranks{};
    uint32_t window_offset{};
};

/// The randomization: the toroidal shift and the index scramble per pixel and dimension, or the
/// raw lattice.
template <bool randomized_, randomize_mode mode, bool tables = false>
struct policy {
    static constexpr bool randomized = randomized_;
    static constexpr bool blue_noise_tables = tables; ///< Keys and ranks from the film's table.
    static constexpr uint32_t modes = randomize_bit(mode);
};
using policies =
    type_list<policy<true, randomize_mode::standard>, policy<false, randomize_mode::none>,
              policy<true, randomize_mode::standard, true>>;

} // namespace strata::kernels::lattice

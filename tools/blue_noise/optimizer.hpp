// SPDX-License-Identifier: MIT
// The optimizer of strata's screen-space blue-noise tables (film_config::blue_noise): it orders
// a fixed set of (key, rank) entries over a toroidal tile so that neighbouring pixels' errors on
// a family of test integrands are anti-correlated, after Heitz and Belcour 2019 ("Distributing
// Monte Carlo errors as a blue noise in screen space by permuting pixel seeds between frames")
// and Belcour and Heitz 2021 ("Lessons learned and improvements when building screen-space
// samplers with blue-noise error distribution").  It only permutes the entries, so the multiset
// of keys stays the seeded uniform draw and every pixel's key stays uniform over placements.
#pragma once

#include "strata/sampler.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace strata::blue_noise {

/// What to optimize, and how long.
struct optimizer_options {
    sampler_kind sampler = sampler_kind::lattice; ///< A sampler with blue_noise_tables.
    uint32_t tile = blue_noise_tile; ///< The optimized tile's side, in [4, blue_noise_tile].
    uint64_t seed = 1;               ///< The entries and the integrands descend from it.
    uint32_t sweeps = 300;           ///< Swap attempts per entry.
};

/// A tile of entries, row-major, and what the optimization did.
struct optimized_table {
    uint32_t tile = 0;
    std::vector<uint32_t> keys;  ///< tile x tile keys.
    std::vector<uint32_t> ranks; ///< tile x tile ranks, below blue_noise_rank_bound.
    double energy_before = 0;    ///< The energy of the seeded order (lower is bluer).
    double energy_after = 0;     ///< The energy of the result.
    uint64_t swaps_accepted = 0;
};

/// The entries before optimization: key and rank of entry i from a SplitMix64 stream of the
/// seed (Steele, Lea and Flood 2014), in entry order; every optimized table is a permutation.
void seeded_entries(uint64_t seed, uint32_t count, std::vector<uint32_t>& keys,
                    std::vector<uint32_t>& ranks);

/// Optimize a tile.  Deterministic: the same options give the same table on every machine
/// (integer energies, one thread).  `progress` is called with the fraction done.
/// @throws std::invalid_argument naming the option out of range.
optimized_table optimize(const optimizer_options& options,
                         const std::function<void(double)>& progress = {});

/// The errors of integrand f (exact integral `exact`) over the 2D draw at `dimension`
/// (draw_dimension_image or draw_dimension_lens) in each pixel of a full-tile film at `spp` of
/// `sampler` with `table` (a full tile) as its blue-noise table, row-major.
std::vector<double> pixel_errors(sampler_kind sampler, const optimized_table& table, uint32_t spp,
                                 uint32_t dimension, double (*f)(double, double), double exact);

/// The table as C++ initializer text (keys, then ranks, 8 per line), what src/samplers/<family>/
/// blue_noise_table.inc holds; `command` goes into its header comment.
std::string table_source(const optimized_table& table, const std::string& command);

} // namespace strata::blue_noise

// SPDX-License-Identifier: MIT
// stratified and lhs: what their kernel body reads (plain data, shared with
// src/samplers/stratified/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::stratified {

struct film : film_shape {
    uint32_t jitter{}; ///< 1: jittered in the stratum; 0: the stratum's centre.
};

struct column : column_shape {
    uint32_t set_size{}; ///< Values stratified together (spp, or n for an array element).
    uint32_t strata{};   ///< Strata along this component (set_size, or nx / ny for stratified 2D).
    const uint32_t* low{};         ///< Stratum lower bounds, `strata` entries.
    const uint32_t* span{};        ///< Stratum spans, `strata` entries.
    const uint32_t* index_along{}; ///< stratified 2D: t % nx (x) or t / nx (y), set_size entries.
    /// Small shuffles (src/reference/small_shuffle.hpp: balanced_shuffle) of a camera column's
    /// spp strata or of an array's n strata, 256 rows each stored twice (2n entries, so that a
    /// rotated row is a run); nullptr when the set is larger (the hash permutation).  Path draws
    /// read row 0's first n entries.
    const uint32_t* sample_slots{};
    const uint32_t* element_slots{}; ///< See sample_slots.
};

/// Latin (lhs: every component permuted by its own key over 1D strata) or not (stratified: one
/// stratum per 2D dimension, split nx x ny), randomized (shuffled strata) or raw.
template <bool latin_, bool randomized_>
struct policy {
    static constexpr bool latin = latin_;
    static constexpr bool randomized = randomized_;
    static constexpr uint32_t samplers =
        sampler_bit(latin ? sampler_kind::lhs : sampler_kind::stratified);
    static constexpr uint32_t modes =
        randomize_bit(randomized ? randomize_mode::standard : randomize_mode::none);
};
using policies =
    type_list<policy<false, true>, policy<false, false>, policy<true, true>, policy<true, false>>;

} // namespace strata::kernels::stratified

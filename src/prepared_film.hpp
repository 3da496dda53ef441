// SPDX-License-Identifier: MIT
// Everything derived once per film: the reference plan, and the plain-data plan the kernels read
// with the tables it points into, both built by the film's sampler family.
#pragma once

#include "kernels/kernel_plan.hpp"
#include "samplers/film_plan.hpp"
#include "samplers/kernel_builder.hpp"

#include <cstdint>
#include <string_view>

namespace strata {

/// A film prepared for generation.  Not copyable: the kernel plan points into its own tables.
class prepared_film {
  public:
    prepared_film(const film_config& film, const sample_layout& layout);
    prepared_film(const prepared_film&) = delete;
    prepared_film& operator=(const prepared_film&) = delete;

    const reference::film_plan& reference() const noexcept { return reference_; }
    const kernels::kernel_plan& kernel() const noexcept { return kernel_.plan(); }
    /// Whether the vectorized kernels implement this film (else every ISA runs the reference).
    bool vectorized() const noexcept { return kernel_.vectorized(); }
    /// Why not, when not vectorized(); "" otherwise.
    std::string_view reference_reason() const noexcept { return kernel_.reference_reason(); }

    /// Most table entries one film may hold (64 MiB).  A film whose kernel tables would exceed it
    /// (spp in the millions: one entry per sample and column for the halton family, per stratum
    /// for stratified and lhs) builds none and runs the reference, whose memory does not grow
    /// with spp.
    static constexpr uint64_t max_table_entries = samplers::kernel_builder::max_table_entries;

  private:
    reference::film_plan reference_;
    samplers::kernel_builder kernel_; // reads reference_: declared after it
};

} // namespace strata

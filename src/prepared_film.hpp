// SPDX-License-Identifier: MIT
// Everything derived once per film: the reference plan, and the plain-data plan the kernels read
// with the tables it points into, both built by the film's sampler family.  And the same kernel
// data for a list of draws (the columns a ray batch reads).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "samplers/film_plan.hpp"
#include "samplers/kernel_builder.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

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

/// The columns of a list of draws, in output order: each draw's components (x then y).
/// @pre every draw is valid (size 1 or 2, dimension + size <= max_draw_dimension).
std::vector<samplers::placed_column> draw_columns(std::span<const draw_request> draws);

/// The kernel data of one list of draws of a prepared film, built by the film's family as for
/// the film's own columns.  Not copyable; must not outlive the film.
class prepared_draws {
  public:
    prepared_draws(const prepared_film& film, std::span<const draw_request> draws);
    prepared_draws(const prepared_draws&) = delete;
    prepared_draws& operator=(const prepared_draws&) = delete;

    const reference::film_plan& reference() const noexcept { return film_.reference(); }
    const kernels::kernel_plan& kernel() const noexcept { return kernel_.plan(); }
    /// The draws' columns, in output order (one plane each).
    const std::vector<samplers::placed_column>& columns() const noexcept {
        return kernel_.columns();
    }
    /// Division by the film's width, for the kernels' split of flat pixel indices (base 1: a
    /// film one pixel wide, whose indices are rows).
    const kernels::divisor& width() const noexcept { return width_; }
    /// Whether the vectorized kernels implement these draws (else the reference computes them).
    bool vectorized() const noexcept { return kernel_.vectorized(); }
    /// Why not, when not vectorized(); "" otherwise.
    std::string_view reference_reason() const noexcept { return kernel_.reference_reason(); }

  private:
    const prepared_film& film_;
    samplers::kernel_builder kernel_;
    kernels::divisor width_;
};

} // namespace strata

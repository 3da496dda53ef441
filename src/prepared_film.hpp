// SPDX-License-Identifier: MIT
// Everything derived once per film: the reference plan and the plain-data plan the kernels read,
// with the tables it points into (stratum bounds, 2D stratum splits, the radical-inverse pattern).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "reference/pixel_samplers.hpp"

#include <cstdint>
#include <map>
#include <string>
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
    const kernels::kernel_plan& kernel() const noexcept { return kernel_; }
    /// Whether the vectorized kernels implement this film (else every ISA runs the reference).
    bool vectorized() const noexcept { return reason_.empty(); }
    /// Why not, when not vectorized(); "" otherwise.
    std::string_view reference_reason() const noexcept { return reason_; }

    /// Most table entries one film may hold (64 MiB).  A film whose kernel tables would exceed it
    /// (spp in the millions: one entry per sample and column for the halton family, per stratum
    /// for stratified and lhs) builds none and runs the reference, whose memory does not grow
    /// with spp.
    static constexpr uint64_t max_table_entries = uint64_t{1} << 24;

  private:
    const uint32_t* bounds_table(uint32_t strata, bool spans);
    const uint32_t* along_table(uint32_t set_size, uint32_t component);
    void prepare_sobol_column(const column& col, kernels::kernel_column& k);
    /// zero-two: 256 rows of n entries, the slots of small_shuffle's rows or (points) the
    /// unscrambled van der Corput or Sobol' second-dimension point each slot takes.
    enum class shuffle_content { slots, first_points, second_points };
    const uint32_t* small_shuffle_table(uint32_t n, shuffle_content content);
    const uint32_t* store(std::vector<uint32_t> table);
    bool room_for(uint64_t entries);

    reference::film_plan reference_;
    std::vector<std::vector<uint32_t>> tables_; // stable storage (inner buffers never move)
    std::map<uint64_t, const uint32_t*> shared_;
    std::vector<kernels::kernel_column> columns_;
    kernels::kernel_plan kernel_{};
    std::string reason_; // why the kernels cannot run this film; "" when they can
    /// Record that the kernels cannot run this film, and why (the first reason is kept).
    void run_reference(std::string reason) {
        if (reason_.empty()) reason_ = std::move(reason);
    }
    uint64_t table_entries_ = 0;
};

} // namespace strata

// SPDX-License-Identifier: MIT
// The scalar reference of every pixel sampler: one value as a pure function of (film, pixel,
// sample, column), through the film's family.  This is the specification the vectorized kernels
// reproduce.
#pragma once

#include "samplers/family.hpp"
#include "strata_families.hpp" // generated from src/samplers/families.txt

#include <cstdint>
#include <variant>

namespace strata::samplers {

/// Position of a sampler's family in registered_families.
uint32_t family_index(sampler_kind kind) noexcept;

template <class List>
struct plans_of;
template <class... Family>
struct plans_of<type_list<Family...>> {
    using type = std::variant<typename Family::plan...>;
};
/// The reference plan of any family.
using family_plan = typename plans_of<registered_families>::type;

} // namespace strata::samplers

namespace strata::reference {

/// Per-film constants derived once from the configuration and layout: the shared ones and the
/// plan of the film's family.
struct film_plan : samplers::film_basics {
    uint32_t family;                        ///< samplers::family_index(film.sampler).
    samplers::family_plan family_constants; ///< The family's plan (alternative `family`).
    /// The family's value function: one value of column `col` at `position` (the layout's index
    /// of a film column, or a draw's dimension + component).
    uint32_t (*value)(const film_plan&, uint32_t px, uint32_t py, uint32_t sample,
                      const column& col, uint32_t position) noexcept;

    film_plan(const film_config& f, const sample_layout& l);
};

/// The 32-bit fraction of column `column`, sample `sample` of pixel (px, py).
/// @pre px < width, py < height, sample < layout.spp, column < layout.columns.size().
inline uint32_t sample_fixed(const film_plan& plan, uint32_t px, uint32_t py, uint32_t sample,
                             uint32_t column) noexcept {
    return plan.value(plan, px, py, sample, plan.layout.columns[column], column);
}

/// The column a draw reads, and its position: the film's image, lens and time columns for the 2D
/// draws at 0 and 2 and the 1D draw at 4 (at the positions a camera film gives them), a path
/// column keyed by dimension_id_path + dimension otherwise (position dimension + component).
samplers::placed_column draw_column_of(uint32_t dimension, uint32_t size,
                                       uint32_t component) noexcept;

/// Component `component` of the `size`-D draw at `dimension` of sample `sample` of pixel (px, py)
/// (see strata::draw_dimension_image).
/// @pre px < width, py < height, sample < layout.spp, size in {1, 2}, component < size,
///      dimension + size <= max_draw_dimension (the halton family: below its prime count).
inline uint32_t draw_fixed(const film_plan& plan, uint32_t px, uint32_t py, uint32_t sample,
                           uint32_t dimension, uint32_t size, uint32_t component) noexcept {
    const samplers::placed_column d = draw_column_of(dimension, size, component);
    return plan.value(plan, px, py, sample, d.col, d.position);
}

} // namespace strata::reference

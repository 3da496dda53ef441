// SPDX-License-Identifier: MIT
// What a sampler family is, as the shared code sees it.  A family lives in two folders:
// src/samplers/<name>/ (its table rows, its reference, its per-film plans) and
// kernels/samplers/<name>/ (its kernel body and the plain data that body reads), and it is
// registered by one line of src/samplers/families.txt.  Nothing outside those places names it.
//
// A family is a struct `strata::samplers::<name>::family` with
//   static constexpr sampler_traits rows[];   its samplers' rows of the sampler table
//   static constexpr sampler_prose prose[];   what each randomize mode does to each row
//   using policies = type_list<...>;          its kernel randomize policies (see below)
//   struct plan;                              per-film constants of its reference
//   static plan make_plan(const film_basics&);
//   static uint32_t value(const film_basics&, const plan&, uint32_t px, uint32_t py,
//                         uint32_t sample, uint32_t column) noexcept;   the specification
//   static void prepare_kernel(kernel_builder&, const film_basics&, const plan&);
//                     the kernel data of the builder's columns (a film's layout, or a draw list)
// and, when its samplers restrict films beyond resolve_layout's own checks,
//   static void check_layout(const sampler_traits&, const film_config&, const sample_layout&);
//
// A policy is a randomize mode as a type: the kernel body is instantiated with it (as pbrt-v4
// passes a randomizer functor to one sample body).  Its `modes` are the randomize_bit()s it
// implements and, optionally, `samplers` the sampler_bit()s of the rows it serves (all of the
// family's rows otherwise).  A mode no policy implements runs on the scalar reference: that is
// what the rows' reference_modes say (src/samplers/table.cpp checks the two agree).
#pragma once

#include "reference/hash.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

#include <cstdint>
#include <string_view>

namespace strata::samplers {

/// The shared per-film constants every family's reference reads.
struct film_basics {
    film_config film;
    sample_layout layout;
    const sampler_traits* sampler; ///< The film's row of the sampler table.
    uint32_t seed_key = 0;         ///< reference::film_key(film.seed, film.frame).
};

/// What each randomize mode does to a sampler's pattern, for reports ("" when not accepted).
struct sampler_prose {
    sampler_kind kind;
    std::string_view standard = {}, raw = {}, scramble = {}, fast_owen = {}, owen = {}, shift = {},
                     shuffle_all = {};
};

/// The samplers a policy serves: its `samplers`, or every one.
template <class Policy>
constexpr uint32_t samplers_of() noexcept {
    if constexpr (requires { Policy::samplers; })
        return Policy::samplers;
    else
        return ~0u;
}

/// Whether a column is a component of a 2D dimension (image, lens, 2D arrays).
constexpr bool is_two_d(const column& col) noexcept {
    return col.kind == dimension_kind::image || col.kind == dimension_kind::lens ||
           col.kind == dimension_kind::array_2d || col.kind == dimension_kind::path_2d;
}

/// Whether a column is an element of an integrator array.
constexpr bool is_array(const column& col) noexcept {
    return col.kind == dimension_kind::array_1d || col.kind == dimension_kind::array_2d;
}

/// The key of pixel (px, py): absorb(absorb(seed key, px), py).
///
/// Keys.  A pixel's key absorbs (seed key, x, y); a dimension's key absorbs the dimension's stable
/// identity into it; every random choice absorbs a purpose tag and then the counters it depends
/// on (sample, element).  Nothing is sequential, so any value can be computed alone.
constexpr uint32_t pixel_key(const film_basics& film, uint32_t px, uint32_t py) noexcept {
    return reference::absorb(reference::absorb(film.seed_key, px), py);
}

/// The key of a dimension in a pixel: the pixel key absorbing the dimension's stable identity.
constexpr uint32_t dimension_key(uint32_t pixel_key, const column& col) noexcept {
    return reference::absorb(pixel_key, col.dimension_id);
}

/// A column and the position its family keys it by: the layout's index of a film column, or a
/// draw's dimension + component (reference::draw_column_of).
struct placed_column {
    column col;
    uint32_t position;
};

class kernel_builder;

} // namespace strata::samplers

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
// and, when a row sets blue_noise_tables,
//   static constexpr uint32_t blue_noise_table_data[];   its table: keys, then ranks (table_of)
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

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string_view>

namespace strata::samplers {

/// A screen-space blue-noise table (film_config::blue_noise): blue_noise_tile^2 entries, row-major,
/// each a key and a rank, optimized by tools/blue_noise (see docs/samplers.md).
struct blue_noise_table {
    const uint32_t* keys;  ///< A dimension's key in the pixel the entry lands on.
    const uint32_t* ranks; ///< XORed into the sample index, below blue_noise_rank_bound.
};
inline constexpr uint32_t blue_noise_entries = blue_noise_tile * blue_noise_tile;

/// A family's committed table: `data` holds the keys, then the ranks (the text strata_blue_noise
/// writes into src/samplers/<family>/blue_noise_table.inc).
template <size_t N>
constexpr blue_noise_table table_of(const uint32_t (&data)[N]) noexcept {
    static_assert(N == 2 * blue_noise_entries, "a table holds a key and a rank per entry");
    return {data, data + blue_noise_entries};
}

/// The shared per-film constants every family's reference reads.
struct film_basics {
    film_config film;
    sample_layout layout;
    const sampler_traits* sampler; ///< The film's row of the sampler table.
    uint32_t seed_key = 0;         ///< reference::film_key(film.seed, film.frame).
    /// The family's table when film.blue_noise (a tool may point it at a table of its own).
    const blue_noise_table* blue_noise = nullptr;
};

/// What each randomize mode does to a sampler's pattern, for reports ("" when not accepted).
struct sampler_prose {
    sampler_kind kind;
    std::string_view standard = {}, raw = {}, scramble = {}, fast_owen = {}, owen = {}, shift = {},
                     shuffle_all = {}, rotate = {}, global = {};
};

/// The samplers a policy serves: its `samplers`, or every one.
template <class Policy>
constexpr uint32_t samplers_of() noexcept {
    if constexpr (requires { Policy::samplers; })
        return Policy::samplers;
    else
        return ~0u;
}

/// How many sample indices a pixel's column reaches: spp times an array's n, or, in a
/// blue-noise film, whose ranks move a sample anywhere below max(spp, blue_noise_rank_bound)
/// rounded up to a power of two, that many times n (resolve_layout bounds it by 2^32).
constexpr uint64_t reached_samples(const film_basics& film, const column& col) noexcept {
    const uint64_t spp =
        film.blue_noise == nullptr
            ? film.layout.spp
            : std::max<uint64_t>(std::bit_ceil(uint64_t{film.layout.spp}), blue_noise_rank_bound);
    return spp * col.array_size;
}

/// Whether a policy reads blue-noise tables (a film with film_config::blue_noise takes only such
/// policies, every other film only the others): its `blue_noise_tables`, or false.
template <class Policy>
constexpr bool reads_blue_noise_tables() noexcept {
    if constexpr (requires { Policy::blue_noise_tables; })
        return Policy::blue_noise_tables;
    else
        return false;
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

/// Where a dimension's blue-noise table is placed: the offset (x in bits 0-5, y in bits 6-11) of
/// its tile, from the film key and the dimension.  Each dimension reads the one table at its own
/// offset (so its keys are decorrelated from the other dimensions'), and a seed or frame moves
/// every offset; a shift of a tile keeps every pixel's neighbours, so the errors stay blue.
constexpr uint32_t blue_noise_placement(uint32_t seed_key, uint32_t dimension_id) noexcept {
    return reference::absorb(reference::absorb(seed_key, reference::purpose_blue_noise),
                             dimension_id);
}

/// The entry of a blue-noise table that pixel (px, py) reads for a dimension placed at `placement`.
constexpr uint32_t blue_noise_entry(uint32_t placement, uint32_t px, uint32_t py) noexcept {
    constexpr uint32_t mask = blue_noise_tile - 1;
    return (((py + (placement >> 6)) & mask) * blue_noise_tile) + ((px + placement) & mask);
}

/// A dimension's randomization in a pixel: its key and the rank XORed into its sample index.
struct dimension_randomization {
    uint32_t key;
    uint32_t rank;
};

/// The key and rank of column `col` in pixel (px, py): the film's blue-noise table entry when
/// it has one (film_config::blue_noise), else dimension_key(pixel_key(...)) and rank 0.
constexpr dimension_randomization randomization_of(const film_basics& film, uint32_t px,
                                                   uint32_t py, const column& col) noexcept {
    if (film.blue_noise == nullptr) return {dimension_key(pixel_key(film, px, py), col), 0};
    const uint32_t e =
        blue_noise_entry(blue_noise_placement(film.seed_key, col.dimension_id), px, py);
    return {film.blue_noise->keys[e], film.blue_noise->ranks[e]};
}

/// A column and the position its family keys it by: the layout's index of a film column, or a
/// draw's dimension + component (reference::draw_column_of).
struct placed_column {
    column col;
    uint32_t position;
};

class kernel_builder;

} // namespace strata::samplers

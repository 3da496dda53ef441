// SPDX-License-Identifier: MIT
// The single registry of implementations.  The scalar reference is an implementation of its own;
// each vectorized one registers with the CPU features it needs.
#pragma once

#include "prepared_film.hpp"
#include "strata/isa.hpp"
#include "strata/tile.hpp"

#include <cstdint>
#include <span>
#include <string_view>

namespace strata::dispatch {

/// Samples [first, first + count) of every pixel of a tile (count >= 1, first + count <= spp).
struct sample_range {
    uint32_t first; ///< First sample index.
    uint32_t count; ///< Samples per pixel held.
};

/// Fill the 32-bit fractions of one tile: column c's plane at out + c * plane_size, each plane in
/// tile_buffer's order (row, x, sample) with `samples.count` values per pixel.  plane_size is at
/// least the tile's width * height * samples.count; a larger one lets the planes of a band of
/// whole rows land in a (columns, rows, width, spp) array directly.
using fill_fixed_fn = void (*)(const prepared_film& film, const tile_rect& rect,
                               sample_range samples, uint32_t* out, uint64_t plane_size);

/// Fill a tile with floats: the fractions of fill_fixed_fn converted by to_unit_float.
using fill_float_fn = void (*)(const prepared_film& film, const tile_rect& rect,
                               sample_range samples, float* out, uint64_t plane_size);

/// A list of rays: ray i is sample samples[i] of the pixel with flat index pixels[i] (checked).
struct ray_list {
    const uint32_t* pixels;
    const uint32_t* samples;
    uint32_t count;
};

/// The 32-bit fractions of every draw column for a list of rays: column c at out + c *
/// plane_size, ray i at offset i (plane_size >= rays.count).
using draw_fixed_fn = void (*)(const prepared_draws& draws, ray_list rays, uint32_t* out,
                               uint64_t plane_size);
/// The same as floats (to_unit_float of each fraction).
using draw_float_fn = void (*)(const prepared_draws& draws, ray_list rays, float* out,
                               uint64_t plane_size);

/// Convert fractions to floats exactly as strata::to_unit_float does.
using convert_fn = void (*)(const uint32_t* in, float* out, uint64_t count);

/// The largest of values[0, count) (0 for none).
using largest_fn = uint32_t (*)(const uint32_t* values, uint64_t count);

/// Evaluate a 1D sequence into out[0, count) (see kernels/kernel_plan.hpp: sequence_plan).
using sequence_fn = void (*)(const kernels::sequence_plan& plan, uint64_t first, uint32_t* out,
                             uint64_t count);

/// Interleave `columns` planes of `count` 32-bit values (column c at planes + c * plane_size)
/// into dst: value k of column c goes to dst[k * columns + c].  Floats travel as their bits.
using interleave_fn = void (*)(const uint32_t* planes, uint64_t plane_size, uint32_t columns,
                               uint64_t count, uint32_t* dst);

/// Fill a buffer with one value as fast as the ISA stores (the benchmarks' roof).
using store_fn = void (*)(float* dst, uint64_t count, float value);

/// One implementation: a name, what it needs, and its function table.
struct implementation {
    std::string_view description; ///< For `strata info`.
    bool (*supported)();          ///< Whether this CPU (and OS) can run it.
    isa_kind id;                  ///< The enum value (registry order is enum order).
    std::string_view name;        ///< isa_name(id); what STRATA_ISA and --isa accept.
    fill_fixed_fn fill_fixed;     ///< Fill a tile's fractions.
    fill_float_fn fill_float;     ///< Fill a tile's floats (conversion fused into the store).
    draw_fixed_fn draw_fixed;     ///< Draw the fractions of a list of rays.
    draw_float_fn draw_float;     ///< Draw floats for a list of rays (conversion fused).
    convert_fn convert;           ///< The final uint -> float conversion on its own.
    largest_fn largest;           ///< The largest of a run of indices (ray-batch checks).
    sequence_fn fill_sequence;    ///< Batch 1D sequences; nullptr: use the scalar reference.
    interleave_fn interleave;     ///< Planes -> (value, column) order (the interleaved layout).
    store_fn store_ceiling;       ///< Plain vector fill of the same bytes (benchmarks only).
};

/// All implementations compiled in, best first; the last is always "scalar".
std::span<const implementation> registry();

/// Resolve "auto" (STRATA_ISA if set, else the best supported) or a name.
/// @throws std::invalid_argument for an unknown name or one this CPU cannot run.
const implementation& select(std::string_view name);
/// The implementation of `kind`.  @throws std::invalid_argument as above.
const implementation& select(isa_kind kind);

} // namespace strata::dispatch

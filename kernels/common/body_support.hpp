// SPDX-License-Identifier: MIT
// What every kernel body (kernels/samplers/<family>/body.hpp) builds on: the pixels of a vector,
// the keys a body derives per (pixel, column) and how the walks hand them back, runs of samples,
// and the small tables and randomizers several bodies share.
//
// A body answers the walks (kernels/common/tile_walks.hpp) through named members:
//   using film, column;             its family's plain data (kernels/samplers/<family>/plan.hpp)
//   using keys = key_slots<N>;      what it derives per (pixel, column), slots named by an enum
//   keys(film, column, pixel, k)    per (pixel, column): from the pixel's key and coordinates
//   value(film, column, k, s)       per sample: the 32-bit fraction of samples s
// and optionally
//   pair_keys / pair                both components of a 2D dimension at once
//   path_key(film, column, ray), path_value(film, column, ray, s, key), path_pair(..., key, x, y)
//                                   the ray walk's path form: path draws straight from the ray,
//                                   a block's keys before its values (see has_path_form in
//                                   tile_walks.hpp)
//   path_block(film, cx, cy, pair, rays, samples, used, emit)
//                                   the same for a whole block of ray vectors at once
//                                   (has_path_block)
//   rows(film, column), row_key, finish_key, finish(point, key)
//                                   a column whose pixel values are one run of a table row,
//                                   finished by one key (the walk then loads instead of computing)
//   reads_pixel_key = false         the walks skip the pixel key's two hashes
//   reads_pixel_table, pixel_table_index(film, x, y)
//                                   a pixel-indexed table, its window decided once per vector
//   ray_key_purpose, ray_sample_term(film, pixel, s)
//                                   what every path draw of a ray shares, taken once per ray
// The film walk calls keys() per pixel (or per lane) and value() per sample vector; a walk over a
// list of (pixel, sample) pairs calls keys() per lane with that lane's pixel and value() with
// that lane's sample, so one body serves both.
#pragma once

#include "kernels/common/base2_sequences.hpp"
#include "kernels/common/hash.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// The pixels of a vector's lanes: their key, absorb(absorb(seed key, x), y), which bodies only
/// ever absorb words into (so it is kept premixed), and film coordinates (the Sobol' samplers
/// place samples by coordinates); for bodies that read a table indexed by pixel (the film's
/// blue-noise table, or one of their own), the lanes' index into it and whether they read it as
/// one window (pixel_table_window).
struct pixel_lanes {
    absorbing_key key;
    vec x, y;
    vec table_index = vec(0u);
    vec table_offsets = vec(0u);    ///< Each lane's index less lane 0's, in a window.
    uint32_t table_first = 0;       ///< Lane 0's index, in a window.
    bool table_window = false;      ///< Every lane's index lies in [table_first, table_first + 16).
    bool table_consecutive = false; ///< In a window, lane i's index is table_first + i.
};

/// The lanes' index into a pixel-indexed table, and whether they read it as one window: decided
/// once per vector of pixels, not once per read, for the reads of every dimension.
STRATA_INLINE void pixel_table_window(pixel_lanes& p, vec index) {
    p.table_index = index;
    p.table_first = first_lane(index, tag{});
    p.table_window = window_offsets(index, p.table_offsets, tag{});
    p.table_consecutive = p.table_window && xsimd::all(p.table_offsets == lane_indices());
}

/// first_table[table_index + i] and second_table[table_index + i] per lane, for lanes known to
/// read one window of two tables stored apart in lane order (pixel.table_consecutive): one load
/// of each table, no test.
STRATA_INLINE void pixel_run_read(const uint32_t* first_table, const uint32_t* second_table,
                                  const pixel_lanes& pixel, uint32_t i, uint32_t index_mask,
                                  vec& first, vec& second) {
    const uint32_t at = (pixel.table_first + i) & index_mask;
    first = vec::load_unaligned(first_table + at);
    second = vec::load_unaligned(second_table + at);
}
/// The same for lanes that read one window (pixel.table_window): one vector load of each (pixels
/// in scanline order read their entries in lane order), or a permutation of it by the lanes'
/// offsets.
STRATA_INLINE void pixel_window_read(const uint32_t* first_table, const uint32_t* second_table,
                                     const pixel_lanes& pixel, uint32_t i, uint32_t index_mask,
                                     vec& first, vec& second) {
    if (pixel.table_consecutive) {
        pixel_run_read(first_table, second_table, pixel, i, index_mask, first, second);
    } else {
        const uint32_t at = (pixel.table_first + i) & index_mask;
        first = lookup(first_table + at, lanes, pixel.table_offsets, tag{});
        second = lookup(second_table + at, lanes, pixel.table_offsets, tag{});
    }
}

/// pairs[2 table_index] and pairs[2 table_index + 1] per lane: one window when the lanes'
/// indices are one (pixel_table_window), else a gather.
STRATA_INLINE void pixel_table_pairs(const uint32_t* pairs, const pixel_lanes& pixel, vec& first,
                                     vec& second) {
    if (pixel.table_window)
        window_pairs(pairs, pixel.table_first, pixel.table_offsets, first, second, tag{});
    else
        gather_pairs(pairs, pixel.table_index, first, second, tag{});
}

/// The kernels' blue-noise table has rows of 128 entries, row r holding the table's row r
/// twice, so that a pixel's entry is one add and one mask away from its base for any column's
/// offset (column_shape::blue_noise_offset): ((y mod 64) << 7 | (x mod 64)) + offset, masked to
/// 13 bits, is row (y + oy) mod 64 and column (x mod 64) + ox < 128 of the doubled rows.  The 16
/// pixels of a coherent vector (x a multiple of 16 up to x + 15) then read 16 neighbouring
/// entries, one vector load of the keys and one of the ranks, wrap or not (pixel_window_read);
/// scattered pixels gather from the table's own 64 x 64 pairs
/// (film_shape::blue_noise_table_pairs), which hold half as many cache lines as the doubled rows.
inline constexpr uint32_t blue_noise_row = 2 * blue_noise_tile;
inline constexpr uint32_t blue_noise_mask = blue_noise_tile * blue_noise_row - 1;
static_assert(blue_noise_tile == 64, "offsets hold 6-bit coordinates");

/// A pixel's blue-noise base: (y mod 64) << 7 | (x mod 64).
STRATA_INLINE vec blue_noise_base_of(vec x, vec y) {
    return ((y & vec(blue_noise_tile - 1)) << 7) | (x & vec(blue_noise_tile - 1));
}

/// A blue-noise reader's pixel table index (pixel_lanes::table_index) is its base.  Its lanes
/// read every dimension's entries as one window when their bases are one: every lane's base in
/// [b0, b0 + 16) for lane 0's b0 means the lanes share a row (another row's base differs by at
/// least 128 - 63) and their columns x0 + d, d < 16, stay below 64, so with a column's offset
/// (oy << 7) + ox each entry is ((row + oy) mod 64) << 7 plus x0 + d + ox < 128, with no carry
/// into the row: lane d's entry is lane 0's plus d for every offset, inside lane 0's doubled row.
/// Bodies derive from it and say whether a policy reads (reads_pixel_table).
struct blue_noise_reader {
    template <class Film>
    STRATA_INLINE static vec pixel_table_index(const Film&, vec x, vec y) {
        return blue_noise_base_of(x, y);
    }
};

/// The ray walk's pixels, for path forms: also absorb(key, Body::ray_key_purpose), once per ray,
/// where a body keys every path draw of a ray by the same purpose, and
/// Body::ray_sample_term(film, pixel, s), once per ray, where every path draw of a ray starts
/// with the same steps on its pixel and sample (0 elsewhere).
struct ray_lanes : pixel_lanes {
    absorbing_key purpose_key;
    vec sample_term = vec(0u);
};

/// The key of a path form whose draws gain nothing from a key pass of their own (the walk then
/// stores nothing between the passes).
struct no_path_key {};

/// Rays per block of the ray walk, and vectors per block: each column runs over a block's
/// vectors before the next column.
inline constexpr uint32_t ray_block = 256;
inline constexpr int ray_block_vectors = static_cast<int>(ray_block) / lanes;

/// What a body derives per (pixel, column): `count` keys, which the body names (an enum of its
/// own), derived once per pixel and read by every sample.
template <int N>
struct key_slots {
    static constexpr int count = N;
    vec v[N];
    STRATA_INLINE vec operator[](int i) const { return v[i]; }
};

/// Keys of lane `lane` of stored key_slots, broadcast on use (one load-broadcast each, which
/// AVX-512 folds into the instruction that uses it).
struct broadcast_keys {
    const uint32_t* table; ///< key_slots::count rows of `row` values
    uint32_t lane;
    uint32_t row = lanes;
    STRATA_INLINE vec operator[](int i) const { return vec(table[i * row + lane]); }
    /// The key itself, for addressing.
    STRATA_INLINE uint32_t scalar(int i) const { return table[i * row + lane]; }
};

/// The samples first, first + 1, ..., first + lanes - 1 of one pixel (walk_pixels): bodies that
/// can load a run of table entries take it as is, the others as the vector of sample indices.
struct sample_run {
    uint32_t first;
    vec iota;
    STRATA_INLINE operator vec() const { return vec(first) + iota; }
};

template <class K>
STRATA_INLINE permutation_keys keys_at(const K& k, int first) {
    return {k[first], k[first + 1], k[first + 2], k[first + 3], k[first + 4]};
}

template <int N>
STRATA_INLINE void set_permutation_keys(key_slots<N>& k, int first, vec key) {
    const permutation_keys p = permutation_keys_of(key);
    k.v[first] = p.k0;
    k.v[first + 1] = p.odd1;
    k.v[first + 2] = p.k2;
    k.v[first + 3] = p.k1s;
    k.v[first + 4] = p.odd0;
}

/// Van der Corput and Sobol' of indices below 16, as tables (the first 16 points of each).
struct small_tables {
    alignas(64) uint32_t vdc[16];
    alignas(64) uint32_t sobol[16];
};

constexpr small_tables make_small_tables() {
    small_tables t{};
    for (uint32_t i = 0; i < 16; ++i) {
        uint32_t r = 0, y = 0, column = 0x80000000u;
        for (uint32_t b = 0; b < 4; ++b, column ^= column >> 1)
            if (i & (1u << b)) {
                r |= 1u << (31 - b);
                y ^= column;
            }
        t.vdc[i] = r;
        t.sobol[i] = y;
    }
    return t;
}

constexpr small_tables first_points = make_small_tables();

/// How the Sobol' samplers randomize a dimension (reference: scrambled_value).
template <sobol_randomizer R, class Column>
STRATA_INLINE vec sobol_randomize(vec v, const Column& col) {
    if constexpr (R == sobol_randomizer::xor_shift) return v ^ vec(col.scramble_seed);
    if constexpr (R == sobol_randomizer::fast_owen) return fast_owen(v, vec(col.scramble_seed));
    return v;
}

/// A GF(2)-linear map of an integer, tabulated by nibbles: table j holds the images of
/// e << 4j for e < 16, so the image of v is the XOR of one 16-entry lookup per nibble of v (an
/// in-register permutation each, where gathers from a table of every v would be slow).
STRATA_INLINE vec linear_lookup(const uint32_t* nibble_tables, uint32_t nibbles, vec v) {
    vec image = lookup16(nibble_tables, v, tag{});
    for (uint32_t j = 1; j < nibbles; ++j)
        image ^= lookup16(nibble_tables + 16 * j, v >> (4 * j), tag{});
    return image;
}

/// A dimension's key and rank in the lanes' pixels (reference: samplers::randomization_of).
struct dimension_lanes {
    vec key, rank;
};

/// The index into the dense 64 x 64 pairs (film_shape::blue_noise_table_pairs) of the lanes'
/// entries for a column at blue_noise_offset `offset`: their entry in the doubled rows, its row
/// and its column (below 64) joined without the doubled rows' gap.
STRATA_INLINE vec blue_noise_pair_index(const pixel_lanes& pixel, uint32_t offset) {
    const vec entry = (pixel.table_index + vec(offset)) & vec(blue_noise_mask);
    return ((entry >> 7) << 6) | (entry & vec(blue_noise_tile - 1));
}

/// The blue-noise entries of the lanes' pixels for column `col` (at its blue_noise_offset):
/// the film's keys, and the ranks of `rank_rows` and `table_pairs`, which hold the film's ranks
/// (film_shape) or a body's transform of them in the same layouts.
STRATA_INLINE dimension_lanes blue_noise_entry_lanes(const film_shape& film,
                                                     const uint32_t* rank_rows,
                                                     const uint32_t* table_pairs,
                                                     const column_shape& col,
                                                     const pixel_lanes& pixel) {
    dimension_lanes d;
    // Scattered pixels gather from the table's own 64 x 64 pairs: half the cache lines.
    if (pixel.table_window)
        pixel_window_read(film.blue_noise_key_rows, rank_rows, pixel, col.blue_noise_offset,
                          blue_noise_mask, d.key, d.rank);
    else
        gather_pairs(table_pairs, blue_noise_pair_index(pixel, col.blue_noise_offset), d.key,
                     d.rank, tag{});
    return d;
}

/// The film's blue-noise table entry each lane's pixel reads for column `col` (at its
/// blue_noise_offset), or the pixel key absorbing the dimension (rank 0) without tables.  A
/// policy reads tables or not (`tables`): the choice is made at compile time.
template <bool tables>
STRATA_INLINE dimension_lanes dimension_randomization(const film_shape& film,
                                                      const column_shape& col,
                                                      const pixel_lanes& pixel) {
    if constexpr (!tables) {
        return {absorb(pixel.key, col.dimension_id), vec(0u)};
    } else {
        return blue_noise_entry_lanes(film, film.blue_noise_rank_rows, film.blue_noise_table_pairs,
                                      col, pixel);
    }
}

/// Which of its dimension's samples a lane's value is: s, or s n + k for element k of an array
/// (reference: sobol_slot).
STRATA_INLINE vec sobol_sample_of(const column_shape& col, vec s) {
    return col.array_size == 1 ? s : s * vec(col.array_size) + vec(col.element);
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

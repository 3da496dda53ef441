// SPDX-License-Identifier: MIT
// What a vectorized kernel needs to fill a tile: plain data only (no STL), so kernel translation
// units hold kernel code only.  Built once per film by the engine from the reference plan.
#pragma once

#include <cstdint>

namespace strata::kernels {

/// Exact division of 32-bit lanes by a base 2 <= b < 2^16, and the split 2^32 = q b + r that
/// keeps a radical inverse's digit steps inside 32 bits (built by make_divisor, src/divisor.hpp).
struct divisor {
    uint32_t base;      ///< b (0: none, the column is not digit-scrambled).
    uint32_t magic;     ///< multiplier (Granlund and Montgomery 1994, figure 4.1)
    uint32_t shift;     ///< post-shift
    uint32_t quotient;  ///< floor(2^32 / b)
    uint32_t remainder; ///< 2^32 mod b
};

/// What every kernel body reads of a column (its family's column data starts with it).
struct column_shape {
    uint32_t dimension_id; ///< Stable identity (see sampler.hpp).
    uint32_t component;    ///< 0 or 1.
    uint32_t element;      ///< Array element k (0 otherwise).
    uint32_t array_size;   ///< n of the array (1 otherwise).
    uint32_t is_array;     ///< 1 for array columns.
    uint32_t two_d;        ///< 1 for components of 2D dimensions.
    uint32_t column_index; ///< Its position: the layout's index, or a draw's dimension + component.
    uint32_t path;         ///< 1 for a path draw (a dimension past the camera's; never a film's).
    /// Blue-noise films: where the column's dimension reads the table, its blue_noise_placement
    /// (oy, ox) as oy << 7 | ox, the offset in the kernels' table of doubled 128-entry rows
    /// (kernels/common/body_support.hpp).
    uint32_t blue_noise_offset;
};

/// What every kernel body may read of the film (its family's film data starts with it).
struct film_shape {
    uint32_t spp;    ///< The film's samples per pixel.
    uint32_t width;  ///< The film's width in pixels.
    uint32_t height; ///< The film's height in pixels.
    /// Blue-noise films: the table's keys in 64 rows, each twice in a row of 128 entries (see
    /// blue_noise_offset), so that neighbouring pixels read one vector of them; null otherwise.
    const uint32_t* blue_noise_key_rows;
    /// The same of the table's ranks.
    const uint32_t* blue_noise_rank_rows;
    /// The same table's 64 x 64 entries as (key, rank) pairs, row-major: where rays gather.
    const uint32_t* blue_noise_table_pairs;
};

/// Zero entries every kernel table holds past its end (kernel_builder::store), so that a
/// windowed read of one vector of entries, or of pairs, from any index inside stays in bounds
/// (window_pairs in kernels/*/primitives.hpp).
inline constexpr uint32_t table_padding = 32;

/// Every kernel table starts on a cache line (kernel_builder::store): a vector of 16 entries read
/// from a multiple of 16 is then one line, not two.
inline constexpr uint32_t table_alignment = 64;

/// The per-film plan of the tile walks.  `film` and `columns` point to the data of the film's
/// family (kernels/samplers/<family>/plan.hpp): one film struct, column_count column structs.
struct kernel_plan {
    uint32_t family;       ///< Position of the family in src/samplers/families.txt.
    uint32_t policy;       ///< Position of the randomize policy in the family's `policies`.
    uint32_t seed_key;     ///< reference::seed_key(seed): the root of every pixel key.
    uint32_t spp;          ///< The film's samples per pixel.
    uint32_t column_count; ///< Output columns.
    const void* film;      ///< The family's film data.
    const void* columns;   ///< The family's column data, column_count entries.
};

/// How Sobol' points are randomized (reference: strata::sobol_scramble; full Owen scrambling
/// has no kernel).
enum class sobol_randomizer : uint32_t { none, xor_shift, fast_owen };

/// Where to write: planes of plane_size values each, pixel-major, samples contiguous.  Each
/// pixel holds samples [sample_first, sample_first + sample_count) of its plan.spp.
struct kernel_tile {
    uint32_t x0, y0, width, height;
    uint32_t sample_first, sample_count;
    void* out; ///< uint32_t fractions (fill_tile) or floats (fill_tile_float).
    /// Values between two columns' planes: at least width * height * sample_count, more when
    /// the tile lands in a larger array's planes (engine::fill_planes).
    uint64_t plane_size;
};

/// A list of rays to draw for: ray i is sample samples[i] of the pixel with flat index
/// pixels[i] = y * width + x.  Column c of the plan goes to out + c * plane_size, ray i at i.
struct kernel_rays {
    const uint32_t* pixels;
    const uint32_t* samples;
    uint32_t count;
    divisor width;       ///< Division by the film's width (base 1: every index is a row).
    void* out;           ///< uint32_t fractions or floats.
    uint64_t plane_size; ///< Values between two columns' planes, >= count.
};

} // namespace strata::kernels

namespace strata::kernels {

/// Which 1D sequence a sequence kernel evaluates.
enum class sequence_kind : uint32_t {
    van_der_corput,
    sobol2,
    radical_inverse,
    hammersley_first,
    sobol
};

/// Indices per block of the sobol sequence kernel: its table holds one block's values.
inline constexpr uint32_t sobol_block_entries = 256;

/// Per-sequence constants (built by src/sequence_batch.cpp).
struct sequence_plan {
    sequence_kind kind;
    uint32_t scramble; ///< van der Corput / Sobol': XOR mask.
    divisor radix;     ///< radical inverse: the prime base, 3 <= base < 65536.
    uint32_t folded;   ///< radical inverse: 1 for the Zaremba fold.
    uint32_t digits;   ///< radical inverse: base-b digits of the largest 32-bit index.
    uint32_t tail;     ///< folded or tabulated: floor(2^32 * the tail after `digits` digits).
    /// radical inverse with a digit randomization: `digits` tables of `radix.base` entries (and
    /// 16 of padding), table k mapping digit k of the index to digit k of the fraction (fold
    /// and randomization in one); nullptr without a randomization.
    const uint32_t* digit_tables;
    /// radical inverse at 64 bits: where the low words go (value i's at low_words[i], the high
    /// words at out[i]); nullptr for 32 bits.
    uint32_t* low_words;
    uint32_t tail_low; ///< low_words: the low word of the tail's 64-bit floor.
    uint64_t total;    ///< hammersley_first: N (the first coordinate is i / N), <= 2^32.
    const uint32_t* sobol_columns; ///< sobol: the 52 generator-matrix columns of the dimension.
    /// sobol: the dimension's values of indices 0 .. 255 (sobol_block_entries), built once per
    /// process for every dimension, so that a short batch does not rebuild them.
    const uint32_t* sobol_block;
    uint32_t sobol_fast_owen; ///< sobol: 1 to apply the fast Owen scramble after the XOR.
};

} // namespace strata::kernels

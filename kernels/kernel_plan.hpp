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

/// Sampler selector (mirrors strata::sampler_kind; the halton family shares one body).
enum class kernel_sampler : uint32_t {
    random,
    stratified,
    lhs,
    zero_two,
    radical_inverse,
    sobol,
    zsobol
};

/// One output column.
struct kernel_column {
    uint32_t dimension_id; ///< Stable identity (see sampler.hpp).
    uint32_t component;    ///< 0 or 1.
    uint32_t element;      ///< Array element k (0 otherwise).
    uint32_t array_size;   ///< n of the array (1 otherwise).
    uint32_t is_array;     ///< 1 for array columns.
    uint32_t two_d;        ///< 1 for components of 2D dimensions.
    uint32_t set_size;     ///< stratified / lhs: values stratified together (spp or n).
    uint32_t strata; ///< strata along this component (set_size, or nx / ny for stratified 2D).

    const uint32_t* low;         ///< stratified / lhs: stratum lower bounds, `strata` entries.
    const uint32_t* span;        ///< stratified / lhs: stratum spans, `strata` entries.
    const uint32_t* index_along; ///< stratified 2D: t % nx (x) or t / nx (y), set_size entries.
    const uint32_t* raw;         ///< radical inverse family: the unrotated value of each sample.
    /// Shuffles of at most 16 elements (reference: small_shuffle.hpp), each 256 rows of spp (or
    /// n) entries.  shuffled_points: zero-two camera dimensions, the unscrambled point of the
    /// column's component at each row's slot.  sample_slots: the element each slot of a row
    /// takes in a shuffle of a pixel's spp samples (zero-two's blocks, stratified and lhs camera
    /// strata); element_slots: the same for n array elements (inside a zero-two block, the
    /// strata of one sample's array).
    const uint32_t* shuffled_points;
    const uint32_t* sample_slots;  ///< See shuffled_points.
    const uint32_t* element_slots; ///< See shuffled_points.
    uint32_t column_index;        ///< Position of the column in the layout.

    /// sobol: the column's unscrambled value is sobol_x[px] ^ sobol_y[py] ^ sobol_f[f] (the
    /// Sobol' value is linear over GF(2) in the pixel and the sample; image columns are stored
    /// shifted to their offset inside the pixel).  width, height and spp x n entries.
    const uint32_t* sobol_x;
    const uint32_t* sobol_y; ///< sobol: see sobol_x.
    const uint32_t* sobol_f; ///< sobol: see sobol_x.
    uint32_t scramble_seed;  ///< sobol, zsobol: the column's scramble seed.
    uint32_t digit_key;      ///< zsobol: the key of the dimension's top digit.
    uint32_t sample_bits;    ///< sobol, zsobol: log2 of spp x n, the dimension's samples.

    /// halton family, scramble: the column's base (radix.base 0 for Hammersley's i / N column,
    /// which is rotated instead), the digit positions the scramble keeps (D(b), see
    /// src/reference/affine_digit_scramble.hpp), those that vary with the sample (the base-b
    /// digits of spp - 1; 0 for base 2, whose scramble is an XOR), and the Zaremba fold.
    divisor radix;
    uint32_t scramble_digits;
    uint32_t sample_digits;
    uint32_t folded;
};

/// The per-film constants.
struct kernel_plan {
    kernel_sampler sampler;
    uint32_t seed_key;
    uint32_t spp;
    uint32_t randomized;    ///< 0 for the raw pattern.
    uint32_t shuffled;      ///< zero-two: 1 for the sample shuffle (randomized only).
    uint32_t shuffle_image; ///< zero-two: 1 to shuffle the image too (shuffle-all).
    uint32_t fast_owen;     ///< zero-two: 1 for the fast Owen scramble instead of the XOR.
    uint32_t jitter;        ///< stratified / lhs jitter on.
    uint32_t
        digit_scramble;   ///< halton family: 1 for the affine digit scramble (randomize scramble).
    uint32_t width;       ///< The film's width in pixels.
    uint32_t height;      ///< The film's height in pixels.
    uint32_t extent_bits; ///< sobol, zsobol: log2 of the film's power-of-two extent.
    uint32_t column_count;
    const kernel_column* columns;
};

/// Where to write: planes of plane_size values each, pixel-major, samples contiguous.  Each
/// pixel holds samples [sample_first, sample_first + sample_count) of its plan.spp.
struct kernel_tile {
    uint32_t x0, y0, width, height;
    uint32_t sample_first, sample_count;
    void* out; ///< uint32_t fractions (fill_tile) or floats (fill_tile_float).
    uint64_t plane_size;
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

/// Per-sequence constants (built by src/sequence_batch.cpp).
struct sequence_plan {
    sequence_kind kind;
    uint32_t scramble; ///< van der Corput / Sobol': XOR mask.
    divisor radix;     ///< radical inverse: the prime base, 3 <= base < 65536.
    uint32_t folded;   ///< radical inverse: 1 for the Zaremba fold.
    uint32_t digits;   ///< radical inverse: base-b digits of the largest 32-bit index.
    uint32_t tail;     ///< folded: floor(2^32 * the fold's tail after `digits` digits).
    uint64_t total;    ///< hammersley_first: N (the first coordinate is i / N), <= 2^32.
    const uint32_t* sobol_columns; ///< sobol: the 52 generator-matrix columns of the dimension.
    uint32_t sobol_fast_owen;      ///< sobol: 1 to apply the fast Owen scramble after the XOR.
};

} // namespace strata::kernels

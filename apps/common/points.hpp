// SPDX-License-Identifier: MIT
// The points of `strata points` and of Python's strata.points: a request's checks and its values,
// row by row, computed once here for both (float32 bit-identical between them).
#pragma once

#include <bit>
#include <cstdint>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace strata::apps {

/// The first points of a low-discrepancy sequence.
struct points_request {
    std::string sequence = "sobol";        ///< One of point_sequences().
    uint64_t count = 1;                    ///< Points, [1, 2^40].
    uint64_t start = 0;                    ///< Index of the first point.
    uint64_t dims = 1;                     ///< Coordinates per point (vdc 1, sobol02 2).
    std::string scramble = "none";         ///< One of point_scrambles(sequence).
    uint64_t seed = 0;                     ///< Seeds every randomization (see README).
    std::optional<uint32_t> scramble_seed; ///< sobol: one raw 32-bit seed for every dimension.
    /// The Hammersley sequences: the set's size N, whose point i has first coordinate i / N
    /// (0: start + count).  A request is then points [start, start + count) of that one set, so
    /// a set drawn in pieces is the set drawn whole.
    uint64_t total = 0;
};

/// vdc, sobol02, sobol, halton, hammersley, halton-zaremba, hammersley-zaremba.
const std::vector<std::string>& point_sequences();
/// The scrambles `sequence` takes (none first).
std::vector<std::string> point_scrambles(std::string_view sequence);

/// Check every field.  `prefix` goes before parameter names in messages ("--" for the CLI).
/// @throws std::invalid_argument naming the parameter and its allowed range.
void check_points(const points_request& request, std::string_view prefix);

/// Points [first, first + rows) of the request (row r is index start + first + r) as float32,
/// rows x dims row-major: the dispatched batch path, and the exact scalar functions past 32-bit
/// indices and below 2^-8.  @pre check_points passed, first + rows <= count.
/// `stop` abandons the fill between columns of at most 2^15 values (milliseconds even on full
/// Owen scrambling's scalar reference), leaving `out` partly written; the caller knows it asked.
void fill_points(const points_request& request, uint64_t first, uint64_t rows, float* out,
                 std::stop_token stop = {});

/// The same as float64: Sobol' values and van der Corput / sobol02 of indices below 2^32 are
/// their 32-bit fractions exactly (u / 2^32: all the bits they have); the Halton family is the
/// exact radical inverse rounded toward zero to double (the scalar functions); Hammersley's
/// i / N is correctly rounded (below 1 for N <= 2^40).
void fill_points(const points_request& request, uint64_t first, uint64_t rows, double* out,
                 std::stop_token stop = {});

} // namespace strata::apps

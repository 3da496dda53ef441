// SPDX-License-Identifier: MIT
// Discrepancy of point sets in [0,1)^d: how far the fraction of points in anchored boxes
// [0, a) strays from the boxes' volumes (the lecture's measure of uniformity; Koksma-Hlawka bounds
// the integration error of a function of bounded variation by its variation times D*).
#pragma once

#include <cstdint>
#include <span>

namespace strata::quality {

/// The L2-star discrepancy T*: the root mean square over a in [0,1]^d of the local discrepancy
/// #{x_i in [0, a)} / n - vol([0, a)), by Warnock's closed form (Warnock 1972):
///   T*^2 = 3^-d - 2^(1-d) / n sum_i prod_k (1 - x_ik^2)
///          + 1 / n^2 sum_i sum_j prod_k (1 - max(x_ik, x_jk)).
/// O(n^2 d); the double sum runs over i < j once and is accumulated in long double.
/// @param points n * dims coordinates, point-major; @pre points.size() is a multiple of dims.
double l2_star_discrepancy(std::span<const double> points, uint32_t dims);

/// The exact star discrepancy D* = sup over a in [0,1]^2 of |#{x_i in [0, a)} / n - a_1 a_2| of
/// a 2D point set.  The supremum is reached at a corner of the grid spanned by the coordinates
/// and 1 (Niederreiter 1972): area minus the count of the open box, or the count of the closed box
/// minus area.  This evaluates every grid corner in O(n^2) with two y-sorted sweeps; ties in
/// either coordinate are handled exactly.
/// @param x, y the coordinates, the same length.
double star_discrepancy_2d(std::span<const double> x, std::span<const double> y);

} // namespace strata::quality

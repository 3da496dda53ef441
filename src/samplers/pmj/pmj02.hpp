// SPDX-License-Identifier: MIT
// The pmj02 sequence as a digital (0,2)-sequence: its generator matrices, from first principles.
#pragma once

#include <array>
#include <cstdint>

namespace strata::samplers::pmj {

/// The generator matrices of pmj02, column by column: columns[c][j] is the image of index bit j
/// in component c, digit r (weight 2^-(r+1)) at bit 31 - r.
///
/// Christensen, Kensler and Kilpatrick's pmj02 (EGSR 2018) places each new point in the
/// stratum opposite an earlier one; Helmer, Christensen and Kensler ("Stochastic Generation of
/// (t,s) Sample Sequences", EGSR 2021, supplemental) write that choice as "xor values" computed
/// from a pair of generator matrices: the unsigned Stirling numbers of the first kind modulo 2,
/// C_x[r][j] = c(j, r) and C_y[r][j] = c(j + 1, r + 1) (c(n, k) = c(n-1, k-1) + (n-1) c(n-1, k),
/// c(0, 0) = 1).  Generating a sequence stochastically from its xor values, with a uniform
/// choice inside each stratum, gives the same distribution as Owen-scrambling the digital
/// sequence of those matrices (their Section 4.7; in base 2 there is only one swap), so strata
/// evaluates pmj02 point by point as that scrambled digital sequence: any sample of any pixel
/// alone, with no stored pattern.  Both matrices are upper triangular with a unit diagonal, and
/// together they make a (0,2)-sequence: every aligned block of 2^k points is a (0,k,2)-net
/// (tests/test_pmj.cpp checks it against the definition).
struct pmj02_matrices {
    std::array<std::array<uint32_t, 32>, 2> columns{};
    constexpr pmj02_matrices() {
        // Unsigned Stirling numbers of the first kind mod 2, rows k, columns n (k <= n <= 32).
        std::array<std::array<uint32_t, 33>, 33> c{};
        c[0][0] = 1;
        for (uint32_t n = 1; n <= 32; ++n)
            for (uint32_t k = 0; k <= n; ++k)
                c[k][n] = ((k > 0 ? c[k - 1][n - 1] : 0u) + (n - 1) * c[k][n - 1]) & 1u;
        for (uint32_t j = 0; j < 32; ++j)
            for (uint32_t r = 0; r < 32; ++r) {
                columns[0][j] |= c[r][j] << (31 - r);
                columns[1][j] |= c[r + 1][j + 1] << (31 - r);
            }
    }
};
inline constexpr pmj02_matrices pmj02{};

/// The unscrambled point of `index` in component c (0: x and 1D values, 1: y).
constexpr uint32_t pmj02_point(uint32_t index, uint32_t component) noexcept {
    uint32_t v = 0;
    for (uint32_t j = 0; index != 0; ++j, index >>= 1)
        if (index & 1u) v ^= pmj02.columns[component][j];
    return v;
}

} // namespace strata::samplers::pmj

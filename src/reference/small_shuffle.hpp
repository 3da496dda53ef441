// SPDX-License-Identifier: MIT
// Shuffles of at most 16 elements: a row of a fixed table of uniform random permutations, picked
// by the key's top byte (the specification the kernels reproduce).  zero-two shuffles its
// samples and array blocks with them, stratified and lhs their strata.
//
// Why a table.  A pixel shuffles its 16 samples once per dimension; the hash permutation
// (hash.hpp: permute) costs about 15 vector operations per evaluation, more than the rest of the
// sample, while a tabulated row is one load.  Where the shuffle's points are then scrambled by a
// random digital shift (XOR) or by Owen's scrambling, the XOR of the index by any constant is
// absorbed: the (0,2)-sequence's first 2^k points are linear over GF(2) in the index, so
// T(pi(s) xor c) = T(pi(s)) xor T(c), and a uniform random shift composed with a fixed one is
// again uniform.  The effective family of a 16-sample shuffle is thus 256 x 16 permutations,
// each row drawn uniformly from all 16! by Fisher-Yates (Knuth, TAOCP vol. 2, 3.4.2, algorithm
// P) from strata's hash.  tests/test_samplers.cpp checks that every slot goes everywhere equally
// often and that shuffled dimensions decorrelate as under the hash permutation.
#pragma once

#include "hash.hpp"
#include "purposes.hpp"

#include <cstdint>

namespace strata::reference {

/// slot[n][row][i]: the element that slot i of row `row` takes, for 1 <= n <= 16.
struct small_shuffle_table {
    uint8_t slot[small_shuffle_limit + 1][small_shuffle_rows][small_shuffle_limit];
};

constexpr small_shuffle_table make_small_shuffle_table() {
    small_shuffle_table t{};
    for (uint32_t n = 1; n <= small_shuffle_limit; ++n) {
        for (uint32_t row = 0; row < small_shuffle_rows; ++row) {
            uint8_t* p = t.slot[n][row];
            for (uint32_t i = 0; i < n; ++i)
                p[i] = static_cast<uint8_t>(i);
            const uint32_t key = absorb(absorb(purpose_small_shuffles, n), row);
            for (uint32_t i = n - 1; i > 0; --i) { // Fisher-Yates, from the top
                const uint32_t j = reduce(absorb(key, i), i + 1);
                const uint8_t swap = p[i];
                p[i] = p[j];
                p[j] = swap;
            }
        }
    }
    return t;
}

inline constexpr small_shuffle_table small_shuffles = make_small_shuffle_table();

/// Whether shuffles of n elements use the table: 1 <= n <= 16.
constexpr bool is_small_shuffle(uint32_t n) noexcept {
    return n >= 1 && n <= small_shuffle_limit;
}

/// The table row a shuffle's key picks: its top byte.
constexpr uint32_t small_shuffle_row(uint32_t key) noexcept {
    return key >> 24;
}

/// A path draw's shuffle offset in [0, n), n <= 16, from an odd multiple of its key: the product's
/// top 28 bits times n, shifted back (fits 32 bits; the bias of the reduction is below n / 2^28).
constexpr uint32_t path_shuffle_offset(uint32_t key, uint32_t multiplier, uint32_t n) noexcept {
    return (((key * multiplier) >> 4) * n) >> 28;
}

/// The shuffle of the n <= 16 strata of a path draw of stratified or lhs (component c's):
///   pi(s) = P[(P[(s + a) mod n] + b) mod n],
/// P row 0 of the small shuffles of n (a fixed uniform random permutation), a and b the offsets
/// of path_shuffle_multiplier[2c] and [2c + 1].  Why not a table row as in films: a ray batch
/// derives a draw's keys per value, not once per pixel, and a row picked per lane is a gather;
/// here the cost is two in-register lookups and no hash beyond the dimension key.  Every slot's
/// stratum is uniform over the keys (either offset alone makes it so), so the estimator stays
/// unbiased; the family holds n^2 permutations (256 for n = 16, as many as the table's rows),
/// whose pairings of strata across draws P makes nonlinear.  tests/test_draws.cpp checks the
/// strata per pixel, the uniformity over pixels and the independence across draws.
constexpr uint32_t path_shuffle(uint32_t index, uint32_t n, uint32_t key, uint32_t c) noexcept {
    const uint8_t* p = small_shuffles.slot[n][0];
    const uint32_t a = path_shuffle_offset(key, path_shuffle_multiplier[2 * c], n);
    const uint32_t b = path_shuffle_offset(key, path_shuffle_multiplier[2 * c + 1], n);
    return p[(p[(index + a) % n] + b) % n];
}

/// The cyclic rotation a key applies to its row's slots in balanced_shuffle: its low 24 bits
/// (the row takes the top 8) times n, shifted back.  Each rotation has probability within 2^-24
/// of 1/n.
constexpr uint32_t small_shuffle_rotation(uint32_t key, uint32_t n) noexcept {
    return ((key & 0xffffffu) * n) >> 24;
}

/// shuffle() for samples that nothing scrambles afterwards (stratified and lhs strata):
/// row[(index + r) mod n], r = small_shuffle_rotation(key, n).  A table row alone is not uniform
/// per slot: 256 rows drawn from n! put a slot in a given stratum Binomial(256, 1/n) times,
/// 16 +- 3.9 for n = 16, which would skew how two dimensions pair their strata.
/// Under a uniform rotation of its slots every row sends each slot to each of its strata with
/// probability within 2^-24 of 1/n, so a pixel's estimator (1/N) sum f(x_s) has the integral as
/// its mean (to 2^-24 of sup |f|), and two dimensions with independent keys pair their strata
/// uniformly in expectation (tests/test_statistics.cpp).  The family is still 256 n
/// permutations, not n!; no estimator that sums over samples can tell, since its mean depends
/// on each slot's marginal alone.  The kernels read rows stored twice in a row, so a rotated
/// row is one unaligned load (kernel_builder::doubled_small_shuffle_slots).
/// @pre index < n.
constexpr uint32_t balanced_shuffle(uint32_t index, uint32_t n, uint32_t key) noexcept {
    if (!is_small_shuffle(n)) return permute(index, n, key);
    const uint32_t slot = index + small_shuffle_rotation(key, n);
    return small_shuffles.slot[n][small_shuffle_row(key)][slot >= n ? slot - n : slot];
}

/// Element `index` of the shuffle of n elements chosen by `key`: a table row for small n, the
/// hash permutation otherwise.  Its users scramble the shuffled points by a uniform digital
/// shift or Owen scrambling, which makes each sample uniform whatever the row (see the top of
/// this file); stratified and lhs take balanced_shuffle.  @pre index < n.
constexpr uint32_t shuffle(uint32_t index, uint32_t n, uint32_t key) noexcept {
    if (is_small_shuffle(n)) return small_shuffles.slot[n][small_shuffle_row(key)][index];
    return permute(index, n, key);
}

} // namespace strata::reference

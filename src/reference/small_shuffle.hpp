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

/// Element `index` of the shuffle of n elements chosen by `key`: a table row for small n, the
/// hash permutation otherwise.  @pre index < n.
constexpr uint32_t shuffle(uint32_t index, uint32_t n, uint32_t key) noexcept {
    if (is_small_shuffle(n)) return small_shuffles.slot[n][small_shuffle_row(key)][index];
    return permute(index, n, key);
}

} // namespace strata::reference

// SPDX-License-Identifier: MIT
// Counter-based hashing and the hash permutation behind every shuffle.
#include "reference/hash.hpp"
#include "reference/small_shuffle.hpp"
#include "strata/sequences.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace {

using strata::reference::absorb;
using strata::reference::mix32;
using strata::reference::permute;

TEST(Permute, IsABijectionForEverySize) {
    for (uint32_t n = 1; n <= 600; ++n) {
        for (uint32_t key = 0; key < 12; ++key) {
            std::vector<int> hits(n, 0);
            for (uint32_t i = 0; i < n; ++i) {
                const uint32_t p = permute(i, n, mix32(key * 977 + n));
                ASSERT_LT(p, n);
                ASSERT_EQ(++hits[p], 1) << "n=" << n << " key=" << key;
            }
        }
    }
    for (uint32_t n : {65537u, 1u << 20, (1u << 20) + 1}) {
        std::vector<bool> hit(n, false);
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t p = permute(i, n, 0xabcdef01u);
            ASSERT_LT(p, n);
            ASSERT_FALSE(hit[p]) << n;
            hit[p] = true;
        }
    }
}

TEST(Permute, KeysChooseDifferentPermutations) {
    // Over many keys, where element 0 lands is close to uniform (chi-square, 15 degrees of
    // freedom; 60 is far beyond the 0.9999 quantile of 44.3), and almost no key gives identity.
    const uint32_t n = 16, keys = 16000;
    std::vector<double> count(n, 0);
    int identities = 0;
    for (uint32_t k = 0; k < keys; ++k) {
        const uint32_t key = mix32(k + 1);
        count[permute(0, n, key)] += 1;
        bool identity = true;
        for (uint32_t i = 0; i < n; ++i)
            identity = identity && permute(i, n, key) == i;
        identities += identity;
    }
    double chi2 = 0;
    for (double c : count)
        chi2 += (c - keys / n) * (c - keys / n) / (keys / n);
    EXPECT_LT(chi2, 60.0);
    EXPECT_LT(identities, 4);
}

TEST(Permute, SingleElement) {
    EXPECT_EQ(permute(0, 1, 123), 0u);
    std::vector<int> seen(2, 0);
    for (uint32_t k = 0; k < 100; ++k)
        seen[permute(0, 2, mix32(k))]++;
    EXPECT_GT(seen[0], 20);
    EXPECT_GT(seen[1], 20);
}

TEST(SmallShuffle, RowsArePermutations) {
    using strata::reference::shuffle;
    for (uint32_t n = 1; n <= 16; ++n)
        for (uint32_t row = 0; row < 256; ++row) {
            std::vector<int> hits(n, 0);
            for (uint32_t i = 0; i < n; ++i) {
                const uint32_t p = shuffle(i, n, row << 24);
                ASSERT_LT(p, n);
                ASSERT_EQ(++hits[p], 1) << "n=" << n << " row=" << row;
            }
        }
    // Past 16 elements the hash permutation serves.
    for (uint32_t n : {17u, 32u, 100u})
        for (uint32_t i = 0; i < n; ++i)
            EXPECT_EQ(shuffle(i, n, 0x1234u), permute(i, n, 0x1234u));
}

TEST(SmallShuffle, EverySlotGoesEverywhereEquallyOften) {
    // Over the 256 rows, slot i takes element j about 256 / n times: a chi-square test of the
    // n x n table (n - 1)^2 degrees of freedom, bounded at k + 6 sqrt(2k).
    for (uint32_t n : {3u, 4u, 7u, 8u, 12u, 16u}) {
        std::vector<uint32_t> count(n * n, 0);
        for (uint32_t row = 0; row < 256; ++row)
            for (uint32_t i = 0; i < n; ++i)
                ++count[i * n + strata::reference::shuffle(i, n, row << 24)];
        const double expected = 256.0 / n, k = (n - 1.0) * (n - 1.0);
        double chi2 = 0;
        for (uint32_t c : count)
            chi2 += (c - expected) * (c - expected) / expected;
        EXPECT_LT(chi2, k + 6 * std::sqrt(2 * k)) << "n=" << n;
        EXPECT_GT(chi2, k - 6 * std::sqrt(2 * k)) << "n=" << n << ": too even to be random";
    }
}

TEST(SmallShuffle, DecorrelatesLikeUniformPermutations) {
    // Two shuffled copies of the first 16 van der Corput points, as zero-two pairs the image with
    // another dimension: the mean |correlation| over 20000 keys under the table's shuffles and
    // under uniform random permutations (Fisher-Yates driven by std::mt19937, independent of
    // strata's hash).  A table of 256 uniform rows has a mean within about 4.5 % (one standard
    // deviation) of the uniform one; the bound is 12 %.  Measured: 0.200 against 0.208; the hash
    // permutation of 16 elements gives 0.238, farther from uniform than the table.
    constexpr uint32_t keys = 20000, n = 16;
    auto abs_r = [](const uint32_t* order) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        for (uint32_t s = 0; s < n; ++s) {
            const double a = strata::van_der_corput32(s) * 0x1p-32;
            const double b = strata::van_der_corput32(order[s]) * 0x1p-32;
            sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
        }
        const double cov = sxy / n - sx * sy / n / n;
        return std::abs(cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n)));
    };
    double table = 0, uniform = 0;
    std::mt19937 rng(12345);
    for (uint32_t key = 0; key < keys; ++key) {
        uint32_t order[n];
        for (uint32_t s = 0; s < n; ++s)
            order[s] = strata::reference::shuffle(s, n, absorb(key, 7));
        table += abs_r(order) / keys;
        std::iota(order, order + n, 0u);
        for (uint32_t i = n - 1; i > 0; --i)
            std::swap(order[i], order[std::uniform_int_distribution<uint32_t>(0, i)(rng)]);
        uniform += abs_r(order) / keys;
    }
    EXPECT_NEAR(table / uniform, 1.0, 0.12) << table << " vs " << uniform;
}

TEST(Hash, AbsorbSeparatesTuples) {
    // Swapping two words, or a zero word, changes the key.
    EXPECT_NE(absorb(absorb(1, 2), 3), absorb(absorb(1, 3), 2));
    EXPECT_NE(absorb(5, 0), mix32(5));
    EXPECT_NE(absorb(0, 0), 0u);
    // Bijective in the key for a fixed word: distinct keys stay distinct.
    std::vector<uint32_t> out;
    for (uint32_t k = 0; k < 1u << 16; ++k)
        out.push_back(absorb(k, 42));
    std::sort(out.begin(), out.end());
    EXPECT_EQ(std::adjacent_find(out.begin(), out.end()), out.end());
}

TEST(Hash, Avalanche) {
    // Flipping one input bit flips about half the output bits of mix32.
    double total = 0;
    int trials = 0;
    for (uint32_t x = 1; x < 4000; ++x)
        for (int bit = 0; bit < 32; ++bit, ++trials)
            total += __builtin_popcount(mix32(x) ^ mix32(x ^ (1u << bit)));
    EXPECT_NEAR(total / trials, 16.0, 0.3);
}

} // namespace

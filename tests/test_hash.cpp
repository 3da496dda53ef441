// SPDX-License-Identifier: MIT
// Counter-based hashing and the hash permutation behind every shuffle.
#include "reference/hash.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

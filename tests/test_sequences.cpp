// SPDX-License-Identifier: MIT
// Base-2 sequences: bit reversal, van der Corput, the Sobol' second dimension, (0,2)-nets.
#include "strata/convert.hpp"
#include "strata/sequences.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

uint32_t reverse_by_bit_loop(uint32_t v) {
    uint32_t r = 0;
    for (int i = 0; i < 32; ++i)
        r |= ((v >> i) & 1u) << (31 - i);
    return r;
}

TEST(BitReversal, MatchesBitLoopAndIsAnInvolution) {
    std::mt19937_64 rng(1);
    for (int i = 0; i < 100000; ++i) {
        const auto v = static_cast<uint32_t>(rng());
        ASSERT_EQ(strata::reverse_bits32(v), reverse_by_bit_loop(v));
        ASSERT_EQ(strata::reverse_bits32(strata::reverse_bits32(v)), v);
        const uint64_t w = rng();
        ASSERT_EQ(strata::reverse_bits64(strata::reverse_bits64(w)), w);
        ASSERT_EQ(strata::reverse_bits64(w) >> 32, reverse_by_bit_loop(static_cast<uint32_t>(w)));
    }
    EXPECT_EQ(strata::reverse_bits64(1), uint64_t{1} << 63);
}

TEST(VanDerCorput, ExactDyadicValues) {
    // 0.1, 0.01, 0.11, 0.001, ... in binary: n-th value is n with its bits mirrored.
    const double expected[16] = {0,      0.5,    0.25,   0.75,   0.125,  0.625,  0.375,  0.875,
                                 0.0625, 0.5625, 0.3125, 0.8125, 0.1875, 0.6875, 0.4375, 0.9375};
    for (uint32_t n = 0; n < 16; ++n) {
        EXPECT_EQ(strata::to_unit_float(strata::van_der_corput32(n)), expected[n]);
        EXPECT_EQ(strata::to_unit_double(strata::van_der_corput64(n)), expected[n]);
    }
    EXPECT_EQ(strata::van_der_corput32(5, 0xFFFFFFFFu), ~0xA0000000u);
}

TEST(VanDerCorput, SixtyFourBitExtendsThirtyTwo) {
    std::mt19937_64 rng(2);
    for (int i = 0; i < 10000; ++i) {
        const auto n = static_cast<uint32_t>(rng());
        const auto s = static_cast<uint32_t>(rng());
        ASSERT_EQ(strata::van_der_corput64(n, s) >> 32, strata::van_der_corput32(n, s));
    }
    // Past 2^32 the 64-bit form keeps going: 2^32 maps to 2^-33.
    EXPECT_EQ(strata::van_der_corput64(uint64_t{1} << 32), uint64_t{1} << 31);
}

TEST(Sobol2, GeneratorColumnsArePascalMod2) {
    // Column k is the image of 2^k; it must equal binomial(k, i) mod 2 in bit 31 - i (Lucas:
    // C(k, i) is odd iff i is a submask of k).
    for (uint32_t k = 0; k < 32; ++k) {
        uint32_t pascal = 0;
        for (uint32_t i = 0; i < 32; ++i)
            if ((i & k) == i) pascal |= 1u << (31 - i);
        EXPECT_EQ(strata::sobol2_32(1u << k), pascal) << "column " << k;
    }
}

TEST(Sobol2, FirstSixteenValues) {
    const uint32_t expected[16] = {0x00000000, 0x80000000, 0xc0000000, 0x40000000,
                                   0xa0000000, 0x20000000, 0x60000000, 0xe0000000,
                                   0xf0000000, 0x70000000, 0x30000000, 0xb0000000,
                                   0x50000000, 0xd0000000, 0x90000000, 0x10000000};
    for (uint32_t n = 0; n < 16; ++n)
        EXPECT_EQ(strata::sobol2_32(n), expected[n]) << n;
}

TEST(Sobol2, LinearOverGF2) {
    std::mt19937 rng(3);
    for (int i = 0; i < 10000; ++i) {
        const auto a = static_cast<uint32_t>(rng()), b = static_cast<uint32_t>(rng());
        ASSERT_EQ(strata::sobol2_32(a ^ b), strata::sobol2_32(a) ^ strata::sobol2_32(b));
        ASSERT_EQ(strata::sobol2_64(a, b) >> 32, strata::sobol2_32(a, b));
    }
}

// Each elementary interval [i 2^-a, (i+1) 2^-a) x [j 2^-(m-a), (j+1) 2^-(m-a)) holds exactly one
// of the 2^m points.
uint64_t top_bits(uint64_t v, int k, int bits) {
    return k == 0 ? 0 : v >> (bits - k);
}

bool is_zero_m_two_net(const std::vector<std::pair<uint64_t, uint64_t>>& points, int m, int bits) {
    for (int a = 0; a <= m; ++a) {
        std::vector<int> count(size_t{1} << m, 0);
        for (const auto& [x, y] : points) {
            const uint64_t cell = (top_bits(x, a, bits) << (m - a)) | top_bits(y, m - a, bits);
            if (++count[cell] > 1) return false;
        }
    }
    return true;
}

TEST(ZeroTwoSequence, ElementaryIntervals) {
    std::mt19937 rng(4);
    for (int m = 0; m <= 12; ++m) {
        const uint32_t n = 1u << m;
        for (int trial = 0; trial < 4; ++trial) {
            const uint32_t sx = trial ? static_cast<uint32_t>(rng()) : 0;
            const uint32_t sy = trial ? static_cast<uint32_t>(rng()) : 0;
            // Any aligned block of 2^m consecutive indices, scrambled or not.
            const uint32_t block = trial == 3 ? (static_cast<uint32_t>(rng()) >> m) << m : 0;
            std::vector<std::pair<uint64_t, uint64_t>> pts;
            for (uint32_t i = 0; i < n; ++i)
                pts.emplace_back(strata::van_der_corput32(block + i, sx),
                                 strata::sobol2_32(block + i, sy));
            EXPECT_TRUE(is_zero_m_two_net(pts, m, 32)) << "m=" << m << " trial " << trial;
        }
    }
}

TEST(ZeroTwoSequence, ElementaryIntervalsBeyond32BitIndices) {
    const uint64_t block = (uint64_t{0x1234567} << 40);
    for (int m : {4, 8, 10}) {
        std::vector<std::pair<uint64_t, uint64_t>> pts;
        for (uint64_t i = 0; i < (uint64_t{1} << m); ++i)
            pts.emplace_back(strata::van_der_corput64(block + i), strata::sobol2_64(block + i));
        EXPECT_TRUE(is_zero_m_two_net(pts, m, 64)) << m;
    }
}

TEST(ZeroTwoSequence, NetCheckDetectsBrokenSets) {
    // The oracle itself must be able to fail: pairing vdc with vdc is not a net.
    std::vector<std::pair<uint64_t, uint64_t>> pts;
    for (uint32_t i = 0; i < 16; ++i)
        pts.emplace_back(strata::van_der_corput32(i), strata::van_der_corput32(i));
    EXPECT_FALSE(is_zero_m_two_net(pts, 4, 32));
}

TEST(Primes, TableIsThePrimes) {
    EXPECT_EQ(strata::prime(0), 2u);
    EXPECT_EQ(strata::prime(1), 3u);
    EXPECT_EQ(strata::prime(9), 29u);
    EXPECT_EQ(strata::prime(999), 7919u);  // the 1000th prime
    EXPECT_EQ(strata::prime(1023), 8161u); // the 1024th prime
    EXPECT_GE(strata::prime_count(), 12251u);
    for (uint32_t i = 1; i < strata::prime_count(); ++i) {
        const uint32_t p = strata::prime(i);
        ASSERT_GT(p, strata::prime(i - 1));
        for (uint32_t d = 2; d * d <= p; ++d)
            ASSERT_NE(p % d, 0u) << p;
    }
}

} // namespace

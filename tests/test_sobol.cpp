// SPDX-License-Identifier: MIT
// Sobol' in 1024 dimensions: the committed table against the direction-number recurrence, the
// first two dimensions against van der Corput and sobol2, the (0,1)-sequence property of every
// dimension, nets of the first two, and what makes the Owen scramblers Owen scramblers.
#include "reference/sobol.hpp"
#include "strata/sequences.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>
#include <vector>

namespace {

using namespace strata;

// The recurrence of Bratley and Fox (1988) for Joe and Kuo's polynomials, written anew here from
// the definition: for x^s + a_1 x^(s-1) + ... + a_(s-1) x + 1,
//   m_k = 2 a_1 m_(k-1) ^ 4 a_2 m_(k-2) ^ ... ^ 2^(s-1) a_(s-1) m_(k-s+1) ^ 2^s m_(k-s) ^ m_(k-s).
std::vector<uint64_t> direction_integers(uint32_t poly, const uint32_t* initial) {
    std::vector<uint64_t> m;
    if (poly == 1) return std::vector<uint64_t>(52, 1); // van der Corput
    const int s = 31 - __builtin_clz(poly);
    for (int k = 0; k < s; ++k)
        m.push_back(initial[k]);
    for (int k = s; k < 52; ++k) {
        uint64_t v = m[k - s] ^ (m[k - s] << s);
        for (int i = 1; i < s; ++i)
            if ((poly >> (s - i)) & 1u) v ^= m[k - i] << i;
        m.push_back(v);
    }
    return m;
}

TEST(Sobol, TableFollowsTheDirectionNumberRecurrence) {
    // Guard: tools/gen_sobol_matrices.py and its provenance (Joe & Kuo new-joe-kuo-6.21201).
    for (uint32_t d = 0; d < sobol_dimensions; ++d) {
        const std::vector<uint64_t> m =
            direction_integers(reference::sobol_polynomials[d], reference::sobol_initial[d]);
        for (int k = 0; k < 52; ++k) {
            // m_k is odd and below 2^k: a direction number V_k = m_k / 2^k in (0, 1).
            ASSERT_EQ(m[k] & 1u, 1u) << d << " " << k;
            ASSERT_LT(m[k], uint64_t{1} << (k + 1)) << d << " " << k;
            const uint32_t column = k <= 31 ? static_cast<uint32_t>(m[k] << (31 - k))
                                            : static_cast<uint32_t>(m[k] >> (k - 31));
            ASSERT_EQ(reference::sobol_matrices[d][k], column)
                << "dimension " << d << " column " << k;
        }
    }
    // Joe and Kuo's first polynomials: x + 1, x^2 + x + 1, x^3 + x + 1, x^3 + x^2 + 1.
    EXPECT_EQ(reference::sobol_polynomials[1], 3u);
    EXPECT_EQ(reference::sobol_polynomials[2], 7u);
    EXPECT_EQ(reference::sobol_polynomials[3], 11u);
    EXPECT_EQ(reference::sobol_polynomials[4], 13u);
}

TEST(Sobol, FirstTwoDimensionsAreVanDerCorputAndSobol2) {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 20000; ++i) {
        const uint64_t index = i < 10000 ? static_cast<uint64_t>(i) : rng() >> 12; // below 2^52
        EXPECT_EQ(sobol32(index, 0), static_cast<uint32_t>(van_der_corput64(index) >> 32)) << index;
        EXPECT_EQ(sobol32(index, 1), static_cast<uint32_t>(sobol2_64(index) >> 32)) << index;
    }
}

TEST(Sobol, EveryDimensionIsStratifiedInEveryAlignedBlock) {
    // Each dimension is a (0,1)-sequence: every aligned block of 2^m consecutive points puts one
    // point in each interval [k 2^-m, (k+1) 2^-m).
    for (uint32_t d = 0; d < sobol_dimensions; ++d)
        for (uint64_t block : {uint64_t{0}, uint64_t{12345}, (uint64_t{1} << 40) / 1024}) {
            constexpr int m = 10;
            std::vector<bool> seen(1u << m, false);
            for (uint64_t i = 0; i < (uint64_t{1} << m); ++i) {
                const uint32_t cell = sobol32((block << m) + i, d) >> (32 - m);
                ASSERT_FALSE(seen[cell]) << "dimension " << d << " block " << block;
                seen[cell] = true;
            }
        }
}

/// Whether the 2^m points (x[i], y[i]) have one point in every elementary interval of area 2^-m.
bool is_net(const std::vector<uint32_t>& x, const std::vector<uint32_t>& y, int m) {
    for (int a = 0; a <= m; ++a) {
        std::vector<bool> seen(size_t{1} << m, false);
        for (size_t i = 0; i < x.size(); ++i) {
            const uint32_t cx = a == 0 ? 0 : x[i] >> (32 - a);
            const uint32_t cy = a == m ? 0 : y[i] >> (32 - (m - a));
            const size_t cell = (size_t{cx} << (m - a)) | cy;
            if (seen[cell]) return false;
            seen[cell] = true;
        }
    }
    return true;
}

TEST(Sobol, OwenScramblingKeepsTheFirstTwoDimensionsNets) {
    // Owen scrambling (full and hash-based) permutes elementary intervals among themselves, so the
    // (0,m,2)-nets of dimensions 0 and 1 stay nets; the XOR shift too.
    constexpr int m = 10;
    for (sobol_scramble mode :
         {sobol_scramble::xor_shift, sobol_scramble::fast_owen, sobol_scramble::owen})
        for (uint32_t seed : {1u, 0x9e3779b9u, 0xdeadbeefu}) {
            std::vector<uint32_t> x, y;
            for (uint64_t i = 0; i < (uint64_t{1} << m); ++i) {
                x.push_back(sobol32(i, 0, mode, seed));
                y.push_back(sobol32(i, 1, mode, seed ^ 0x5bd1e995u));
            }
            EXPECT_TRUE(is_net(x, y, m)) << static_cast<int>(mode) << " seed " << seed;
            EXPECT_NE(x, [&] {
                std::vector<uint32_t> raw;
                for (uint64_t i = 0; i < (uint64_t{1} << m); ++i)
                    raw.push_back(sobol32(i, 0));
                return raw;
            }()) << "a scramble that changes nothing";
        }
}

TEST(Sobol, OwenScramblesAreNestedBitPermutations) {
    // What makes a scramble Owen's: bit b of the result depends only on bits b and above of the
    // value, and flipping bit b of the value flips bit b of the result.  So two values that share
    // their top k bits map to values that share their top k bits, and differ at bit k if they did.
    std::mt19937 rng(11);
    for (sobol_scramble mode : {sobol_scramble::fast_owen, sobol_scramble::owen})
        for (int trial = 0; trial < 2000; ++trial) {
            const uint32_t seed = rng(), a = rng();
            const int k = static_cast<int>(rng() % 32);
            const uint32_t b =
                a ^ (1u << (31 - k)) ^ (k < 31 ? (rng() & ((1u << (31 - k)) - 1)) : 0);
            const uint32_t sa = mode == sobol_scramble::owen ? reference::owen{seed}(a)
                                                             : reference::fast_owen{seed}(a);
            const uint32_t sb = mode == sobol_scramble::owen ? reference::owen{seed}(b)
                                                             : reference::fast_owen{seed}(b);
            const uint32_t top = k == 0 ? 0u : ~0u << (32 - k);
            ASSERT_EQ(sa & top, sb & top) << "bits above " << k << " must agree";
            ASSERT_NE((sa >> (31 - k)) & 1u, (sb >> (31 - k)) & 1u)
                << "bit " << k << " must differ";
        }
    // The XOR shift is the scramble whose flips depend on nothing.
    EXPECT_EQ(sobol32(5, 7, sobol_scramble::xor_shift, 0x12345678u), sobol32(5, 7) ^ 0x12345678u);
}

TEST(Sobol, RefusesWhatTheTableCannotServe) {
    EXPECT_NO_THROW(sobol32(sobol_index_limit - 1, sobol_dimensions - 1, sobol_scramble::owen, 3));
    EXPECT_THROW(sobol32(0, sobol_dimensions), std::invalid_argument);
    EXPECT_THROW(sobol32(sobol_index_limit, 0), std::invalid_argument);
    EXPECT_THROW(sobol32(0, 0, static_cast<sobol_scramble>(9)), std::invalid_argument);
}

} // namespace

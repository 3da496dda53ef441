// SPDX-License-Identifier: MIT
// The halton family's affine digit scramble (src/reference/affine_digit_scramble.hpp) against
// exact rational arithmetic (GMP), and the properties its rationale claims: maps uniform over the
// affine group, pairs of digits sent like a uniform permutation's, the variance of a uniform
// permutation scramble.
#include "reference/affine_digit_scramble.hpp"
#include "reference/hash.hpp"
#include "strata/sequences.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace {

using namespace strata;
using reference::affine_digit_map_of;
using reference::affine_scramble_digits;
using reference::affine_scrambled_fixed32;
using reference::offset_digits_scrambled_fixed32;

/// floor(2^32 * sum_{k < m} pi_k(e_k) b^-(k+1)) in exact rationals.
uint64_t exact_floor(uint32_t base, digit_fold fold, uint32_t key, uint64_t index, uint32_t m) {
    mpq_class x = 0;
    mpz_class weight = 1;
    for (uint32_t k = 0; k < m; ++k) {
        uint64_t e = index % base;
        index /= base;
        if (fold == digit_fold::zaremba) e = (e + k) % base;
        const reference::affine_digit_map map = affine_digit_map_of(key, k, base);
        weight *= base;
        x += mpq_class(
            mpz_class(static_cast<unsigned long>((map.multiplier * e + map.offset) % base)),
            weight);
    }
    x *= mpz_class(1) << 32;
    const mpz_class floor = x.get_num() / x.get_den();
    return floor.get_ui();
}

const uint32_t bases[] = {2, 3, 5, 7, 11, 13, 31, 251, 1021, 65521, 65537, 131071};

TEST(AffineScramble, KeepsTheDigitsOfWeightDownTo2To32) {
    for (uint32_t base : bases) {
        const uint32_t d = affine_scramble_digits(base);
        EXPECT_GE(std::pow(static_cast<long double>(base), d), 0x1p32L) << base;
        EXPECT_LT(std::pow(static_cast<long double>(base), d - 1), 0x1p32L) << base;
    }
    EXPECT_EQ(affine_scramble_digits(2), 32u);
    EXPECT_EQ(affine_scramble_digits(3), 21u); // 3^20 < 2^32 <= 3^21
}

TEST(AffineScramble, EqualsTheExactFloorOfItsDigits) {
    for (uint32_t base : bases)
        for (digit_fold fold : {digit_fold::none, digit_fold::zaremba})
            for (uint32_t key : {0u, 1u, 0x9e3779b9u, 0xffffffffu})
                for (uint64_t index :
                     {uint64_t{0}, uint64_t{1}, uint64_t{base - 1}, uint64_t{base} * base + 7,
                      uint64_t{123456789}, uint64_t{0xffffffffu}}) {
                    const uint32_t d = affine_scramble_digits(base);
                    ASSERT_EQ(affine_scrambled_fixed32(base, fold, key, index),
                              exact_floor(base, fold, key, index, d))
                        << "base " << base << " key " << key << " index " << index;
                }
}

TEST(AffineScramble, WithinOneUnitOfTheInfiniteScramble) {
    // The digits dropped past D(b) (the permuted zeros) weigh less than b^-D <= 2^-32 together,
    // so the infinite scramble's floor is the value or one more.  40 more digits bound it.
    for (uint32_t base : bases)
        for (uint32_t key = 0; key < 64; ++key) {
            const uint64_t index = reference::absorb(key, 5) % 100000;
            const uint32_t d = affine_scramble_digits(base);
            const uint32_t v = affine_scrambled_fixed32(base, digit_fold::none, key, index);
            const uint64_t deeper = exact_floor(base, digit_fold::none, key, index, d + 40);
            EXPECT_TRUE(deeper == v || deeper == uint64_t{v} + 1) << base << " " << key;
        }
}

TEST(AffineScramble, DigitMapsAreUniformOverTheAffineGroup) {
    // Every (a, c) with a in [1, b) and c in [0, b) about equally often over keys and positions:
    // a chi-square test against the b (b - 1) equally likely maps.
    for (uint32_t base : {2u, 3u, 5u, 7u, 13u}) {
        const uint32_t cells = base * (base - 1), draws = 2000 * cells;
        std::vector<uint32_t> count(cells, 0);
        for (uint32_t i = 0; i < draws; ++i) {
            const auto map = affine_digit_map_of(reference::absorb(0x5eedu, i / 8), i % 8, base);
            ASSERT_GE(map.multiplier, 1u);
            ASSERT_LT(map.multiplier, base);
            ASSERT_LT(map.offset, base);
            ++count[(map.multiplier - 1) * base + map.offset];
        }
        double chi2 = 0;
        for (uint32_t n : count)
            chi2 += (n - 2000.0) * (n - 2000.0) / 2000.0;
        // The chi-square with k = cells - 1 degrees of freedom stays below k + 6 sqrt(2k) but in
        // a vanishing fraction of cases.
        const double k = cells - 1.0;
        EXPECT_LT(chi2, k + 6 * std::sqrt(2 * k) + 6) << "base " << base;
    }
}

TEST(AffineScramble, PairsOfDigitsGoWhereAUniformPermutationSendsThem) {
    // Sharp 2-transitivity, the reason the variance equals a uniform permutation's: distinct
    // digits land on each of the b (b - 1) ordered pairs of distinct digits equally often.
    for (uint32_t base : {3u, 5u, 7u}) {
        const uint32_t e0 = 1, e1 = base - 1, cells = base * (base - 1), draws = 2000 * cells;
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> count;
        for (uint32_t i = 0; i < draws; ++i) {
            const auto map = affine_digit_map_of(reference::absorb(0xbeefu, i), 3, base);
            const uint32_t p0 = (map.multiplier * e0 + map.offset) % base,
                           p1 = (map.multiplier * e1 + map.offset) % base;
            ASSERT_NE(p0, p1) << "a digit map must be a bijection";
            ++count[{p0, p1}];
        }
        ASSERT_EQ(count.size(), cells) << "base " << base;
        double chi2 = 0;
        for (const auto& [pair, n] : count)
            chi2 += (n - 2000.0) * (n - 2000.0) / 2000.0;
        const double k = cells - 1.0;
        EXPECT_LT(chi2, k + 6 * std::sqrt(2 * k) + 6) << "base " << base;
    }
}

/// The variance over `keys` keys (absorb(salt, i)) of the mean of f over the first `points`
/// values of `scrambled(key, i)`, as 32-bit fractions.
template <class F, class Scrambled>
double variance_over_keys(uint32_t keys, uint32_t points, uint32_t salt, F f, Scrambled scrambled) {
    double sum = 0, square = 0;
    for (uint32_t seed = 0; seed < keys; ++seed) {
        const uint32_t key = reference::absorb(salt, seed);
        double estimate = 0;
        for (uint32_t i = 0; i < points; ++i)
            estimate += f(scrambled(key, i) * 0x1p-32);
        estimate /= points;
        sum += estimate;
        square += estimate * estimate;
    }
    return square / keys - (sum / keys) * (sum / keys);
}

TEST(AffineScramble, VarianceEqualsTheUniformPermutationScrambles) {
    // The estimator's variance over seeds, affine against the hash-permutation scramble
    // (digit_scramble::permutation, close to uniform permutations), on a smooth integrand and a
    // discontinuous one, 20 points of base 3 and of base 5.  4000 seeds estimate each variance to
    // about 2.2 %; the two agree within 15 %.  A scramble that lost the stratification (a map
    // that is not a bijection, digits left unpermuted by position) moves the variance by far more.
    auto f_smooth = [](double x) { return std::exp(x) * std::sin(3 * x); };
    auto f_step = [](double x) { return x < 0.3 ? 1.0 : 0.0; };
    constexpr uint32_t seeds = 4000, points = 20;
    for (uint32_t base : {3u, 5u})
        for (int which = 0; which < 2; ++which) {
            auto f = [&](double x) { return which == 0 ? f_smooth(x) : f_step(x); };
            const double var_a = variance_over_keys(seeds, points, 0x1234u + base, f,
                                                    [&](uint32_t key, uint32_t i) {
                return affine_scrambled_fixed32(base, digit_fold::none, key, i);
            });
            const double var_p = variance_over_keys(seeds, points, 0x1234u + base, f,
                                                    [&](uint32_t key, uint32_t i) {
                return radical_inverse_fixed32(
                    {base, digit_fold::none, digit_scramble::permutation, key}, i);
            });
            EXPECT_NEAR(var_a / var_p, 1.0, 0.15)
                << "base " << base << (which == 0 ? " smooth" : " step") << ": " << var_a << " vs "
                << var_p;
        }
}

/// The offset-digit scramble's definition in exact rationals, over m >= the index's digits:
/// floor(2^32 (sum_{k<m} pi_k(e_k) b^-(k+1) + W - trunc_m(W))), W = w / 2^32, c_k digit k + 1
/// of W, a_k as the hashed scramble's.
uint64_t exact_offset_digits(uint32_t base, uint32_t key, uint64_t index, uint32_t m) {
    const uint32_t w = reference::absorb(key, reference::purpose_digit_offsets);
    const mpq_class word(mpz_class(static_cast<unsigned long>(w)), mpz_class(1) << 32);
    mpq_class x = word, scaled = word;
    mpz_class weight = 1;
    for (uint32_t k = 0; k < m; ++k) {
        const uint64_t e = index % base;
        index /= base;
        scaled *= base;
        const mpz_class c = scaled.get_num() / scaled.get_den(); // digit k of W
        scaled -= c;
        weight *= base;
        const uint64_t a = affine_digit_map_of(key, k, base).multiplier;
        const uint64_t image = (a * e + c.get_ui()) % base;
        x += mpq_class(mpz_class(static_cast<unsigned long>(image)) - c, weight);
    }
    x *= mpz_class(1) << 32;
    const mpz_class floor = x.get_num() / x.get_den();
    return floor.get_ui();
}

TEST(OffsetDigitScramble, EqualsTheExactFloorOfItsDigitsForEveryDigitCount) {
    // The value is the floor of the permuted digits plus the word's remaining digits, and the
    // same however many digits past the index's own are counted (a zero digit maps to the word's
    // digit), which is what lets the kernels stop at the film's sample digits.
    for (uint32_t base : {2u, 3u, 5u, 13u, 251u, 1021u, 65521u})
        for (uint32_t key : {0u, 1u, 0x9e3779b9u, 0xffffffffu})
            for (uint64_t index : {uint64_t{0}, uint64_t{1}, uint64_t{base - 1}, uint64_t{base},
                                   uint64_t{base} * base + 7, uint64_t{123456789}}) {
                uint32_t digits = 0;
                for (uint64_t i = index; i != 0; i /= base)
                    ++digits;
                const uint32_t v = offset_digits_scrambled_fixed32(base, key, index);
                for (uint32_t m = digits; m <= digits + 3; ++m)
                    ASSERT_EQ(v, exact_offset_digits(base, key, index, m))
                        << "base " << base << " key " << key << " index " << index << " m " << m;
            }
}

TEST(OffsetDigitScramble, VarianceEqualsTheHashedOffsets) {
    // Offsets from one word's digits are uniform and independent across digit positions as
    // hashed ones are (to b / 2^32), so the variance over keys matches the hashed scramble's.
    // Tolerance: each variance over 4000 keys has a relative standard error near sqrt(2 / 4000),
    // 2.2 %; their ratio about 3.2 %, so 15 % is more than 4 standard errors.
    constexpr uint32_t keys = 4000, points = 27;
    for (uint32_t base : {3u, 5u, 7u})
        for (int which = 0; which < 2; ++which) {
            auto f = [&](double x) {
                return which == 0 ? std::sin(6.283185307179586 * x) + x * x : (x < 0.3 ? 1.0 : 0.0);
            };
            const double var_o = variance_over_keys(keys, points, 0x4321u + base, f,
                                                    [&](uint32_t key, uint32_t i) {
                return offset_digits_scrambled_fixed32(base, key, i);
            });
            const double var_h = variance_over_keys(keys, points, 0x4321u + base, f,
                                                    [&](uint32_t key, uint32_t i) {
                return affine_scrambled_fixed32(base, digit_fold::none, key, i);
            });
            EXPECT_NEAR(var_o / var_h, 1.0, 0.15) << "base " << base << " integrand " << which;
        }
}

} // namespace

// SPDX-License-Identifier: MIT
// Radical inverse, folded radical inverse and digit scrambles against exact rational arithmetic
// (GMP), for bases up to beyond the 1024th prime and indices up to 2^64 - 1.
#include "strata/sequences.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace {

mpz_class from_u64(uint64_t v) {
    mpz_class z = static_cast<unsigned long>(v >> 32);
    z <<= 32;
    z += static_cast<unsigned long>(v & 0xffffffffu);
    return z;
}

std::vector<uint32_t> digits_of(uint64_t n, uint32_t b) {
    std::vector<uint32_t> d;
    for (; n != 0; n /= b)
        d.push_back(static_cast<uint32_t>(n % b));
    return d;
}

/// Exact Phi_b(n) = sum d_k b^-(k+1).
mpq_class exact_radical_inverse(uint32_t b, uint64_t n) {
    mpz_class numerator = 0, denominator = 1;
    for (uint32_t d : digits_of(n, b)) {
        numerator = numerator * b + d;
        denominator *= b;
    }
    mpq_class q(numerator, denominator);
    q.canonicalize();
    return q;
}

/// The b-digit number whose digits, most significant first, are 0, 1, ..., b - 1, by summing
/// its digits (the slow definition, to check the closed form below).
mpz_class ascending_digits_by_sum(uint32_t b) {
    mpz_class s = 0;
    for (uint32_t j = 0; j < b; ++j)
        s = s * b + j;
    return s;
}

/// The same in closed form: sum_j j b^(b-1-j) = (b^b - 1) - b (1 + (b - 2) b^b) / (b - 1)^2 (the
/// arithmetico-geometric sum), fast enough for every base of the 1024 first primes.
mpz_class ascending_digits(uint32_t b) {
    mpz_class bb;
    mpz_ui_pow_ui(bb.get_mpz_t(), b, b);
    const mpz_class t = mpz_class(b) * (1 + mpz_class(b - 2) * bb);
    const mpz_class d = mpz_class(b - 1) * (b - 1);
    return bb - 1 - t / d;
}

/// Exact folded radical inverse: digits (d_k + k) mod b for k < K (K digits of n), then the pure
/// fold k mod b forever, which repeats with period b: a tail of value P / (b^b - 1) * b^-K, where
/// the period P has digits K mod b, K + 1 mod b, ...: the ascending digits rotated left by
/// K mod b places, which is multiplication by b^(K mod b) modulo b^b - 1.
mpq_class exact_folded(uint32_t b, uint64_t n) {
    const std::vector<uint32_t> d = digits_of(n, b);
    const auto K = static_cast<uint32_t>(d.size());
    mpz_class head = 0, scale = 1;
    for (uint32_t k = 0; k < K; ++k) {
        head = head * b + (d[k] + k) % b;
        scale *= b;
    }
    mpz_class bb, rotation;
    mpz_ui_pow_ui(bb.get_mpz_t(), b, b);
    mpz_ui_pow_ui(rotation.get_mpz_t(), b, K % b);
    const mpz_class period = ascending_digits(b) * rotation % (bb - 1);
    mpq_class tail(period, (bb - 1) * scale);
    tail.canonicalize();
    mpq_class result = mpq_class(head, scale) + tail;
    result.canonicalize();
    return result;
}

/// f must be the largest value of its format <= x: f <= x < next(f).
template <class F>
void expect_truncated(F f, const mpq_class& x, const std::string& what) {
    ASSERT_GE(f, F(0)) << what;
    ASSERT_LT(f, F(1)) << what;
    const mpq_class low(static_cast<double>(f));
    const mpq_class high(static_cast<double>(std::nextafter(f, F(2))));
    ASSERT_LE(low, x) << what;
    ASSERT_LT(x, high) << what << " (value " << f << " is more than one ulp low)";
}

void expect_fixed(const strata::radical_inverse_spec& spec, uint64_t n, const mpq_class& x,
                  const std::string& what) {
    // floor(x * 2^32) and floor(x * 2^64), exactly.
    mpz_class f32 = mpz_class(x * mpq_class(mpz_class(1) << 32));
    mpz_class f64 = mpz_class(x * mpq_class(mpz_class(1) << 64));
    ASSERT_EQ(mpz_class(static_cast<unsigned long>(strata::radical_inverse_fixed32(spec, n))), f32)
        << what;
    ASSERT_EQ(from_u64(strata::radical_inverse_fixed64(spec, n)), f64) << what;
}

std::vector<uint64_t> hard_indices(uint32_t b) {
    std::vector<uint64_t> out = {0,
                                 1,
                                 2,
                                 (uint64_t{1} << 31) - 1,
                                 (uint64_t{1} << 32) - 1,
                                 uint64_t{1} << 32,
                                 (uint64_t{1} << 32) + 1,
                                 uint64_t{1} << 53,
                                 ~uint64_t{0},
                                 ~uint64_t{0} - 1};
    // b^k - 1 and b^k for every k that fits.
    unsigned __int128 p = b;
    while (p <= ~uint64_t{0}) {
        out.push_back(static_cast<uint64_t>(p) - 1);
        out.push_back(static_cast<uint64_t>(p));
        p *= b;
    }
    return out;
}

std::vector<uint32_t> test_bases() {
    std::vector<uint32_t> bases;
    for (uint32_t i = 0; i < 16; ++i)
        bases.push_back(strata::prime(i));
    for (uint32_t i : {100u, 511u, 1000u, 1021u, 1022u, 1023u, 1024u, 4095u, 12250u})
        bases.push_back(strata::prime(i));
    return bases;
}

TEST(RadicalInverse, FirstValuesBase3AreThirds) {
    const strata::radical_inverse_spec s{3};
    // 1/3, 2/3, 1/9, 4/9, 7/9: truncated to double, compared exactly.
    EXPECT_EQ(strata::radical_inverse_fixed32(s, 0), 0u);
    EXPECT_EQ(strata::radical_inverse_fixed32(s, 1), 0x55555555u);
    EXPECT_EQ(strata::radical_inverse_fixed32(s, 2), 0xAAAAAAAAu);
    expect_truncated(strata::radical_inverse_double(s, 3), mpq_class(1, 9), "1/9");
    expect_truncated(strata::radical_inverse_float(s, 5), mpq_class(7, 9), "7/9"); // 5 = 12_3
}

/// All four outputs of `spec` at every hard index of its base against the exact value.
template <class Oracle>
void expect_all_outputs_exact(const strata::radical_inverse_spec& spec, Oracle exact) {
    for (uint64_t n : hard_indices(spec.base)) {
        const mpq_class x = exact(spec.base, n);
        const std::string what =
            "base " + std::to_string(spec.base) + " index " + std::to_string(n);
        expect_truncated(strata::radical_inverse_float(spec, n), x, what);
        expect_truncated(strata::radical_inverse_double(spec, n), x, what);
        expect_fixed(spec, n, x, what);
    }
}

TEST(RadicalInverse, MatchesExactRationalAtHardIndices) {
    for (uint32_t b : test_bases())
        expect_all_outputs_exact({b}, exact_radical_inverse);
}

TEST(RadicalInverse, AllFirst1024PrimesAtEdgeIndices) {
    // Indices 0, 1, 2^31 - 1, 2^32 - 1, 2^32, 2^53, 2^64 - 1 and b^k - 1, b^k for every k, in
    // float, double and both fixed widths, below 1 and within one ulp (truncated) of the exact
    // rational.  Guards: the digit loop runs on a 64-bit index (a 32-bit one fails at 2^32), and
    // the result is truncated from exact digits (rounding a double sum sends b^k - 1 to 1.0).
    for (uint32_t i = 0; i < 1024; ++i)
        expect_all_outputs_exact({strata::prime(i)}, exact_radical_inverse);
}

TEST(FoldedRadicalInverse, ClosedFormOfThePeriodMatchesTheDigitSum) {
    for (uint32_t b : {2u, 3u, 5u, 7u, 11u, 13u, 97u, 101u})
        EXPECT_EQ(ascending_digits(b), ascending_digits_by_sum(b)) << b;
}

TEST(FoldedRadicalInverse, AllFirst1024PrimesAtEdgeIndices) {
    // The same oracle for the folded form, whose infinite tail never terminates: guard, the tail
    // bound of exact_fraction.hpp (dropping the tail truncates below the exact value by more than
    // an ulp for small indices).  That the whole sweep completes is the bounded-time check: the
    // evaluation does a fixed number of steps per digit, whatever the base and index.
    for (uint32_t i = 0; i < 1024; ++i)
        expect_all_outputs_exact({strata::prime(i), strata::digit_fold::zaremba}, exact_folded);
}

TEST(RadicalInverse, Base2IsVanDerCorput) {
    const strata::radical_inverse_spec spec{2};
    for (uint64_t n : hard_indices(2)) {
        EXPECT_EQ(strata::radical_inverse_fixed64(spec, n), strata::van_der_corput64(n));
        EXPECT_EQ(strata::radical_inverse_fixed32(spec, n), strata::van_der_corput64(n) >> 32);
    }
}

TEST(FoldedRadicalInverse, KnownValuesBase2) {
    // Phi_2 folded: n = 0 -> 0.010101..._2 = 1/3; n = 1 -> 0.110101..._2 = 5/6; n = 2 -> 1/12.
    const strata::radical_inverse_spec spec{2, strata::digit_fold::zaremba};
    expect_truncated(strata::radical_inverse_double(spec, 0), mpq_class(1, 3), "n=0");
    expect_truncated(strata::radical_inverse_double(spec, 1), mpq_class(5, 6), "n=1");
    expect_truncated(strata::radical_inverse_double(spec, 2), mpq_class(1, 12), "n=2");
    expect_truncated(strata::radical_inverse_double(spec, 3), mpq_class(7, 12), "n=3");
}

TEST(FoldedRadicalInverse, MatchesExactRationalAtHardIndices) {
    for (uint32_t b : test_bases()) {

        expect_all_outputs_exact({b, strata::digit_fold::zaremba}, exact_folded);
    }
}

TEST(FoldedRadicalInverse, ContributesPastTheLastDigit) {
    // Without the tail, index 0 would give 0 and collide with nothing-but-zeros; with it every
    // base gives 1/b^2 + 2/b^3 + ... > 0, and the first b^k points fall one per b^-k interval.
    for (uint32_t b : {2u, 3u, 5u, 7u, 31u}) {
        const strata::radical_inverse_spec spec{b, strata::digit_fold::zaremba};
        EXPECT_GT(strata::radical_inverse_fixed32(spec, 0), 0u) << b;
        const uint32_t count = b <= 5 ? b * b * b : b * b;
        std::set<uint64_t> cells;
        for (uint32_t n = 0; n < count; ++n)
            cells.insert(static_cast<uint64_t>(strata::radical_inverse_double(spec, n) * count));
        EXPECT_EQ(cells.size(), count) << "base " << b;
    }
}

TEST(DigitScramble, PermutationStratifiesEveryPrefix) {
    // The first b^k points of any digit-permuted radical inverse fall one per b^-k interval:
    // the property pbrt-v2 #52 broke by dropping the permuted-zero tail (duplicates).
    for (uint32_t b : {2u, 3u, 5u, 7u, 11u, 8161u}) {
        for (auto mode : {strata::digit_scramble::permutation, strata::digit_scramble::shift}) {
            for (uint64_t seed : {uint64_t{0}, uint64_t{1}, uint64_t{0xdeadbeef}}) {
                const strata::radical_inverse_spec spec{b, strata::digit_fold::none, mode, seed};
                const uint32_t count = b < 100 ? (b <= 3 ? b * b * b * b : b * b) : b;
                std::set<uint64_t> cells;
                for (uint32_t n = 0; n < count; ++n) {
                    const double v = strata::radical_inverse_double(spec, n);
                    ASSERT_GE(v, 0.0);
                    ASSERT_LT(v, 1.0);
                    cells.insert(static_cast<uint64_t>(v * count));
                }
                EXPECT_EQ(cells.size(), count) << "base " << b << " seed " << seed;
            }
        }
    }
}

TEST(DigitScramble, PermutedZeroTailIsIncluded) {
    // Index 0 has no digits; its value is the scrambled-zero tail alone, which is non-zero for
    // almost every seed, and equal across the three output precisions to within truncation.
    int nonzero = 0;
    for (uint64_t seed = 0; seed < 64; ++seed) {
        const strata::radical_inverse_spec spec{3, strata::digit_fold::none,
                                                strata::digit_scramble::permutation, seed};
        const uint64_t f64 = strata::radical_inverse_fixed64(spec, 0);
        if (f64 != 0) ++nonzero;
        EXPECT_EQ(strata::radical_inverse_fixed32(spec, 0), f64 >> 32);
        const double d = strata::radical_inverse_double(spec, 0);
        EXPECT_LE(std::ldexp(static_cast<double>(f64 >> 11), -53), d);
    }
    EXPECT_GE(nonzero, 60);
}

TEST(DigitScramble, DifferentSeedsGiveDifferentSequences) {
    const strata::radical_inverse_spec a{5, strata::digit_fold::none,
                                         strata::digit_scramble::permutation, 1};
    strata::radical_inverse_spec b = a;
    b.seed = 2;
    int differ = 0;
    for (uint64_t n = 0; n < 100; ++n)
        differ += strata::radical_inverse_fixed32(a, n) != strata::radical_inverse_fixed32(b, n);
    EXPECT_GT(differ, 90);
}

TEST(Hammersley, FirstCoordinateIsIOverN) {
    for (uint64_t n : {uint64_t{1}, uint64_t{3}, uint64_t{7}, uint64_t{1000}, uint64_t{1} << 33}) {
        for (uint64_t i : {uint64_t{0}, uint64_t{1}, n / 2, n - 1}) {
            if (i >= n) continue;
            const mpq_class x(from_u64(i), from_u64(n));
            expect_truncated(strata::hammersley_first_float(i, n), x, "i/n");
            mpz_class f32 = mpz_class(x * mpq_class(mpz_class(1) << 32));
            EXPECT_EQ(mpz_class(static_cast<unsigned long>(strata::hammersley_first_fixed32(i, n))),
                      f32);
        }
    }
}

} // namespace

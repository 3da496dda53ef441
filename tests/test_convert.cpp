// SPDX-License-Identifier: MIT
// The uint -> float conversion: [0, 1), round toward zero, exact on dyadics, monotone.
#include "strata/convert.hpp"
#include "strata/isa.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

// Exact check that f is the largest float <= u / 2^32.  Every float below 1 times 2^32 is exact in
// double (at most 24 significant bits), so the comparisons are exact.
void expect_truncation(uint32_t u) {
    const float f = strata::to_unit_float(u);
    ASSERT_GE(f, 0.0f);
    ASSERT_LT(f, 1.0f);
    ASSERT_LE(std::ldexp(static_cast<double>(f), 32), static_cast<double>(u)) << "u=" << u;
    const float up = std::nextafter(f, 2.0f);
    ASSERT_GT(std::ldexp(static_cast<double>(up), 32), static_cast<double>(u))
        << "u=" << u << ": a larger float is still <= u/2^32";
}

TEST(Convert, InUnitIntervalAtTheTop) {
    EXPECT_EQ(strata::to_unit_float(0xFFFFFFFFu), strata::one_minus_epsilon_float);
    for (uint32_t u = 0xFFFFFF00u; u != 0; ++u)
        EXPECT_LT(strata::to_unit_float(u), 1.0f);
    EXPECT_EQ(strata::to_unit_float(~uint64_t{0}), strata::one_minus_epsilon_float);
    EXPECT_EQ(strata::to_unit_double(~uint64_t{0}), strata::one_minus_epsilon_double);
}

TEST(Convert, ExactOnDyadicValues) {
    EXPECT_EQ(strata::to_unit_float(0u), 0.0f);
    EXPECT_EQ(strata::to_unit_float(1u), 0x1p-32f);
    EXPECT_EQ(strata::to_unit_float(0x80000000u), 0.5f);
    EXPECT_EQ(strata::to_unit_float(0xC0000000u), 0.75f);
    EXPECT_EQ(strata::to_unit_float(0x12345600u), 0x123456p-32f * 256.0f);
    // Any 24-bit significand at any position converts exactly.
    for (int shift = 0; shift <= 8; ++shift)
        EXPECT_EQ(strata::to_unit_float(uint32_t{0xABCDEF} << shift),
                  std::ldexp(static_cast<float>(0xABCDEF), shift - 32));
    EXPECT_EQ(strata::to_unit_double(uint64_t{1} << 63), 0.5);
    EXPECT_EQ(strata::to_unit_double(uint64_t{0x1FFFFFFFFFFFFF} << 11),
              std::ldexp(static_cast<double>(0x1FFFFFFFFFFFFF), -53));
}

TEST(Convert, RoundsTowardZero) {
    for (uint32_t u : {0x01000001u, 0x7FFFFFFFu, 0x80000001u, 0xFFFFFF7Fu, 0xFFFFFF80u, 0x00FFFFFFu,
                       0x01FFFFFFu})
        expect_truncation(u);
    std::mt19937 rng(12345);
    for (int i = 0; i < 200000; ++i)
        expect_truncation(static_cast<uint32_t>(rng()));
}

TEST(Convert, DoubleRoundsTowardZero) {
    // 64-bit: d * 2^64 <= v < next double * 2^64, compared exactly in long double (its 64-bit
    // significand holds every uint64_t and every double).  Both halves of the top bit are
    // covered, and the widths around 53 significant bits where the truncation starts.
    auto exact = [](double d) { return std::ldexp(static_cast<long double>(d), 64); };
    std::mt19937_64 rng(777);
    std::vector<uint64_t> inputs{0, 1, ~uint64_t{0}, uint64_t{1} << 63, (uint64_t{1} << 63) - 1};
    for (int width = 50; width <= 64; ++width)
        inputs.push_back(~uint64_t{0} >> (64 - width));
    for (int i = 0; i < 200000; ++i)
        inputs.push_back(rng() >> (i % 64));
    for (uint64_t v : inputs) {
        const double d = strata::to_unit_double(v);
        ASSERT_LT(d, 1.0);
        ASSERT_LE(exact(d), static_cast<long double>(v)) << v;
        ASSERT_GT(exact(std::nextafter(d, 2.0)), static_cast<long double>(v)) << v;
    }
    // 32-bit: exact.
    for (uint32_t u : {0u, 1u, 0x80000000u, 0xFFFFFFFFu, 0x12345678u})
        EXPECT_EQ(std::ldexp(strata::to_unit_double(u), 32), static_cast<double>(u));
}

TEST(Convert, Monotone) {
    // Every boundary where the float exponent changes, plus a random walk.
    for (int bit = 1; bit < 32; ++bit) {
        const uint32_t b = uint32_t{1} << bit;
        EXPECT_LE(strata::to_unit_float(b - 1), strata::to_unit_float(b));
    }
    std::mt19937 rng(7);
    float previous = 0.0f;
    for (uint64_t u = 0; u <= 0xFFFFFFFFu; u += 1 + (rng() & 0xFFFFF)) {
        const float f = strata::to_unit_float(static_cast<uint32_t>(u));
        ASSERT_LE(previous, f);
        previous = f;
    }
}

TEST(Convert, IndependentOfRoundingMode) {
    const int modes[] = {FE_TONEAREST, FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO};
    std::mt19937 rng(99);
    std::vector<uint32_t> inputs(10000);
    for (auto& u : inputs)
        u = static_cast<uint32_t>(rng());
    std::vector<float> expected;
    for (uint32_t u : inputs)
        expected.push_back(strata::to_unit_float(u));
    for (int mode : modes) {
        std::fesetround(mode);
        for (size_t i = 0; i < inputs.size(); ++i) {
            volatile uint32_t u = inputs[i]; // keep the conversion at run time
            ASSERT_EQ(strata::to_unit_float(u), expected[i]) << "mode " << mode;
        }
    }
    std::fesetround(FE_TONEAREST);
}

} // namespace

TEST(Convert, BatchConversionIsToUnitFloatOnEveryIsaAndInPlace) {
    // to_unit_floats is to_unit_float value by value on every ISA: every value below 2^20,
    // around every power of two, a stride through the whole range, in lengths that leave every
    // vector tail; in place too.  Mismatched sizes and shifted overlaps are refused.
    std::vector<uint32_t> values;
    for (uint32_t v = 0; v < (1u << 20); ++v)
        values.push_back(v);
    for (uint32_t k = 20; k < 32; ++k)
        for (int64_t d = -300; d <= 300; ++d)
            values.push_back(static_cast<uint32_t>((int64_t{1} << k) + d));
    for (uint64_t v = 0; v < (uint64_t{1} << 32); v += 4099)
        values.push_back(static_cast<uint32_t>(v));
    values.push_back(0xffffffffu);
    for (const strata::isa_info& isa : strata::list_isas()) {
        if (!isa.supported) continue;
        for (size_t length : {values.size(), size_t{1}, size_t{15}, size_t{17}, size_t{33}}) {
            const std::span<const uint32_t> in(values.data(), length);
            std::vector<float> out(length);
            strata::to_unit_floats(in, out, isa.name);
            std::vector<uint32_t> same(in.begin(), in.end());
            strata::to_unit_floats(same, std::span(reinterpret_cast<float*>(same.data()), length),
                                   isa.name);
            for (size_t i = 0; i < length; ++i) {
                ASSERT_EQ(std::bit_cast<uint32_t>(out[i]),
                          std::bit_cast<uint32_t>(strata::to_unit_float(values[i])))
                    << isa.name << " " << std::hex << values[i];
                ASSERT_EQ(same[i], std::bit_cast<uint32_t>(out[i])) << isa.name << " in place";
            }
        }
    }
    std::vector<uint32_t> in(40);
    std::vector<float> short_out(39);
    EXPECT_THROW(strata::to_unit_floats(in, short_out), std::invalid_argument);
    EXPECT_THROW(strata::to_unit_floats(std::span<const uint32_t>(in.data() + 1, 20),
                                        std::span(reinterpret_cast<float*>(in.data()), 20)),
                 std::invalid_argument);
}

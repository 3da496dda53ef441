// SPDX-License-Identifier: MIT
// The tile engine: results independent of tiling, threads and FP environment; 64-bit addressing;
// validation messages.
#include "sampler_test_util.hpp"

#include "reference/pixel_samplers.hpp"
#include "strata/convert.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cstring>
#include <mutex>
#include <xmmintrin.h>

namespace {

using namespace strata;
using test::fetch_pixel;
using test::film_bits;
using test::film_of;
using test::full_request;

TEST(Engine, DeterministicAcrossThreads) {
    for (sampler_kind kind : all_samplers()) {
        const engine e(film_of(kind, 16, 37, 23, 5), full_request());
        const auto one = film_bits(e, 8, 8, 1);
        EXPECT_EQ(std::count(one.begin(), one.end(), 0xFFFFFFFFu), 0) << "film not covered";
        EXPECT_EQ(film_bits(e, 8, 8, 2), one) << sampler_name(kind);
        EXPECT_EQ(film_bits(e, 8, 8, 8), one) << sampler_name(kind);
    }
}

TEST(Engine, TileSizeInvariant) {
    for (sampler_kind kind : all_samplers()) {
        const engine e(film_of(kind, 3, 19, 11, 8), full_request());
        const auto reference = film_bits(e, 16, 16, 0);
        for (auto [w, h] : {std::pair{1u, 1u}, {5u, 3u}, {19u, 11u}, {64u, 64u}, {7u, 1u}})
            EXPECT_EQ(film_bits(e, w, h, 0), reference)
                << sampler_name(kind) << " " << w << "x" << h;
    }
}

TEST(Engine, ConsistentValuesForAPixelAlone) {
    const engine e(film_of(sampler_kind::zero_two, 8, 13, 7, 2), full_request());
    const auto film = film_bits(e, 4, 4, 0);
    const uint64_t columns = e.layout().columns.size();
    const auto p = fetch_pixel(e, 12, 6);
    for (uint32_t s = 0; s < 8; ++s)
        for (uint32_t c = 0; c < columns; ++c) {
            const float v = to_unit_float(p.values[c][s]);
            uint32_t bits;
            std::memcpy(&bits, &v, 4);
            ASSERT_EQ(film[((uint64_t{6} * 13 + 12) * 8 + s) * columns + c], bits);
        }
}

TEST(Engine, FarCornerOfAHugeFilmUses64BitAddressing) {
    // 16384 x 16384 pixels at 65536 spp is 2^44 samples: generate only the far corner pixel and
    // check it against the per-value specification and against its own (0,2)-net property.
    // Guard: 64-bit plane offsets and pixel indices in the engine and kernels (a 32-bit
    // (y * width + x) * spp wraps at this corner and writes another pixel's samples).
    for (sampler_kind kind :
         {sampler_kind::zero_two, sampler_kind::stratified, sampler_kind::halton}) {
        const film_config f = film_of(kind, 65536, 16384, 16384, 1);
        const engine e(f, {});
        const auto p = fetch_pixel(e, 16383, 16383);
        const reference::film_plan plan(f, e.layout());
        for (uint32_t s : {0u, 1u, 4095u, 65535u}) {
            EXPECT_EQ(p.values[0][s], reference::sample_fixed(plan, 16383, 16383, s, 0));
            EXPECT_EQ(p.values[1][s], reference::sample_fixed(plan, 16383, 16383, s, 1));
        }
        std::vector<bool> seen(65536, false);
        for (uint32_t s = 0; s < 65536; ++s) {
            // 256 x 256 cells: one sample per cell for both stratified and (0,2) samplers.
            const uint32_t c = (p.values[1][s] >> 24) * 256 + (p.values[0][s] >> 24);
            if (kind != sampler_kind::halton) {
                ASSERT_FALSE(seen[c]) << sampler_name(kind);
            }
            seen[c] = true;
        }
    }
}

TEST(Engine, SameBitsUnderFlushToZeroAndEveryRoundingMode) {
    // Guard: integer-only generation with one conversion that truncates before converting, or
    // converts with an embedded rounding mode (AVX-512); a conversion that follows MXCSR
    // (cvtdq2ps after a float multiply) changes the last bit under FE_UPWARD.
    const engine e(film_of(sampler_kind::zero_two, 16, 9, 9, 3), full_request());
    const engine h(film_of(sampler_kind::halton_zaremba, 16, 9, 9, 3), full_request());
    const engine s(film_of(sampler_kind::stratified, 10, 9, 9, 3), full_request());
    const auto a = film_bits(e, 4, 4, 0), b = film_bits(h, 4, 4, 0), c = film_bits(s, 4, 4, 0);
    const unsigned int saved = _mm_getcsr();
    for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO, FE_TONEAREST}) {
        std::fesetround(mode);
        _mm_setcsr(_mm_getcsr() | 0x8040); // FTZ | DAZ, as renderers run
        EXPECT_EQ(film_bits(e, 4, 4, 1), a);
        EXPECT_EQ(film_bits(h, 4, 4, 1), b);
        EXPECT_EQ(film_bits(s, 4, 4, 1), c);
    }
    _mm_setcsr(saved);
}

TEST(Engine, RejectsBadConfigurationsNamingTheParameter) {
    auto message = [](const film_config& f, const scene_request& r) {
        try {
            engine e(f, r);
        } catch (const std::invalid_argument& ex) {
            return std::string(ex.what());
        }
        return std::string("no error");
    };
    film_config f = film_of(sampler_kind::stratified, 4);
    f.width = 0;
    EXPECT_NE(message(f, {}).find("width must be in [1, 1048576]"), std::string::npos);
    f = film_of(sampler_kind::stratified, 0);
    EXPECT_NE(message(f, {}).find("spp must be in [1, 16777216]"), std::string::npos);
    f = film_of(sampler_kind::stratified, max_spp + 1);
    EXPECT_NE(message(f, {}).find("spp"), std::string::npos);
    scene_request r;
    r.arrays_2d = {0};
    EXPECT_NE(message(film_of(sampler_kind::lhs, 4), r).find("array2d size must be in"),
              std::string::npos);
    r.arrays_2d = {65536};
    EXPECT_NE(message(film_of(sampler_kind::zero_two, 1u << 20), r).find("2^32"),
              std::string::npos);
    EXPECT_NE(message(film_of(sampler_kind::lhs, 4), {}).find("no error"), std::string::npos);
}

TEST(Engine, RejectsTilesOutsideTheFilm) {
    const engine e(film_of(sampler_kind::random, 2, 10, 10), {});
    tile_buffer t;
    EXPECT_THROW(e.fill_tile({5, 5, 6, 1}, t), std::invalid_argument);
    EXPECT_THROW(e.fill_tile({0, 0, 0, 1}, t), std::invalid_argument);
    std::vector<uint32_t> small(3);
    EXPECT_THROW(e.fill_tile_fixed({0, 0, 1, 1}, small), std::invalid_argument);
    generate_options o;
    o.tile_width = 0;
    EXPECT_THROW(e.generate(o, [](const tile_buffer&) {}), std::invalid_argument);
}

TEST(Engine, IsaSelection) {
    const auto isas = list_isas();
    ASSERT_FALSE(isas.empty());
    EXPECT_EQ(isas.back().name, "scalar");
    EXPECT_TRUE(isas.back().supported);
    const engine e(film_of(sampler_kind::random, 1), {}, "scalar");
    EXPECT_EQ(e.isa(), "scalar");
    EXPECT_THROW(engine(film_of(sampler_kind::random, 1), {}, "avx9000"), std::invalid_argument);
}

} // namespace

// SPDX-License-Identifier: MIT
// The tile engine: results independent of tiling, threads and FP environment; 64-bit addressing;
// validation messages.
#include "sampler_test_util.hpp"

#include "samplers/film_plan.hpp"
#include "strata/convert.hpp"
#include "strata/isa.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <xmmintrin.h>

namespace {

using namespace strata;
using test::fetch_pixel;
using test::film_bits;
using test::film_of;
using test::full_request;

TEST(Engine, DeterministicAcrossThreads) {
    for (sampler_kind kind : all_samplers())
        for (uint32_t frame : {0u, 3u}) {
            film_config f = film_of(kind, 16, 37, 23, 5);
            f.frame = frame;
            const engine e(f, full_request());
            const auto one = film_bits(e, 8, 8, 1);
            EXPECT_EQ(std::count(one.begin(), one.end(), 0xFFFFFFFFu), 0) << "film not covered";
            EXPECT_EQ(film_bits(e, 8, 8, 2), one) << sampler_name(kind) << " frame " << frame;
            EXPECT_EQ(film_bits(e, 8, 8, 8), one) << sampler_name(kind) << " frame " << frame;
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

TEST(Engine, MisuseGetsAClearErrorNotUndefinedBehaviour) {
    const engine e(film_of(sampler_kind::zero_two, 16, 10, 10), full_request());
    tile_buffer t;
    // A tile whose end wraps 32 bits must not pass the bounds check.
    EXPECT_THROW(e.fill_tile({0xFFFFFFF0u, 0, 0x20, 1}, t), std::invalid_argument);
    EXPECT_THROW(e.fill_tile({0, 0xFFFFFFFFu, 1, 2}, t), std::invalid_argument);
    // A buffer that holds a different spp is resized, never overrun: fill a 64-spp tile into it.
    const engine big(film_of(sampler_kind::zero_two, 64, 10, 10), full_request());
    big.fill_tile({0, 0, 1, 1}, t);
    e.fill_tile({0, 0, 2, 2}, t);
    EXPECT_EQ(t.spp, 16u);
    EXPECT_EQ(t.values.size(), 2u * 2u * 16u * e.layout().columns.size());
    // No consumer, and a consumer that throws: the exception reaches the caller, and the engine
    // stays usable.
    EXPECT_THROW(e.generate({}, tile_consumer{}), std::invalid_argument);
    generate_options o;
    o.tile_width = o.tile_height = 2;
    o.threads = 2;
    EXPECT_THROW(e.generate(o,
                            [](const tile_buffer& tile) {
                                if (tile.rect.x0 == 4) throw std::runtime_error("consumer failed");
                            }),
                 std::runtime_error);
    EXPECT_NO_THROW(e.fill_tile({9, 9, 1, 1}, t));
    // A moved-from engine refuses work instead of dereferencing nothing.
    engine moved(film_of(sampler_kind::random, 1), {});
    const engine taken(std::move(moved));
    EXPECT_THROW(moved.fill_tile({0, 0, 1, 1}, t),
                 std::logic_error); // NOLINT(bugprone-use-after-move)
    std::vector<uint32_t> fixed(8);
    EXPECT_THROW(moved.fill_tile_fixed({0, 0, 1, 1}, fixed), std::logic_error);
    EXPECT_THROW(moved.generate({}, [](const tile_buffer&) {}), std::logic_error);
}

TEST(Engine, ConcurrentCallsFromEightThreads) {
    // One engine, eight application threads at once, each mixing the three entry points (and
    // generate() nesting oneTBB work inside them): every result equals the sequential one.
    const engine e(film_of(sampler_kind::zero_two, 16, 24, 20, 5), full_request());
    const auto expected = film_bits(e, 4, 4, 1);
    std::vector<std::vector<uint32_t>> got(8);
    std::vector<std::thread> threads;
    for (int i = 0; i < 8; ++i)
        threads.emplace_back([&, i] {
            for (int round = 0; round < 3; ++round) {
                got[i] = film_bits(e, 3 + i % 4, 2 + i % 3, i % 2 ? 2 : 1);
                tile_buffer t;
                e.fill_tile({static_cast<uint32_t>(i), 1, 3, 2}, t);
                std::vector<uint32_t> fixed(t.values.size());
                e.fill_tile_fixed({static_cast<uint32_t>(i), 1, 3, 2}, fixed);
                for (size_t k = 0; k < fixed.size(); ++k)
                    if (to_unit_float(fixed[k]) != t.values[k]) got[i].clear();
            }
        });
    for (std::thread& t : threads)
        t.join();
    for (int i = 0; i < 8; ++i)
        EXPECT_EQ(got[i], expected) << "thread " << i;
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

namespace {

TEST(Engine, InOrderDeliveryIsFilmOrderOnTheCallingThread) {
    // generate_options::in_order: what streaming output needs; tiles of one row, and pixels too
    // large for a buffer in sample ranges, arrive in the order of the .npy file.
    using namespace strata;
    const engine e(test::film_of(sampler_kind::zero_two, 64, 7, 3, 2), test::full_request());
    const uint64_t columns = e.layout().columns.size();
    for (uint64_t max_values : {uint64_t{1} << 24, 3 * 64 * columns, 16 * columns}) {
        generate_options o;
        o.in_order = true;
        o.tile_width = 7;
        o.tile_height = 1;
        o.max_tile_values = max_values;
        uint64_t next = 0; // position in the file: (pixel * spp + sample)
        const auto caller = std::this_thread::get_id();
        e.generate(o, [&](const tile_buffer& t) {
            EXPECT_EQ(std::this_thread::get_id(), caller);
            ASSERT_EQ(t.rect.height, 1u);
            const uint64_t at = (uint64_t{t.rect.y0} * 7 + t.rect.x0) * 64 + t.first_sample;
            ASSERT_EQ(at, next) << "out of order";
            tile_buffer whole;
            e.fill_tile(t.rect, whole);
            for (uint32_t c = 0; c < t.columns; ++c)
                for (uint32_t x = 0; x < t.rect.width; ++x)
                    for (uint32_t s = 0; s < t.spp; ++s)
                        ASSERT_EQ(t.at(x, 0, s, c), whole.at(x, 0, t.first_sample + s, c));
            next += uint64_t{t.rect.width} * t.spp;
        });
        EXPECT_EQ(next, 7u * 3 * 64) << max_values;
    }
}

} // namespace

namespace {

using namespace strata;
using test::film_of;

TEST(Engine, InterleavedAndPlanesRowsEqualTheTilesValues) {
    // fill_interleaved is (row, x, sample, column) and fill_planes (column, row, x, sample) of
    // the same values fill_tile gives, on every ISA, for any row range, thread count and
    // segmenting (a pixel of 2^20 x 5 values goes in sample chunks), for column counts on both
    // sides of a vector's 16 lanes (arrays add columns).
    scene_request camera;
    camera.lens = camera.time = true;
    scene_request wide = camera; // 5 + 13 = 18 columns
    wide.arrays_1d = {3, 1};
    wide.arrays_2d = {4};
    scene_request sixteen = camera; // 5 + 11
    sixteen.arrays_1d = {11};
    for (const isa_info& isa : list_isas()) {
        if (!isa.supported) continue;
        for (auto [kind, spp, w, h, request] :
             {std::tuple{sampler_kind::zero_two, 16u, 37u, 5u, camera},
              std::tuple{sampler_kind::stratified, 7u, 3u, 4u, camera},
              std::tuple{sampler_kind::halton, 3u, 29u, 3u, wide},
              std::tuple{sampler_kind::sobol, 4u, 33u, 2u, sixteen},
              std::tuple{sampler_kind::zsobol, 1u << 20, 1u, 1u, camera}}) {
            if (spp > 1024 && isa.name != "avx512icl" && isa.name != "scalar") continue;
            const engine e(film_of(kind, spp, w, h, 3), request, isa.name);
            const uint32_t n = e.layout().spp;
            const auto columns = static_cast<uint32_t>(e.layout().columns.size());
            tile_buffer whole;
            e.fill_tile({0, 0, w, h}, whole);
            for (uint32_t threads : {1u, 2u})
                for (auto [first, rows] : {std::pair{0u, h}, std::pair{h - 1, 1u}}) {
                    const uint64_t size = uint64_t{rows} * w * n * columns;
                    std::vector<float> out(size), planes(size);
                    std::vector<uint32_t> fixed(size), planes_fixed(size);
                    e.fill_interleaved(first, rows, out, threads);
                    e.fill_interleaved_fixed(first, rows, fixed, threads);
                    e.fill_planes(first, rows, planes, threads);
                    e.fill_planes_fixed(first, rows, planes_fixed, threads);
                    for (uint32_t y = 0; y < rows; ++y)
                        for (uint32_t x = 0; x < w; ++x)
                            for (uint32_t s = 0; s < n; s += (n > 64 ? 997 : 1))
                                for (uint32_t c = 0; c < columns; ++c) {
                                    const uint64_t pixel = (uint64_t{y} * w + x) * n + s;
                                    const uint64_t k = pixel * columns + c;
                                    const uint64_t p = c * (uint64_t{rows} * w * n) + pixel;
                                    const float expected = whole.at(x, first + y, s, c);
                                    ASSERT_EQ(out[k], expected)
                                        << isa.name << " " << sampler_name(kind) << " " << x << ","
                                        << y << " s " << s << " column " << c;
                                    ASSERT_EQ(to_unit_float(fixed[k]), expected);
                                    ASSERT_EQ(planes[p], expected)
                                        << isa.name << " planes " << sampler_name(kind) << " " << x
                                        << "," << y << " s " << s << " column " << c;
                                    ASSERT_EQ(to_unit_float(planes_fixed[p]), expected);
                                }
                }
        }
    }
}

TEST(Engine, InterleavedRefusesBadRowsAndSizes) {
    const engine e(film_of(sampler_kind::random, 2, 3, 4, 1), {});
    std::vector<float> out(2 * 3 * 2 * 2);
    EXPECT_THROW(e.fill_interleaved(3, 2, out), std::invalid_argument); // rows 3, 4 of 4
    EXPECT_THROW(e.fill_interleaved(0, 0, out), std::invalid_argument);
    std::vector<float> small(out.size() - 1);
    EXPECT_THROW(e.fill_interleaved(0, 2, small), std::invalid_argument);
    EXPECT_NO_THROW(e.fill_interleaved(2, 2, out));
    EXPECT_THROW(e.fill_planes(3, 2, out), std::invalid_argument);
    EXPECT_THROW(e.fill_planes(0, 0, out), std::invalid_argument);
    EXPECT_THROW(e.fill_planes(0, 2, small), std::invalid_argument);
    EXPECT_NO_THROW(e.fill_planes(2, 2, out));
}

} // namespace

// SPDX-License-Identifier: MIT
// Ray batches (engine::draw): every ISA this CPU has against the scalar reference, bit for bit,
// for every sampler and mode; the camera draws against the film's own bits; invariance under the
// batch's order, split and thread count; bad input refused before anything is written; and the
// halton family at the dimension bound against exact radical inverses.
#include "sampler_test_util.hpp"
#include "samplers/film_plan.hpp"

#include "strata/convert.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace {

using namespace strata;

/// A path tracer's draws at depths 0 and 1 (pbrt-v4's 6 + 7k), the camera's and the bound's.
const std::vector<draw_request> mixed_draws = {{0, 2},
                                               {2, 2},
                                               {4, 1},
                                               {5, 1},
                                               {6, 1},
                                               {7, 2},
                                               {9, 1},
                                               {10, 2},
                                               {12, 1},
                                               {13, 2},
                                               {100, 2},
                                               {max_draw_dimension - 2, 2},
                                               {max_draw_dimension - 1, 1}};

uint32_t components_of(const std::vector<draw_request>& draws) {
    uint32_t n = 0;
    for (const draw_request& d : draws)
        n += d.size;
    return n;
}

struct batch {
    std::vector<uint32_t> pixels, samples;
};

/// n rays at random pixels and samples, with the film's last pixel and last sample among them.
batch random_batch(const engine& e, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    const uint32_t film_pixels = e.film().width * e.film().height, spp = e.layout().spp;
    batch b;
    for (size_t i = 0; i < n; ++i) {
        b.pixels.push_back(i == 0 ? film_pixels - 1 : rng() % film_pixels);
        b.samples.push_back(i == 1 ? spp - 1 : rng() % spp);
    }
    return b;
}

/// The reference's planes for a batch.
std::vector<uint32_t> reference_planes(const engine& e, const batch& b,
                                       const std::vector<draw_request>& draws) {
    const reference::film_plan plan(e.film(), e.layout());
    const size_t n = b.pixels.size();
    std::vector<uint32_t> out;
    for (const draw_request& d : draws)
        for (uint32_t c = 0; c < d.size; ++c)
            for (size_t i = 0; i < n; ++i)
                out.push_back(reference::draw_fixed(plan, b.pixels[i] % e.film().width,
                                                    b.pixels[i] / e.film().width, b.samples[i],
                                                    d.dimension, d.size, c));
    return out;
}

class RayBatches : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        for (const isa_info& i : list_isas())
            if (i.name == GetParam() && !i.supported)
                GTEST_SKIP() << GetParam() << " is compiled in but this CPU lacks it";
    }
};

TEST_P(RayBatches, EqualTheReferenceForEverySamplerAndMode) {
    // Batch sizes around the vector widths (tails shorter than a vector, one past it) and past one
    // 4096-ray chunk; a film whose width is not a power of two and one of width 1, and films
    // with at most 16 samples per pixel (in-register tables) and with more.
    for (const film_config& variant : test::every_sampler_mode_and_tables())
        for (const auto& [width, height, spp] :
             {std::tuple{13u, 5u, 16u}, std::tuple{1u, 9u, 7u}, std::tuple{70u, 2u, 4u},
              std::tuple{9u, 3u, 64u}}) {
            const sampler_kind kind = variant.sampler;
            const randomize_mode mode = variant.randomize;
            film_config f = test::film_of(kind, spp, width, height);
            f.randomize = mode;
            f.blue_noise = variant.blue_noise;
            f.seed = 977;
            const engine e(f, {}, GetParam());
            for (size_t n : {1, 15, 17, 33, 4100}) {
                if (n == 4100 && mode != randomize_modes(kind).front()) continue; // time
                const batch b = random_batch(e, n, static_cast<uint32_t>(n) + spp);
                const std::vector<uint32_t> expected = reference_planes(e, b, mixed_draws);
                std::vector<uint32_t> got(expected.size(), 0xDEADBEEFu);
                e.draw_fixed(b.pixels, b.samples, mixed_draws, got);
                ASSERT_EQ(got, expected)
                    << GetParam() << " " << sampler_name(kind) << " " << randomize_name(mode)
                    << (f.blue_noise ? " blue-noise" : "") << " film " << width << "x" << height
                    << " spp " << spp << " n " << n;
                std::vector<float> floats(expected.size(), -1.0f);
                e.draw(b.pixels, b.samples, mixed_draws, floats);
                for (size_t i = 0; i < floats.size(); ++i)
                    ASSERT_EQ(floats[i], to_unit_float(expected[i]))
                        << GetParam() << " " << sampler_name(kind) << " value " << i;
            }
        }
}

TEST_P(RayBatches, EveryStrataShapeEqualsTheReference) {
    // stratified and lhs, jittered and not (every value its stratum's centre), whose path draws
    // take the strata's shape as a constant chosen once per block of rays: in-register shuffles
    // of a power-of-two count (16, 4, 8: a 4 x 2 split) whose points are shifts, of 2 (split
    // 2 x 1: one stratum along y, which takes the table shape) and of another count (7), and the
    // hash permutation (64).
    for (const film_config& variant : test::every_sampler_mode_and_tables()) {
        if (variant.sampler != sampler_kind::stratified && variant.sampler != sampler_kind::lhs)
            continue;
        for (bool jitter : {false, true})
            for (uint32_t spp : {16u, 4u, 8u, 2u, 7u, 64u}) {
                film_config f = test::film_of(variant.sampler, spp, 37, 11);
                f.randomize = variant.randomize;
                f.jitter = jitter;
                f.seed = 12;
                const engine e(f, {}, GetParam());
                const batch b = random_batch(e, 300, spp);
                const std::vector<uint32_t> expected = reference_planes(e, b, mixed_draws);
                std::vector<uint32_t> got(expected.size(), 0xDEADBEEFu);
                e.draw_fixed(b.pixels, b.samples, mixed_draws, got);
                ASSERT_EQ(got, expected) << GetParam() << " " << sampler_name(f.sampler) << " "
                                         << randomize_name(f.randomize)
                                         << (jitter ? " jittered" : " centred") << " spp " << spp;
            }
    }
}

TEST_P(RayBatches, CoherentQueuesEqualTheReference) {
    // Pixels in scanline order, as a wavefront's first depths hold them: the walks read
    // pixel-indexed tables (blue-noise keys and ranks, zsobol's top digits) as one window when a
    // vector's entries are neighbours, and gather otherwise.  Queues starting at pixel 0 and 5,
    // one with every seventh pixel gone and one with every pixel twice (each vector a window
    // whose lanes are not one run).  Films wider than the 64-pixel blue-noise tile: one not a
    // multiple of 16 wide, so windows cross the tile's wrap and rows end mid-vector (every
    // block of rays then holds a vector that gathers), and one a multiple of 16 wide, so that
    // whole blocks read windows (a block's reads are chosen once for all its vectors).
    const std::vector<draw_request> draws = {{0, 2}, {4, 1}, {7, 2}, {100, 2}};
    for (const film_config& variant : test::every_sampler_mode_and_tables())
        for (const auto& [width, height] : {std::pair{150u, 40u}, std::pair{192u, 12u}}) {
            film_config f = test::film_of(variant.sampler, 16, width, height);
            f.randomize = variant.randomize;
            f.blue_noise = variant.blue_noise;
            f.seed = 31;
            const engine e(f, {}, GetParam());
            for (uint32_t queue = 0; queue < 4; ++queue) {
                batch b;
                for (uint32_t p = queue == 1 ? 5 : 0; p < width * height; ++p) {
                    if (queue == 2 && p % 7 == 3) continue;
                    b.pixels.push_back(queue == 3 ? p / 2 : p);
                    b.samples.push_back(queue == 0 ? 3 : (p * 5) % 16);
                }
                const std::vector<uint32_t> expected = reference_planes(e, b, draws);
                std::vector<uint32_t> got(expected.size(), 0xDEADBEEFu);
                e.draw_fixed(b.pixels, b.samples, draws, got);
                ASSERT_EQ(got, expected)
                    << GetParam() << " " << sampler_name(f.sampler) << " "
                    << randomize_name(f.randomize) << (f.blue_noise ? " blue-noise" : "")
                    << " film " << width << "x" << height << " queue " << queue;
            }
        }
}

TEST_P(RayBatches, SplitFlatIndicesOfWideFilmsExactly) {
    // The walk splits y * width + x by one multiply-shift division: films wider than 2^16 and of
    // odd widths, pixels at the ends of rows and at the last one.
    for (uint32_t width : {65537u, 99991u, 1u << 20}) {
        film_config f = test::film_of(sampler_kind::random, 2, width, 3);
        f.seed = 4;
        const engine e(f, {}, GetParam());
        batch b;
        for (uint32_t y = 0; y < 3; ++y)
            for (uint32_t x : {0u, 1u, width / 2, width - 2, width - 1}) {
                b.pixels.push_back(y * width + x);
                b.samples.push_back((x + y) % 2);
            }
        const std::vector<draw_request> draws{{0, 2}, {5, 1}};
        const std::vector<uint32_t> expected = reference_planes(e, b, draws);
        std::vector<uint32_t> got(expected.size());
        e.draw_fixed(b.pixels, b.samples, draws, got);
        ASSERT_EQ(got, expected) << GetParam() << " width " << width;
    }
}

TEST_P(RayBatches, CameraDrawsAreTheFilmsBits) {
    // Every (pixel, sample) of a camera film, drawn at 0 (2D), 2 (2D) and 4 (1D), equals the
    // film's image, lens and time planes as fill_tile_fixed writes them.
    scene_request camera;
    camera.lens = camera.time = true;
    for (const film_config& variant : test::every_sampler_mode_and_tables()) {
        const sampler_kind kind = variant.sampler;
        const randomize_mode mode = variant.randomize;
        film_config f = test::film_of(kind, 8, 6, 5);
        f.randomize = mode;
        f.blue_noise = variant.blue_noise;
        f.seed = 5;
        const engine e(f, camera, GetParam());
        const uint32_t spp = e.layout().spp, pixels = f.width * f.height;
        const uint64_t plane = uint64_t{pixels} * spp;
        std::vector<uint32_t> film(plane * 5);
        e.fill_tile_fixed({0, 0, f.width, f.height}, film);
        batch b;
        for (uint32_t p = 0; p < pixels; ++p)
            for (uint32_t s = 0; s < spp; ++s) {
                b.pixels.push_back(p);
                b.samples.push_back(s);
            }
        std::vector<uint32_t> drawn(plane * 5);
        e.draw_fixed(b.pixels, b.samples, std::vector<draw_request>{{0, 2}, {2, 2}, {4, 1}}, drawn);
        ASSERT_EQ(drawn, film) << GetParam() << " " << sampler_name(kind) << " "
                               << randomize_name(mode);
    }
}

TEST_P(RayBatches, ZsobolPastItsTabulatedTopDigits) {
    // zsobol's kernels read the key chain of a pixel's top 7 base-4 digits from a table and hash
    // the digits below: extents of 2^2 (all tabulated), 2^7 (exactly), 2^8 and 2^10 (digits
    // left below the table), through the film walk and the ray walk.
    scene_request camera;
    camera.lens = camera.time = true;
    for (randomize_mode mode : randomize_modes(sampler_kind::zsobol))
        for (const auto& [width, height, spp] :
             {std::tuple{3u, 4u, 4u}, std::tuple{128u, 1u, 2u}, std::tuple{129u, 2u, 16u},
              std::tuple{1000u, 3u, 32u}}) {
            film_config f = test::film_of(sampler_kind::zsobol, spp, width, height);
            f.randomize = mode;
            f.seed = 61;
            const engine e(f, camera, GetParam());
            const batch b = random_batch(e, 301, width);
            const std::vector<uint32_t> expected = reference_planes(e, b, mixed_draws);
            std::vector<uint32_t> got(expected.size());
            e.draw_fixed(b.pixels, b.samples, mixed_draws, got);
            ASSERT_EQ(got, expected)
                << GetParam() << " " << randomize_name(mode) << " film " << width << "x" << height;
            const reference::film_plan plan(e.film(), e.layout());
            const tile_rect rect{width - std::min(width, 40u), 0, std::min(width, 40u), height};
            const uint64_t plane = uint64_t{rect.width} * rect.height * spp;
            std::vector<uint32_t> film(plane * 5);
            e.fill_tile_fixed(rect, film);
            for (uint32_t y = 0; y < rect.height; ++y)
                for (uint32_t x = 0; x < rect.width; ++x)
                    for (uint32_t s = 0; s < spp; ++s)
                        for (uint32_t c = 0; c < 5; ++c)
                            ASSERT_EQ(film[c * plane + (uint64_t{y} * rect.width + x) * spp + s],
                                      reference::sample_fixed(plan, rect.x0 + x, y, s, c))
                                << GetParam() << " " << randomize_name(mode) << " film " << width
                                << "x" << height << " column " << c;
        }
}

TEST_P(RayBatches, DoNotDependOnOrderSplitOrThreads) {
    for (sampler_kind kind : all_samplers()) {
        const film_config f = test::film_of(kind, 32, 37, 29);
        const engine e(f, {}, GetParam());
        const batch whole = random_batch(e, 3 * 4096 + 77, 12);
        const size_t n = whole.pixels.size(), k = components_of(mixed_draws);
        std::vector<uint32_t> one(n * k), two(n * k);
        e.draw_fixed(whole.pixels, whole.samples, mixed_draws, one, 1);
        e.draw_fixed(whole.pixels, whole.samples, mixed_draws, two, 2);
        ASSERT_EQ(one, two) << sampler_name(kind) << ": 1 thread against 2";
        // Shuffled: ray order[i] of the whole batch is ray i of the shuffled one.
        std::vector<size_t> order(n);
        std::iota(order.begin(), order.end(), size_t{0});
        std::shuffle(order.begin(), order.end(), std::mt19937(3));
        batch shuffled;
        for (size_t i : order) {
            shuffled.pixels.push_back(whole.pixels[i]);
            shuffled.samples.push_back(whole.samples[i]);
        }
        std::vector<uint32_t> mixed(n * k);
        e.draw_fixed(shuffled.pixels, shuffled.samples, mixed_draws, mixed);
        for (size_t j = 0; j < k; ++j)
            for (size_t i = 0; i < n; ++i)
                ASSERT_EQ(mixed[j * n + i], one[j * n + order[i]]) << sampler_name(kind);
        // Split at odd sizes, each part its own batch.
        size_t first = 0;
        for (size_t part : {1, 7, 4095, 4097, 63, 5000}) {
            part = std::min(part, n - first);
            const std::span<const uint32_t> px(whole.pixels.data() + first, part),
                sx(whole.samples.data() + first, part);
            std::vector<uint32_t> piece(part * k);
            e.draw_fixed(px, sx, mixed_draws, piece);
            for (size_t j = 0; j < k; ++j)
                for (size_t i = 0; i < part; ++i)
                    ASSERT_EQ(piece[j * part + i], one[j * n + first + i])
                        << sampler_name(kind) << " part at " << first;
            first += part;
        }
        // Each draw on its own equals its planes in the list.
        size_t plane = 0;
        for (const draw_request& d : mixed_draws) {
            std::vector<uint32_t> alone(n * d.size);
            e.draw_fixed(whole.pixels, whole.samples, std::vector<draw_request>{d}, alone);
            ASSERT_TRUE(std::equal(alone.begin(), alone.end(), one.begin() + plane * n))
                << sampler_name(kind) << " draw at " << d.dimension;
            plane += d.size;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, RayBatches, ::testing::ValuesIn([] {
                             std::vector<std::string> names;
                             for (const isa_info& i : list_isas())
                                 names.push_back(i.name);
                             return names;
                         }()),
                         [](const auto& info) { return info.param; });

/// The message of the std::invalid_argument `call` throws, with `out` untouched.
template <class Call>
std::string refusal(std::vector<uint32_t>& out, Call call) {
    const std::vector<uint32_t> before = out;
    try {
        call();
    } catch (const std::invalid_argument& error) {
        EXPECT_EQ(out, before) << "written before refusing: " << error.what();
        return error.what();
    }
    ADD_FAILURE() << "no std::invalid_argument";
    return "";
}

TEST(RayBatchErrors, NameTheArgumentBeforeWritingAnything) {
    const engine e(test::film_of(sampler_kind::zero_two, 16, 8, 4), {});
    const std::vector<uint32_t> pixels{0, 31, 5}, samples{0, 15, 3};
    const std::vector<draw_request> one{{5, 2}};
    std::vector<uint32_t> out(6, 0xABCDu);
    auto draw = [&](std::vector<uint32_t> px, std::vector<uint32_t> s, std::vector<draw_request> d,
                    size_t size) {
        out.assign(size, 0xABCDu);
        return refusal(out, [&] { e.draw_fixed(px, s, d, out); });
    };
    EXPECT_NE(draw(pixels, {0, 1}, one, 6).find("samples must hold one sample index per pixel"),
              std::string::npos);
    EXPECT_NE(draw({0, 32, 5}, samples, one, 6).find("pixels[1] must be in [0, 31]"),
              std::string::npos);
    EXPECT_NE(draw(pixels, {0, 16, 3}, one, 6).find("samples[1] must be in [0, 15]"),
              std::string::npos);
    EXPECT_NE(draw(pixels, samples, {{5, 3}}, 9).find("draws[0].size must be 1 or 2"),
              std::string::npos);
    EXPECT_NE(draw(pixels, samples, {{4, 1}, {max_draw_dimension - 1, 2}}, 9)
                  .find("draws[1].dimension must be in [0, 65534]"),
              std::string::npos);
    EXPECT_NE(draw(pixels, samples, one, 5).find("out must hold 6 values"), std::string::npos);
    // The largest valid request of each kind is accepted.
    out.assign(6, 0);
    EXPECT_NO_THROW(e.draw_fixed(pixels, samples, std::vector<draw_request>{{65534, 2}}, out));
    std::vector<float> none;
    EXPECT_NO_THROW(e.draw({}, {}, one, none));
}

/// Every prime below `limit`, by trial division (independent of the library's sieve).
std::vector<uint32_t> primes_below(uint32_t limit) {
    std::vector<uint32_t> primes;
    for (uint32_t n = 2; n < limit; ++n) {
        bool prime = true;
        for (uint32_t p : primes) {
            if (p * p > n) break;
            if (n % p == 0) {
                prime = false;
                break;
            }
        }
        if (prime) primes.push_back(n);
    }
    return primes;
}

/// floor(2^32 * the radical inverse of i in base b), exactly: digits e_k of i give
/// sum e_k b^-(k+1) = N / b^K with N an integer, and the floor is (N 2^32) / b^K.
uint32_t exact_radical_inverse(uint64_t i, uint64_t base) {
    unsigned __int128 n = 0, power = 1;
    for (; i != 0; i /= base) {
        n = n * base + i % base;
        power *= base;
    }
    return static_cast<uint32_t>((n << 32) / power);
}

TEST(RayBatchBounds, HaltonDrawsAtTheBoundAreExactRadicalInverses) {
    // Raw halton: the 1D draw at d is the radical inverse of the sample in the d-th prime (the
    // 65536th, 821641, at the bound); hammersley's position d the (d - 1)-th.
    const std::vector<uint32_t> primes = primes_below(821642);
    ASSERT_EQ(primes.size(), 65536u);
    ASSERT_EQ(primes.back(), 821641u);
    for (sampler_kind kind : {sampler_kind::halton, sampler_kind::hammersley})
        for (const std::string& isa : {std::string("scalar"), default_isa()}) {
            film_config f = test::film_of(kind, 64, 3, 2);
            f.randomize = randomize_mode::none;
            const engine e(f, {}, isa);
            batch b;
            for (uint32_t s = 0; s < 64; ++s) {
                b.pixels.push_back(s % 6);
                b.samples.push_back(s);
            }
            for (uint32_t d : {5u, 1000u, 12250u, 12251u, 40000u, max_draw_dimension - 1}) {
                std::vector<uint32_t> out(64);
                e.draw_fixed(b.pixels, b.samples, std::vector<draw_request>{{d, 1}}, out);
                const uint32_t base = primes[kind == sampler_kind::halton ? d : d - 1];
                for (uint32_t s = 0; s < 64; ++s)
                    ASSERT_EQ(out[s], exact_radical_inverse(s, base))
                        << sampler_name(kind) << " " << isa << " dimension " << d << " sample "
                        << s;
            }
        }
}

} // namespace

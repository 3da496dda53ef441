// SPDX-License-Identifier: MIT
// Properties of every pixel sampler, each stated so that a wrong implementation fails it.
#include "sampler_test_util.hpp"

#include "samplers/film_plan.hpp"
#include "samplers/stratified/family.hpp"
#include "strata/convert.hpp"
#include "strata/sequences.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>
#include <tuple>

namespace {

using namespace strata;
using test::column_index;
using test::fetch_pixel;
using test::film_of;
using test::full_request;

/// Cell index floor(x * n) of the float value of fraction u, computed exactly in double.
uint64_t cell(uint32_t u, uint64_t n) {
    return static_cast<uint64_t>(std::floor(static_cast<double>(to_unit_float(u)) * n));
}

bool one_per_cell(const std::vector<uint32_t>& v, uint64_t n) {
    std::set<uint64_t> cells;
    for (uint32_t u : v)
        cells.insert(cell(u, n));
    return cells.size() == v.size() && v.size() == n && *cells.rbegin() < n;
}

/// (0,m,2)-net check on 32-bit fractions: every elementary box of area 2^-m holds one point.
bool is_net(const std::vector<uint32_t>& x, const std::vector<uint32_t>& y) {
    const int m = std::bit_width(x.size()) - 1;
    if ((size_t{1} << m) != x.size()) return false;
    for (int a = 0; a <= m; ++a) {
        std::set<uint64_t> boxes;
        for (size_t i = 0; i < x.size(); ++i) {
            const uint64_t bx = a == 0 ? 0 : x[i] >> (32 - a);
            const uint64_t by = m - a == 0 ? 0 : y[i] >> (32 - (m - a));
            boxes.insert((bx << (m - a)) | by);
        }
        if (boxes.size() != x.size()) return false;
    }
    return true;
}

/// Whether the 2^m points (x, y) form a (0, m, 2)-net, with a bitmap per box shape instead of a
/// set (2^20 points stay fast).
bool is_net_bitmap(const std::vector<uint32_t>& x, const std::vector<uint32_t>& y, int m) {
    std::vector<bool> seen(size_t{1} << m);
    for (int a = 0; a <= m; ++a) {
        std::fill(seen.begin(), seen.end(), false);
        for (size_t i = 0; i < x.size(); ++i) {
            const uint64_t bx = a == 0 ? 0 : x[i] >> (32 - a);
            const uint64_t by = m - a == 0 ? 0 : y[i] >> (32 - (m - a));
            const uint64_t box = (bx << (m - a)) | by;
            if (seen[box]) return false;
            seen[box] = true;
        }
    }
    return true;
}

/// Whether the float values of v fall one per 1/n cell.
bool one_per_cell_bitmap(const std::vector<uint32_t>& v, uint64_t n) {
    std::vector<bool> seen(n);
    for (uint32_t u : v) {
        const uint64_t c = cell(u, n);
        if (c >= n || seen[c]) return false;
        seen[c] = true;
    }
    return v.size() == n;
}

// ---------------------------------------------------------------------------------------------
TEST(AllSamplers, MillionSamplesInOnePixelKeepTheirStructure) {
    // spp = 2^20.  Guards: zero-two's 32-bit sequence index s * n + k and the shuffle's
    // permutation width (a 16-bit width breaks the net); stratified's and lhs's stratum bounds
    // computed in 64 bits (i * 2^24 overflows 32 bits from i = 256 on, and the strata collide).
    constexpr uint32_t spp = 1u << 20;
    scene_request r;
    r.lens = r.time = true;
    {
        const auto p = fetch_pixel(engine(film_of(sampler_kind::zero_two, spp, 2, 2, 5), r), 1, 1);
        EXPECT_TRUE(is_net_bitmap(p.values[0], p.values[1], 20)) << "image";
        EXPECT_TRUE(is_net_bitmap(p.values[2], p.values[3], 20)) << "lens";
        EXPECT_TRUE(one_per_cell_bitmap(p.values[4], spp)) << "time";
    }
    {
        const auto p =
            fetch_pixel(engine(film_of(sampler_kind::stratified, spp, 2, 2, 5), r), 1, 0);
        std::vector<uint32_t> strata(spp);
        for (uint32_t s = 0; s < spp; ++s) // 1024 x 1024 strata, as one index
            strata[s] = static_cast<uint32_t>(cell(p.values[1][s], 1024) * 1024 +
                                              cell(p.values[0][s], 1024))
                        << 12;
        EXPECT_TRUE(one_per_cell_bitmap(strata, spp));
        EXPECT_TRUE(one_per_cell_bitmap(p.values[4], spp)) << "time";
    }
    {
        const auto p = fetch_pixel(engine(film_of(sampler_kind::lhs, spp, 2, 2, 5), r), 0, 1);
        for (int c = 0; c < 5; ++c)
            EXPECT_TRUE(one_per_cell_bitmap(p.values[c], spp)) << "column " << c;
    }
}

TEST(AllSamplers, InUnitInterval) {
    // Guard: every value is an integer fraction converted by to_unit_float (round toward zero),
    // so no seed, including 0 (mix32's fixed point) and 2^64 - 1, can give NaN or 1.0.
    for (sampler_kind kind : all_samplers())
        for (uint32_t spp : {1u, 3u, 16u})
            for (uint64_t seed : {uint64_t{0}, uint64_t{1}, uint64_t{1} << 63, ~uint64_t{0}}) {
                const engine e(film_of(kind, spp, 5, 3, seed), full_request());
                tile_buffer tile;
                e.fill_tile({0, 0, 5, 3}, tile);
                for (float v : tile.values) {
                    ASSERT_TRUE(v >= 0.0f && v < 1.0f)
                        << sampler_name(kind) << " spp " << spp << " seed " << seed << ": " << v;
                }
            }
}

TEST(AllSamplers, PixelsAndSeedsDecorrelate) {
    for (sampler_kind kind : all_samplers()) {
        const engine a(film_of(kind, 16, 4, 4, 1), {});
        const engine b(film_of(kind, 16, 4, 4, 2), {});
        const auto p00 = fetch_pixel(a, 0, 0), p10 = fetch_pixel(a, 1, 0),
                   q00 = fetch_pixel(b, 0, 0);
        EXPECT_NE(p00.values[0], p10.values[0]) << sampler_name(kind) << ": pixels identical";
        EXPECT_NE(p00.values[0], q00.values[0]) << sampler_name(kind) << ": seeds identical";
    }
}

TEST(AllSamplers, DimensionsKeepTheirValuesWhenEffectsChange) {
    // Dimensions have identities: adding lens, time or arrays never changes another column.
    // (Halton-family samplers pack primes onto present columns instead; see HaltonFamily.)
    for (sampler_kind kind : {sampler_kind::random, sampler_kind::stratified, sampler_kind::lhs,
                              sampler_kind::zero_two, sampler_kind::sobol, sampler_kind::zsobol,
                              sampler_kind::lattice, sampler_kind::pmj02, sampler_kind::pmj02bn}) {
        const film_config f = film_of(kind, 8, 3, 2, 42);
        const engine pinhole(f, {});
        scene_request lens_only;
        lens_only.lens = true;
        scene_request with_arrays = full_request();
        scene_request fewer = full_request();
        fewer.lens = false;
        fewer.arrays_2d.clear();
        const engine lens(f, lens_only), full(f, with_arrays), partial(f, fewer);
        const auto a = fetch_pixel(pinhole, 2, 1), b = fetch_pixel(lens, 2, 1),
                   c = fetch_pixel(full, 2, 1), d = fetch_pixel(partial, 2, 1);
        const std::string name(sampler_name(kind));
        for (const char* col : {"image.x", "image.y"}) {
            EXPECT_EQ(a.values[column_index(pinhole, col)], c.values[column_index(full, col)])
                << name << " " << col;
            EXPECT_EQ(a.values[column_index(pinhole, col)], d.values[column_index(partial, col)])
                << name << " " << col;
        }
        EXPECT_EQ(b.values[column_index(lens, "lens.v")], c.values[column_index(full, "lens.v")])
            << name;
        for (const char* col : {"time", "array1d[1][2]"})
            EXPECT_EQ(c.values[column_index(full, col)], d.values[column_index(partial, col)])
                << name << " " << col;
    }
}

// ---------------------------------------------------------------------------------------------
TEST(ZeroTwo, ElementaryIntervals) {
    // XOR scrambles and the shuffle both keep every pixel's points a net; so does the raw pattern.
    for (randomize_mode mode : randomize_modes(sampler_kind::zero_two))
        for (uint32_t spp : {1u, 2u, 16u, 64u, 256u}) {
            film_config f = film_of(sampler_kind::zero_two, spp, 3, 3, 9);
            f.randomize = mode;
            const engine e(f, full_request());
            for (uint32_t px = 0; px < 3; ++px) {
                const auto p = fetch_pixel(e, px, 2);
                for (const char* dim : {"image", "lens"}) {
                    const std::string x = std::string(dim) + (dim[0] == 'i' ? ".x" : ".u");
                    const std::string y = std::string(dim) + (dim[0] == 'i' ? ".y" : ".v");
                    EXPECT_TRUE(is_net(p.values[column_index(e, x)], p.values[column_index(e, y)]))
                        << dim << " spp " << spp;
                }
                EXPECT_TRUE(one_per_cell(p.values[column_index(e, "time")], spp));
            }
        }
}

TEST(ZeroTwo, ArraysAreNetsWithinAndAcrossSamples) {
    const uint32_t spp = 16, n = 4;
    const engine e(film_of(sampler_kind::zero_two, spp, 2, 2, 5), full_request());
    const auto p = fetch_pixel(e, 1, 1);
    std::vector<uint32_t> all_x, all_y, all_1d;
    for (uint32_t s = 0; s < spp; ++s) {
        std::vector<uint32_t> xs, ys, ones;
        for (uint32_t k = 0; k < n; ++k) {
            const std::string base = "array2d[0][" + std::to_string(k) + "]";
            xs.push_back(p.values[column_index(e, base + ".x")][s]);
            ys.push_back(p.values[column_index(e, base + ".y")][s]);
            ones.push_back(p.values[column_index(e, "array1d[1][" + std::to_string(k) + "]")][s]);
        }
        EXPECT_TRUE(is_net(xs, ys)) << "sample " << s;
        EXPECT_TRUE(one_per_cell(ones, n)) << "sample " << s;
        all_x.insert(all_x.end(), xs.begin(), xs.end());
        all_y.insert(all_y.end(), ys.begin(), ys.end());
        all_1d.insert(all_1d.end(), ones.begin(), ones.end());
    }
    EXPECT_TRUE(is_net(all_x, all_y));
    EXPECT_TRUE(one_per_cell(all_1d, n * spp));
}

TEST(ZeroTwo, ArrayElementsShuffledWithinBlocks) {
    // Element k of a sample's block of n = 4 points is point pi(k) of the block.  The top two
    // bits of a van der Corput value are the mirrored low two index bits, XOR a per-pixel mask, so
    // without the within-block shuffle every sample of a pixel shows the same top-bit pattern.
    const engine e(film_of(sampler_kind::zero_two, 16, 4, 4, 12), full_request());
    int shuffled_pixels = 0;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const auto p = fetch_pixel(e, x, y);
            std::set<uint32_t> patterns;
            for (uint32_t s = 0; s < 16; ++s) {
                uint32_t pattern = 0;
                for (uint32_t k = 0; k < 4; ++k)
                    pattern =
                        pattern * 4 +
                        (p.values[column_index(e, "array1d[1][" + std::to_string(k) + "]")][s] >>
                         30);
                patterns.insert(pattern);
            }
            shuffled_pixels += patterns.size() > 1;
        }
    EXPECT_EQ(shuffled_pixels, 16);
}

TEST(ZeroTwo, RawPatternIsTheSequence) {
    film_config f = film_of(sampler_kind::zero_two, 8, 2, 2);
    f.randomize = randomize_mode::none;
    const engine e(f, full_request());
    const auto p = fetch_pixel(e, 1, 0);
    for (uint32_t s = 0; s < 8; ++s) {
        EXPECT_EQ(p.values[column_index(e, "image.x")][s], van_der_corput32(s));
        EXPECT_EQ(p.values[column_index(e, "image.y")][s], sobol2_32(s));
        EXPECT_EQ(p.values[column_index(e, "lens.v")][s], sobol2_32(s));
        EXPECT_EQ(p.values[column_index(e, "time")][s], van_der_corput32(s));
        for (uint32_t k = 0; k < 4; ++k) {
            EXPECT_EQ(p.values[column_index(e, "array2d[0][" + std::to_string(k) + "].y")][s],
                      sobol2_32(s * 4 + k));
            EXPECT_EQ(p.values[column_index(e, "array1d[0][" + std::to_string(k % 3) + "]")][s],
                      van_der_corput32(s * 4 + k % 3)); // array of 3 rounds up to 4
        }
    }
    EXPECT_EQ(fetch_pixel(e, 0, 0).values, p.values) << "raw pattern must not depend on pixel";
}

TEST(ZeroTwo, RoundsSppAndArraysUpWithWarnings) {
    scene_request r;
    r.arrays_1d = {3};
    const engine e(film_of(sampler_kind::zero_two, 100), r);
    EXPECT_EQ(e.layout().spp, 128u);
    EXPECT_EQ(e.layout().columns.size(), 2u + 4u);
    ASSERT_EQ(e.layout().warnings.size(), 2u);
    EXPECT_NE(e.layout().warnings[0].find("100 rounded up to 128"), std::string::npos);
}

TEST(ZeroTwo, ImagePrefixesAreNets) {
    // The default keeps the image in sequence order: every prefix of 2^j of a pixel's image
    // samples is a (0,j,2)-net (progressive and adaptive renderers stop at any power of two).
    // shuffle-all (pbrt-v2's order) does not keep that, which the test shows it can detect.
    auto prefixes_are_nets = [](const test::pixel_values& p) {
        for (uint32_t n = 1; n <= p.spp; n *= 2) {
            const uint32_t j = static_cast<uint32_t>(std::bit_width(n) - 1);
            for (uint32_t a = 0; a <= j; ++a) {
                std::set<std::pair<uint32_t, uint32_t>> cells;
                for (uint32_t s = 0; s < n; ++s)
                    cells.insert({a == 0 ? 0 : p.values[0][s] >> (32 - a),
                                  j - a == 0 ? 0 : p.values[1][s] >> (32 - (j - a))});
                if (cells.size() != n) return false;
            }
        }
        return true;
    };
    for (randomize_mode mode :
         {randomize_mode::standard, randomize_mode::fast_owen, randomize_mode::owen,
          randomize_mode::scramble, randomize_mode::none}) {
        film_config f = film_of(sampler_kind::zero_two, 64, 4, 4, 17);
        f.randomize = mode;
        const engine e(f, full_request());
        for (uint32_t y = 0; y < 4; ++y)
            for (uint32_t x = 0; x < 4; ++x)
                ASSERT_TRUE(prefixes_are_nets(fetch_pixel(e, x, y)))
                    << randomize_name(mode) << " pixel " << x << "," << y;
    }
    film_config all = film_of(sampler_kind::zero_two, 64, 4, 4, 17);
    all.randomize = randomize_mode::shuffle_all;
    const engine e(all, full_request());
    int broken = 0;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x)
            broken += !prefixes_are_nets(fetch_pixel(e, x, y));
    EXPECT_GT(broken, 12) << "shuffle-all keeps prefixes nets by chance in most pixels?";
}

TEST(ZeroTwo, ShuffleDecorrelatesDimensions) {
    // Without the per-dimension shuffle, image.x and lens.u of a pixel are the same van der
    // Corput points under different XOR masks, strongly correlated sample by sample.
    const uint32_t spp = 16;
    scene_request r;
    r.lens = true;
    for (randomize_mode mode : randomize_modes(sampler_kind::zero_two)) {
        film_config f = film_of(sampler_kind::zero_two, spp, 16, 16, 3);
        f.randomize = mode;
        const engine e(f, r);
        double mean_abs_r = 0;
        for (uint32_t y = 0; y < 16; ++y)
            for (uint32_t x = 0; x < 16; ++x) {
                const auto p = fetch_pixel(e, x, y);
                double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
                for (uint32_t s = 0; s < spp; ++s) {
                    const double a = to_unit_float(p.values[0][s]),
                                 b = to_unit_float(p.values[2][s]);
                    sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
                }
                const double cov = sxy / spp - sx * sy / spp / spp;
                const double va = sxx / spp - sx * sx / spp / spp,
                             vb = syy / spp - sy * sy / spp / spp;
                mean_abs_r += std::abs(cov / std::sqrt(va * vb)) / 256;
            }
        if (mode == randomize_mode::standard || mode == randomize_mode::fast_owen ||
            mode == randomize_mode::owen || mode == randomize_mode::shuffle_all)
            EXPECT_LT(mean_abs_r, 0.35) << randomize_name(mode) << " keeps the shuffle";
        else if (mode == randomize_mode::none)
            EXPECT_GT(mean_abs_r, 0.9); // the raw pattern pairs identical values
        else
            EXPECT_GT(mean_abs_r, 0.5) << "XOR scrambles alone keep the sequence order";
    }
}

// ---------------------------------------------------------------------------------------------
TEST(StrataSplit, NearSquare) {
    using P = std::pair<uint32_t, uint32_t>;
    EXPECT_EQ(strata_split(1), P(1, 1));
    EXPECT_EQ(strata_split(2), P(2, 1));
    EXPECT_EQ(strata_split(12), P(4, 3));
    EXPECT_EQ(strata_split(16), P(4, 4));
    EXPECT_EQ(strata_split(17), P(17, 1));
    EXPECT_EQ(strata_split(100), P(10, 10));
    EXPECT_EQ(strata_split(1000), P(40, 25));
}

TEST(StratumPoint, StaysInsideItsStratumAfterConversion) {
    // The extreme jitters put the value at the very ends of its stratum; after the float
    // conversion it must still be inside: stratum <= f * n < stratum + 1 (exact in double).
    for (uint32_t n : {1u, 2u, 3u, 5u, 7u, 12u, 100u, 1000u, 65535u, (1u << 24) - 1, 1u << 24}) {
        const uint32_t step = n > 4096 ? n / 4093 : 1;
        for (uint32_t i = 0; i < n; i += (i + 2 >= n ? 1 : step))
            for (uint32_t jitter : {0u, 1u, 0x80000000u, 0xFFFFFFFEu, 0xFFFFFFFFu}) {
                const double f = to_unit_float(samplers::stratified::stratum_point(i, n, jitter));
                ASSERT_EQ(std::floor(f * n), i)
                    << "n=" << n << " stratum " << i << " jitter " << jitter;
            }
    }
}

TEST(Stratified, OneSamplePerStratum) {
    // Prime (2, 3, 17) and non-square (12, 100, 1000) spp.  Guard: strata_split's divisor search
    // and the inward-rounded stratum bounds (plain i / n ends let a float land in the next
    // stratum when n is not a power of two).
    for (uint32_t spp : {1u, 2u, 3u, 12u, 16u, 17u, 100u, 1000u}) {
        for (bool jitter : {true, false}) {
            film_config f = film_of(sampler_kind::stratified, spp, 3, 2, 11);
            f.jitter = jitter;
            const engine e(f, full_request());
            EXPECT_EQ(uint64_t{e.layout().strata_x} * e.layout().strata_y, spp);
            const auto [nx, ny] = strata_split(spp);
            for (uint32_t px = 0; px < 3; ++px) {
                const auto p = fetch_pixel(e, px, 1);
                for (const auto& [xs, ys] :
                     {std::pair{"image.x", "image.y"}, std::pair{"lens.u", "lens.v"}}) {
                    std::set<uint64_t> strata;
                    const auto& X = p.values[column_index(e, xs)];
                    const auto& Y = p.values[column_index(e, ys)];
                    for (uint32_t s = 0; s < spp; ++s)
                        strata.insert(cell(Y[s], ny) * nx + cell(X[s], nx));
                    EXPECT_EQ(strata.size(), spp) << xs << " spp " << spp;
                }
                EXPECT_TRUE(one_per_cell(p.values[column_index(e, "time")], spp)) << spp;
            }
        }
    }
}

TEST(Stratified, ArraysStratifiedPerSample) {
    const engine e(film_of(sampler_kind::stratified, 6, 2, 2, 3), full_request());
    const auto p = fetch_pixel(e, 0, 1);
    for (uint32_t s = 0; s < 6; ++s) {
        std::vector<uint32_t> ones;
        for (uint32_t k = 0; k < 3; ++k)
            ones.push_back(p.values[column_index(e, "array1d[0][" + std::to_string(k) + "]")][s]);
        EXPECT_TRUE(one_per_cell(ones, 3));
        std::set<uint64_t> strata; // 5 values: 5 x 1 strata
        for (uint32_t k = 0; k < 5; ++k)
            strata.insert(
                cell(p.values[column_index(e, "array2d[1][" + std::to_string(k) + "].x")][s], 5));
        EXPECT_EQ(strata.size(), 5u);
    }
}

TEST(Stratified, CentredWithoutJitterAndRowMajorWhenRaw) {
    for (auto mode : {randomize_mode::standard, randomize_mode::none}) {
        film_config f = film_of(sampler_kind::stratified, 12, 2, 2, 4);
        f.jitter = false;
        f.randomize = mode;
        const engine e(f, {});
        const auto p = fetch_pixel(e, 1, 1);
        for (uint32_t s = 0; s < 12; ++s) {
            const double x = to_unit_float(p.values[0][s]), y = to_unit_float(p.values[1][s]);
            const double cx = (std::floor(x * 4) + 0.5) / 4, cy = (std::floor(y * 3) + 0.5) / 3;
            EXPECT_NEAR(x, cx, 0x1p-23);
            EXPECT_NEAR(y, cy, 0x1p-23);
            if (mode == randomize_mode::none) {
                EXPECT_NEAR(x, (s % 4 + 0.5) / 4, 0x1p-23);
                EXPECT_NEAR(y, (s / 4 + 0.5) / 3, 0x1p-23);
            }
        }
    }
}

TEST(Stratified, JitterCoversTheStratum) {
    // Jitter is uniform inside a stratum: over many pixels, offsets fill all 4 quarters of it.
    const engine e(film_of(sampler_kind::stratified, 4, 16, 16, 8), {});
    std::set<uint64_t> quarters;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const auto p = fetch_pixel(e, x, y);
            for (uint32_t u : p.values[0])
                quarters.insert(cell(u, 8) % 4); // 2 strata along x
        }
    EXPECT_EQ(quarters.size(), 4u);
}

// ---------------------------------------------------------------------------------------------
TEST(LatinHypercube, OneSamplePerRowInEveryComponent) {
    for (uint32_t spp : {1u, 5u, 16u, 97u}) {
        const engine e(film_of(sampler_kind::lhs, spp, 2, 2, 6), full_request());
        const auto p = fetch_pixel(e, 1, 0);
        for (const char* col : {"image.x", "image.y", "lens.u", "lens.v", "time"})
            EXPECT_TRUE(one_per_cell(p.values[column_index(e, col)], spp)) << col << " " << spp;
        for (uint32_t s = 0; s < spp; ++s) {
            std::vector<uint32_t> xs, ys;
            for (uint32_t k = 0; k < 5; ++k) {
                const std::string base = "array2d[1][" + std::to_string(k) + "]";
                xs.push_back(p.values[column_index(e, base + ".x")][s]);
                ys.push_back(p.values[column_index(e, base + ".y")][s]);
            }
            EXPECT_TRUE(one_per_cell(xs, 5) && one_per_cell(ys, 5));
        }
    }
}

TEST(LatinHypercube, ComponentsArePermutedIndependently) {
    const uint32_t spp = 16;
    const engine e(film_of(sampler_kind::lhs, spp, 8, 8, 6), {});
    int diagonal_pixels = 0;
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) {
            const auto p = fetch_pixel(e, x, y);
            bool diagonal = true;
            for (uint32_t s = 0; s < spp; ++s)
                diagonal = diagonal && cell(p.values[0][s], spp) == cell(p.values[1][s], spp);
            diagonal_pixels += diagonal;
        }
    EXPECT_EQ(diagonal_pixels, 0);
}

TEST(LatinHypercube, RawIsCentredDiagonal) {
    film_config f = film_of(sampler_kind::lhs, 7);
    f.randomize = randomize_mode::none;
    const engine e(f, {});
    const auto p = fetch_pixel(e, 3, 3);
    for (uint32_t s = 0; s < 7; ++s) {
        EXPECT_NEAR(to_unit_float(p.values[0][s]), (s + 0.5) / 7, 0x1p-23);
        EXPECT_EQ(p.values[0][s], p.values[1][s]);
    }
}

// ---------------------------------------------------------------------------------------------
TEST(Random, UniformAndDistinct) {
    const engine e(film_of(sampler_kind::random, 64, 16, 16, 1), full_request());
    double sum = 0;
    uint64_t count = 0, low_quarter = 0;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const auto p = fetch_pixel(e, x, y);
            for (const auto& col : p.values) {
                std::set<uint32_t> distinct(col.begin(), col.end());
                ASSERT_GE(distinct.size(), col.size() - 1);
                for (uint32_t u : col) {
                    sum += to_unit_float(u);
                    low_quarter += u < 0x40000000u;
                    ++count;
                }
            }
        }
    // Mean 1/2 with standard error sqrt(1/12 / count); 6 sigma bounds.
    EXPECT_NEAR(sum / count, 0.5, 6 * std::sqrt(1.0 / 12 / count));
    EXPECT_NEAR(double(low_quarter) / count, 0.25, 6 * std::sqrt(0.25 * 0.75 / count));
}

TEST(Random, RawPatternIsRefused) {
    film_config f = film_of(sampler_kind::random, 4);
    f.randomize = randomize_mode::none;
    EXPECT_THROW(engine(f, {}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
TEST(HaltonFamily, RawColumnsAreTheSequenceDimensions) {
    for (sampler_kind kind : {sampler_kind::halton, sampler_kind::hammersley,
                              sampler_kind::halton_zaremba, sampler_kind::hammersley_zaremba}) {
        film_config f = film_of(kind, 12, 2, 2);
        f.randomize = randomize_mode::none;
        const engine e(f, full_request());
        const bool hammersley =
            kind == sampler_kind::hammersley || kind == sampler_kind::hammersley_zaremba;
        const bool folded =
            kind == sampler_kind::halton_zaremba || kind == sampler_kind::hammersley_zaremba;
        const auto p = fetch_pixel(e, 1, 1);
        for (uint32_t c = 0; c < p.values.size(); ++c)
            for (uint32_t s = 0; s < 12; ++s) {
                uint32_t expected;
                if (hammersley && c == 0)
                    expected = hammersley_first_fixed32(s, 12);
                else
                    expected =
                        radical_inverse_fixed32({prime(hammersley ? c - 1 : c),
                                                 folded ? digit_fold::zaremba : digit_fold::none},
                                                s);
                ASSERT_EQ(p.values[c][s], expected) << sampler_name(kind) << " col " << c;
            }
    }
}

TEST(HaltonFamily, FirstPointsOfHaltonTwoThree) {
    // (0,0) (1/2,1/3) (1/4,2/3) (3/4,1/9) (1/8,4/9): exact 32-bit floors.
    film_config f = film_of(sampler_kind::halton, 5);
    f.randomize = randomize_mode::none;
    const auto p = fetch_pixel(engine(f, {}), 0, 0);
    const uint32_t x[5] = {0, 0x80000000u, 0x40000000u, 0xC0000000u, 0x20000000u};
    const uint32_t y[5] = {0, 0x55555555u, 0xAAAAAAAAu, 0x1C71C71Cu, 0x71C71C71u};
    for (int s = 0; s < 5; ++s) {
        EXPECT_EQ(p.values[0][s], x[s]);
        EXPECT_EQ(p.values[1][s], y[s]);
    }
}

TEST(HaltonFamily, RotationIsOneShiftPerPixelAndColumn) {
    for (sampler_kind kind : {sampler_kind::halton, sampler_kind::hammersley_zaremba}) {
        film_config raw_f = film_of(kind, 16, 4, 4, 77), rotate_f = raw_f;
        raw_f.randomize = randomize_mode::none;
        rotate_f.randomize = randomize_mode::rotate;
        const engine rotated(rotate_f, full_request()), raw(raw_f, full_request());
        std::set<uint32_t> shifts;
        for (uint32_t px = 0; px < 4; ++px) {
            const auto a = fetch_pixel(rotated, px, 2), b = fetch_pixel(raw, px, 2);
            for (uint32_t c = 0; c < a.values.size(); ++c) {
                const uint32_t shift = a.values[c][0] - b.values[c][0];
                for (uint32_t s = 1; s < 16; ++s)
                    ASSERT_EQ(a.values[c][s] - b.values[c][s], shift);
                shifts.insert(shift);
            }
        }
        EXPECT_GT(shifts.size(), 4 * rotated.layout().columns.size() - 2);
    }
}

TEST(HaltonFamily, DigitPermutationsKeepPrefixesStratified) {
    // With random digit permutations the first b^k samples of the column of base b still fall
    // one per 1/b^k interval (a rotation would shift the intervals), yet every pixel differs.
    for (sampler_kind kind : {sampler_kind::halton, sampler_kind::halton_zaremba}) {
        for (auto [spp, column, base] : {std::tuple{16u, 0u, 2u}, {27u, 1u, 3u}, {25u, 2u, 5u}}) {
            film_config f = film_of(kind, spp, 3, 2, 41);
            f.randomize = randomize_mode::scramble;
            scene_request r;
            r.lens = true;
            const engine e(f, r);
            film_config raw_f = f;
            raw_f.randomize = randomize_mode::none;
            const auto raw = fetch_pixel(engine(raw_f, r), 0, 0).values[column];
            std::set<std::vector<uint32_t>> patterns;
            for (uint32_t px = 0; px < 3; ++px) {
                const auto v = fetch_pixel(e, px, 1).values[column];
                for (uint32_t k = base; k <= spp; k *= base)
                    EXPECT_TRUE(one_per_cell({v.begin(), v.begin() + k}, k))
                        << sampler_name(kind) << " base " << base << " prefix " << k;
                EXPECT_NE(v, raw);
                patterns.insert(v);
            }
            EXPECT_EQ(patterns.size(), 3u) << "pixels must get their own permutations";
        }
    }
}

TEST(HaltonFamily, ScrambleIsRefusedWhereItHasNoMeaning) {
    for (sampler_kind kind : {sampler_kind::random, sampler_kind::stratified, sampler_kind::lhs}) {
        film_config f = film_of(kind, 4);
        f.randomize = randomize_mode::scramble;
        EXPECT_THROW(engine(f, {}), std::invalid_argument) << sampler_name(kind);
    }
}

TEST(HaltonFamily, HammersleyFirstColumnIsStratified) {
    const engine e(film_of(sampler_kind::hammersley, 10, 2, 2, 3), {});
    // A rotation of s/N keeps one sample per 1/N interval (mod 1).
    EXPECT_TRUE(one_per_cell(fetch_pixel(e, 1, 1).values[0], 10));
}

TEST(HaltonFamily, TooManyColumnsAreRefused) {
    // Past 1000 dimensions.  Guard: the prime-count check in resolve_layout (without it column
    // 12252 would read past the prime table).
    scene_request r;
    r.arrays_1d = std::vector<uint32_t>(200, 64); // 12800 + 2 columns > 12251 primes
    EXPECT_THROW(engine(film_of(sampler_kind::halton, 1), r), std::invalid_argument);
    r.arrays_1d.resize(15); // 16 arrays of 64: 1026 columns, Halton past 1000 dimensions
    r.arrays_1d.push_back(64);
    const engine e(film_of(sampler_kind::halton, 2), r);
    EXPECT_EQ(e.layout().columns.size(), 2u + 16u * 64u);
    const auto p = fetch_pixel(e, 0, 0);
    EXPECT_EQ(p.values.size(), 1026u);
}

} // namespace

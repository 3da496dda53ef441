// SPDX-License-Identifier: MIT
// The Sobol' pixel samplers.  sobol: every pixel's sample f is the one point of the global
// sequence's f-th net that falls in it, aligned pixel blocks form nets and the lens pair keeps the
// t-value its generator matrices give.  zsobol: aligned blocks of 4^j pixels form nets, and the
// error image of a smooth integrand has less low-frequency energy than random's and zero-two's.
#include "quality/spectrum.hpp"
#include "reference/sobol.hpp"
#include "reference/sobol_samplers.hpp"
#include "sampler_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace strata;
using namespace strata::test;

film_config sobol_film(sampler_kind kind, uint32_t w, uint32_t h, uint32_t spp, randomize_mode mode,
                       uint64_t seed = 5) {
    film_config f = film_of(kind, spp, w, h, seed);
    f.randomize = mode;
    return f;
}

/// Whether the points (x, y), coordinates of `bits` bits each (fractions of 2^bits), form a
/// (t, M, 2)-net: each of the 2^(M - t) elementary intervals of every shape holds 2^t of them.
bool is_net(const std::vector<uint64_t>& x, const std::vector<uint64_t>& y, uint32_t bits,
            uint32_t t) {
    const size_t n = x.size();
    const uint32_t M = static_cast<uint32_t>(std::bit_width(n) - 1);
    if ((size_t{1} << M) != n || t > M) return false;
    const uint32_t k = M - t;
    for (uint32_t a = 0; a <= k; ++a) {
        std::vector<uint32_t> count(size_t{1} << k, 0);
        for (size_t i = 0; i < n; ++i) {
            const uint64_t cx = a == 0 ? 0 : x[i] >> (bits - a);
            const uint64_t cy = k - a == 0 ? 0 : y[i] >> (bits - (k - a));
            ++count[(cx << (k - a)) | cy];
        }
        for (uint32_t c : count)
            if (c != (1u << t)) return false;
    }
    return true;
}

/// The smallest t for which the points are a (t, M, 2)-net.
uint32_t net_quality(const std::vector<uint64_t>& x, const std::vector<uint64_t>& y,
                     uint32_t bits) {
    const uint32_t M = static_cast<uint32_t>(std::bit_width(x.size()) - 1);
    for (uint32_t t = 0; t <= M; ++t)
        if (is_net(x, y, bits, t)) return t;
    return M + 1;
}

/// The t-value of the first 2^M points of Sobol' dimensions (d0, d1), from their generator
/// matrices alone (Niederreiter 1992, the rank criterion): the smallest t such that the first
/// a rows of one and b rows of the other, over the first M index bits, are independent for
/// every a + b = M - t.
uint32_t matrix_t_value(uint32_t d0, uint32_t d1, uint32_t M) {
    auto row = [&](uint32_t dim, uint32_t r) { // output bit r (from the top) as an index mask
        uint64_t v = 0;
        for (uint32_t c = 0; c < M; ++c)
            v |= uint64_t{(reference::sobol_matrices[dim][c] >> (31 - r)) & 1u} << c;
        return v;
    };
    auto rank = [](std::vector<uint64_t> rows) {
        uint32_t r = 0;
        for (int bit = 63; bit >= 0; --bit) {
            auto it = std::find_if(rows.begin() + r, rows.end(),
                                   [&](uint64_t v) { return (v >> bit) & 1; });
            if (it == rows.end()) continue;
            std::swap(*it, rows[r]);
            for (size_t i = 0; i < rows.size(); ++i)
                if (i != r && ((rows[i] >> bit) & 1)) rows[i] ^= rows[r];
            ++r;
        }
        return r;
    };
    for (uint32_t t = 0; t <= M; ++t) {
        bool ok = true;
        for (uint32_t a = 0; a <= M - t && ok; ++a) {
            std::vector<uint64_t> rows;
            for (uint32_t r = 0; r < a; ++r)
                rows.push_back(row(d0, r));
            for (uint32_t r = 0; r < M - t - a; ++r)
                rows.push_back(row(d1, r));
            ok = rank(rows) == M - t;
        }
        if (ok) return t;
    }
    return M + 1;
}

const randomize_mode sobol_modes[] = {randomize_mode::standard, randomize_mode::none,
                                      randomize_mode::xor_shift, randomize_mode::fast_owen,
                                      randomize_mode::owen};

// ---------------------------------------------------------------------------------------------
TEST(SobolSampler, PixelIndexIsThePixelsPointOfTheNet) {
    std::mt19937_64 rng(3);
    for (uint32_t m : {0u, 1u, 2u, 5u, 10u, 16u, 20u}) {
        const reference::sobol_pixel_grid grid(m);
        for (int trial = 0; trial < 2000; ++trial) {
            const uint32_t px = m == 0 ? 0 : static_cast<uint32_t>(rng() >> (64 - m));
            const uint32_t py = m == 0 ? 0 : static_cast<uint32_t>(rng() >> (64 - m));
            const uint64_t f = rng() >> (64 - (52 - 2 * m));
            const uint64_t a = grid.index(px, py, f);
            ASSERT_EQ(a >> (2 * m), f) << "m " << m;
            if (m == 0) continue;
            ASSERT_EQ(reference::sobol_unscrambled(a, 0) >> (32 - m), px) << "m " << m;
            ASSERT_EQ(reference::sobol_unscrambled(a, 1) >> (32 - m), py) << "m " << m;
        }
    }
}

/// Image samples of a block of pixels as fractions of the block, 32 + j bits each.
void block_points(const engine& e, uint32_t bx, uint32_t by, uint32_t j, std::vector<uint64_t>& x,
                  std::vector<uint64_t>& y) {
    x.clear();
    y.clear();
    for (uint32_t py = by; py < by + (1u << j); ++py)
        for (uint32_t px = bx; px < bx + (1u << j); ++px) {
            const auto p = fetch_pixel(e, px, py);
            for (uint32_t s = 0; s < p.spp; ++s) {
                x.push_back((uint64_t{px - bx} << 32) | p.values[0][s]);
                y.push_back((uint64_t{py - by} << 32) | p.values[1][s]);
            }
        }
}

TEST(SobolSampler, AlignedPixelBlocksAreNets) {
    // A film whose power-of-two extent is 8: blocks of 1, 2, 4 and 8 pixels aside.
    for (randomize_mode mode : sobol_modes)
        for (uint32_t spp : {1u, 2u, 8u}) {
            const engine e(sobol_film(sampler_kind::sobol, 8, 8, spp, mode), {});
            std::vector<uint64_t> x, y;
            for (uint32_t j = 0; j <= 3; ++j)
                for (uint32_t by = 0; by < 8; by += 1u << j)
                    for (uint32_t bx = 0; bx < 8; bx += 1u << j) {
                        block_points(e, bx, by, j, x, y);
                        ASSERT_TRUE(is_net(x, y, 32 + j, 0))
                            << randomize_name(mode) << " spp " << spp << " block " << bx << ","
                            << by << " of side " << (1u << j);
                    }
        }
}

TEST(SobolSampler, SamplesStayInTheirPixelsOnFilmsThatAreNotSquare) {
    // 6 x 3 pixels inside an extent of 8: every pixel still gets its own 2^k samples, which form
    // a net of the pixel (j = 0) whatever the randomization.
    for (randomize_mode mode : sobol_modes) {
        const engine e(sobol_film(sampler_kind::sobol, 6, 3, 16, mode), {});
        std::vector<uint64_t> x, y;
        for (uint32_t py = 0; py < 3; ++py)
            for (uint32_t px = 0; px < 6; ++px) {
                block_points(e, px, py, 0, x, y);
                ASSERT_TRUE(is_net(x, y, 32, 0)) << randomize_name(mode);
            }
    }
}

TEST(SobolSampler, LensPairsKeepTheirTValue) {
    // Over the whole 8 x 8 film the lens samples are the first 2^(6 + k) points of Sobol'
    // dimensions 2 and 3: their t-value is the generator matrices' (computed by rank), with every
    // scramble (all keep nets: they are nested scrambles of each coordinate).
    scene_request lens;
    lens.lens = true;
    for (uint32_t spp : {1u, 4u, 16u}) {
        const uint32_t M = 6 + static_cast<uint32_t>(std::bit_width(spp) - 1);
        const uint32_t expected = matrix_t_value(2, 3, M);
        for (randomize_mode mode : sobol_modes) {
            const engine e(sobol_film(sampler_kind::sobol, 8, 8, spp, mode), lens);
            std::vector<uint64_t> u, v;
            for (uint32_t py = 0; py < 8; ++py)
                for (uint32_t px = 0; px < 8; ++px) {
                    const auto p = fetch_pixel(e, px, py);
                    for (uint32_t s = 0; s < spp; ++s) {
                        u.push_back(p.values[2][s]);
                        v.push_back(p.values[3][s]);
                    }
                }
            EXPECT_EQ(net_quality(u, v, 32), expected)
                << randomize_name(mode) << " spp " << spp << " M " << M;
        }
    }
}

TEST(SobolSampler, ArraysAreStratifiedPerPixel) {
    // An array of n values per sample takes the pixel's n x spp samples of one dimension: a
    // (0,1)-sequence segment, so they are stratified in n x spp intervals.
    scene_request arrays;
    arrays.arrays_1d = {4};
    for (randomize_mode mode : sobol_modes) {
        const engine e(sobol_film(sampler_kind::sobol, 4, 4, 8, mode), arrays);
        const auto p = fetch_pixel(e, 3, 1);
        std::vector<uint32_t> cells;
        for (uint32_t k = 0; k < 4; ++k)
            for (uint32_t v : p.values[column_index(e, "array1d[0][" + std::to_string(k) + "]")])
                cells.push_back(v >> 27); // 32 intervals
        std::sort(cells.begin(), cells.end());
        for (uint32_t i = 0; i < 32; ++i)
            ASSERT_EQ(cells[i], i) << randomize_name(mode);
    }
}

TEST(SobolSampler, RefusesFilmsPastTheIndexBits) {
    // 2^20 pixels aside leave 12 index bits: spp 4096 fits, 8192 does not; arrays count too.
    EXPECT_NO_THROW(resolve_layout(
        sobol_film(sampler_kind::sobol, 1u << 20, 1, 4096, randomize_mode::standard), {}));
    EXPECT_THROW(
        resolve_layout(sobol_film(sampler_kind::sobol, 1u << 20, 1, 8192, randomize_mode::standard),
                       {}),
        std::invalid_argument);
    scene_request arrays;
    arrays.arrays_2d = {4};
    EXPECT_THROW(
        resolve_layout(
            sobol_film(sampler_kind::zsobol, 1, 1u << 20, 2048, randomize_mode::standard), arrays),
        std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
TEST(ZSobol, PermuteDigitIsAUniformChoiceOfAllPermutations) {
    // Every key gives a permutation of {0,1,2,3}; over all 2^24 key prefixes each of the 24
    // permutations appears within one count of 2^24 / 24.
    std::vector<uint32_t> count(256, 0);
    for (uint32_t high = 0; high < (1u << 24); ++high) {
        const uint32_t key = high << 8 | (high & 0xff);
        uint32_t code = 0, seen = 0;
        for (uint32_t d = 0; d < 4; ++d) {
            const uint32_t image = reference::permute_digit(key, d);
            ASSERT_LT(image, 4u);
            seen |= 1u << image;
            code |= image << (2 * d);
        }
        ASSERT_EQ(seen, 0xfu);
        ++count[code];
    }
    uint32_t distinct = 0;
    for (uint32_t c : count)
        if (c != 0) {
            ++distinct;
            EXPECT_NEAR(static_cast<double>(c), (1u << 24) / 24.0, 1.0);
        }
    EXPECT_EQ(distinct, 24u);
}

TEST(ZSobol, AlignedBlocksOf4jPixelsAreNets) {
    // The pixels of an aligned 2^j x 2^j block hold an aligned block of 4^j x spp indices of the
    // (0,2)-sequence, so their image (and lens) samples together form a (0, 2j + k, 2)-net of the
    // unit square, for even and odd k and every randomization.
    scene_request lens;
    lens.lens = true;
    for (randomize_mode mode : sobol_modes)
        for (uint32_t spp : {1u, 2u, 4u, 32u}) {
            const engine e(sobol_film(sampler_kind::zsobol, 8, 8, spp, mode), lens);
            for (uint32_t j = 0; j <= 3; ++j)
                for (uint32_t by = 0; by < 8; by += 1u << j)
                    for (uint32_t bx = 0; bx < 8; bx += 1u << j)
                        for (uint32_t c : {0u, 2u}) {
                            std::vector<uint64_t> x, y;
                            for (uint32_t py = by; py < by + (1u << j); ++py)
                                for (uint32_t px = bx; px < bx + (1u << j); ++px) {
                                    const auto p = fetch_pixel(e, px, py);
                                    x.insert(x.end(), p.values[c].begin(), p.values[c].end());
                                    y.insert(y.end(), p.values[c + 1].begin(),
                                             p.values[c + 1].end());
                                }
                            ASSERT_TRUE(is_net(x, y, 32, 0))
                                << randomize_name(mode) << " spp " << spp << " side " << (1u << j)
                                << " column " << c;
                        }
        }
}

TEST(ZSobol, TheSpectrumMeasureSeparatesLowFromHighFrequencies) {
    // A slow cosine is all low frequency, a checkerboard all Nyquist; white noise's share is the
    // fraction of bins under the cutoff.
    constexpr uint32_t n = 32;
    std::vector<double> slow(n * n), checker(n * n);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            slow[y * n + x] = std::cos(2 * std::acos(-1.0) * x / n);
            checker[y * n + x] = ((x + y) & 1) ? 1.0 : -1.0;
        }
    EXPECT_NEAR(quality::low_frequency_share(slow, n, 0.25), 1.0, 1e-12);
    EXPECT_NEAR(quality::low_frequency_share(checker, n, 0.25), 0.0, 1e-12);
    // Bins with radius below 1/4 of Nyquist on a 32 x 32 grid: |k|, |l| in units of 1/16.
    uint32_t bins = 0;
    for (int k = -15; k <= 16; ++k)
        for (int l = -15; l <= 16; ++l)
            if ((k != 0 || l != 0) && k * k + l * l < 16) ++bins;
    EXPECT_DOUBLE_EQ(quality::white_noise_share(n, 0.25), bins / 1023.0);
}

TEST(ZSobol, PixelErrorsAreBlueNoise) {
    // The report's blue-noise ratio (the error image's energy below a quarter of Nyquist over
    // white noise's) of a smooth integrand on a 64 x 64 film: zsobol's must be under half of
    // random's and of zero-two's at 1, 4 and 16 spp (each averaged over three seeds).
    for (uint32_t spp : {1u, 4u, 16u}) {
        double ratio[3] = {0, 0, 0};
        const sampler_kind kinds[3] = {sampler_kind::zsobol, sampler_kind::random,
                                       sampler_kind::zero_two};
        for (int i = 0; i < 3; ++i)
            for (uint64_t seed : {1u, 2u, 3u})
                ratio[i] += quality::blue_noise_ratio(film_of(kinds[i], spp, 64, 64, seed)) / 3;
        EXPECT_LT(ratio[0], 0.5 * ratio[1])
            << "spp " << spp << " zsobol " << ratio[0] << " random " << ratio[1];
        EXPECT_LT(ratio[0], 0.5 * ratio[2])
            << "spp " << spp << " zsobol " << ratio[0] << " zero-two " << ratio[2];
        std::printf("spp %u: blue-noise ratio zsobol %.3f random %.3f zero-two %.3f\n", spp,
                    ratio[0], ratio[1], ratio[2]);
    }
}

} // namespace

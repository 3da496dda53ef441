// SPDX-License-Identifier: MIT
// The Sobol' pixel samplers.  sobol: every pixel's sample f is the one point of the global
// sequence's f-th net that falls in it, aligned pixel blocks form nets and the lens pair keeps the
// t-value its generator matrices give.  zsobol: aligned blocks of 4^j pixels form nets, and the
// error image of a smooth integrand has less low-frequency energy than random's and zero-two's.
#include "reference/sobol.hpp"
#include "reference/sobol_samplers.hpp"
#include "sampler_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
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

/// Share of the error image's energy (the mean removed) at radial frequencies below `cutoff`
/// of Nyquist: 1/4 * pi * cutoff^2 for white noise, less for blue noise.
double low_frequency_share(const std::vector<double>& error, uint32_t n, double cutoff) {
    double mean = 0;
    for (double e : error)
        mean += e;
    mean /= static_cast<double>(error.size());
    // Separable DFT, rows then columns.
    std::vector<std::complex<double>> rows(error.size()), spectrum(error.size());
    const double tau = 2 * std::acos(-1.0);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t k = 0; k < n; ++k) {
            std::complex<double> sum = 0;
            for (uint32_t x = 0; x < n; ++x)
                sum += (error[y * n + x] - mean) * std::polar(1.0, -tau * k * x / n);
            rows[y * n + k] = sum;
        }
    for (uint32_t k = 0; k < n; ++k)
        for (uint32_t l = 0; l < n; ++l) {
            std::complex<double> sum = 0;
            for (uint32_t y = 0; y < n; ++y)
                sum += rows[y * n + k] * std::polar(1.0, -tau * l * y / n);
            spectrum[l * n + k] = sum;
        }
    double low = 0, total = 0;
    for (uint32_t l = 0; l < n; ++l)
        for (uint32_t k = 0; k < n; ++k) {
            const double fx = (k <= n / 2 ? k : n - k) / (n / 2.0);
            const double fy = (l <= n / 2 ? l : n - l) / (n / 2.0);
            const double energy = std::norm(spectrum[l * n + k]);
            total += energy;
            if (std::hypot(fx, fy) < cutoff) low += energy;
        }
    return low / total;
}

/// The error image of a smooth integrand over the pixel's image samples.
std::vector<double> error_image(sampler_kind kind, uint32_t n, uint32_t spp, uint64_t seed) {
    film_config f = film_of(kind, spp, n, n, seed);
    const engine e(f, {});
    std::vector<uint32_t> raw(uint64_t{n} * n * spp * 2);
    e.fill_tile_fixed({0, 0, n, n}, raw);
    const uint64_t plane = uint64_t{n} * n * spp;
    // f(x, y) = x y e^(x + y) ... its integral over the unit square is 1.
    std::vector<double> error(uint64_t{n} * n);
    for (uint64_t p = 0; p < uint64_t{n} * n; ++p) {
        double sum = 0;
        for (uint32_t s = 0; s < spp; ++s) {
            const double x = (raw[p * spp + s] + 0.5) * 0x1p-32;
            const double y = (raw[plane + p * spp + s] + 0.5) * 0x1p-32;
            sum += x * y * std::exp(x + y);
        }
        error[p] = sum / spp - 1.0;
    }
    return error;
}

TEST(ZSobol, PixelErrorsAreBlueNoise) {
    // Energy below a quarter of Nyquist: white noise puts about pi / 64 = 4.9 % there.  zsobol's
    // share must be under half of random's and of zero-two's at 1, 4 and 16 spp (averaged over
    // three seeds).
    constexpr uint32_t n = 64;
    for (uint32_t spp : {1u, 4u, 16u}) {
        double share[3] = {0, 0, 0};
        const sampler_kind kinds[3] = {sampler_kind::zsobol, sampler_kind::random,
                                       sampler_kind::zero_two};
        for (int i = 0; i < 3; ++i)
            for (uint64_t seed : {1u, 2u, 3u})
                share[i] += low_frequency_share(error_image(kinds[i], n, spp, seed), n, 0.25) / 3;
        EXPECT_LT(share[0], 0.5 * share[1])
            << "spp " << spp << " zsobol " << share[0] << " random " << share[1];
        EXPECT_LT(share[0], 0.5 * share[2])
            << "spp " << spp << " zsobol " << share[0] << " zero-two " << share[2];
        RecordProperty("low_frequency_share_spp_" + std::to_string(spp),
                       std::to_string(share[0]) + " vs random " + std::to_string(share[1]) +
                           " zero-two " + std::to_string(share[2]));
        std::printf("spp %u: low-frequency share zsobol %.4f random %.4f zero-two %.4f\n", spp,
                    share[0], share[1], share[2]);
    }
}

} // namespace

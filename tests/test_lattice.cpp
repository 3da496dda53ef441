// SPDX-License-Identifier: MIT
// lattice (issue 23): every aligned block of 2^k samples of a pixel, in every dimension, is the
// rank-1 lattice of 2^k points with the generator (1, 364981), shifted: checked in exact 32-bit
// integers against the lattice built from its definition.  The raw pattern is the lattice
// itself, and the pixels' shifts are uniform (chi-square).
#include "sampler_test_util.hpp"
#include "samplers/film_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace {

using namespace strata;

using point = std::pair<uint32_t, uint32_t>;

/// The rank-1 lattice {(m / N, m g / N mod 1) : m < N}, N = 2^k, in 32-bit fixed point, sorted.
std::vector<point> rank1_lattice(uint32_t k) {
    const uint32_t n = 1u << k, g = 364981u;
    std::vector<point> p;
    for (uint64_t m = 0; m < n; ++m)
        p.emplace_back(static_cast<uint32_t>(m << (32 - k)) * (k != 0),
                       static_cast<uint32_t>(((m * g) % n) << (32 - k)) * (k != 0));
    std::sort(p.begin(), p.end());
    return p;
}

/// The points of samples [first, first + count) of draw (dimension, size) in pixel (px, py),
/// minus the first one's, component by component mod 2^32 (the y of a 1D draw is 0).
std::vector<point> differences(const reference::film_plan& plan, uint32_t px, uint32_t py,
                               uint32_t first, uint32_t count, uint32_t dimension, uint32_t size) {
    const auto at = [&](uint32_t s) -> point {
        return {reference::draw_fixed(plan, px, py, s, dimension, size, 0),
                size == 2 ? reference::draw_fixed(plan, px, py, s, dimension, size, 1) : 0u};
    };
    const point origin = at(first);
    std::vector<point> d;
    for (uint32_t s = first; s < first + count; ++s) {
        const point p = at(s);
        d.emplace_back(p.first - origin.first, p.second - origin.second);
    }
    std::sort(d.begin(), d.end());
    return d;
}

/// The first component of the lattice alone (a 1D draw's values).
std::vector<point> first_component(std::vector<point> lattice) {
    for (point& p : lattice)
        p.second = 0;
    std::sort(lattice.begin(), lattice.end());
    return lattice;
}

film_config lattice_film(uint32_t spp, randomize_mode mode = randomize_mode::standard) {
    film_config f = test::film_of(sampler_kind::lattice, spp, 16, 16);
    f.randomize = mode;
    f.seed = 2023;
    return f;
}

TEST(Lattice, EveryAlignedPowerOfTwoBlockIsTheShiftedRank1Lattice) {
    const film_config f = lattice_film(1024);
    const reference::film_plan plan(f, resolve_layout(f, {}));
    for (const auto& [dimension, size] : {std::pair{0u, 2u},
                                          {2u, 2u},
                                          {4u, 1u},
                                          {6u, 1u},
                                          {7u, 2u},
                                          {100u, 2u},
                                          {max_draw_dimension - 2, 2u},
                                          {max_draw_dimension - 1, 1u}})
        for (uint32_t k = 0; k <= 10; ++k) {
            const std::vector<point> lattice = rank1_lattice(k);
            const std::vector<point> expected = size == 2 ? lattice : first_component(lattice);
            for (uint32_t first : {0u, 1024u - (1u << k), (1u << k) * ((7u << 4) % (1024u >> k))})
                for (const auto& [px, py] : {std::pair{0u, 0u}, {15u, 9u}})
                    ASSERT_EQ(differences(plan, px, py, first, 1u << k, dimension, size), expected)
                        << "dimension " << dimension << " k " << k << " block at " << first;
        }
}

TEST(Lattice, PrefixesUpTo65536SamplesAreShiftedRank1Lattices) {
    const film_config f = lattice_film(1u << 16);
    const reference::film_plan plan(f, resolve_layout(f, {}));
    for (uint32_t dimension : {0u, 8u})
        for (uint32_t k : {12u, 16u})
            ASSERT_EQ(differences(plan, 3, 5, 0, 1u << k, dimension, 2), rank1_lattice(k))
                << "dimension " << dimension << " k " << k;
}

TEST(Lattice, ArraysAreBlocksOfTheLattice) {
    // An array's index is sample x n + element: one sample's n = 8 elements, and all 16 x 8
    // elements of a pixel, are shifted lattices.
    scene_request r;
    r.arrays_2d = {8};
    const engine e(lattice_film(16), r);
    const test::pixel_values pixel = test::fetch_pixel(e, 2, 3);
    const auto at = [&](uint32_t i) -> point {
        const int x = test::column_index(e, "array2d[0][" + std::to_string(i % 8) + "].x");
        const int y = test::column_index(e, "array2d[0][" + std::to_string(i % 8) + "].y");
        return {pixel.values[x][i / 8], pixel.values[y][i / 8]};
    };
    for (const auto& [first, k] : {std::pair{0u, 3u}, {40u, 3u}, {0u, 7u}}) {
        std::vector<point> d;
        for (uint32_t i = first; i < first + (1u << k); ++i)
            d.emplace_back(at(i).first - at(first).first, at(i).second - at(first).second);
        std::sort(d.begin(), d.end());
        ASSERT_EQ(d, rank1_lattice(k)) << "elements " << first << " + 2^" << k;
    }
}

/// The base-2 radical inverse of s in 32-bit fixed point, bit by bit.
uint32_t radical_inverse_bits(uint32_t s) {
    uint32_t r = 0;
    for (int b = 0; b < 32; ++b)
        r |= ((s >> b) & 1u) << (31 - b);
    return r;
}

TEST(Lattice, TheRawPatternIsTheProgressiveLatticeItself) {
    const film_config f = lattice_film(64, randomize_mode::none);
    const reference::film_plan plan(f, resolve_layout(f, {}));
    for (uint32_t s = 0; s < 64; ++s)
        for (uint32_t d : {0u, 2u, 9u})
            for (const auto& [px, py] : {std::pair{7u, 1u}, {0u, 0u}}) {
                const uint32_t x = radical_inverse_bits(s);
                EXPECT_EQ(reference::draw_fixed(plan, px, py, s, d, 2, 0), x);
                EXPECT_EQ(reference::draw_fixed(plan, px, py, s, d, 2, 1), x * 364981u);
            }
}

TEST(Lattice, ShiftsAreUniformOverPixels) {
    // Sample 0 of the image is the pixel's shift itself (the lattice's point 0 is the origin);
    // of a path draw, the shift plus the scrambled index's point.  Over 64 x 64 pixels, 8 x 8
    // cells: chi-square with 63 degrees of freedom, limit 110 (p ~ 0.0002).  A shift that
    // ignores the pixel, or one of too few values, fails it.
    const film_config f = lattice_film(4);
    const reference::film_plan plan(f, resolve_layout(f, {}));
    for (uint32_t dimension : {0u, 2u, 6u, 300u}) {
        std::array<double, 64> counts{};
        for (uint32_t py = 0; py < 64; ++py)
            for (uint32_t px = 0; px < 64; ++px) {
                const uint32_t x = reference::draw_fixed(plan, px, py, 0, dimension, 2, 0);
                const uint32_t y = reference::draw_fixed(plan, px, py, 0, dimension, 2, 1);
                counts[(x >> 29) * 8 + (y >> 29)] += 1;
            }
        double chi2 = 0;
        for (double c : counts)
            chi2 += (c - 64.0) * (c - 64.0) / 64.0;
        EXPECT_LT(chi2, 110.0) << "dimension " << dimension;
    }
}

} // namespace

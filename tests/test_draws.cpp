// SPDX-License-Identifier: MIT
// Draws: every sampler defines every dimension (issue 22, the reference).  The film's camera
// columns are draws, a draw does not depend on the film's other effects, and the 2D draws
// beyond the camera keep the stratification their sampler promises.
#include "sampler_test_util.hpp"
#include "samplers/film_plan.hpp"

#include <gtest/gtest.h>

#include <array>
#include <set>

namespace {

using namespace strata;

film_config camera_film(sampler_kind kind, randomize_mode mode, uint32_t spp) {
    film_config f = test::film_of(kind, spp, 9, 7);
    f.randomize = mode;
    f.seed = 31;
    return f;
}

TEST(Draws, TheCameraDrawsAreTheFilmsColumns) {
    scene_request camera;
    camera.lens = camera.time = true;
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind)) {
            const film_config f = camera_film(kind, mode, 16);
            const reference::film_plan plan(f, resolve_layout(f, camera));
            for (uint32_t py = 0; py < f.height; ++py)
                for (uint32_t px = 0; px < f.width; ++px)
                    for (uint32_t s = 0; s < 16; s += 5) {
                        for (uint32_t c = 0; c < 2; ++c) {
                            ASSERT_EQ(reference::draw_fixed(plan, px, py, s, 0, 2, c),
                                      reference::sample_fixed(plan, px, py, s, c))
                                << sampler_name(kind) << " " << randomize_name(mode);
                            ASSERT_EQ(reference::draw_fixed(plan, px, py, s, 2, 2, c),
                                      reference::sample_fixed(plan, px, py, s, 2 + c))
                                << sampler_name(kind) << " " << randomize_name(mode);
                        }
                        ASSERT_EQ(reference::draw_fixed(plan, px, py, s, 4, 1, 0),
                                  reference::sample_fixed(plan, px, py, s, 4))
                            << sampler_name(kind) << " " << randomize_name(mode);
                    }
        }
}

TEST(Draws, DoNotDependOnTheFilmsOtherEffects) {
    // A path draw is a function of (sampler, seed, pixel, sample, dimension): a pinhole film and
    // one with every effect give the same values.
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind)) {
            const film_config f = camera_film(kind, mode, 8);
            const reference::film_plan pinhole(f, resolve_layout(f, {}));
            const reference::film_plan full(f, resolve_layout(f, test::full_request()));
            for (uint32_t d : {5u, 6u, 7u, 40u, 1000u})
                for (uint32_t size : {1u, 2u})
                    for (uint32_t c = 0; c < size; ++c)
                        for (uint32_t s = 0; s < 8; ++s)
                            ASSERT_EQ(reference::draw_fixed(pinhole, 3, 5, s, d, size, c),
                                      reference::draw_fixed(full, 3, 5, s, d, size, c))
                                << sampler_name(kind) << " " << randomize_name(mode) << " d " << d;
        }
}

/// Whether the n = 2^k points (x, y) of one pixel have one point in every elementary interval
/// of area 1/n (a (0, k, 2)-net), checked on the points' top bits.
bool is_net(const std::vector<std::pair<uint32_t, uint32_t>>& points) {
    const auto n = static_cast<uint32_t>(points.size());
    const int k = std::countr_zero(n);
    for (int a = 0; a <= k; ++a) {
        std::set<uint64_t> cells;
        for (const auto& [x, y] : points) {
            const uint64_t cx = a == 0 ? 0 : x >> (32 - a);
            const uint64_t cy = a == k ? 0 : y >> (32 - (k - a));
            if (!cells.insert(cx << 32 | cy).second) return false;
        }
    }
    return true;
}

TEST(Draws, PathDrawsOfTheZeroTwoFamiliesAreNetsPerPixel) {
    // zero-two and zsobol build every 2D draw from the (0,2)-sequence: a pixel's 16 samples of a
    // 2D draw beyond the camera are a (0,4,2)-net, at any dimension.
    for (sampler_kind kind : {sampler_kind::zero_two, sampler_kind::zsobol})
        for (randomize_mode mode : randomize_modes(kind)) {
            const film_config f = camera_film(kind, mode, 16);
            const reference::film_plan plan(f, resolve_layout(f, {}));
            for (uint32_t d : {5u, 6u, 7u, 100u, max_draw_dimension - 2})
                for (uint32_t px = 0; px < 3; ++px) {
                    std::vector<std::pair<uint32_t, uint32_t>> points;
                    for (uint32_t s = 0; s < 16; ++s)
                        points.emplace_back(reference::draw_fixed(plan, px, 2, s, d, 2, 0),
                                            reference::draw_fixed(plan, px, 2, s, d, 2, 1));
                    EXPECT_TRUE(is_net(points))
                        << sampler_name(kind) << " " << randomize_name(mode) << " d " << d;
                }
        }
}

TEST(Draws, SobolPathDrawsArePaddedAsZeroTwosOwenDraws) {
    // sobol pads its path draws (issue 42): the same per-pixel shuffled, Owen-scrambled (0,2)
    // pattern per draw as zero-two's fast-owen and owen, from the same keys, so the values are
    // equal; each is then a (0,4,2)-net per pixel at 16 spp.  Camera draws stay the global
    // sequence, and so does every draw of the raw pattern.
    for (randomize_mode mode : {randomize_mode::fast_owen, randomize_mode::owen}) {
        const film_config fs = camera_film(sampler_kind::sobol, mode, 16),
                          fz = camera_film(sampler_kind::zero_two, mode, 16);
        const reference::film_plan sobol(fs, resolve_layout(fs, {})),
            zero_two(fz, resolve_layout(fz, {}));
        for (uint32_t d : {5u, 6u, 7u, 100u, max_draw_dimension - 2})
            for (uint32_t px = 0; px < 3; ++px) {
                std::vector<std::pair<uint32_t, uint32_t>> points;
                for (uint32_t s = 0; s < 16; ++s) {
                    for (uint32_t c = 0; c < 2; ++c)
                        ASSERT_EQ(reference::draw_fixed(sobol, px, 2, s, d, 2, c),
                                  reference::draw_fixed(zero_two, px, 2, s, d, 2, c))
                            << randomize_name(mode) << " d " << d << " sample " << s;
                    points.emplace_back(reference::draw_fixed(sobol, px, 2, s, d, 2, 0),
                                        reference::draw_fixed(sobol, px, 2, s, d, 2, 1));
                }
                EXPECT_TRUE(is_net(points)) << randomize_name(mode) << " d " << d;
            }
    }
    // The camera draws differ from zero-two's: the global sequence's image samples lie in the
    // pixel, so the image x of all 16 samples of one pixel is not a (0,2) pattern of its own.
    const film_config fs = camera_film(sampler_kind::sobol, randomize_mode::standard, 16),
                      fz = camera_film(sampler_kind::zero_two, randomize_mode::fast_owen, 16);
    const reference::film_plan sobol(fs, resolve_layout(fs, {})),
        zero_two(fz, resolve_layout(fz, {}));
    int equal = 0;
    for (uint32_t s = 0; s < 16; ++s)
        equal += reference::draw_fixed(sobol, 1, 1, s, 2, 2, 0) ==
                 reference::draw_fixed(zero_two, 1, 1, s, 2, 2, 0);
    EXPECT_LT(equal, 2) << "the lens draw must stay the global sequence's";
}

TEST(Draws, EveryPowerOfTwoPrefixOfAZeroTwoPathDrawIsANet) {
    // The nested shuffle permutes the residues modulo every 2^j, so a pixel's first 2^j samples
    // of a 2D path draw are a (0,j,2)-net for every j, not only all 256 of them; a 1D draw's
    // first 2^j samples fall one in each interval of 2^-j.
    for (randomize_mode mode : randomize_modes(sampler_kind::zero_two)) {
        const film_config f = camera_film(sampler_kind::zero_two, mode, 256);
        const reference::film_plan plan(f, resolve_layout(f, {}));
        for (uint32_t d : {6u, 7u, 100u, max_draw_dimension - 2})
            for (uint32_t px = 0; px < 4; ++px)
                for (uint32_t prefix = 1; prefix <= 256; prefix *= 2) {
                    std::vector<std::pair<uint32_t, uint32_t>> points;
                    std::set<uint32_t> intervals;
                    for (uint32_t s = 0; s < prefix; ++s) {
                        points.emplace_back(reference::draw_fixed(plan, px, 1, s, d, 2, 0),
                                            reference::draw_fixed(plan, px, 1, s, d, 2, 1));
                        intervals.insert(static_cast<uint32_t>(
                            uint64_t{reference::draw_fixed(plan, px, 1, s, d, 1, 0)} * prefix >>
                            32));
                    }
                    ASSERT_TRUE(is_net(points)) << randomize_name(mode) << " d " << d << " pixel "
                                                << px << " prefix " << prefix;
                    ASSERT_EQ(intervals.size(), prefix) << randomize_name(mode) << " d " << d;
                }
    }
}

/// Over side x side pixels of a 16-spp film, how many pair their samples across 1D draws d and e
/// at the first interval of 1/16: the sample whose value of draw d lies in [0, 1/16) is the one
/// whose value of draw e does.  Independent shuffles give a binomial(pixels, 1/16).
int pixels_pairing_first_intervals(const reference::film_plan& plan, uint32_t side, uint32_t d,
                                   uint32_t e) {
    int same = 0;
    for (uint32_t py = 0; py < side; ++py)
        for (uint32_t px = 0; px < side; ++px) {
            auto first_interval = [&](uint32_t dim) {
                for (uint32_t s = 0; s < 16; ++s)
                    if (reference::draw_fixed(plan, px, py, s, dim, 1, 0) < (1u << 28)) return s;
                return 16u;
            };
            same += first_interval(d) == first_interval(e) ? 1 : 0;
        }
    return same;
}

TEST(Draws, ZeroTwoPathDrawsAreShuffledIndependentlyPerDimension) {
    // The padding decorrelates draws: two draws of one pixel pair their samples by independent
    // shuffles.  Over 256 pixels at 16 spp, the sample whose 1D value lies in [0, 1/16) in draw
    // 7 is the one that does in draw 8 for about 1/16 of the pixels (the binomial's mean 16,
    // sd 3.9; a shared or absent shuffle gives 256).
    const film_config f = camera_film(sampler_kind::zero_two, randomize_mode::standard, 16);
    const reference::film_plan plan(f, resolve_layout(f, {}));
    const int same = pixels_pairing_first_intervals(plan, 16, 7, 8);
    EXPECT_GT(same, 2);
    EXPECT_LT(same, 40);
}

TEST(Draws, PathDrawsOfStratifiedHaveOneSamplePerStratum) {
    // stratified splits a 2D draw's spp strata nx x ny (12 = 4 x 3, 32 = 8 x 4) as it splits the
    // camera's; lhs puts one sample in every 1/spp row of each component.  12 strata take the
    // composed shuffle of path draws, 32 the hash permutation.
    for (sampler_kind kind : {sampler_kind::stratified, sampler_kind::lhs})
        for (auto [spp, nx, ny] : {std::array<uint32_t, 3>{12, 4, 3}, {32, 8, 4}}) {
            const film_config f = camera_film(kind, randomize_mode::standard, spp);
            const reference::film_plan plan(f, resolve_layout(f, {}));
            for (uint32_t d : {5u, 6u, 7u, 100u, max_draw_dimension - 2}) {
                std::set<uint64_t> cells, rows_x, rows_y;
                for (uint32_t s = 0; s < spp; ++s) {
                    const uint64_t x = reference::draw_fixed(plan, 4, 4, s, d, 2, 0);
                    const uint64_t y = reference::draw_fixed(plan, 4, 4, s, d, 2, 1);
                    cells.insert((x * nx >> 32) * ny + (y * ny >> 32));
                    rows_x.insert(x * spp >> 32);
                    rows_y.insert(y * spp >> 32);
                }
                if (kind == sampler_kind::stratified)
                    EXPECT_EQ(cells.size(), spp) << "spp " << spp << " d " << d;
                else
                    EXPECT_TRUE(rows_x.size() == spp && rows_y.size() == spp)
                        << "spp " << spp << " d " << d;
            }
        }
}

TEST(Draws, PathStrataOfEverySampleAreUniformOverPixels) {
    // The composed shuffle of path draws (reference: path_shuffle) must give every sample every
    // stratum equally often over the pixels, or the estimator is biased.  Sample 5 of a 12-spp
    // 1D draw over 64 x 64 pixels: 4096 draws into 12 strata; chi-square with 11 degrees of
    // freedom, limit 35 (p = 0.00025).  A fixed shuffle (no offsets) fails it.
    for (sampler_kind kind : {sampler_kind::stratified, sampler_kind::lhs}) {
        const film_config f = camera_film(kind, randomize_mode::standard, 12);
        const reference::film_plan plan(f, resolve_layout(f, {}));
        for (uint32_t d : {6u, 100u}) {
            std::array<double, 12> counts{};
            for (uint32_t py = 0; py < 64; ++py)
                for (uint32_t px = 0; px < 64; ++px)
                    counts[uint64_t{reference::draw_fixed(plan, px, py, 5, d, 1, 0)} * 12 >> 32] +=
                        1;
            const double expected = 4096.0 / 12;
            double chi2 = 0;
            for (double c : counts)
                chi2 += (c - expected) * (c - expected) / expected;
            EXPECT_LT(chi2, 35.0) << sampler_name(kind) << " d " << d;
        }
    }
}

TEST(Draws, StratifiedPathDrawsPairStrataIndependentlyAcrossDimensions) {
    // Two draws of one pixel pair their strata by independent shuffles: over 64 x 64 pixels at
    // 16 spp, the sample in stratum 0 of draw 7 is the one in stratum 0 of draw 8 for about 1/16
    // of the pixels (binomial mean 256, sd 15.5); shuffles that moved together would give 4096.
    for (sampler_kind kind : {sampler_kind::stratified, sampler_kind::lhs}) {
        const film_config f = camera_film(kind, randomize_mode::standard, 16);
        const reference::film_plan plan(f, resolve_layout(f, {}));
        const int same = pixels_pairing_first_intervals(plan, 64, 7, 8);
        EXPECT_GT(same, 256 - 80) << sampler_name(kind);
        EXPECT_LT(same, 256 + 80) << sampler_name(kind);
    }
}

} // namespace

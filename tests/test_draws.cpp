// SPDX-License-Identifier: MIT
// Draws: every sampler defines every dimension (issue 22, the reference).  The film's camera
// columns are draws, a draw does not depend on the film's other effects, and the 2D draws
// beyond the camera keep the stratification their sampler promises.
#include "sampler_test_util.hpp"
#include "samplers/film_plan.hpp"

#include <gtest/gtest.h>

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

TEST(Draws, PathDrawsOfStratifiedHaveOneSamplePerStratum) {
    // stratified splits a 2D draw's spp strata nx x ny (12 = 4 x 3) as it splits the camera's;
    // lhs puts one sample in every 1/spp row of each component.
    for (sampler_kind kind : {sampler_kind::stratified, sampler_kind::lhs}) {
        const film_config f = camera_film(kind, randomize_mode::standard, 12);
        const reference::film_plan plan(f, resolve_layout(f, {}));
        for (uint32_t d : {5u, 6u, 7u, 100u, max_draw_dimension - 2}) {
            std::set<uint32_t> cells, rows_x, rows_y;
            for (uint32_t s = 0; s < 12; ++s) {
                const uint64_t x = reference::draw_fixed(plan, 4, 4, s, d, 2, 0);
                const uint64_t y = reference::draw_fixed(plan, 4, 4, s, d, 2, 1);
                cells.insert(static_cast<uint32_t>((x * 4 >> 32) * 3 + (y * 3 >> 32)));
                rows_x.insert(static_cast<uint32_t>(x * 12 >> 32));
                rows_y.insert(static_cast<uint32_t>(y * 12 >> 32));
            }
            if (kind == sampler_kind::stratified)
                EXPECT_EQ(cells.size(), 12u) << "d " << d;
            else
                EXPECT_TRUE(rows_x.size() == 12u && rows_y.size() == 12u) << "d " << d;
        }
    }
}

} // namespace

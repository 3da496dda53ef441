// SPDX-License-Identifier: MIT
// Frames (issue 23): frame f is an independent randomization of the film, frame 0 the film as it
// was before frames existed.
#include "reference/hash.hpp"
#include "sampler_test_util.hpp"
#include "samplers/film_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace {

using namespace strata;

TEST(Frames, FrameZeroKeepsTheSeedsKey) {
    // The seed's key as documented before frames existed: both halves of the seed absorbed into
    // 0x243f6a88.  Frame 0 must be exactly that key, so every film of frame 0 keeps its bits.
    for (uint64_t seed : {uint64_t{0}, uint64_t{1}, (uint64_t{1} << 40) + 3, ~uint64_t{0}}) {
        const uint32_t documented =
            reference::absorb(reference::absorb(0x243f6a88u, static_cast<uint32_t>(seed)),
                              static_cast<uint32_t>(seed >> 32));
        film_config f = test::film_of(sampler_kind::zero_two, 16, 4, 4);
        f.seed = seed;
        EXPECT_EQ(reference::film_plan(f, resolve_layout(f, {})).seed_key, documented);
        f.frame = 1;
        EXPECT_NE(reference::film_plan(f, resolve_layout(f, {})).seed_key, documented);
    }
}

/// Pearson's correlation of two equally long samples.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = static_cast<double>(a.size());
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        ma += a[i] / n;
        mb += b[i] / n;
    }
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

TEST(Frames, FramesAreIndependentRandomizationsOfEverySampler) {
    // Over 400 seeds, the value of one (pixel, sample, column) in frame 1 against frame 0 and
    // frame 2: independent randomizations give a correlation near 0 (sd 1/sqrt(400) = 0.05; the
    // limit 0.25 is 5 sd), a frame that were ignored gives 1.  For the samplers whose scrambles
    // are global per dimension (sobol, zsobol) this is the only sense in which frames are
    // independent: within one film, their pixels share each frame's scrambles.
    scene_request camera;
    camera.lens = camera.time = true;
    // Blue-noise films too: there a frame moves every dimension's table to a new placement.
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind))
            for (bool blue_noise : {false, true}) {
                if (mode == randomize_mode::none) continue;
                if (blue_noise &&
                    (mode != randomize_mode::standard || !traits(kind).blue_noise_tables))
                    continue;
                for (auto [px, py, s, column] : {std::array<uint32_t, 4>{0, 0, 0, 0},
                                                 {3, 2, 5, 1},
                                                 {1, 3, 9, 3},
                                                 {2, 1, 15, 4}}) {
                    std::vector<double> frame[3];
                    int equal = 0;
                    for (uint64_t seed = 0; seed < 400; ++seed)
                        for (uint32_t f = 0; f < 3; ++f) {
                            film_config film = test::film_of(kind, 16, 4, 4);
                            film.randomize = mode;
                            film.seed = seed;
                            film.frame = f;
                            film.blue_noise = blue_noise;
                            const reference::film_plan plan(film, resolve_layout(film, camera));
                            const uint32_t v = reference::sample_fixed(plan, px, py, s, column);
                            frame[f].push_back(v);
                            if (f > 0 && v == static_cast<uint32_t>(frame[0].back())) ++equal;
                        }
                    EXPECT_LT(std::abs(correlation(frame[0], frame[1])), 0.25)
                        << sampler_name(kind) << " " << randomize_name(mode) << " column "
                        << column;
                    EXPECT_LT(std::abs(correlation(frame[1], frame[2])), 0.25)
                        << sampler_name(kind) << " " << randomize_name(mode) << " column "
                        << column;
                    EXPECT_LT(equal, 40) << sampler_name(kind) << " " << randomize_name(mode);
                }
            }
}

TEST(Frames, RawPatternsAreTheSameInEveryFrame) {
    // randomize none has nothing to randomize: the frame cannot change it.
    for (sampler_kind kind : all_samplers()) {
        const std::vector<randomize_mode> modes = randomize_modes(kind);
        if (std::find(modes.begin(), modes.end(), randomize_mode::none) == modes.end()) continue;
        film_config a = test::film_of(kind, 16, 4, 4);
        a.randomize = randomize_mode::none;
        film_config b = a;
        b.frame = 12345;
        const reference::film_plan pa(a, resolve_layout(a, {})), pb(b, resolve_layout(b, {}));
        for (uint32_t p = 0; p < 16; ++p)
            for (uint32_t s = 0; s < 16; ++s)
                for (uint32_t c = 0; c < 2; ++c)
                    ASSERT_EQ(reference::sample_fixed(pa, p % 4, p / 4, s, c),
                              reference::sample_fixed(pb, p % 4, p / 4, s, c))
                        << sampler_name(kind);
    }
}

} // namespace

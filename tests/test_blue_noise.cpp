// SPDX-License-Identifier: MIT
// Screen-space blue-noise tables (issue 23, part 4): the committed tables are what their command
// writes (a small one regenerated here byte for byte) and a permutation of the seeded entries,
// pixel errors are blue noise at 1 and 4 spp where the same samplers without tables give white
// noise, seeds and frames only move the table, and the nets and lattices of each pixel survive
// the ranks.
#include "optimizer.hpp"
#include "quality/spectrum.hpp"
#include "sampler_test_util.hpp"
#include "samplers/film_plan.hpp"

#include "strata/engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace strata;
using test::is_net;

const sampler_kind with_tables[] = {sampler_kind::lattice, sampler_kind::pmj02,
                                    sampler_kind::sobol};

std::string read_source_file(const std::string& relative) {
    std::ifstream in(std::string(STRATA_SOURCE_DIR) + "/" + relative);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The table a film of `kind` reads, through the reference the engine is held to.
const samplers::blue_noise_table& committed_table(sampler_kind kind) {
    film_config f;
    f.sampler = kind;
    f.blue_noise = true;
    const reference::film_plan plan(f, resolve_layout(f, scene_request{}));
    return *plan.blue_noise;
}

TEST(BlueNoise, SmallTableRegeneratesByteForByte) {
    // tests/data/blue_noise_pmj02_16.inc was written by
    //   strata_blue_noise --sampler pmj02 --seed 3 --sweeps 40 --tile 16 --out ...
    // and the optimizer must write it again, to the byte: the tables are data with a command.
    blue_noise::optimizer_options o;
    o.sampler = sampler_kind::pmj02;
    o.seed = 3;
    o.sweeps = 40;
    o.tile = 16;
    const blue_noise::optimized_table t = blue_noise::optimize(o);
    EXPECT_LT(t.energy_after, t.energy_before);
    EXPECT_EQ(blue_noise::table_source(
                  t, "strata_blue_noise --sampler pmj02 --seed 3 --sweeps 40 --tile 16"),
              read_source_file("tests/data/blue_noise_pmj02_16.inc"));
}

TEST(BlueNoise, CommittedTablesArePermutationsOfTheSeededEntries) {
    // Swaps only: each table holds exactly the entries SplitMix64 draws from seed 1, so a pixel's
    // key over all placements is as uniform as those draws; and the order is not the seeded one.
    std::vector<uint32_t> keys, ranks;
    blue_noise::seeded_entries(1, samplers::blue_noise_entries, keys, ranks);
    std::vector<std::pair<uint32_t, uint32_t>> seeded;
    for (uint32_t i = 0; i < keys.size(); ++i)
        seeded.push_back({keys[i], ranks[i]});
    std::sort(seeded.begin(), seeded.end());
    for (sampler_kind kind : with_tables) {
        const samplers::blue_noise_table& t = committed_table(kind);
        std::vector<std::pair<uint32_t, uint32_t>> entries;
        uint32_t in_place = 0;
        for (uint32_t i = 0; i < samplers::blue_noise_entries; ++i) {
            entries.push_back({t.keys[i], t.ranks[i]});
            ASSERT_LT(t.ranks[i], blue_noise_rank_bound);
            in_place += t.keys[i] == keys[i];
        }
        std::sort(entries.begin(), entries.end());
        EXPECT_EQ(entries, seeded) << sampler_name(kind);
        EXPECT_LT(in_place, samplers::blue_noise_entries / 2) << sampler_name(kind);
    }
}

TEST(BlueNoise, PixelErrorsAreBlueAtOneAndFourSpp) {
    // The quality report's measure: the low-frequency share of the gaussian's error image over a
    // 64 x 64 film, against white noise's.  Tables put it under half of white noise's.  lattice
    // and pmj02 randomize each pixel independently without them (white, near 1), so tables also
    // halve their own ratio; sobol without tables is one global sequence, already stratified
    // across pixels (its ratio is about 0.03 at 1 spp and 0.6 at 4), so it is held to the bound.
    for (sampler_kind kind : with_tables)
        for (uint32_t spp : {1u, 4u}) {
            film_config f = test::film_of(kind, spp, 64, 64, 11);
            const double without = quality::blue_noise_ratio(f);
            f.blue_noise = true;
            const double with = quality::blue_noise_ratio(f);
            EXPECT_LT(with, 0.5) << sampler_name(kind) << " spp " << spp;
            if (kind != sampler_kind::sobol) {
                EXPECT_GT(without, 0.7) << sampler_name(kind) << " spp " << spp;
                EXPECT_LT(with, 0.5 * without) << sampler_name(kind) << " spp " << spp;
            }
        }
}

TEST(BlueNoise, SeedsAndFramesOnlyMoveTheTable) {
    // Over a film of one tile every pixel reads a distinct entry, so the films of two seeds (or
    // frames) hold the same per-pixel patterns, placed differently.
    scene_request camera;
    camera.lens = true;
    for (sampler_kind kind : with_tables) {
        auto patterns = [&](uint64_t seed, uint32_t frame) {
            film_config f = test::film_of(kind, 4, blue_noise_tile, blue_noise_tile, seed);
            f.frame = frame;
            f.blue_noise = true;
            const engine e(f, camera);
            std::vector<std::vector<uint32_t>> out;
            for (uint32_t y = 0; y < f.height; ++y)
                for (uint32_t x = 0; x < f.width; ++x) {
                    std::vector<uint32_t> p;
                    for (const auto& column : test::fetch_pixel(e, x, y).values) // image, lens
                        p.insert(p.end(), column.begin(), column.end());
                    out.push_back(p);
                }
            return out;
        };
        const auto a = patterns(5, 0), b = patterns(6, 0), c = patterns(5, 9);
        EXPECT_NE(a, b) << sampler_name(kind);
        EXPECT_NE(a, c) << sampler_name(kind);
        // The image columns alone: the same multiset of pixel patterns.
        auto image_multiset = [](std::vector<std::vector<uint32_t>> films) {
            for (auto& p : films)
                p.resize(8); // image.x then image.y of 4 samples
            std::sort(films.begin(), films.end());
            return films;
        };
        EXPECT_EQ(image_multiset(a), image_multiset(b)) << sampler_name(kind);
        EXPECT_EQ(image_multiset(a), image_multiset(c)) << sampler_name(kind);
    }
}

/// The 32-bit fractions of `count` samples of pixel `pixel` for the 2D (or 1D) draw at
/// `dimension`: component c of sample s at c * count + s.
std::vector<uint32_t> pixel_draw(const engine& e, uint32_t pixel, uint32_t dimension, uint32_t size,
                                 uint32_t count) {
    std::vector<uint32_t> pixels(count, pixel), samples(count), out(uint64_t{size} * count);
    for (uint32_t s = 0; s < count; ++s)
        samples[s] = s;
    e.draw_fixed(pixels, samples, std::vector<draw_request>{{dimension, size}}, out);
    return out;
}

TEST(BlueNoise, RanksKeepEveryPixelsNetsStrataAndLattices) {
    // The rank moves a pixel's samples to another aligned block of its sequence, which keeps
    // what each family promises of every prefix of 2^k samples: pmj02's 2D draws and sobol's
    // image (Sobol' dimensions 0 and 1) are (0,k,2)-nets, every 1D draw has a value in each of
    // 2^k strata, and lattice's points are the rank-1 lattice of 2^k points, shifted.
    constexpr uint32_t count = 64;
    const uint32_t dimensions[] = {draw_dimension_image, 6u, 100u, max_draw_dimension - 2};
    for (sampler_kind kind : with_tables) {
        film_config f = test::film_of(kind, count, 5, 3, 21);
        f.blue_noise = true;
        const engine e(f, scene_request{});
        for (uint32_t pixel = 0; pixel < f.width * f.height; ++pixel)
            for (uint32_t dimension : dimensions) {
                const std::vector<uint32_t> v = pixel_draw(e, pixel, dimension, 2, count);
                const std::vector<uint32_t> one = pixel_draw(e, pixel, dimension + 1, 1, count);
                for (uint32_t k = 0; k <= 6; ++k) {
                    const uint32_t n = 1u << k;
                    std::vector<uint32_t> strata;
                    for (uint32_t s = 0; s < n; ++s)
                        strata.push_back(k ? one[s] >> (32 - k) : 0);
                    std::sort(strata.begin(), strata.end());
                    EXPECT_EQ(std::adjacent_find(strata.begin(), strata.end()), strata.end())
                        << sampler_name(kind) << " 1D d " << dimension + 1 << " k " << k;
                    if (kind == sampler_kind::lattice) {
                        // x_s - x_0 runs over the multiples m 2^(32-k), m < 2^k (generator 1).
                        std::vector<uint32_t> steps;
                        for (uint32_t s = 0; s < n; ++s)
                            steps.push_back(v[s] - v[0]);
                        std::sort(steps.begin(), steps.end());
                        for (uint32_t m = 0; m < n; ++m)
                            ASSERT_EQ(steps[m], k ? m << (32 - k) : 0u)
                                << "lattice d " << dimension << " k " << k;
                    } else if (kind == sampler_kind::pmj02 || dimension == draw_dimension_image) {
                        const auto at = [&](uint32_t i) { return std::pair{v[i], v[count + i]}; };
                        ASSERT_TRUE(is_net(0, k, at))
                            << sampler_name(kind) << " d " << dimension << " k " << k;
                    }
                }
            }
    }
}

TEST(BlueNoise, RefusesSamplersWithoutTablesAndRawPatterns) {
    film_config f = test::film_of(sampler_kind::zero_two, 4);
    f.blue_noise = true;
    try {
        (void)resolve_layout(f, scene_request{});
        FAIL() << "zero-two took blue_noise";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("blue_noise"), std::string::npos) << m;
        for (const char* name : {"lattice", "pmj02", "sobol"})
            EXPECT_NE(m.find(name), std::string::npos) << m;
    }
    f.sampler = sampler_kind::lattice;
    f.randomize = randomize_mode::none;
    EXPECT_THROW((void)resolve_layout(f, scene_request{}), std::invalid_argument);
}

} // namespace

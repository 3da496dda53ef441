// SPDX-License-Identifier: MIT
// The wavefront path tracer (apps/render/path_tracer.hpp): its images do not depend on how its
// queues are split into draw batches or on threads, it draws exactly the values its live rays
// read, and its estimates are unbiased: the mean of many seeds at low spp matches an independent
// high-spp estimate within their statistical error.
#include "render/path_tracer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace strata;
using render::builtin_path_scene;
using render::trace_options;
using render::trace_paths;

trace_options options_for(sampler_kind kind, uint32_t spp, uint64_t seed) {
    trace_options o;
    o.film.sampler = kind;
    o.film.spp = spp;
    o.film.seed = seed;
    return o;
}

TEST(PathTracer, ImageDoesNotDependOnBatchSizeOrThreads) {
    for (const std::string& name : render::builtin_path_scenes()) {
        render::path_scene scene = builtin_path_scene(name);
        scene.width = 24;
        scene.height = 20;
        trace_options one = options_for(sampler_kind::zero_two, 4, 7);
        one.threads = 1;
        trace_options split = one;
        split.threads = 2;
        split.batch = 37;
        const auto a = trace_paths(scene, one), b = trace_paths(scene, split);
        ASSERT_EQ(a.img.pixels, b.img.pixels) << name;
        EXPECT_EQ(a.counts.values_drawn, b.counts.values_drawn) << name;
        EXPECT_EQ(a.counts.live, b.counts.live) << name;
    }
}

TEST(PathTracer, DrawsExactlyTheValuesItsLiveRaysRead) {
    for (const std::string& name : render::builtin_path_scenes()) {
        render::path_scene scene = builtin_path_scene(name);
        scene.width = scene.height = 16;
        const auto r = trace_paths(scene, options_for(sampler_kind::sobol, 8, 1));
        EXPECT_EQ(r.counts.values_drawn, r.counts.values_consumed) << name;
        EXPECT_EQ(r.counts.paths, 16u * 16 * 8);
        EXPECT_EQ(r.counts.live.front(), r.counts.paths) << name;
        for (size_t k = 1; k < r.counts.live.size(); ++k)
            EXPECT_LE(r.counts.live[k], r.counts.live[k - 1]) << name << " vertex " << k;
        // Misses and Russian roulette end paths: fewer values than a layout fixed to max depth.
        EXPECT_LT(r.counts.values_drawn, r.counts.values_fixed_layout) << name;
        EXPECT_GT(r.counts.live.back(), 0u) << name;
    }
}

TEST(PathTracer, MeanOfSeedsIsUnbiased) {
    // Per pixel: the mean of 40 seeds at 2 spp against the mean of 24 independent-sampler seeds
    // at 64 spp; z = difference / the two means' standard errors (from the seeds' spread).  An
    // unbiased estimator gives z^2 about 1 on average; a bias of a few percent of the radiance
    // gives far more at these errors.
    render::path_scene scene = builtin_path_scene("cornell");
    scene.width = scene.height = 8;
    const size_t pixels = 64;
    auto seeds = [&](sampler_kind kind, uint32_t spp, uint32_t count, std::vector<double>& mean,
                     std::vector<double>& se) {
        std::vector<double> sum(pixels, 0), sum2(pixels, 0);
        for (uint32_t seed = 0; seed < count; ++seed) {
            const auto r = trace_paths(scene, options_for(kind, spp, 1000 + seed));
            for (size_t p = 0; p < pixels; ++p) {
                sum[p] += r.img.pixels[p];
                sum2[p] += double{r.img.pixels[p]} * r.img.pixels[p];
            }
        }
        mean.resize(pixels);
        se.resize(pixels);
        for (size_t p = 0; p < pixels; ++p) {
            mean[p] = sum[p] / count;
            const double var = std::max(0.0, (sum2[p] - count * mean[p] * mean[p]) / (count - 1));
            se[p] = std::sqrt(var / count);
        }
    };
    std::vector<double> ref, ref_se;
    seeds(sampler_kind::random, 64, 24, ref, ref_se);
    for (sampler_kind kind : {sampler_kind::zero_two, sampler_kind::sobol, sampler_kind::stratified,
                              sampler_kind::halton}) {
        std::vector<double> mean, se;
        seeds(kind, 2, 40, mean, se);
        double z2 = 0;
        int used = 0;
        for (size_t p = 0; p < pixels; ++p) {
            const double s = std::sqrt(se[p] * se[p] + ref_se[p] * ref_se[p]);
            if (s == 0) continue;
            const double z = (mean[p] - ref[p]) / s;
            z2 += z * z;
            ++used;
        }
        ASSERT_GT(used, 32);
        EXPECT_LT(z2 / used, 2.0) << sampler_name(kind);
    }
}

} // namespace

// SPDX-License-Identifier: MIT
// Ray batches against the film walk, the way a wavefront path tracer consumes samples:
//
//   draws/<sampler>/<isa>/film/threads:1       the film walk: fill_tile of a 256x256 camera film
//                                              at 16 spp (the baseline of the two ratios)
//   draws/<sampler>/<isa>/coherent/threads:1   every pixel of that film, one sample index, the
//                                              seven dimensions of one depth (pbrt-v4's 6 + 7k:
//                                              1D, 2D, 1D, 2D, 1D) in one engine::draw
//   draws/<sampler>/<isa>/scattered/threads:1  the same rays in a random order, each with a
//                                              random sample index
//   draws/<sampler>/reference/<queue>/threads:1 the scalar loop a renderer would write: the
//                                              reference called once per ray and draw component
//
// items_per_second counts float values written in every case.  bench/summary.py divides them.
#include "samplers/film_plan.hpp"
#include "strata/convert.hpp"
#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace strata;

constexpr uint32_t side = 256, spp = 16;

/// The draws of depth 0 of pbrt-v4's wavefront integrator: light uc and u, BSDF uc and u, RR.
const std::vector<draw_request> depth_draws = {{6, 1}, {7, 2}, {9, 1}, {10, 2}, {12, 1}};
constexpr uint32_t depth_components = 7;

film_config film_of(sampler_kind kind, bool blue_noise) {
    film_config f;
    f.sampler = kind;
    f.blue_noise = blue_noise;
    f.width = f.height = side;
    f.spp = spp;
    f.seed = 1;
    return f;
}

scene_request camera() {
    scene_request r;
    r.lens = r.time = true;
    return r;
}

struct queue {
    std::vector<uint32_t> pixels, samples;
};

queue make_queue(bool scattered) {
    queue q;
    for (uint32_t p = 0; p < side * side; ++p) {
        q.pixels.push_back(p);
        q.samples.push_back(3);
    }
    if (scattered) {
        std::mt19937 rng(7);
        std::shuffle(q.pixels.begin(), q.pixels.end(), rng);
        for (uint32_t& s : q.samples)
            s = rng() % spp;
    }
    return q;
}

void run_film(benchmark::State& state, film_config f, std::string isa) {
    const engine e(f, camera(), isa);
    tile_buffer tile;
    for (auto _ : state) {
        e.fill_tile({0, 0, side, side}, tile);
        benchmark::DoNotOptimize(tile.values.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * tile.values.size()));
    state.SetLabel(e.vectorized() ? "vectorized" : "reference");
}

void run_batch(benchmark::State& state, film_config f, std::string isa, bool scattered) {
    const engine e(f, camera(), isa);
    const queue q = make_queue(scattered);
    std::vector<float> out(q.pixels.size() * depth_components);
    for (auto _ : state) {
        e.draw(q.pixels, q.samples, depth_draws, out, 1);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * out.size()));
    state.SetLabel(e.vectorized() ? "vectorized" : "reference");
}

void run_scalar_loop(benchmark::State& state, film_config f, bool scattered) {
    const reference::film_plan plan(f, resolve_layout(f, camera()));
    const queue q = make_queue(scattered);
    const size_t n = q.pixels.size();
    std::vector<float> out(n * depth_components);
    for (auto _ : state) {
        for (size_t i = 0; i < n; ++i) {
            const uint32_t px = q.pixels[i] % side, py = q.pixels[i] / side, s = q.samples[i];
            size_t plane = 0;
            for (const draw_request& d : depth_draws)
                for (uint32_t c = 0; c < d.size; ++c, ++plane)
                    out[plane * n + i] = to_unit_float(
                        reference::draw_fixed(plan, px, py, s, d.dimension, d.size, c));
        }
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * out.size()));
}

} // namespace

void register_draw_benchmarks() {
    // Every sampler, and those with blue-noise tables once more with them ("<sampler>+blue-noise").
    for (sampler_kind kind : all_samplers())
        for (bool blue_noise : {false, true}) {
            if (blue_noise && !traits(kind).blue_noise_tables) continue;
            const film_config f = film_of(kind, blue_noise);
            const std::string sampler =
                std::string(sampler_name(kind)) + (blue_noise ? "+blue-noise" : "");
            for (const isa_info& isa : list_isas()) {
                if (!isa.supported) continue;
                const std::string prefix = "draws/" + sampler + "/" + isa.name + "/";
                benchmark::RegisterBenchmark((prefix + "film/threads:1").c_str(), run_film, f,
                                             isa.name)
                    ->Unit(benchmark::kMicrosecond);
                for (bool scattered : {false, true})
                    benchmark::RegisterBenchmark(
                        (prefix + (scattered ? "scattered" : "coherent") + "/threads:1").c_str(),
                        run_batch, f, isa.name, scattered)
                        ->Unit(benchmark::kMicrosecond);
            }
            for (bool scattered : {false, true})
                benchmark::RegisterBenchmark(("draws/" + sampler + "/reference/" +
                                              (scattered ? "scattered" : "coherent") + "/threads:1")
                                                 .c_str(),
                                             run_scalar_loop, f, scattered)
                    ->Unit(benchmark::kMillisecond);
        }
}

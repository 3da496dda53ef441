// SPDX-License-Identifier: MIT
// Effects cost what they add: scene/<name>/<sampler>/threads:1 generates the sample layout of each
// example scene (examples/scenes, the film of the file: 192x128 at 16 spp) through the public API.
//
// Counters: columns (the dimensions the scene asked for), ns_per_pixel (all of a pixel's samples)
// and ns_per_column (ns_per_pixel / columns / spp: the cost of one value).  If absent effects cost
// nothing and each effect costs its columns, ns_per_column stays flat from scene to scene while
// ns_per_pixel grows with the columns.
#include "generate_loop.hpp"
#include "render/scene.hpp"
#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstring>
#include <string>

namespace {

void run_scene(benchmark::State& state, std::string file, strata::sampler_kind kind) {
    strata::scene s = strata::load_scene(file);
    s.film.sampler = kind;
    const strata::scene_sampling sampling = strata::sampling_for(s);
    const strata::engine engine(s.film, sampling.request);
    strata::generate_options options;
    options.threads = 1;
    strata::bench::generate_every_iteration(state, engine, options);
    const auto columns = static_cast<double>(engine.layout().columns.size());
    const double pixels = static_cast<double>(s.film.width) * s.film.height,
                 spp = engine.layout().spp;
    const auto values = static_cast<int64_t>(pixels * spp * columns);
    state.SetItemsProcessed(state.iterations() * values);
    state.counters["columns"] = columns;
    state.counters["ns_per_pixel"] = benchmark::Counter(
        pixels * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["ns_per_column"] = benchmark::Counter(
        pixels * spp * columns * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.SetLabel("film " + std::to_string(s.film.width) + "x" + std::to_string(s.film.height) +
                   ", " + std::to_string(engine.layout().spp) + " spp, isa " +
                   std::string(engine.isa()));
}

} // namespace

void register_scene_benchmarks() {
    for (const char* name :
         {"checkerboard", "defocus", "motion-blur", "soft-shadows", "everything"})
        for (strata::sampler_kind kind :
             {strata::sampler_kind::zero_two, strata::sampler_kind::stratified,
              strata::sampler_kind::halton}) {
            const std::string file =
                std::string(STRATA_SOURCE_DIR) + "/examples/scenes/" + name + ".json";
            const std::string label = std::string("scene/") + name + "/" +
                                      std::string(strata::sampler_name(kind)) + "/threads:1";
            benchmark::RegisterBenchmark(label.c_str(), run_scene, file, kind)
                ->Unit(benchmark::kMicrosecond);
        }
}

// SPDX-License-Identifier: MIT
// Throughput of the public engine API: generate/<sampler>/<isa>/<layout>/spp:<N>/threads:<T>.
//
// Each iteration streams a whole film through engine::generate to a consumer that reads one value
// per tile (so nothing is optimized away).  items_per_second counts float values written,
// bytes_per_second their bytes.  The film is sized for about 2^20 values per iteration; its size
// and the tile size are in the label.  Threaded cases use real time.
#include "generate_loop.hpp"
#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <oneapi/tbb/info.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

namespace {

struct layout_choice {
    const char* name;
    strata::scene_request request;
};

std::vector<layout_choice> layouts() {
    strata::scene_request camera;
    camera.lens = camera.time = true;
    strata::scene_request full = camera;
    full.arrays_1d = {4, 4};
    full.arrays_2d = {4, 4};
    return {{"pinhole", {}}, {"camera", camera}, {"full", full}};
}

void run_generate(benchmark::State& state, strata::sampler_kind kind, std::string isa,
                  strata::scene_request request, uint32_t spp, uint32_t threads) {
    strata::film_config film;
    film.sampler = kind;
    film.spp = spp;
    film.seed = 1;
    // About 2^20 values per iteration, at least one 16x16 tile.
    const strata::engine probe(film, request, isa);
    const double per_pixel =
        static_cast<double>(probe.layout().spp) * probe.layout().columns.size();
    const auto side = static_cast<uint32_t>(std::max(16.0, std::sqrt((1 << 20) / per_pixel)));
    film.width = film.height = side;
    const strata::engine engine(film, request, isa);
    strata::generate_options options;
    options.threads = threads;
    options.tile_width = options.tile_height = spp >= 256 ? 4 : 16;
    const uint64_t values =
        uint64_t{side} * side * engine.layout().spp * engine.layout().columns.size();
    strata::bench::generate_every_iteration(state, engine, options);
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * values));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * values * sizeof(float)));
    state.SetLabel("film " + std::to_string(side) + "x" + std::to_string(side) + ", tile " +
                   std::to_string(options.tile_width) + "x" + std::to_string(options.tile_height));
}

void register_generate() {
    const auto all_threads = static_cast<uint32_t>(tbb::info::default_concurrency());
    for (strata::sampler_kind kind : strata::all_samplers())
        for (const strata::isa_info& isa : strata::list_isas()) {
            if (!isa.supported) continue;
            for (const layout_choice& layout : layouts())
                for (uint32_t spp : {1u, 16u, 64u, 256u})
                    for (uint32_t threads : {1u, all_threads}) {
                        const std::string name =
                            "generate/" + std::string(strata::sampler_name(kind)) + "/" + isa.name +
                            "/" + layout.name + "/spp:" + std::to_string(spp) +
                            "/threads:" + std::to_string(threads);
                        auto* b =
                            benchmark::RegisterBenchmark(name.c_str(), run_generate, kind, isa.name,
                                                         layout.request, spp, threads);
                        b->Unit(benchmark::kMillisecond)->UseRealTime();
                        if (all_threads == 1) break; // "all" is 1: register once
                    }
        }
}

/// film/zero-two/<isa>/camera/spp:16/<W>x<H>/threads:<T>: thread scaling on large films and the
/// cost of threads on tiny ones.
void register_film_sizes() {

    strata::scene_request camera;
    camera.lens = camera.time = true;
    const std::string isa = strata::default_isa();
    for (uint32_t side : {1u, 8u, 512u, 1024u})
        for (uint32_t threads : {1u, 2u}) {
            const std::string name = "film/zero-two/" + isa + "/camera/spp:16/" +
                                     std::to_string(side) + "x" + std::to_string(side) +
                                     "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
                strata::film_config film;
                film.sampler = strata::sampler_kind::zero_two;
                film.spp = 16;
                film.width = film.height = side;
                const strata::engine engine(film, camera, isa);
                strata::generate_options options;
                options.threads = threads;
                strata::bench::generate_every_iteration(state, engine, options);
                const int64_t values = int64_t{side} * side * 16 * 5;
                state.SetItemsProcessed(state.iterations() * values);
            })->UseRealTime();
        }
}

/// interleaved/zero-two/<isa>/camera/spp:16/1024x1024/threads:<T>: a whole film into one array
/// in NumPy's (H, W, spp, D) order (engine::fill_interleaved), and planes/... the same film as
/// (D, H, W, spp) (engine::fill_planes): the C++ side of the Python binding's speed ratios
/// (bench/python_speed.py runs them in one go).
void register_interleaved() {
    strata::scene_request camera;
    camera.lens = camera.time = true;
    const std::string isa = strata::default_isa();
    const auto all_threads = static_cast<uint32_t>(tbb::info::default_concurrency());
    for (uint32_t threads : {1u, all_threads}) {
        for (const bool planes : {false, true}) {
            const std::string name = std::string(planes ? "planes/" : "interleaved/") +
                                     "zero-two/" + isa +
                                     "/camera/spp:16/1024x1024/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(
                name.c_str(),
                [=](benchmark::State& state) {
                    strata::film_config film;
                    film.sampler = strata::sampler_kind::zero_two;
                    film.spp = 16;
                    film.width = film.height = 1024;
                    const strata::engine engine(film, camera, isa);
                    std::vector<float> out(uint64_t{1024} * 1024 * 16 * 5);
                    for (auto _ : state) {
                        if (planes)
                            engine.fill_planes(0, 1024, out, threads);
                        else
                            engine.fill_interleaved(0, 1024, out, threads);
                        benchmark::DoNotOptimize(out.data());
                    }
                    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(out.size()));
                })
                ->UseRealTime()
                ->Unit(benchmark::kMillisecond);
        }
        if (all_threads == 1) break;
    }
}

/// `name`: the camera layout (image, lens, time) of `film` at 16 spp over 114 x 114 pixels (about
/// 2^20 values, as generate/...), generated on one thread by `isa`; items are values.
void register_camera_film(const std::string& name, strata::film_config film,
                          const std::string& isa) {
    film.spp = 16;
    film.width = film.height = 114;
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
        strata::scene_request camera;
        camera.lens = camera.time = true;
        const strata::engine engine(film, camera, isa);
        strata::generate_options options;
        options.threads = 1;
        strata::bench::generate_every_iteration(state, engine, options);
        state.SetItemsProcessed(state.iterations() * int64_t{114} * 114 * 16 * 5);
    })->UseRealTime();
}

/// randomize/<sampler>/<isa>/<mode>/camera/spp:16/threads:1: what each randomization costs, for
/// every sampler with more than one (the sampler table says which), in one run (the same film and
/// walk as film/...); the scalar reference of each mode runs too (<isa> "scalar") for the ratio.
void register_randomize_modes() {
    for (strata::sampler_kind kind : strata::all_samplers()) {
        if (strata::randomize_modes(kind).size() < 2) continue;
        for (const std::string& isa : {strata::default_isa(), std::string("scalar")})
            for (strata::randomize_mode mode : strata::randomize_modes(kind)) {
                strata::film_config film;
                film.sampler = kind;
                film.randomize = mode;
                register_camera_film("randomize/" + std::string(strata::sampler_name(kind)) + "/" +
                                         isa + "/" + std::string(strata::randomize_name(mode)) +
                                         "/camera/spp:16/threads:1",
                                     film, isa);
            }
    }
}

/// jitter/<stratified|lhs>/<isa>/<on|off>/camera/spp:16/threads:1: what the per-value jitter
/// hash costs, the same film with and without it, in one run.
void register_jitter() {
    for (strata::sampler_kind kind : {strata::sampler_kind::stratified, strata::sampler_kind::lhs})
        for (bool jitter : {true, false}) {
            strata::film_config film;
            film.sampler = kind;
            film.jitter = jitter;
            register_camera_film("jitter/" + std::string(strata::sampler_name(kind)) + "/" +
                                     strata::default_isa() + (jitter ? "/on" : "/off") +
                                     "/camera/spp:16/threads:1",
                                 film, strata::default_isa());
        }
}

/// blue-noise/<sampler>/<isa>/<on|off>/camera/spp:16/threads:1: the samplers with blue-noise
/// tables with and without them, and the scalar reference with them (<isa> "scalar"), in one run.
void register_blue_noise() {
    for (strata::sampler_kind kind : strata::all_samplers()) {
        if (!strata::traits(kind).blue_noise_tables) continue;
        for (const std::string& isa : {strata::default_isa(), std::string("scalar")})
            for (bool tables : {true, false}) {
                if (isa == "scalar" && !tables) continue;
                strata::film_config film;
                film.sampler = kind;
                film.blue_noise = tables;
                register_camera_film("blue-noise/" + std::string(strata::sampler_name(kind)) + "/" +
                                         isa + (tables ? "/on" : "/off") +
                                         "/camera/spp:16/threads:1",
                                     film, isa);
            }
    }
}

} // namespace

void register_sequence_benchmarks(); // bench_sequence.cpp
void register_baseline_benchmarks(); // bench_baseline.cpp
void register_ceiling_benchmarks();  // bench_baseline.cpp
void register_scene_benchmarks();    // bench_scenes.cpp
void register_draw_benchmarks();     // bench_draws.cpp

int main(int argc, char** argv) {
    register_generate();
    register_film_sizes();
    register_randomize_modes();
    register_jitter();
    register_blue_noise();
    register_interleaved();
    register_sequence_benchmarks();
    register_baseline_benchmarks();
    register_ceiling_benchmarks();
    register_scene_benchmarks();
    register_draw_benchmarks();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::AddCustomContext("strata_version", strata::version_string);
    benchmark::AddCustomContext("strata_default_isa", strata::default_isa());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

// SPDX-License-Identifier: MIT
// baseline/textbook/<sampler>/<layout>: the pbrt-v2-style per-sample code of textbook.hpp at
// 16 spp, over a film sized like the generate benchmarks (about 2^20 requested values).  It draws
// all five camera dimensions as the textbook does; items_per_second counts only the values the
// layout requests, so the figures compare with generate/<sampler>/<isa>/<layout>/spp:16.
//
// ceiling/store/<isa>/<bytes>: the fastest store of `bytes` into one reused buffer (a plain
// vector fill), the roof generation speeds are divided by.
#include "dispatch.hpp"
#include "textbook.hpp"

#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

struct layout_request {
    const char* name;
    uint32_t requested_per_sample;
    std::vector<uint32_t> arrays_1d, arrays_2d;
};

void run_textbook(benchmark::State& state, strata::sampler_kind kind, layout_request layout) {
    constexpr uint32_t spp = 16;
    const auto side = static_cast<uint32_t>(
        std::max(16.0, std::sqrt((1 << 20) / double(spp * layout.requested_per_sample))));
    strata::textbook::pixel_sampler sampler(kind, spp, layout.arrays_1d, layout.arrays_2d, 1);
    std::vector<float> pixel(static_cast<size_t>(spp) * sampler.row_size());
    float sink = 0;
    for (auto _ : state) {
        for (uint32_t p = 0; p < side * side; ++p) {
            sampler.pixel(p * spp, pixel.data());
            sink += pixel[p % pixel.size()];
        }
        benchmark::DoNotOptimize(sink);
    }
    const int64_t values = int64_t{side} * side * spp * layout.requested_per_sample;
    state.SetItemsProcessed(state.iterations() * values);
    state.SetBytesProcessed(state.iterations() * values * 4);
    state.SetLabel("film " + std::to_string(side) + "x" + std::to_string(side) + ", 16 spp");
}

void run_ceiling(benchmark::State& state, strata::dispatch::store_fn store, uint64_t bytes) {
    const uint64_t count = bytes / sizeof(float);
    auto* raw = static_cast<float*>(std::aligned_alloc(64, count * sizeof(float)));
    std::unique_ptr<float, decltype(&std::free)> buffer(raw, &std::free);
    store(buffer.get(), count, 0.0f); // fault the pages in before timing
    float value = 0.0f;
    for (auto _ : state) {
        store(buffer.get(), count, value);
        value += 1.0f;
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * count));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}

/// The conversion roof: 32-bit fractions (16 KiB, in L1) to floats in a 16 KiB buffer, the
/// load + convert + store that every float value of every sampler ends with.
void run_convert_ceiling(benchmark::State& state, strata::dispatch::convert_fn convert) {
    constexpr uint64_t count = 4096;
    std::vector<uint32_t> in(count);
    for (uint64_t i = 0; i < count; ++i)
        in[i] = static_cast<uint32_t>(i * 0x9e3779b9u);
    std::vector<float> out(count);
    for (auto _ : state) {
        convert(in.data(), out.data(), count);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * count));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * count * sizeof(float)));
}

} // namespace

/// Registers baseline/textbook/<sampler>/<layout>.
void register_baseline_benchmarks() {
    const layout_request layouts[] = {
        {"pinhole", 2, {}, {}}, {"camera", 5, {}, {}}, {"full", 5 + 8 + 16, {4, 4}, {4, 4}}};
    for (strata::sampler_kind kind : strata::all_samplers()) {
        // The Sobol' samplers have no pbrt-v2 textbook form: their baseline is the scalar
        // reference (generate/<sampler>/scalar/...).
        if (!strata::textbook::has_textbook_form(kind)) continue;
        for (const layout_request& l : layouts) {
            const std::string name =
                "baseline/textbook/" + std::string(strata::sampler_name(kind)) + "/" + l.name;
            benchmark::RegisterBenchmark(name.c_str(), run_textbook, kind, l)
                ->Unit(benchmark::kMillisecond);
        }
    }
}

/// Registers ceiling/convert/<isa> and ceiling/store/<isa>/<bytes>: L1 (16 KiB), the sequence
/// buffers (32 and 64 KiB), the 16x16-tile buffer sizes of the pinhole, camera and full layouts at
/// 16 spp (32, 80 and 464 KiB, L2), L2 (512 KiB) and DRAM (1 GiB).
void register_ceiling_benchmarks() {
    const uint64_t sizes[] = {16u << 10,  32u << 10,  64u << 10,        80u << 10,
                              464u << 10, 512u << 10, uint64_t{1} << 30};
    for (const strata::dispatch::implementation& impl : strata::dispatch::registry()) {
        if (!impl.supported()) continue;
        for (uint64_t bytes : sizes) {
            const std::string name =
                "ceiling/store/" + std::string(impl.name) + "/" + std::to_string(bytes);
            auto* b =
                benchmark::RegisterBenchmark(name.c_str(), run_ceiling, impl.store_ceiling, bytes);
            if (bytes > (1u << 20)) b->Unit(benchmark::kMillisecond);
        }
        benchmark::RegisterBenchmark(("ceiling/convert/" + std::string(impl.name)).c_str(),
                                     run_convert_ceiling, impl.convert);
    }
}

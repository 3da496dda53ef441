// SPDX-License-Identifier: MIT
// The timed loop every generation benchmark shares: the whole film through engine::generate,
// each tile read once (one word XORed into a sink), so that no tile can be optimized away.
#pragma once

#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdint>
#include <cstring>

namespace strata::bench {

inline void generate_every_iteration(benchmark::State& state, const engine& e,
                                     const generate_options& options) {
    std::atomic<uint32_t> sink{0};
    for (auto _ : state)
        e.generate(options, [&](const tile_buffer& tile) {
            uint32_t bits;
            std::memcpy(&bits, &tile.values[tile.values.size() / 2], 4);
            sink.fetch_xor(bits, std::memory_order_relaxed);
        });
    benchmark::DoNotOptimize(sink.load());
}

} // namespace strata::bench

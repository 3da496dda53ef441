// SPDX-License-Identifier: MIT
// The timed loop every generation benchmark shares: the whole film through engine::generate,
// each tile read once (one word through DoNotOptimize), so that no tile can be optimized away.
#pragma once

#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>

namespace strata::bench {

inline void generate_every_iteration(benchmark::State& state, const engine& e,
                                     const generate_options& options) {
    // Each tile's middle word goes through DoNotOptimize, with no shared state: a shared sink
    // would move one cache line between the workers' cores once per tile.
    for (auto _ : state)
        e.generate(options, [](const tile_buffer& tile) {
            uint32_t bits;
            std::memcpy(&bits, &tile.values[tile.values.size() / 2], 4);
            benchmark::DoNotOptimize(bits);
        });
}

} // namespace strata::bench

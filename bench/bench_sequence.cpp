// SPDX-License-Identifier: MIT
// Raw sequence throughput: sequence/<name>/<isa>.
//
// Each iteration evaluates 8192 consecutive points (advancing the start index every iteration)
// of the sequence into one reused buffer of 32-bit fractions that stays in L2 (8192 x dims x 4
// bytes: 32 KiB for vdc up to 256 KiB for 8 dimensions).  items_per_second counts values.
#include "strata/strata.hpp"

#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

namespace {

struct sequence_choice {
    const char* name;
    uint32_t dims;
    bool hammersley, folded, sobol;
};

constexpr uint64_t points_per_iteration = 8192;

void run_sequence(benchmark::State& state, sequence_choice choice, std::string isa) {
    std::vector<uint32_t> buffer(points_per_iteration * choice.dims);
    uint64_t first = 0;
    for (auto _ : state) {
        for (uint32_t d = 0; d < choice.dims; ++d) {
            strata::sequence_spec spec;
            if (choice.sobol) {
                spec.kind =
                    d == 0 ? strata::sequence_kind::van_der_corput : strata::sequence_kind::sobol2;
            } else if (choice.hammersley && d == 0) {
                spec.kind = strata::sequence_kind::hammersley_first;
                spec.total = uint64_t{1} << 31;
            } else {
                spec.kind = strata::sequence_kind::radical_inverse;
                spec.radical.base = strata::prime(choice.hammersley ? d - 1 : d);
                spec.radical.fold =
                    choice.folded ? strata::digit_fold::zaremba : strata::digit_fold::none;
            }
            strata::fill_sequence_fixed32(
                spec, first,
                std::span(buffer.data() + d * points_per_iteration, points_per_iteration), isa);
        }
        benchmark::DoNotOptimize(buffer.data());
        benchmark::ClobberMemory();
        first = (first + points_per_iteration) % (uint64_t{1} << 30);
    }
    const int64_t values = static_cast<int64_t>(points_per_iteration * choice.dims);
    state.SetItemsProcessed(state.iterations() * values);
    state.SetBytesProcessed(state.iterations() * values * 4);
    state.SetLabel(std::to_string(choice.dims) + " dims x " + std::to_string(points_per_iteration) +
                   " points, u32");
}

/// sequence/sobol-1024/<isa>/<scramble>: 8 of the 1024 Sobol' dimensions, 8192 points each per
/// iteration, through the batch path (full Owen: the scalar reference on every ISA).
void run_sobol(benchmark::State& state, strata::sobol_scramble scramble, std::string isa) {
    std::vector<uint32_t> buffer(points_per_iteration * 8);
    uint64_t first = 0;
    for (auto _ : state) {
        for (uint32_t d = 0; d < 8; ++d) {
            strata::sequence_spec spec;
            spec.kind = strata::sequence_kind::sobol;
            spec.dimension = d * 127 + 3;
            spec.sobol_mode = scramble;
            spec.sobol_seed = 0x9e3779b9u + d;
            strata::fill_sequence_fixed32(
                spec, first,
                std::span(buffer.data() + d * points_per_iteration, points_per_iteration), isa);
        }
        benchmark::DoNotOptimize(buffer.data());
        benchmark::ClobberMemory();
        first = (first + points_per_iteration) % (uint64_t{1} << 40);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(buffer.size()));
    state.SetLabel("8 of 1024 dims x 8192 points, u32");
}

} // namespace

/// Registers sequence/<name>/<isa> for every supported ISA.
void register_sequence_benchmarks() {
    for (const auto& [name, scramble] : {std::pair{"none", strata::sobol_scramble::none},
                                         std::pair{"xor", strata::sobol_scramble::xor_shift},
                                         std::pair{"fast-owen", strata::sobol_scramble::fast_owen},
                                         std::pair{"owen", strata::sobol_scramble::owen}}) {
        for (const strata::isa_info& isa : strata::list_isas()) {
            if (!isa.supported) continue;
            const std::string label = std::string("sequence/sobol-1024/") + isa.name + "/" + name;
            benchmark::RegisterBenchmark(label.c_str(), run_sobol, scramble, isa.name);
        }
    }
    const sequence_choice choices[] = {
        {"vdc", 1, false, false, true},
        {"sobol02", 2, false, false, true},
        {"halton", 8, false, false, false},
        {"hammersley", 8, true, false, false},
        {"halton-zaremba", 8, false, true, false},
        {"hammersley-zaremba", 8, true, true, false},
    };
    for (const sequence_choice& c : choices)
        for (const strata::isa_info& isa : strata::list_isas()) {
            if (!isa.supported) continue;
            const std::string name = std::string("sequence/") + c.name + "/" + isa.name;
            benchmark::RegisterBenchmark(name.c_str(), run_sequence, c, isa.name);
        }
}

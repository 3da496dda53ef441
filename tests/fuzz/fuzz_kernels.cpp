// SPDX-License-Identifier: MIT
// Differential fuzz target: a random film, layout, tile, seed and ISA, then a random ray batch
// and list of draws, a band of rows in both whole-array layouts, and a randomized radical
// inverse's batches; every vectorized ISA the CPU has must produce the scalar reference's bits.
// A mismatch aborts with the configuration.
#include "strata/engine.hpp"
#include "strata/sequences.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace {

/// Reads the input as little numbers; past the end it returns zeros.
struct byte_reader {
    const uint8_t* data;
    size_t size, at = 0;
    uint32_t next(uint32_t bound) { // in [0, bound)
        uint32_t v = 0;
        for (int i = 0; i < 2; ++i)
            v = (v << 8) | (at < size ? data[at++] : 0u);
        return bound == 0 ? 0 : v % bound;
    }
    uint64_t next64() {
        uint64_t v = 0;
        for (int i = 0; i < 8; ++i)
            v = (v << 8) | (at < size ? data[at++] : 0u);
        return v;
    }
};

} // namespace

/// pmj02bn's sets are generated once per process (0.1 s, many times that under the sanitizers):
/// libFuzzer calls this before the inputs, whose time it bounds, so no input pays for them.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    strata::film_config film;
    film.sampler = strata::sampler_kind::pmj02bn;
    film.width = film.height = film.spp = 1;
    const strata::engine warm(film, {});
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace strata;
    byte_reader in{data, size};
    film_config film;
    const auto& samplers = all_samplers();
    film.sampler = samplers[in.next(static_cast<uint32_t>(samplers.size()))];
    const auto modes = randomize_modes(film.sampler);
    film.randomize = modes[in.next(static_cast<uint32_t>(modes.size()))];
    film.jitter = in.next(4) != 0;
    film.spp = 1 + in.next(300);
    film.width = 1 + in.next(40);
    film.height = 1 + in.next(24);
    film.seed = in.next64();
    film.frame = in.next(2) != 0 ? in.next(1000) : 0;
    scene_request request;
    request.lens = in.next(2) != 0;
    request.time = in.next(2) != 0;
    for (uint32_t n = in.next(3); n > 0; --n)
        request.arrays_1d.push_back(1 + in.next(20));
    for (uint32_t n = in.next(3); n > 0; --n)
        request.arrays_2d.push_back(1 + in.next(20));
    tile_rect rect;
    rect.x0 = in.next(film.width);
    rect.y0 = in.next(film.height);
    rect.width = 1 + in.next(film.width - rect.x0);
    rect.height = 1 + in.next(film.height - rect.y0);
    // Read last, so that the inputs kept before blue noise still mean the films they meant.
    film.blue_noise = accepts_blue_noise(film.sampler, film.randomize) && in.next(2) != 0;

    std::vector<const char*> vector_isas;
    static std::vector<isa_info> isas = list_isas();
    for (const isa_info& isa : isas)
        if (isa.supported && isa.name != "scalar") vector_isas.push_back(isa.name.c_str());
    if (vector_isas.empty()) return 0;
    const char* isa = vector_isas[in.next(static_cast<uint32_t>(vector_isas.size()))];

    try { // a film its sampler's check_layout refuses is no input
        (void)resolve_layout(film, request);
    } catch (const std::invalid_argument&) {
        return 0;
    }
    const engine reference(film, request, "scalar"), vectorized(film, request, isa);
    const uint64_t values = uint64_t{rect.width} * rect.height * reference.layout().spp *
                            reference.layout().columns.size();
    // The scalar reference of the slowest modes (full Owen, the Sobol' samplers) runs at a few
    // million values a second under the sanitizers: bound one input's work well inside
    // libFuzzer's -timeout of 10 s.  Larger tiles are the kernel tests' job.
    constexpr uint64_t max_values = uint64_t{1} << 20;
    if (values > max_values) return 0;
    std::vector<uint32_t> expected(values), got(values);
    reference.fill_tile_fixed(rect, expected);
    vectorized.fill_tile_fixed(rect, got);
    if (expected != got) {
        std::fprintf(stderr,
                     "mismatch: isa %s sampler %s randomize %s jitter %d spp %u film %ux%u "
                     "tile %u,%u %ux%u lens %d time %d arrays %zu/%zu\n",
                     isa, std::string(sampler_name(film.sampler)).c_str(),
                     std::string(randomize_name(film.randomize)).c_str(), film.jitter, film.spp,
                     film.width, film.height, rect.x0, rect.y0, rect.width, rect.height,
                     request.lens, request.time, request.arrays_1d.size(),
                     request.arrays_2d.size());
        std::abort();
    }
    // A ray batch of the same film: random rays (pixel, sample), a random list of draws at any
    // dimension up to the bound.
    const uint32_t pixels = film.width * film.height, spp = reference.layout().spp;
    const uint32_t rays = 1 + in.next(300);
    std::vector<uint32_t> ray_pixels(rays), ray_samples(rays);
    for (uint32_t i = 0; i < rays; ++i) {
        ray_pixels[i] = in.next(pixels);
        ray_samples[i] = in.next(spp);
    }
    std::vector<draw_request> draws;
    uint64_t components = 0;
    for (uint32_t n = 1 + in.next(6); n > 0; --n) {
        const uint32_t size = 1 + in.next(2);
        const uint32_t near_bound = in.next(4) == 0;
        const uint32_t dimension =
            near_bound ? max_draw_dimension - size - in.next(3) : in.next(2000);
        draws.push_back({dimension, size});
        components += size;
    }
    std::vector<uint32_t> drawn_expected(rays * components), drawn(rays * components);
    reference.draw_fixed(ray_pixels, ray_samples, draws, drawn_expected);
    vectorized.draw_fixed(ray_pixels, ray_samples, draws, drawn);
    if (drawn != drawn_expected) {
        std::fprintf(stderr,
                     "draw mismatch: isa %s sampler %s randomize %s spp %u film %ux%u rays %u "
                     "draws %zu, first dimension %u\n",
                     isa, std::string(sampler_name(film.sampler)).c_str(),
                     std::string(randomize_name(film.randomize)).c_str(), film.spp, film.width,
                     film.height, rays, draws.size(), draws.front().dimension);
        std::abort();
    }
    // A band of rows of the same film as one array, interleaved and as planes, against the
    // reference's tile of those rows (plane order (column, y, x, sample)).
    const uint32_t first_row = in.next(film.height);
    const uint32_t rows = 1 + in.next(film.height - first_row);
    const uint64_t columns = reference.layout().columns.size();
    const uint64_t band = uint64_t{rows} * film.width * spp * columns;
    if (band <= max_values) {
        std::vector<uint32_t> tile(band), interleaved(band), planes(band);
        reference.fill_tile_fixed({0, first_row, film.width, rows}, tile);
        const uint32_t threads = 1 + in.next(2);
        vectorized.fill_interleaved_fixed(first_row, rows, interleaved, threads);
        vectorized.fill_planes_fixed(first_row, rows, planes, threads);
        const uint64_t plane = band / columns;
        for (uint64_t c = 0; c < columns; ++c)
            for (uint64_t k = 0; k < plane; ++k)
                if (planes[c * plane + k] != tile[c * plane + k] ||
                    interleaved[k * columns + c] != tile[c * plane + k]) {
                    std::fprintf(stderr,
                                 "rows mismatch: isa %s sampler %s spp %u film %ux%u rows %u+%u "
                                 "column %llu value %llu\n",
                                 isa, std::string(sampler_name(film.sampler)).c_str(), film.spp,
                                 film.width, film.height, first_row, rows,
                                 static_cast<unsigned long long>(c),
                                 static_cast<unsigned long long>(k));
                    std::abort();
                }
    }
    // A radical inverse's batches at 32 and 64 bits: any table prime, fold and randomization,
    // starts near 0 and near 2^32, any count up to a few vectors past 4096.
    sequence_spec spec;
    spec.kind = sequence_kind::radical_inverse;
    spec.radical.base = prime(in.next(in.next(2) != 0 ? 64 : prime_count()));
    spec.radical.fold = in.next(2) != 0 ? digit_fold::zaremba : digit_fold::none;
    spec.radical.scramble = static_cast<digit_scramble>(in.next(3));
    spec.radical.seed = in.next64();
    const uint64_t first = in.next(2) != 0 ? in.next(60000) : (uint64_t{1} << 32) - in.next(5000);
    const uint64_t count = 1 + in.next(5000);
    std::vector<uint32_t> narrow(count), narrow_expected(count);
    std::vector<uint64_t> wide(count), wide_expected(count);
    fill_sequence_fixed32(spec, first, narrow, isa);
    fill_sequence_fixed32(spec, first, narrow_expected, "scalar");
    fill_sequence_fixed64(spec, first, wide, isa);
    fill_sequence_fixed64(spec, first, wide_expected, "scalar");
    if (narrow != narrow_expected || wide != wide_expected) {
        std::fprintf(stderr,
                     "sequence mismatch: isa %s base %u fold %d scramble %d seed %llu first %llu "
                     "count %llu (%s)\n",
                     isa, spec.radical.base, static_cast<int>(spec.radical.fold),
                     static_cast<int>(spec.radical.scramble),
                     static_cast<unsigned long long>(spec.radical.seed),
                     static_cast<unsigned long long>(first), static_cast<unsigned long long>(count),
                     narrow != narrow_expected ? "32 bits" : "64 bits");
        std::abort();
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// `strata verify [--quick]`: every sampler x every ISA this CPU supports x layouts x awkward
// sizes, compared bit for bit with the scalar reference: tiles, sample ranges and ray batches.
#include "commands.hpp"

#include "arguments.hpp"
#include "strata/strata.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace strata::cli {

namespace {

struct verify_case {
    film_config film;
    scene_request request;
    uint32_t tile_w, tile_h;
};

/// The report's row of a film: its sampler, and "+blue-noise" with tables.
std::string row_name(const film_config& film) {
    return std::string(sampler_name(film.sampler)) + (film.blue_noise ? "+blue-noise" : "");
}

std::vector<verify_case> build_cases(bool quick) {
    scene_request pinhole, camera, arrays, full;
    camera.lens = camera.time = true;
    arrays.arrays_1d = {3, 4};
    arrays.arrays_2d = {5};
    full = camera;
    full.arrays_1d = {1, 7};
    full.arrays_2d = {4, 3};
    const std::vector<scene_request> layouts = {pinhole, camera, arrays, full};
    struct size {
        uint32_t w, h, spp, tile_w, tile_h;
    };
    std::vector<size> sizes = {
        {1, 1, 1, 1, 1}, {7, 5, 3, 4, 3}, {13, 3, 16, 5, 2}, {3, 2, 1000, 2, 2}};
    if (!quick) {
        // Tails: one pixel of 1 .. 33 values per plane covers every remainder for 4, 8, 16 lanes.
        for (uint32_t spp = 1; spp <= 33; ++spp)
            sizes.push_back({1, 1, spp, 1, 1});
        // Prime widths, tiles that do not divide the film, spp around and above the lane counts.
        for (uint32_t spp : {2u, 5u, 8u, 16u, 17u, 31u, 64u, 100u, 256u})
            for (const auto& [w, h, tw, th] : {std::array<uint32_t, 4>{31, 2, 16, 16},
                                               {17, 11, 5, 4},
                                               {2, 3, 1, 3},
                                               {64, 3, 7, 2}})
                sizes.push_back({w, h, spp, tw, th});
        sizes.push_back({3, 2, 4096, 2, 1});
    }
    std::vector<verify_case> cases;
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind))
            for (bool blue_noise : {false, true}) {
                if (blue_noise && !accepts_blue_noise(kind, mode)) continue;
                for (const size& sz : sizes)
                    for (size_t l = 0; l < layouts.size(); ++l) {
                        if (quick && l != 0 && l != 3) continue;
                        verify_case c;
                        c.film.sampler = kind;
                        c.film.width = sz.w;
                        c.film.height = sz.h;
                        c.film.spp = sz.spp;
                        c.film.seed = 0x5eed0000ull + cases.size();
                        c.film.randomize = mode;
                        c.film.blue_noise = blue_noise;
                        c.film.jitter = cases.size() % 5 != 4; // some centred stratified / lhs
                        c.film.frame =
                            cases.size() % 3 == 2 ? static_cast<uint32_t>(cases.size()) : 0;
                        c.request = layouts[l];
                        c.tile_w = sz.tile_w;
                        c.tile_h = sz.tile_h;
                        try { // a film its sampler's check_layout refuses is no case
                            (void)resolve_layout(c.film, c.request);
                        } catch (const std::invalid_argument&) {
                            continue;
                        }
                        cases.push_back(c);
                    }
            }
    return cases;
}

} // namespace

int command_verify(const std::vector<std::string>& words) {
    const arguments args(words, {"--quick"}, {"--quick"});
    const bool quick = args.flag("--quick");
    // Test hook: flip one bit of every vector result, to prove the sweep can fail.
    const bool corrupt = std::getenv("STRATA_VERIFY_CORRUPT") != nullptr;
    std::vector<std::string> isas;
    for (const isa_info& i : list_isas())
        if (i.supported && i.name != "scalar") isas.push_back(i.name);
    const std::vector<verify_case> cases = build_cases(quick);

    struct tally {
        uint64_t values = 0, mismatches = 0;
        uint64_t on_reference = 0; // values of films the kernels do not implement
        std::string first;
    };
    std::map<std::pair<std::string, std::string>, tally> table;
    const bool tty = isatty(2);
    uint64_t done = 0;
    for (const verify_case& c : cases) {
        const engine scalar(c.film, c.request, "scalar");
        std::vector<engine> vectors;
        for (const std::string& isa : isas)
            vectors.emplace_back(c.film, c.request, isa);
        const uint64_t columns = scalar.layout().columns.size(), spp = scalar.layout().spp;
        for (uint32_t y0 = 0; y0 < c.film.height; y0 += c.tile_h)
            for (uint32_t x0 = 0; x0 < c.film.width; x0 += c.tile_w) {
                const tile_rect rect{x0, y0, std::min(c.tile_w, c.film.width - x0),
                                     std::min(c.tile_h, c.film.height - y0)};
                const uint64_t n = uint64_t{rect.width} * rect.height * spp * columns;
                std::vector<uint32_t> expected(n), got(n);
                scalar.fill_tile_fixed(rect, expected);
                tile_buffer expected_floats, got_floats, expected_range, got_range;
                scalar.fill_tile(rect, expected_floats);
                // A sample range as generate() delivers pixels too large for one buffer: from a
                // third of the way in to the end (odd starts and lengths on purpose).
                const auto range_first = static_cast<uint32_t>(spp / 3);
                const auto range_count = static_cast<uint32_t>(spp - range_first);
                scalar.fill_samples(rect, range_first, range_count, expected_range);
                const uint64_t m = expected_range.values.size();
                for (size_t v = 0; v < isas.size(); ++v) {
                    const std::string& isa = isas[v];
                    const engine& vector = vectors[v];
                    // Both entry points: the fractions, and the floats with the fused conversion.
                    vector.fill_tile_fixed(rect, got);
                    vector.fill_tile(rect, got_floats);
                    vector.fill_samples(rect, range_first, range_count, got_range);
                    if (corrupt) got[n / 2] ^= 1u;
                    tally& t = table[{row_name(c.film), isa}];
                    t.values += 2 * n + m;
                    if (!vector.vectorized()) t.on_reference += 2 * n + m;
                    for (uint64_t i = 0; i < 2 * n + m; ++i) {
                        uint32_t a, b;
                        if (i < n) {
                            a = got[i];
                            b = expected[i];
                        } else if (i < 2 * n) {
                            std::memcpy(&a, &got_floats.values[i - n], 4);
                            std::memcpy(&b, &expected_floats.values[i - n], 4);
                        } else {
                            std::memcpy(&a, &got_range.values[i - 2 * n], 4);
                            std::memcpy(&b, &expected_range.values[i - 2 * n], 4);
                        }
                        if (a == b) continue;
                        if (t.mismatches++ == 0) {
                            char where[256];
                            std::snprintf(where, sizeof where,
                                          "%ux%u spp %u tile %u,%u value %llu (fractions, "
                                          "floats, then a sample range): %08x != %08x",
                                          c.film.width, c.film.height, c.film.spp, x0, y0,
                                          static_cast<unsigned long long>(i), a, b);
                            t.first = where;
                        }
                    }
                }
            }
        // A ray batch (engine::draw) of the film: up to 2000 rays spread over its pixels and
        // samples, the last pixel and sample among them, drawing the camera's dimensions, path
        // dimensions and those at the bound, as fractions and as floats.
        {
            const uint64_t pixels = uint64_t{c.film.width} * c.film.height,
                           spp = scalar.layout().spp;
            const uint64_t rays = std::min<uint64_t>(2000, pixels * spp);
            std::vector<uint32_t> ray_pixels(rays), ray_samples(rays);
            for (uint64_t i = 0; i < rays; ++i) {
                ray_pixels[i] = static_cast<uint32_t>(i == 0 ? pixels - 1 : (i * 7919) % pixels);
                ray_samples[i] = static_cast<uint32_t>(i == 1 ? spp - 1 : (i * 104729) % spp);
            }
            const std::vector<draw_request> draws = {{0, 2}, {2, 2},    {4, 1},     {5, 1},
                                                     {6, 2}, {1000, 2}, {65534, 2}, {65535, 1}};
            const uint64_t n = rays * 13; // the draws' components
            std::vector<uint32_t> expected(n), got(n);
            std::vector<float> expected_floats(n), got_floats(n);
            scalar.draw_fixed(ray_pixels, ray_samples, draws, expected);
            scalar.draw(ray_pixels, ray_samples, draws, expected_floats);
            for (size_t v = 0; v < isas.size(); ++v) {
                vectors[v].draw_fixed(ray_pixels, ray_samples, draws, got);
                vectors[v].draw(ray_pixels, ray_samples, draws, got_floats);
                if (corrupt) got[n / 2] ^= 1u;
                tally& t = table[{row_name(c.film), isas[v]}];
                t.values += 2 * n;
                if (!vectors[v].vectorized()) t.on_reference += 2 * n;
                for (uint64_t i = 0; i < 2 * n; ++i) {
                    uint32_t a = got[i % n], b = expected[i % n];
                    if (i >= n) {
                        std::memcpy(&a, &got_floats[i - n], 4);
                        std::memcpy(&b, &expected_floats[i - n], 4);
                    }
                    if (a == b) continue;
                    if (t.mismatches++ == 0) {
                        char where[256];
                        std::snprintf(where, sizeof where,
                                      "%ux%u spp %u ray batch value %llu (fractions, then "
                                      "floats): %08x != %08x",
                                      c.film.width, c.film.height, c.film.spp,
                                      static_cast<unsigned long long>(i), a, b);
                        t.first = where;
                    }
                }
            }
        }
        ++done;
        if (tty)
            std::fprintf(stderr, "\rstrata: verify %5.1f%% (%llu/%zu cases)",
                         100.0 * static_cast<double>(done) / static_cast<double>(cases.size()),
                         static_cast<unsigned long long>(done), cases.size());
    }
    if (tty) std::fputc('\n', stderr);

    uint64_t total_mismatches = 0;
    // The last column says how much of the comparison was the reference against itself: films
    // the kernels do not implement (full Owen scrambling, the size limits; engine::vectorized).
    std::printf("| sampler | isa | values compared | mismatches | of them on the reference |\n"
                "|---|---|---:|---:|---:|\n");
    for (const auto& [key, t] : table) {
        std::printf("| %s | %s | %llu | %llu | %llu |\n", key.first.c_str(), key.second.c_str(),
                    static_cast<unsigned long long>(t.values),
                    static_cast<unsigned long long>(t.mismatches),
                    static_cast<unsigned long long>(t.on_reference));
        total_mismatches += t.mismatches;
    }
    for (const auto& [key, t] : table)
        if (t.mismatches)
            std::printf("first mismatch, %s on %s: %s\n", key.first.c_str(), key.second.c_str(),
                        t.first.c_str());
    if (isas.empty()) std::printf("no vectorized ISA runs on this CPU: nothing to compare\n");
    std::printf("%s: %zu cases, %zu ISAs, %llu mismatches\n", total_mismatches ? "FAIL" : "OK",
                cases.size(), isas.size(), static_cast<unsigned long long>(total_mismatches));
    return total_mismatches ? 1 : 0;
}

} // namespace strata::cli

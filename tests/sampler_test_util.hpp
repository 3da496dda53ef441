// SPDX-License-Identifier: MIT
// Helpers shared by the sampler and engine tests.
#pragma once

#include "strata/engine.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

namespace strata::test {

/// The 32-bit fractions of one pixel: values[c][s].
struct pixel_values {
    uint32_t spp = 0;
    std::vector<std::vector<uint32_t>> values;
};

inline pixel_values fetch_pixel(const engine& e, uint32_t x, uint32_t y) {
    const uint32_t spp = e.layout().spp;
    const auto columns = static_cast<uint32_t>(e.layout().columns.size());
    std::vector<uint32_t> raw(uint64_t{spp} * columns);
    e.fill_tile_fixed({x, y, 1, 1}, raw);
    pixel_values out;
    out.spp = spp;
    out.values.resize(columns);
    for (uint32_t c = 0; c < columns; ++c)
        out.values[c].assign(raw.begin() + uint64_t{c} * spp, raw.begin() + uint64_t{c + 1} * spp);
    return out;
}

/// Index of the column named `name` in the engine's layout (or -1).
inline int column_index(const engine& e, const std::string& name) {
    const auto i = e.layout().find(name);
    return i ? static_cast<int>(*i) : -1;
}

/// The request used by "full" layouts: lens, time, two 1D arrays and two 2D arrays.
inline scene_request full_request() {
    scene_request r;
    r.lens = true;
    r.time = true;
    r.arrays_1d = {3, 4};
    r.arrays_2d = {4, 5};
    return r;
}

inline film_config film_of(sampler_kind kind, uint32_t spp, uint32_t w = 8, uint32_t h = 8,
                           uint64_t seed = 0) {
    film_config f;
    f.sampler = kind;
    f.spp = spp;
    f.width = w;
    f.height = h;
    f.seed = seed;
    return f;
}

/// The whole film as one (H, W, spp, columns) array of float bits, via generate().
inline std::vector<uint32_t> film_bits(const engine& e, uint32_t tile_w, uint32_t tile_h,
                                       uint32_t threads) {
    const auto& f = e.film();
    const uint64_t spp = e.layout().spp, columns = e.layout().columns.size();
    std::vector<uint32_t> out(uint64_t{f.width} * f.height * spp * columns, 0xFFFFFFFFu);
    std::mutex m;
    generate_options options;
    options.tile_width = tile_w;
    options.tile_height = tile_h;
    options.threads = threads;
    e.generate(options, [&](const tile_buffer& t) {
        std::lock_guard lock(m);
        for (uint32_t y = 0; y < t.rect.height; ++y)
            for (uint32_t x = 0; x < t.rect.width; ++x)
                for (uint32_t s = 0; s < spp; ++s)
                    for (uint32_t c = 0; c < columns; ++c) {
                        const float v = t.at(x, y, s, c);
                        uint32_t bits;
                        std::memcpy(&bits, &v, 4);
                        out[(((uint64_t{t.rect.y0} + y) * f.width + t.rect.x0 + x) * spp + s) *
                                columns +
                            c] = bits;
                    }
    });
    return out;
}

/// Whether points [first, first + 2^k) have one point in every elementary interval of area
/// 2^-k, for every shape 2^-a x 2^-(k-a).
template <class Point>
inline bool is_net(uint32_t first, uint32_t k, Point at) {
    const uint32_t n = 1u << k;
    std::vector<char> seen(n);
    for (uint32_t a = 0; a <= k; ++a) {
        std::fill(seen.begin(), seen.end(), 0);
        for (uint32_t i = first; i < first + n; ++i) {
            const auto [x, y] = at(i);
            const uint64_t cx = a == 0 ? 0 : x >> (32 - a);
            const uint64_t cy = a == k ? 0 : y >> (32 - (k - a));
            char& cell = seen[(cx << (k - a)) | cy];
            if (cell) return false;
            cell = 1;
        }
    }
    return true;
}

/// Every sampler in every randomize mode, and the samplers with blue-noise tables once more with
/// them in each randomized mode: sampler, randomize and blue_noise of a film_config.
inline std::vector<film_config> every_sampler_mode_and_tables() {
    std::vector<film_config> out;
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind))
            for (bool blue_noise : {false, true}) {
                if (blue_noise && !accepts_blue_noise(kind, mode)) continue;
                film_config f;
                f.sampler = kind;
                f.randomize = mode;
                f.blue_noise = blue_noise;
                out.push_back(f);
            }
    return out;
}

} // namespace strata::test

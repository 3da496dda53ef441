// SPDX-License-Identifier: MIT
// The README's API example: a renderer asks for a thin-lens camera with motion blur and one
// 2D array of 4 light samples, streams a small film, and checks what it got.
#include <strata/strata.hpp>

#include <atomic>
#include <cstdio>

int main() {
    strata::film_config film;
    film.sampler = strata::sampler_kind::zero_two;
    film.width = 32;
    film.height = 16;
    film.spp = 16;
    film.seed = 7;

    strata::scene_request scene;
    scene.lens = true;     // aperture > 0
    scene.time = true;     // shutter open < close
    scene.arrays_2d = {4}; // 4 area-light samples per camera sample

    const strata::engine engine(film, scene);
    const auto& layout = engine.layout(); // columns: image.x image.y lens.u lens.v time ...

    std::atomic<unsigned long> values{0}, outside{0};
    strata::generate_options options; // 16x16 tiles, all cores
    engine.generate(options, [&](const strata::tile_buffer& tile) {
        for (uint32_t c = 0; c < tile.columns; ++c)
            for (uint64_t i = 0; i < tile.plane_size(); ++i) {
                const float v = tile.plane(c)[i];
                if (!(v >= 0.0f && v < 1.0f)) ++outside;
                ++values;
            }
    });

    const unsigned long expected = 32ul * 16 * 16 * layout.columns.size();
    std::printf("%lu values in %zu columns via %s, %lu outside [0,1)\n", values.load(),
                layout.columns.size(), std::string(engine.isa()).c_str(), outside.load());
    return values == expected && outside == 0 && layout.columns.size() == 13 ? 0 : 1;
}

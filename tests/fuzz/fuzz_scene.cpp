// SPDX-License-Identifier: MIT
// Fuzz target: the scene parser, and the renderer on whatever it accepts (shrunk to 2x2 pixels
// and 1 spp so that each input stays fast).  Invalid text must end in scene_error; an accepted
// scene must resolve to a layout and render without crashing.
#include "render/renderer.hpp"
#include "render/scene.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace strata;
    scene s;
    try {
        s = parse_scene(std::string_view(reinterpret_cast<const char*>(data), size));
    } catch (const scene_error&) {
        return 0;
    }
    s.film.width = std::min(s.film.width, 2u);
    s.film.height = std::min(s.film.height, 2u);
    s.film.spp = 1;
    s.integrator.light_samples = std::min(s.integrator.light_samples, 4u);
    s.integrator.bsdf_samples = std::min(s.integrator.bsdf_samples, 4u);
    render::render_options options;
    options.threads = 1;
    (void)render::render_scene(s, options);
    return 0;
}

// SPDX-License-Identifier: MIT
#include "dispatch.hpp"

#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace strata::dispatch {

namespace {

void scalar_fill_fixed(const reference::film_plan& plan, const tile_rect& rect,
                       std::span<uint32_t> out) {
    const uint32_t spp = plan.layout.spp;
    const uint64_t plane = uint64_t{rect.width} * rect.height * spp;
    const auto columns = static_cast<uint32_t>(plan.layout.columns.size());
    for (uint32_t c = 0; c < columns; ++c)
        for (uint32_t y = 0; y < rect.height; ++y)
            for (uint32_t x = 0; x < rect.width; ++x) {
                uint32_t* dst = out.data() + c * plane + (uint64_t{y} * rect.width + x) * spp;
                for (uint32_t s = 0; s < spp; ++s)
                    dst[s] = reference::sample_fixed(plan, rect.x0 + x, rect.y0 + y, s, c);
            }
}

bool always() {
    return true;
}

const std::array<implementation, 1> implementations{{
    {"scalar", "portable scalar reference (the specification)", &always, &scalar_fill_fixed},
}};

} // namespace

std::span<const implementation> registry() {
    return implementations;
}

const implementation& select(std::string_view name) {
    std::string wanted(name), source = "isa";
    if (wanted == "auto") {
        if (const char* env = std::getenv("STRATA_ISA"); env != nullptr && *env != '\0') {
            wanted = env;
            source = "STRATA_ISA";
        } else
            for (const implementation& impl : implementations)
                if (impl.supported()) return impl;
    }
    std::string known;
    for (const implementation& impl : implementations) {
        if (impl.name == wanted) {
            if (!impl.supported())
                throw std::invalid_argument(source + " '" + wanted +
                                            "' is compiled in but this CPU "
                                            "lacks the instructions it needs");
            return impl;
        }
        known += (known.empty() ? "" : "|") + std::string(impl.name);
    }
    throw std::invalid_argument(source + " must be auto|" + known + ", got '" + wanted + "'");
}

} // namespace strata::dispatch

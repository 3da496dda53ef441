// SPDX-License-Identifier: MIT
// The single registry of implementations.  The scalar reference is an implementation of its own;
// vectorized ones register here with the CPU features they need.
#pragma once

#include "reference/pixel_samplers.hpp"
#include "strata/engine.hpp"

#include <cstdint>
#include <span>
#include <string_view>

namespace strata::dispatch {

/// Fill the 32-bit fractions of one tile (plane layout as in tile_buffer).
using fill_fixed_fn = void (*)(const reference::film_plan& plan, const tile_rect& rect,
                               std::span<uint32_t> out);

/// One implementation: a name, what it needs, and its function table.
struct implementation {
    std::string_view name;
    std::string_view description;
    bool (*supported)();
    fill_fixed_fn fill_fixed;
};

/// All implementations compiled in, best first; the last is always "scalar".
std::span<const implementation> registry();

/// Resolve "auto" (STRATA_ISA, else the best supported) or a name.
/// @throws std::invalid_argument for an unknown name or one this CPU cannot run.
const implementation& select(std::string_view name);

} // namespace strata::dispatch

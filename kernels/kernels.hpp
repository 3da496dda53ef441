// SPDX-License-Identifier: MIT
// Entry points of the per-ISA kernel translation units (one namespace per ISA of
// kernels/isa_list.hpp).
#pragma once

#include "kernels/kernel_plan.hpp"

#include <cstdint>

/// Declares what every kernel translation unit (kernels/common/entry_points.hpp) defines.
#define STRATA_ISA(isa, ...)                                                                       \
    namespace strata::kernels::isa {                                                               \
    void fill_tile(const kernel_plan& plan, const kernel_tile& tile);                              \
    void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile);                        \
    void draw_rays(const kernel_plan& plan, const kernel_rays& rays);                              \
    void draw_rays_float(const kernel_plan& plan, const kernel_rays& rays);                        \
    void fill_sequence(const sequence_plan& plan, uint64_t first, uint32_t* out, uint64_t count);  \
    void convert_to_float(const uint32_t* in, float* out, uint64_t count);                         \
    uint32_t largest(const uint32_t* values, uint64_t count);                                      \
    void interleave(const uint32_t* planes, uint64_t plane_size, uint32_t columns, uint64_t count, \
                    uint32_t* dst);                                                                \
    void store_ceiling(float* dst, uint64_t count, float value);                                   \
    }
#include "kernels/isa_list.hpp"
#undef STRATA_ISA

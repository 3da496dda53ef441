// SPDX-License-Identifier: MIT
// Entry points of the per-ISA kernel translation units (one namespace per ISA).
#pragma once

#include "kernels/kernel_plan.hpp"

#include <cstdint>

/// Declares what every kernel translation unit (kernels/common/kernels.inl) defines.
#define STRATA_DECLARE_KERNELS(isa)                                                                \
    namespace strata::kernels::isa {                                                               \
    void fill_tile(const kernel_plan& plan, const kernel_tile& tile);                              \
    void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile);                        \
    void fill_sequence(const sequence_plan& plan, uint64_t first, uint32_t* out, uint64_t count);  \
    void convert_to_float(const uint32_t* in, float* out, uint64_t count);                         \
    void store_ceiling(float* dst, uint64_t count, float value);                                   \
    }

STRATA_DECLARE_KERNELS(sse4_2)
STRATA_DECLARE_KERNELS(avx2)
STRATA_DECLARE_KERNELS(avx512)
STRATA_DECLARE_KERNELS(avx512icl)

#undef STRATA_DECLARE_KERNELS

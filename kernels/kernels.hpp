// SPDX-License-Identifier: MIT
// Entry points of the per-ISA kernel translation units (one namespace per ISA).
#pragma once

#include "kernels/kernel_plan.hpp"

#include <cstdint>

namespace strata::kernels {
namespace sse4_2 {
void fill_tile(const kernel_plan& plan, const kernel_tile& tile);
void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile);
void convert_to_float(const uint32_t* in, float* out, uint64_t count);
} // namespace sse4_2
namespace avx2 {
void fill_tile(const kernel_plan& plan, const kernel_tile& tile);
void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile);
void convert_to_float(const uint32_t* in, float* out, uint64_t count);
} // namespace avx2
namespace avx512 {
void fill_tile(const kernel_plan& plan, const kernel_tile& tile);
void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile);
void convert_to_float(const uint32_t* in, float* out, uint64_t count);
} // namespace avx512
namespace avx512icl {
void fill_tile(const kernel_plan& plan, const kernel_tile& tile);
void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile);
void convert_to_float(const uint32_t* in, float* out, uint64_t count);
} // namespace avx512icl
} // namespace strata::kernels

// SPDX-License-Identifier: MIT
// The entry points of one ISA, declared in kernels/kernels.hpp: included once, by the ISA's
// translation unit, after it has named the ISA (kernels/common/vector_types.hpp).
#pragma once

#include "kernels/common/sequence_fill.hpp"
#include "kernels/common/tile_walks.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {

/// Convert `count` fractions to floats (see convert.hpp); `out` may be `in` itself, lane i of a
/// vector being loaded before it is stored, but no other overlap.
void convert_to_float(const uint32_t* in, float* out, uint64_t count) {
    uint64_t i = 0;
    for (; i + lanes <= count; i += lanes)
        unit_float(vec::load_unaligned(in + i), tag{}).store_unaligned(out + i);
    if (i < count) {
        alignas(64) uint32_t tail_in[lanes] = {};
        alignas(64) float tail_out[lanes];
        std::memcpy(tail_in, in + i, (count - i) * sizeof(uint32_t));
        unit_float(vec::load_aligned(tail_in), tag{}).store_aligned(tail_out);
        std::memcpy(out + i, tail_out, (count - i) * sizeof(float));
    }
}

/// The largest of values[0, count) (0 for none): a ray batch's range check, before any output.
uint32_t largest(const uint32_t* values, uint64_t count) {
    vec top(0u), top1(0u), top2(0u), top3(0u); // four chains: loads, not maxima, bound the pass
    uint64_t i = 0;
    for (; i + 4 * lanes <= count; i += 4 * lanes) {
        top = xsimd::max(top, vec::load_unaligned(values + i));
        top1 = xsimd::max(top1, vec::load_unaligned(values + i + lanes));
        top2 = xsimd::max(top2, vec::load_unaligned(values + i + 2 * lanes));
        top3 = xsimd::max(top3, vec::load_unaligned(values + i + 3 * lanes));
    }
    top = xsimd::max(xsimd::max(top, top1), xsimd::max(top2, top3));
    for (; i + lanes <= count; i += lanes)
        top = xsimd::max(top, vec::load_unaligned(values + i));
    if (i < count) { // the tail, padded with zeros (which never raise a maximum)
        alignas(64) uint32_t tail[lanes] = {};
        std::memcpy(tail, values + i, (count - i) * sizeof(uint32_t));
        top = xsimd::max(top, vec::load_aligned(tail));
    }
    alignas(64) uint32_t lanes_top[lanes];
    top.store_aligned(lanes_top);
    uint32_t result = 0;
    for (uint32_t v : lanes_top) // across the lanes
        result = v > result ? v : result;
    return result;
}

/// Interleave `columns` planes of `count` values into (value, column) rows (the registry's
/// interleave_fn): the interleaved layout of engine::fill_interleaved.
void interleave(const uint32_t* planes, uint64_t plane_size, uint32_t columns, uint64_t count,
                uint32_t* dst) {
    interleave_planes(planes, plane_size, columns, count, dst, tag{});
}

/// The store ceiling: fill dst[0, count) with `value` as fast as this ISA stores (4 vectors per
/// step), the roof that benchmarks divide generation speed by.
void store_ceiling(float* dst, uint64_t count, float value) {
    const fvec v(value);
    uint64_t i = 0;
    for (; i + 4 * lanes <= count; i += 4 * lanes) {
        v.store_unaligned(dst + i);
        v.store_unaligned(dst + i + lanes);
        v.store_unaligned(dst + i + 2 * lanes);
        v.store_unaligned(dst + i + 3 * lanes);
    }
    for (; i + lanes <= count; i += lanes)
        v.store_unaligned(dst + i);
    for (; i < count; ++i) // the benchmarks' sizes are whole vectors; this only keeps it correct
        dst[i] = value;
}

/// Fill every column of one tile with 32-bit fractions (see kernel_plan.hpp).
void fill_tile(const kernel_plan& plan, const kernel_tile& tile) {
    fill<false>(plan, tile);
}

/// Fill every column of one tile with floats: the fractions converted as to_unit_float does.
void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile) {
    fill<true>(plan, tile);
}

/// The 32-bit fractions of every column of the plan for a list of rays.
void draw_rays(const kernel_plan& plan, const kernel_rays& rays) {
    fill_rays<false>(plan, rays);
}

/// The same as floats, converted as to_unit_float does.
void draw_rays_float(const kernel_plan& plan, const kernel_rays& rays) {
    fill_rays<true>(plan, rays);
}

} // namespace strata::kernels::STRATA_KERNEL_NS

#undef STRATA_INLINE

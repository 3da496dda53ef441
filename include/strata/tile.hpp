// SPDX-License-Identifier: MIT
/// @file tile.hpp
/// Tiles: rectangles of a film and the structure-of-arrays buffers that hold their samples.
#pragma once

#include <cstdint>
#include <vector>

namespace strata {

/// A rectangle of pixels: [x0, x0 + width) x [y0, y0 + height).
struct tile_rect {
    uint32_t x0 = 0;     ///< First column.
    uint32_t y0 = 0;     ///< First row.
    uint32_t width = 0;  ///< Columns, >= 1.
    uint32_t height = 0; ///< Rows, >= 1.
};

/// Samples of one tile, structure of arrays: one plane per output column; inside a plane the
/// pixels are in row-major order and the samples of a pixel are contiguous.  A buffer holds
/// either every sample of its pixels (first_sample 0, spp the effective spp) or, for pixels too
/// large for one buffer, the range [first_sample, first_sample + spp) of them.
struct tile_buffer {
    tile_rect rect;            ///< The pixels held.
    uint32_t spp = 0;          ///< Samples held per pixel (the effective spp for whole pixels).
    uint32_t first_sample = 0; ///< Sample index of each pixel's first held sample.
    uint32_t columns = 0;      ///< Number of planes (sample_layout::columns.size()).
    std::vector<float> values; ///< columns * (width * height * spp) floats.

    /// Values per plane: width * height * spp.
    uint64_t plane_size() const noexcept { return uint64_t{rect.width} * rect.height * spp; }
    /// Plane `c` (all held samples of column c).  Unchecked: @pre c < columns.
    float* plane(uint32_t c) noexcept { return values.data() + c * plane_size(); }
    /// Plane `c`, read-only.
    const float* plane(uint32_t c) const noexcept { return values.data() + c * plane_size(); }
    /// The value of column c, held sample s, pixel (x, y) in tile-local coordinates.
    /// Unchecked, like std::vector::operator[]: @pre x < width, y < height, s < spp, c < columns.
    float at(uint32_t x, uint32_t y, uint32_t s, uint32_t c) const noexcept {
        return plane(c)[(uint64_t{y} * rect.width + x) * spp + s];
    }
};

} // namespace strata

// SPDX-License-Identifier: MIT
// A small CPU renderer of analytic scenes that consumes strata the way a renderer would: every
// random number it uses comes from the engine's tile buffers, tile by tile, on oneTBB threads, and
// it evaluates only the effects its scene has (a pinhole camera never reads lens samples).
#pragma once

#include "strata/scene.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace strata::render {

/// Bumped whenever the renderer's output for a scene changes: part of the reference cache key.
inline constexpr int renderer_revision = 2;

/// A grey-scale radiance image, row-major, top row first.
struct image {
    uint32_t width = 0, height = 0; ///< Size in pixels.
    std::vector<float> pixels;      ///< width * height radiance values.
};

/// How to render.
struct render_options {
    std::string isa = "auto";                         ///< Sample-generation ISA.
    uint32_t threads = 0;                             ///< 0: all cores.
    std::function<void(uint64_t, uint64_t)> progress; ///< Tiles done / total (any thread).
};

/// Render `s` with its film settings.  Radiance estimates are averages over each pixel's samples
/// (a box filter), so a pixel's value depends only on that pixel's samples.
image render_scene(const scene& s, const render_options& options = {});

/// Root mean square difference of two images of the same size.
/// @throws std::invalid_argument when the sizes differ.
double rmse(const image& a, const image& b);

/// Write an 8-bit grey PNG (libpng): radiance clamped to [0, 1] and gamma 2.2 encoded.  Written to
/// a temporary name beside `path` and renamed, so `path` never holds a partial file.
/// @throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const image& img);

/// Save / load an image as raw floats with a small header (the reference cache).
void save_image(const std::string& path, const image& img);
/// @return false when the file is absent or not a valid image of this format.
bool load_image(const std::string& path, image& img);

} // namespace strata::render

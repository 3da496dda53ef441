// SPDX-License-Identifier: MIT
/// @file path_tracer.hpp
/// A wavefront path tracer that consumes strata as modern renderers do: no layout declared up
/// front, but one queue of live rays per depth whose dimensions are drawn in one batch
/// (engine::draw), so a path that Russian roulette or a miss ended draws nothing more.  Analytic
/// scenes of spheres and quads, diffuse and emissive materials, next-event estimation, Russian
/// roulette and a maximum depth; grey-scale radiance.
#pragma once

#include "render/renderer.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::render {

/// A surface of a path-traced scene.
struct path_shape {
    enum class kind { sphere, quad };
    kind type = kind::quad; ///< Shape.
    vec3 point;             ///< sphere: the centre; quad: a corner.
    vec3 edge_u, edge_v;    ///< quad: the edges from the corner (emits towards edge_u x edge_v).
    double radius = 1;      ///< sphere: radius > 0.
    double albedo = 0;      ///< Diffuse reflectance in [0, 1).
    double emission = 0;    ///< quad: radiance emitted from its front side; > 0 makes it a light.
};

/// A path-traced scene: a pinhole camera, the shapes, and the integrator's depth limits.
struct path_scene {
    std::string name;                 ///< "cornell", "small-light".
    uint32_t width = 64, height = 64; ///< Film size.
    vec3 eye, look_at, up{0, 1, 0};   ///< Camera.
    double fov_degrees = 40;          ///< Vertical field of view.
    std::vector<path_shape> shapes;   ///< Lights are the emissive quads.
    uint32_t max_depth = 5;           ///< Path vertices at most, in [1, 64].
    uint32_t roulette_depth = 2;      ///< Russian roulette at this vertex and after.
};

/// The built-in scenes: "cornell" (a closed box lit by a ceiling quad, two spheres) and
/// "small-light" (spheres on a floor under a tiny, bright light and a large dim one).
/// @throws std::invalid_argument naming the known scenes.
path_scene builtin_path_scene(std::string_view name);
/// The built-in scenes' names.
std::vector<std::string> builtin_path_scenes();

/// The dimension map (pbrt-v4's wavefront integrator: vertex k from 6 + 7k): the camera's pixel
/// jitter is the 2D draw at 0; vertex k draws the light choice (1D, only with several lights) at
/// 6 + 7k, the point on the light (2D) at 7 + 7k, the next direction (2D, all but the last
/// vertex) at 10 + 7k, Russian roulette (1D, from roulette_depth on, all but the last vertex) at
/// 12 + 7k.  Only what a vertex uses is drawn.
std::vector<draw_request> vertex_draws(const path_scene& scene, uint32_t vertex);

/// How to trace.
struct trace_options {
    film_config film;         ///< Sampler, spp, seed, randomize, jitter (size: the scene's).
    std::string isa = "auto"; ///< Sample-generation ISA.
    uint32_t threads = 0;     ///< 0: all cores.
    uint64_t batch = 0;       ///< Rays per engine::draw call (0: a whole queue in one).
    /// Called after each pass with (passes done, spp); empty: none.
    std::function<void(uint64_t, uint64_t)> progress;
};

/// What a trace did.
struct trace_counts {
    uint64_t paths = 0;               ///< Camera rays: pixels x spp.
    uint64_t values_drawn = 0;        ///< Values engine::draw produced.
    uint64_t values_consumed = 0;     ///< Values the shading read (equals values_drawn).
    uint64_t values_fixed_layout = 0; ///< What a layout fixed up to max_depth would hold.
    std::vector<uint64_t> live;       ///< Rays alive at each vertex (summed over passes).
    double draw_seconds = 0;          ///< Time inside engine::draw.
    double total_seconds = 0;         ///< The whole trace.
};

/// A traced image and its counts.
struct trace_result {
    image img;           ///< Radiance per pixel: the mean over its samples.
    trace_counts counts; ///< See trace_counts.
};

/// Trace `scene` with one pass per sample index, each a wavefront over every pixel.  The image
/// depends only on the sampler's values, never on options.batch or options.threads.
/// @throws std::invalid_argument for a bad film (resolve_layout's messages) or ISA.
trace_result trace_paths(const path_scene& scene, const trace_options& options);

} // namespace strata::render

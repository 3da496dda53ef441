// SPDX-License-Identifier: MIT
/// @file scene.hpp
/// What a renderer's scene needs from the sampler: scene descriptions (read from JSON) and the
/// sample layout they imply.  Only the effects a scene has become dimensions: a pinhole camera asks
/// for no lens samples, a static scene or a closed shutter for no time, and the integrator's light
/// and BSDF arrays exist only when some light or surface consumes them.
#pragma once

#include "strata/sampler.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// A point or direction in world space.
struct vec3 {
    double x = 0, y = 0, z = 0; ///< Components.
};

/// Camera models.
enum class camera_kind {
    pinhole,  ///< Every ray starts at the eye: no lens samples.
    thin_lens ///< Rays start on a disk of aperture_radius and meet on the focus plane.
};

/// The camera.
struct camera_desc {
    camera_kind kind = camera_kind::pinhole; ///< Model.
    vec3 position{0, 1, -4};                 ///< Eye (the lens centre for thin_lens).
    vec3 look_at{0, 0, 0};                   ///< Point at the image centre.
    vec3 up{0, 1, 0};                        ///< Up direction (not parallel to the view).
    double fov_degrees = 40;                 ///< Vertical field of view, in (0, 180).
    double aperture_radius = 0;              ///< thin_lens: > 0 (0 behaves as a pinhole).
    double focus_distance = 1;               ///< thin_lens: distance of the sharp plane, > 0.
};

/// The shutter; open == close (the default) means none: no motion blur.
struct shutter_desc {
    double open = 0;  ///< Opening time.
    double close = 0; ///< Closing time, >= open.
    /// Whether time varies over an exposure.
    bool is_open() const noexcept { return open < close; }
};

/// Light models.
enum class light_kind {
    point, ///< A point light: no samples (a delta distribution).
    area   ///< A one-sided parallelogram emitting uniformly: 2D samples on its surface.
};

/// One light.
struct light_desc {
    light_kind kind = light_kind::point; ///< Model.
    vec3 position;                       ///< point: position; area: the centre.
    double intensity = 1;                ///< point: radiant intensity; area: emitted radiance.
    vec3 edge_u{1, 0, 0};                ///< area: first edge (the full side, centred).
    vec3 edge_v{0, 0, 1};                ///< area: second edge; emits towards edge_u x edge_v.
};

/// Surface shapes.
enum class shape_kind { plane, sphere, disk };
/// Reflectance models.
enum class material_kind {
    diffuse, ///< Lambertian.
    glossy   ///< Normalized Phong lobe around the mirror direction: needs BSDF samples.
};
/// Albedo patterns, in the surface's (u, v) coordinates (plane: x and z).
enum class texture_kind {
    constant,  ///< albedo everywhere.
    checker,   ///< albedo and albedo / 10 squares of side texture_scale.
    zone_plate ///< albedo * (1 + cos(r^2 / texture_scale^2)) / 2: every spatial frequency.
};

/// One surface.
struct surface_desc {
    shape_kind shape = shape_kind::plane;            ///< Shape.
    vec3 point;                                      ///< plane: a point; sphere, disk: centre.
    vec3 normal{0, 1, 0};                            ///< plane, disk: normal.
    double radius = 1;                               ///< sphere, disk: radius > 0.
    vec3 velocity;                                   ///< Displacement per unit of time.
    material_kind material = material_kind::diffuse; ///< Reflectance.
    double albedo = 0.8;                             ///< In [0, 1].
    double exponent = 50;                            ///< glossy: Phong exponent >= 1.
    texture_kind texture = texture_kind::constant;   ///< Albedo pattern.
    double texture_scale = 1;                        ///< Pattern size, > 0.
    /// Whether the surface moves.
    bool moves() const noexcept { return velocity.x != 0 || velocity.y != 0 || velocity.z != 0; }
};

/// The integrator: direct lighting at each of max_depth path vertices.
struct integrator_desc {
    uint32_t light_samples = 1; ///< L light samples per camera sample and vertex, >= 1.
    uint32_t bsdf_samples = 1;  ///< B BSDF samples per camera sample and vertex, >= 1.
    uint32_t max_depth = 1;     ///< Path vertices with direct lighting, in [1, 8].
};

/// A scene: film, camera, shutter, lights, surfaces, integrator.
struct scene {
    film_config film;                   ///< Width, height, spp, sampler and seed.
    camera_desc camera;                 ///< The camera.
    shutter_desc shutter;               ///< The shutter.
    std::vector<light_desc> lights;     ///< At least one.
    std::vector<surface_desc> surfaces; ///< The geometry.
    integrator_desc integrator;         ///< Sample counts and depth.
    double background = 0;              ///< Radiance of rays that escape.
};

/// A scene file that is not valid.  what() names the JSON path ("lights[1].edge_u") and what is
/// expected there; values and keys are quoted up to 100 characters.
struct scene_error : std::invalid_argument {
    /// @param json_path where the problem is; @param message what is expected.
    scene_error(std::string json_path, const std::string& message);
    std::string path;   ///< The JSON path of the offending value.
    std::string detail; ///< The message without the path.
};

/// Largest scene file or text accepted: 1 MiB.
inline constexpr uint64_t max_scene_bytes = uint64_t{1} << 20;
/// Deepest nesting of arrays and objects accepted in a scene (the format itself needs 3).
inline constexpr uint32_t max_scene_depth = 32;

/// Parse a JSON scene description (the format is in README.md, "Scenes").  Texts over
/// max_scene_bytes, nesting deeper than max_scene_depth and duplicate keys are refused before any
/// document is built.
/// @throws scene_error on any invalid, unknown or duplicate field.
scene parse_scene(std::string_view json_text);

/// Read a scene file's text: a regular file (or a symlink to one) of at most max_scene_bytes.
/// Devices, FIFOs and directories are refused without reading (or blocking on) them.
/// @throws scene_error (path "") naming the file and the reason.
std::string read_scene_file(const std::string& file);

/// read_scene_file, then parse_scene.
/// @throws scene_error (path "") when the file cannot be read, or on invalid content.
scene load_scene(const std::string& file);

/// Which integrator arrays one path vertex reads; -1 when absent.  Indices are into
/// scene_request::arrays_1d / arrays_2d.
struct vertex_arrays {
    int32_t light_choice = -1; ///< 1D, L values: which light (only with several lights).
    int32_t light_point = -1;  ///< 2D, L values: the point on an area light (area lights only).
    int32_t bsdf = -1;   ///< 2D, B values: BSDF directions (with a glossy surface or a sky > 0).
    int32_t bounce = -1; ///< 2D, 1 value: the next path direction (all but the last vertex).
};

/// The dimensions a scene calls for, and which array serves what.
struct scene_sampling {
    scene_request request;               ///< Lens, time and arrays: only what the scene uses.
    std::vector<vertex_arrays> vertices; ///< One entry per path vertex (integrator.max_depth).
};

/// The sample layout of a scene: lens only for a thin lens with aperture > 0, time only for a
/// moving surface under an open shutter, light arrays only for lights that need samples, BSDF
/// arrays only for glossy surfaces or a lit background, bounce arrays only for paths longer than
/// one vertex.
scene_sampling sampling_for(const scene& s);

} // namespace strata

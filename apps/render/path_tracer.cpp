// SPDX-License-Identifier: MIT
#include "render/path_tracer.hpp"

#include "render/vec_math.hpp"
#include "strata/engine.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace strata::render {

namespace {

constexpr double epsilon = 1e-6; // ray offsets: scenes are of unit scale

path_shape quad(vec3 corner, vec3 u, vec3 v, double albedo, double emission = 0) {
    path_shape s;
    s.type = path_shape::kind::quad;
    s.point = corner;
    s.edge_u = u;
    s.edge_v = v;
    s.albedo = albedo;
    s.emission = emission;
    return s;
}

path_shape sphere(vec3 centre, double radius, double albedo) {
    path_shape s;
    s.type = path_shape::kind::sphere;
    s.point = centre;
    s.radius = radius;
    s.albedo = albedo;
    return s;
}

struct hit {
    double t = std::numeric_limits<double>::infinity();
    int32_t shape = -1;
};

/// The nearest hit of the ray o + t d, t in (epsilon, t_max).
hit intersect(const path_scene& scene, vec3 o, vec3 d, double t_max) {
    hit best;
    best.t = t_max;
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        const path_shape& s = scene.shapes[i];
        double t = -1;
        if (s.type == path_shape::kind::sphere) {
            const vec3 oc = o - s.point;
            const double b = dot(oc, d), c = dot(oc, oc) - s.radius * s.radius;
            const double disc = b * b - c;
            if (disc < 0) continue;
            const double root = std::sqrt(disc);
            t = -b - root > epsilon ? -b - root : -b + root;
        } else {
            // o + t d = corner + a u + b v (Moller-Trumbore on the parallelogram).
            const vec3 p = cross(d, s.edge_v);
            const double det = dot(s.edge_u, p);
            if (std::abs(det) < 1e-12) continue;
            const vec3 q = o - s.point;
            const double a = dot(q, p) / det;
            if (a < 0 || a > 1) continue;
            const vec3 r = cross(q, s.edge_u);
            const double b = dot(d, r) / det;
            if (b < 0 || b > 1) continue;
            t = dot(s.edge_v, r) / det;
        }
        if (t > epsilon && t < best.t) {
            best.t = t;
            best.shape = static_cast<int32_t>(i);
        }
    }
    return best;
}

vec3 normal_at(const path_shape& s, vec3 p) {
    return s.type == path_shape::kind::sphere ? normalize(p - s.point)
                                              : normalize(cross(s.edge_u, s.edge_v));
}

double area_of(const path_shape& s) {
    const vec3 n = cross(s.edge_u, s.edge_v);
    return std::sqrt(dot(n, n));
}

/// A cosine-weighted direction about n from (u, v) (Malley's method on the concentric disk).
vec3 cosine_direction(vec3 n, double u, double v) {
    const double a = 2 * u - 1, b = 2 * v - 1;
    double x = 0, y = 0;
    if (a != 0 || b != 0) {
        const bool wide = std::abs(a) > std::abs(b);
        const double r = wide ? a : b;
        const double phi = wide ? pi / 4 * (b / a) : pi / 2 - pi / 4 * (a / b);
        x = r * std::cos(phi);
        y = r * std::sin(phi);
    }
    const double z = std::sqrt(std::max(0.0, 1 - x * x - y * y));
    vec3 t1, t2;
    tangents(n, t1, t2);
    return normalize(x * t1 + y * t2 + z * n);
}

/// A live path: its ray, pixel, throughput and where its radiance goes.
struct path_state {
    uint32_t pixel;
    vec3 origin, direction;
    double throughput;
    double radiance;
};

/// Where each of a vertex's draws sits in its planes (-1: not drawn).
struct vertex_planes {
    int32_t light_choice = -1, light_point = -1, direction = -1, roulette = -1;
    uint32_t components = 0;
};

vertex_planes planes_of(const path_scene& scene, uint32_t vertex) {
    vertex_planes p;
    for (const draw_request& d : vertex_draws(scene, vertex)) {
        const uint32_t offset = d.dimension - (6 + 7 * vertex);
        const auto plane = static_cast<int32_t>(p.components);
        if (offset == 0) p.light_choice = plane;
        if (offset == 1) p.light_point = plane;
        if (offset == 4) p.direction = plane;
        if (offset == 6) p.roulette = plane;
        p.components += d.size;
    }
    return p;
}

template <class Body>
void for_rays(size_t n, uint32_t threads, Body body) {
    const int workers =
        threads == 0 ? tbb::this_task_arena::max_concurrency() : static_cast<int>(threads);
    if (workers <= 1 || n < 1024) {
        for (size_t i = 0; i < n; ++i)
            body(i);
        return;
    }
    tbb::task_arena arena(workers);
    arena.execute([&] {
        tbb::parallel_for(size_t{0}, n, size_t{256}, [&](size_t first) {
            for (size_t i = first; i < std::min(n, first + 256); ++i)
                body(i);
        });
    });
}

} // namespace

std::vector<std::string> builtin_path_scenes() {
    return {"cornell", "small-light"};
}

path_scene builtin_path_scene(std::string_view name) {
    path_scene s;
    s.name = std::string(name);
    if (name == "cornell") {
        s.eye = {0, 0, -3.4};
        s.look_at = {0, 0, 0};
        s.fov_degrees = 38;
        s.max_depth = 6;
        const double w = 0.75;
        s.shapes = {quad({-1, -1, -1}, {2, 0, 0}, {0, 0, 2}, w),   // floor
                    quad({-1, 1, -1}, {0, 0, 2}, {2, 0, 0}, w),    // ceiling
                    quad({-1, -1, 1}, {2, 0, 0}, {0, 2, 0}, w),    // back
                    quad({-1, -1, -1}, {0, 0, 2}, {0, 2, 0}, 0.6), // left
                    quad({1, -1, -1}, {0, 2, 0}, {0, 0, 2}, 0.3),  // right
                    quad({-0.25, 0.999, -0.25}, {0.5, 0, 0}, {0, 0, 0.5}, 0, 12),
                    sphere({-0.4, -0.6, 0.3}, 0.4, 0.8),
                    sphere({0.45, -0.7, -0.3}, 0.3, 0.5)};
        return s;
    }
    if (name == "small-light") {
        s.eye = {0, 1.2, -4};
        s.look_at = {0, 0.4, 0};
        s.fov_degrees = 40;
        s.max_depth = 5;
        s.shapes = {quad({-4, 0, -4}, {0, 0, 8}, {8, 0, 0}, 0.6),
                    quad({-0.03, 2, -0.03}, {0.06, 0, 0}, {0, 0, 0.06}, 0, 3000),
                    quad({-3, 3, 2}, {6, 0, 0}, {0, -1, 1}, 0, 0.4),
                    sphere({-0.8, 0.5, 0.2}, 0.5, 0.7),
                    sphere({0.6, 0.35, -0.3}, 0.35, 0.4),
                    sphere({0.1, 0.15, -1.0}, 0.15, 0.8)};
        return s;
    }
    std::string known;
    for (const std::string& n : builtin_path_scenes())
        known += (known.empty() ? "" : "|") + n;
    throw std::invalid_argument("path scene must be " + known + ", got '" +
                                std::string(name.substr(0, 100)) + "'");
}

std::vector<draw_request> vertex_draws(const path_scene& scene, uint32_t vertex) {
    uint32_t lights = 0;
    for (const path_shape& s : scene.shapes)
        lights += s.emission > 0 ? 1 : 0;
    const uint32_t base = 6 + 7 * vertex;
    const bool bounces = vertex + 1 < scene.max_depth;
    std::vector<draw_request> draws;
    if (lights > 1) draws.push_back({base, 1});
    if (lights > 0) draws.push_back({base + 1, 2});
    if (bounces) draws.push_back({base + 4, 2});
    if (bounces && vertex >= scene.roulette_depth) draws.push_back({base + 6, 1});
    return draws;
}

trace_result trace_paths(const path_scene& scene, const trace_options& options) {
    const auto start = std::chrono::steady_clock::now();
    if (scene.max_depth < 1 || scene.max_depth > 64)
        throw std::invalid_argument("max_depth must be in [1, 64], got " +
                                    std::to_string(scene.max_depth));
    film_config f = options.film;
    f.width = scene.width;
    f.height = scene.height;
    const engine e(f, {}, options.isa);
    const uint32_t spp = e.layout().spp, pixels = f.width * f.height;
    std::vector<uint32_t> lights;
    for (uint32_t i = 0; i < scene.shapes.size(); ++i)
        if (scene.shapes[i].emission > 0) lights.push_back(i);

    // The camera frame.
    const vec3 forward = normalize(scene.look_at - scene.eye);
    const vec3 right = normalize(cross(scene.up, forward));
    const vec3 up = cross(forward, right);
    const double half = std::tan(scene.fov_degrees * pi / 360);
    const double aspect = static_cast<double>(f.width) / f.height;

    trace_result result;
    result.img.width = f.width;
    result.img.height = f.height;
    result.img.pixels.assign(pixels, 0.0f);
    trace_counts& counts = result.counts;
    counts.live.assign(scene.max_depth, 0);
    std::vector<vertex_planes> planes;
    uint64_t fixed_per_path = 2;
    for (uint32_t k = 0; k < scene.max_depth; ++k) {
        planes.push_back(planes_of(scene, k));
        fixed_per_path += planes.back().components;
    }
    counts.paths = uint64_t{pixels} * spp;
    counts.values_fixed_layout = counts.paths * fixed_per_path;

    std::vector<double> sum(pixels, 0.0);
    std::vector<uint32_t> ray_pixels, ray_samples;
    std::vector<float> values;
    std::vector<uint64_t> consumed(pixels);
    double draw_seconds = 0;
    // Draw `draws` for the rays of ray_pixels (sample `s`), in batches of options.batch.
    auto draw = [&](const std::vector<draw_request>& draws, uint32_t components) {
        const size_t n = ray_pixels.size();
        values.assign(n * components, 0.0f);
        const size_t batch = options.batch == 0 ? n : static_cast<size_t>(options.batch);
        std::vector<float> part;
        const auto t0 = std::chrono::steady_clock::now();
        for (size_t first = 0; first < n; first += batch) {
            const size_t m = std::min(batch, n - first);
            const std::span<const uint32_t> px(ray_pixels.data() + first, m),
                sx(ray_samples.data() + first, m);
            if (m == n) {
                e.draw(px, sx, draws, values, options.threads);
                continue;
            }
            part.resize(m * components);
            e.draw(px, sx, draws, part, options.threads);
            for (uint32_t c = 0; c < components; ++c)
                std::copy_n(part.data() + c * m, m, values.data() + c * n + first);
        }
        draw_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        counts.values_drawn += n * components;
    };

    std::vector<path_state> queue, next;
    for (uint32_t s = 0; s < spp; ++s) {
        ray_pixels.resize(pixels);
        for (uint32_t p = 0; p < pixels; ++p)
            ray_pixels[p] = p;
        ray_samples.assign(pixels, s);
        draw({{draw_dimension_image, 2}}, 2);
        queue.resize(pixels);
        for_rays(pixels, options.threads, [&](size_t i) {
            const uint32_t x = static_cast<uint32_t>(i) % f.width,
                           y = static_cast<uint32_t>(i) / f.width;
            const double sx = (x + values[i]) / f.width, sy = (y + values[pixels + i]) / f.height;
            const double cx = (2 * sx - 1) * half * aspect, cy = (1 - 2 * sy) * half;
            queue[i] = {static_cast<uint32_t>(i), scene.eye,
                        normalize(cx * right + cy * up + forward), 1.0, 0.0};
            consumed[i] = 2;
        });
        for (uint32_t k = 0; k < scene.max_depth && !queue.empty(); ++k) {
            counts.live[k] += queue.size();
            // Intersect; a camera ray that sees a light takes its emission (later vertices see
            // lights through next-event estimation only, so that no light is counted twice).
            std::vector<hit> hits(queue.size());
            for_rays(queue.size(), options.threads, [&](size_t i) {
                path_state& r = queue[i];
                hits[i] = intersect(scene, r.origin, r.direction,
                                    std::numeric_limits<double>::infinity());
                if (k == 0 && hits[i].shape >= 0) {
                    const path_shape& sh = scene.shapes[static_cast<size_t>(hits[i].shape)];
                    if (sh.emission > 0 && dot(r.direction, normal_at(sh, r.origin)) < 0)
                        r.radiance += r.throughput * sh.emission;
                }
            });
            // Rays that missed or hit a light end here: the queue keeps the others, in order.
            next.clear();
            std::vector<hit> kept;
            for (size_t i = 0; i < queue.size(); ++i) {
                const bool alive = hits[i].shape >= 0 &&
                                   scene.shapes[static_cast<size_t>(hits[i].shape)].emission == 0;
                if (alive) {
                    next.push_back(queue[i]);
                    kept.push_back(hits[i]);
                } else {
                    sum[queue[i].pixel] += queue[i].radiance;
                }
            }
            queue.swap(next);
            if (queue.empty()) break;
            const vertex_planes& vp = planes[k];
            ray_pixels.resize(queue.size());
            for (size_t i = 0; i < queue.size(); ++i)
                ray_pixels[i] = queue[i].pixel;
            ray_samples.assign(queue.size(), s);
            draw(vertex_draws(scene, k), vp.components);
            const size_t n = queue.size();
            std::vector<uint8_t> survives(n, 0);
            for_rays(n, options.threads, [&](size_t i) {
                path_state& r = queue[i];
                const path_shape& sh = scene.shapes[static_cast<size_t>(kept[i].shape)];
                const vec3 p = r.origin + kept[i].t * r.direction;
                vec3 normal = normal_at(sh, p);
                if (dot(normal, r.direction) > 0) normal = -1.0 * normal; // two-sided surfaces
                auto value = [&](int32_t plane) {
                    ++consumed[r.pixel];
                    return static_cast<double>(values[static_cast<size_t>(plane) * n + i]);
                };
                // Next-event estimation: one point on one light, chosen uniformly.
                if (!lights.empty()) {
                    const size_t which =
                        vp.light_choice >= 0
                            ? std::min(lights.size() - 1,
                                       static_cast<size_t>(value(vp.light_choice) * lights.size()))
                            : 0;
                    const path_shape& light = scene.shapes[lights[which]];
                    const double lu = value(vp.light_point), lv = value(vp.light_point + 1);
                    const vec3 q = light.point + lu * light.edge_u + lv * light.edge_v;
                    const vec3 to = q - p;
                    const double d2 = dot(to, to), d = std::sqrt(d2);
                    const vec3 wi = (1 / d) * to;
                    const double cos_surface = dot(normal, wi);
                    const double cos_light = -dot(normal_at(light, q), wi);
                    if (cos_surface > 0 && cos_light > 0 &&
                        intersect(scene, p + epsilon * normal, wi, d - 2 * epsilon).shape < 0)
                        r.radiance += r.throughput * sh.albedo / pi * light.emission * cos_surface *
                                      cos_light / d2 * area_of(light) *
                                      static_cast<double>(lights.size());
                }
                if (vp.direction < 0) return; // the last vertex
                // The bounce: cosine-weighted, so the throughput takes the albedo alone.
                const double u = value(vp.direction), v = value(vp.direction + 1);
                r.origin = p + epsilon * normal;
                r.direction = cosine_direction(normal, u, v);
                r.throughput *= sh.albedo;
                if (vp.roulette >= 0) {
                    const double keep = std::min(0.95, r.throughput);
                    if (value(vp.roulette) >= keep) return;
                    r.throughput /= keep;
                }
                survives[i] = 1;
            });
            next.clear();
            for (size_t i = 0; i < n; ++i) {
                if (survives[i])
                    next.push_back(queue[i]);
                else
                    sum[queue[i].pixel] += queue[i].radiance;
            }
            queue.swap(next);
        }
        for (const path_state& r : queue)
            sum[r.pixel] += r.radiance;
        queue.clear();
        for (uint64_t c : consumed)
            counts.values_consumed += c;
        if (options.progress) options.progress(s + 1, spp);
    }
    for (uint32_t p = 0; p < pixels; ++p)
        result.img.pixels[p] = static_cast<float>(sum[p] / spp);
    counts.draw_seconds = draw_seconds;
    counts.total_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

} // namespace strata::render

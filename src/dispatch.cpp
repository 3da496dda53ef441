// SPDX-License-Identifier: MIT
#include "dispatch.hpp"

#include "kernels/kernels.hpp"
#include "strata/convert.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace strata::dispatch {

namespace {

void scalar_fill_fixed(const prepared_film& film, const tile_rect& rect, sample_range samples,
                       uint32_t* out, uint64_t plane_size) {
    const reference::film_plan& plan = film.reference();
    const uint32_t held = samples.count;
    const auto columns = static_cast<uint32_t>(plan.layout.columns.size());
    for (uint32_t c = 0; c < columns; ++c)
        for (uint32_t y = 0; y < rect.height; ++y)
            for (uint32_t x = 0; x < rect.width; ++x) {
                uint32_t* dst = out + c * plane_size + (uint64_t{y} * rect.width + x) * held;
                for (uint32_t s = 0; s < held; ++s)
                    dst[s] = reference::sample_fixed(plan, rect.x0 + x, rect.y0 + y,
                                                     samples.first + s, c);
            }
}

void scalar_convert(const uint32_t* in, float* out, uint64_t count) {
    for (uint64_t i = 0; i < count; ++i)
        out[i] = to_unit_float(in[i]);
}

void scalar_fill_float(const prepared_film& film, const tile_rect& rect, sample_range samples,
                       float* out, uint64_t plane_size) {
    // The fractions go into the float planes themselves (same size), then are converted in
    // place: no second buffer of the tile's size.
    static_assert(sizeof(float) == sizeof(uint32_t));
    scalar_fill_fixed(film, rect, samples, reinterpret_cast<uint32_t*>(out), plane_size);
    const uint64_t plane = uint64_t{rect.width} * rect.height * samples.count;
    const size_t columns = film.reference().layout.columns.size();
    for (size_t c = 0; c < columns; ++c)
        for (uint64_t i = 0; i < plane; ++i) {
            float& value = out[c * plane_size + i];
            uint32_t u;
            std::memcpy(&u, &value, sizeof u);
            value = to_unit_float(u);
        }
}

/// The reference for a list of rays: one value per (column, ray), each a pure function.
template <class T>
void scalar_draw(const prepared_draws& draws, ray_list rays, T* out, uint64_t plane_size) {
    const reference::film_plan& plan = draws.reference();
    const uint32_t width = plan.film.width;
    const auto& columns = draws.columns();
    for (size_t c = 0; c < columns.size(); ++c) {
        const auto& [col, position] = columns[c];
        T* plane = out + c * plane_size;
        for (uint32_t i = 0; i < rays.count; ++i) {
            const uint32_t px = rays.pixels[i] % width, py = rays.pixels[i] / width;
            const uint32_t v = plan.value(plan, px, py, rays.samples[i], col, position);
            if constexpr (std::is_same_v<T, float>)
                plane[i] = to_unit_float(v);
            else
                plane[i] = v;
        }
    }
}

uint32_t scalar_largest(const uint32_t* values, uint64_t count) {
    uint32_t top = 0;
    for (uint64_t i = 0; i < count; ++i)
        top = std::max(top, values[i]);
    return top;
}

void scalar_interleave(const uint32_t* planes, uint64_t plane_size, uint32_t columns,
                       uint64_t count, uint32_t* dst) {
    for (uint64_t k = 0; k < count; ++k)
        for (uint32_t c = 0; c < columns; ++c)
            dst[k * columns + c] = planes[c * plane_size + k];
}

void scalar_store_ceiling(float* dst, uint64_t count, float value) {
    for (uint64_t i = 0; i < count; ++i)
        dst[i] = value;
}

using kernel_fn = void (*)(const kernels::kernel_plan&, const kernels::kernel_tile&);

/// Adapt a kernel entry point (fractions or floats, by T) to the registry's signature.
template <kernel_fn Kernel, class T>
void kernel_fill(const prepared_film& film, const tile_rect& rect, sample_range samples, T* out,
                 uint64_t plane_size) {
    if (!film.vectorized()) {
        if constexpr (std::is_same_v<T, float>)
            scalar_fill_float(film, rect, samples, out, plane_size);
        else
            scalar_fill_fixed(film, rect, samples, out, plane_size);
        return;
    }
    const kernels::kernel_tile tile{rect.x0,       rect.y0,       rect.width, rect.height,
                                    samples.first, samples.count, out,        plane_size};
    Kernel(film.kernel(), tile);
}

using rays_fn = void (*)(const kernels::kernel_plan&, const kernels::kernel_rays&);

/// Adapt a ray-list entry point (fractions or floats, by T) to the registry's signature.
template <rays_fn Kernel, class T>
void kernel_draw(const prepared_draws& draws, ray_list rays, T* out, uint64_t plane_size) {
    if (!draws.vectorized()) return scalar_draw(draws, rays, out, plane_size);
    const kernels::kernel_rays list{rays.pixels,   rays.samples, rays.count,
                                    draws.width(), out,          plane_size};
    Kernel(draws.kernel(), list);
}

/// Whether this CPU (and OS) has every feature of a space-separated list of
/// __builtin_cpu_supports names (kernels/isa_list.hpp).  __builtin_cpu_supports checks the
/// OS-enabled state (XCR0) too, unlike xsimd 8.1's detection; it takes literals only, hence the
/// table of the names the list may use.
bool cpu_has(std::string_view features) {
    static const std::pair<std::string_view, bool> known[] = {
        {"sse4.2", __builtin_cpu_supports("sse4.2")},
        {"avx2", __builtin_cpu_supports("avx2")},
        {"avx512f", __builtin_cpu_supports("avx512f")},
        {"avx512bw", __builtin_cpu_supports("avx512bw")},
        {"avx512dq", __builtin_cpu_supports("avx512dq")},
        {"avx512vl", __builtin_cpu_supports("avx512vl")},
        {"avx512cd", __builtin_cpu_supports("avx512cd")},
        {"avx512vbmi", __builtin_cpu_supports("avx512vbmi")},
        {"gfni", __builtin_cpu_supports("gfni")},
    };
    while (!features.empty()) {
        const size_t end = std::min(features.find(' '), features.size());
        const std::string_view name = features.substr(0, end);
        features.remove_prefix(std::min(end + 1, features.size()));
        if (name.empty()) continue;
        bool has = false, listed = false;
        for (const auto& [n, present] : known)
            if (n == name) {
                listed = true;
                has = present;
            }
        if (!listed || !has) return false; // an unknown name: never claim support
    }
    return true;
}

bool always() {
    return true;
}

/// The list's CPU test of one ISA, evaluated once: select() runs on every sequence batch, and
/// parsing the feature names each time halved the speed of short batches.
template <const char* features>
bool supports() {
    static const bool has = cpu_has(features);
    return has;
}

// Each ISA's CPU features, as the template argument of its test.
#define STRATA_ISA(isa, arch, parent, description, flags, features)                                \
    constexpr char features_##isa[] = features;
#include "kernels/isa_list.hpp"
#undef STRATA_ISA

// The entry: description, CPU test, the kind, its one spelling (the namespace and folder of its
// kernels), then the table.
#define STRATA_ISA(isa, arch, parent, description, flags, features)                                \
    {description,                                                                                  \
     &supports<features_##isa>,                                                                    \
     isa_kind::isa,                                                                                \
     #isa,                                                                                         \
     &kernel_fill<&kernels::isa::fill_tile, uint32_t>,                                             \
     &kernel_fill<&kernels::isa::fill_tile_float, float>,                                          \
     &kernel_draw<&kernels::isa::draw_rays, uint32_t>,                                             \
     &kernel_draw<&kernels::isa::draw_rays_float, float>,                                          \
     &kernels::isa::convert_to_float,                                                              \
     &kernels::isa::largest,                                                                       \
     &kernels::isa::fill_sequence,                                                                 \
     &kernels::isa::interleave,                                                                    \
     &kernels::isa::store_ceiling},

constexpr implementation implementations[] = {
#include "kernels/isa_list.hpp"
    {"portable scalar reference (the specification)", &always, isa_kind::scalar, "scalar",
     &scalar_fill_fixed, &scalar_fill_float, &scalar_draw<uint32_t>, &scalar_draw<float>,
     &scalar_convert, &scalar_largest, nullptr, &scalar_interleave, &scalar_store_ceiling},
};

#undef STRATA_ISA

} // namespace

// The registry's order is isa_kind's order, so that an enum value indexes it.
constexpr bool registry_in_enum_order() {
    for (size_t i = 0; i < std::size(implementations); ++i)
        if (static_cast<size_t>(implementations[i].id) != i) return false;
    return true;
}
static_assert(registry_in_enum_order(),
              "kernels/isa_list.hpp must list isa_kind's vector ISAs in its order, scalar last");

std::span<const implementation> registry() {
    return implementations;
}

const implementation& select(isa_kind kind) {
    if (static_cast<size_t>(kind) >= std::size(implementations))
        throw std::invalid_argument("isa must be an isa_kind, got " +
                                    std::to_string(static_cast<long long>(kind)));
    return select(implementations[static_cast<size_t>(kind)].name);
}

namespace {

/// At most 100 bytes of a name for a message: a hostile value must not turn one into megabytes.
std::string clipped(std::string_view text) {
    if (text.size() <= 100) return std::string(text);
    size_t cut = 100;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut; // not inside a UTF-8 character
    return std::string(text.substr(0, cut)) + "... (" + std::to_string(text.size()) +
           " characters)";
}

} // namespace

const implementation& select(std::string_view name) {
    std::string wanted(name), source = "isa";
    if (wanted == "auto") {
        if (const char* env = std::getenv("STRATA_ISA"); env != nullptr && *env != '\0') {
            wanted = env;
            source = "STRATA_ISA";
        }
        if (wanted == "auto") // no override, or STRATA_ISA=auto: the best this CPU runs
            for (const implementation& impl : implementations)
                if (impl.supported()) return impl;
    }
    wanted = clipped(wanted);
    std::string known;
    for (const implementation& impl : implementations) {
        if (impl.name == wanted) {
            if (!impl.supported())
                throw std::invalid_argument(source + " '" + wanted +
                                            "' is compiled in but this CPU "
                                            "lacks the instructions it needs");
            return impl;
        }
        if (!known.empty()) known += '|';
        known += impl.name;
    }
    throw std::invalid_argument(source + " must be auto|" + known + ", got '" + wanted + "'");
}

} // namespace strata::dispatch

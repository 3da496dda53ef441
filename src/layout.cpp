// SPDX-License-Identifier: MIT
// Scene request -> column layout, with the validation every entry point shares.
#include "samplers/film_plan.hpp"
#include "strata/sampler.hpp"
#include "strata/sequences.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <stdexcept>
#include <string>
#include <tuple>

namespace strata {

namespace {

constexpr std::array<std::pair<randomize_mode, std::string_view>, 9> randomize_names{{
    {randomize_mode::standard, "default"},
    {randomize_mode::none, "none"},
    {randomize_mode::scramble, "scramble"},
    {randomize_mode::fast_owen, "fast-owen"},
    {randomize_mode::owen, "owen"},
    {randomize_mode::xor_shift, "xor"},
    {randomize_mode::shuffle_all, "shuffle-all"},
    {randomize_mode::rotate, "rotate"},
    {randomize_mode::global, "global"},
}};

/// The CLI name of `value` in a (value, name) table.
template <class Table, class T>
constexpr std::string_view name_in(const Table& table, T value) noexcept {
    for (const auto& [v, name] : table)
        if (v == value) return name;
    return "unknown";
}

/// The value named `name` in a (value, name) table.
template <class Table>
constexpr auto value_in(const Table& table, std::string_view name) noexcept
    -> std::optional<typename Table::value_type::first_type> {
    for (const auto& [v, n] : table)
        if (n == name) return v;
    return std::nullopt;
}

void require(bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument(message);
}

bool in_table(sampler_kind kind) {
    return static_cast<size_t>(kind) < sampler_table().size();
}

} // namespace

const sampler_traits& traits(sampler_kind kind) {
    if (!in_table(kind))
        throw std::invalid_argument("sampler must be a sampler_kind, got " +
                                    std::to_string(static_cast<long long>(kind)));
    return sampler_table()[static_cast<size_t>(kind)];
}

std::string_view sampler_name(sampler_kind kind) noexcept {
    return in_table(kind) ? sampler_table()[static_cast<size_t>(kind)].name : "unknown";
}

std::optional<sampler_kind> parse_sampler(std::string_view name) noexcept {
    for (const sampler_traits& row : sampler_table())
        if (row.name == name) return row.kind;
    return std::nullopt;
}

std::string_view randomize_name(randomize_mode mode) noexcept {
    return name_in(randomize_names, mode);
}

std::optional<randomize_mode> parse_randomize(std::string_view name) noexcept {
    return value_in(randomize_names, name);
}

/// The names column of a (value, name) table.
template <class Table>
std::vector<std::string> names_of(const Table& table) {
    std::vector<std::string> names;
    for (const auto& entry : table)
        names.emplace_back(entry.second);
    return names;
}

std::vector<std::string> sampler_names_list() {
    std::vector<std::string> names;
    for (const sampler_traits& row : sampler_table())
        names.emplace_back(row.name);
    return names;
}

std::vector<std::string> randomize_names_list() {
    return names_of(randomize_names);
}

std::vector<randomize_mode> randomize_modes(sampler_kind kind) {
    std::vector<randomize_mode> modes;
    for (const auto& [mode, name] : randomize_names)
        if (in_table(kind) && (traits(kind).randomize_modes & randomize_bit(mode)) != 0)
            modes.push_back(mode);
    return modes;
}

const std::vector<sampler_kind>& all_samplers() {
    static const std::vector<sampler_kind> all = [] {
        std::vector<sampler_kind> v;
        for (const sampler_traits& row : sampler_table())
            v.push_back(row.kind);
        return v;
    }();
    return all;
}

std::optional<uint32_t> sample_layout::find(std::string_view name) const noexcept {
    for (size_t i = 0; i < columns.size(); ++i)
        if (columns[i].name == name) return static_cast<uint32_t>(i);
    return std::nullopt;
}

uint32_t sample_layout::index_of(std::string_view name) const {
    if (const auto i = find(name)) return *i;
    throw std::out_of_range("the layout has no column '" + std::string(name) + "'");
}

uint32_t sobol_dimension_of(const column& col) noexcept {
    uint32_t d = 0;
    switch (col.kind) {
    case dimension_kind::image:
        return col.component;
    case dimension_kind::lens:
        return 2 + col.component;
    case dimension_kind::time:
        return 4;
    case dimension_kind::array_1d:
        d = 5 + 3 * (col.dimension_id - dimension_id_array_1d);
        break;
    case dimension_kind::array_2d:
        d = 6 + 3 * (col.dimension_id - dimension_id_array_2d) + col.component;
        break;
    case dimension_kind::path_1d:
    case dimension_kind::path_2d:
        d = col.dimension_id - dimension_id_path + col.component;
        break;
    }
    constexpr uint32_t first_wrapped = 5;
    return d < sobol_dimensions
               ? d
               : first_wrapped + (d - first_wrapped) % (sobol_dimensions - first_wrapped);
}

std::pair<uint32_t, uint32_t> strata_split(uint32_t n) noexcept {
    uint32_t ny = 1;
    for (uint32_t d = 1; uint64_t{d} * d <= n; ++d)
        if (n % d == 0) ny = d;
    return {n / ny, ny};
}

sample_layout resolve_layout(const film_config& film, const scene_request& request) {
    const sampler_traits& sampler = traits(film.sampler); // refuses values outside the enum
    require(randomize_name(film.randomize) != "unknown",
            "randomize must be a randomize_mode, got " +
                std::to_string(static_cast<long long>(film.randomize)));
    const std::string range_side = "[1, " + std::to_string(max_film_side) + "]";
    require(film.width >= 1 && film.width <= max_film_side,
            "width must be in " + range_side + ", got " + std::to_string(film.width));
    require(film.height >= 1 && film.height <= max_film_side,
            "height must be in " + range_side + ", got " + std::to_string(film.height));
    require(film.spp >= 1 && film.spp <= max_spp,
            "spp must be in [1, " + std::to_string(max_spp) + "], got " + std::to_string(film.spp));
    if (const auto modes = randomize_modes(film.sampler);
        std::find(modes.begin(), modes.end(), film.randomize) == modes.end()) {
        std::string allowed;
        for (randomize_mode m : modes)
            allowed += (allowed.empty() ? "" : "|") + std::string(randomize_name(m));
        require(false, "randomize '" + std::string(randomize_name(film.randomize)) +
                           "' is not available for the " + std::string(sampler_name(film.sampler)) +
                           " sampler; it takes " + allowed);
    }
    if (film.blue_noise) {
        std::string with_tables;
        for (const sampler_traits& row : sampler_table())
            if (row.blue_noise_tables)
                with_tables += (with_tables.empty() ? "" : ", ") + std::string(row.name);
        require(sampler.blue_noise_tables, "blue_noise is not available for the " +
                                               std::string(sampler.name) +
                                               " sampler; samplers with tables: " + with_tables);
        require(film.randomize != randomize_mode::none,
                "blue_noise needs a randomized pattern (its tables are per-pixel keys), got "
                "randomize none");
    }
    require(request.arrays_1d.size() <= max_arrays && request.arrays_2d.size() <= max_arrays,
            "at most " + std::to_string(max_arrays) + " arrays of each kind (array1d, array2d)");

    // The column count first, before any column is built (1D array: n columns, 2D: 2n).
    uint64_t columns = 2 + (request.lens ? 2 : 0) + (request.time ? 1 : 0);
    for (uint32_t n : request.arrays_1d)
        columns += sampler.power_of_two ? std::bit_ceil(uint64_t{n}) : n;
    for (uint32_t n : request.arrays_2d)
        columns += 2 * (sampler.power_of_two ? std::bit_ceil(uint64_t{n}) : n);
    require(columns <= max_columns, "a film has at most " + std::to_string(max_columns) +
                                        " columns (image, lens, time and each array element's "
                                        "components), the request needs " +
                                        std::to_string(columns));

    sample_layout layout;
    layout.spp = film.spp;
    const std::string name(sampler.name);
    if (sampler.power_of_two && !std::has_single_bit(film.spp)) {
        layout.spp = std::bit_ceil(film.spp);
        layout.warnings.push_back(name + " needs a power-of-two spp: " + std::to_string(film.spp) +
                                  " rounded up to " + std::to_string(layout.spp));
    }
    if (splits_2d_strata(sampler))
        std::tie(layout.strata_x, layout.strata_y) = strata_split(layout.spp);

    auto add = [&](dimension_kind kind, uint32_t id, uint32_t component, uint32_t array_index,
                   uint32_t element, uint32_t size, std::string name) {
        layout.columns.push_back(
            {kind, id, component, array_index, element, size, std::move(name)});
    };
    layout.columns.reserve(columns);
    add(dimension_kind::image, dimension_id_image, 0, 0, 0, 1, "image.x");
    add(dimension_kind::image, dimension_id_image, 1, 0, 0, 1, "image.y");
    if (request.lens) {
        add(dimension_kind::lens, dimension_id_lens, 0, 0, 0, 1, "lens.u");
        add(dimension_kind::lens, dimension_id_lens, 1, 0, 0, 1, "lens.v");
    }
    if (request.time) add(dimension_kind::time, dimension_id_time, 0, 0, 0, 1, "time");

    auto effective_array_size = [&](uint32_t n, const char* option, size_t i) {
        require(n >= 1 && n <= max_array_size, std::string(option) + " size must be in [1, " +
                                                   std::to_string(max_array_size) + "], got " +
                                                   std::to_string(n));
        uint32_t eff = n;
        if (sampler.power_of_two && !std::has_single_bit(n)) {
            eff = std::bit_ceil(n);
            layout.warnings.push_back(name + " needs power-of-two array sizes: " + option + " #" +
                                      std::to_string(i) + " " + std::to_string(n) +
                                      " rounded up to " + std::to_string(eff));
        }
        // Sequence points per pixel are 32-bit (n * spp of them for zero-two).
        require(uint64_t{eff} * layout.spp <= (uint64_t{1} << 32),
                std::string(option) + " size times spp must be at most 2^32");
        // A blue-noise rank moves a sample index anywhere below max(spp, the rank bound).
        require(!film.blue_noise || uint64_t{eff} * std::max(std::bit_ceil(uint64_t{layout.spp}),
                                                             uint64_t{blue_noise_rank_bound}) <=
                                        (uint64_t{1} << 32),
                std::string(option) + " size times max(spp, " +
                    std::to_string(blue_noise_rank_bound) +
                    ") must be at most 2^32 with blue_noise (ranks reach every index below it)");
        return eff;
    };
    for (size_t i = 0; i < request.arrays_1d.size(); ++i) {
        const uint32_t n = effective_array_size(request.arrays_1d[i], "array1d", i);
        const uint32_t id = dimension_id_array_1d + static_cast<uint32_t>(i);
        for (uint32_t k = 0; k < n; ++k)
            add(dimension_kind::array_1d, id, 0, static_cast<uint32_t>(i), k, n,
                "array1d[" + std::to_string(i) + "][" + std::to_string(k) + "]");
    }
    for (size_t i = 0; i < request.arrays_2d.size(); ++i) {
        const uint32_t n = effective_array_size(request.arrays_2d[i], "array2d", i);
        const uint32_t id = dimension_id_array_2d + static_cast<uint32_t>(i);
        const std::string base = "array2d[" + std::to_string(i) + "][";
        for (uint32_t k = 0; k < n; ++k) {
            add(dimension_kind::array_2d, id, 0, static_cast<uint32_t>(i), k, n,
                base + std::to_string(k) + "].x");
            add(dimension_kind::array_2d, id, 1, static_cast<uint32_t>(i), k, n,
                base + std::to_string(k) + "].y");
        }
    }
    // What the film's family restricts beyond these checks (prime counts, index bits).
    for_each_type(samplers::registered_families{}, [&](auto family, auto index) {
        using Family = decltype(family);
        if constexpr (requires { Family::check_layout(sampler, film, layout); })
            if (index == samplers::family_index(film.sampler))
                Family::check_layout(sampler, film, layout);
    });
    return layout;
}

} // namespace strata

// SPDX-License-Identifier: MIT
// The sampler table, assembled from the rows of the registered families, and what is checked of
// it at compile time: one row per sampler_kind, in enum order, and the rows' reference_modes
// exactly the modes their family has no kernel policy for.
#include "samplers/film_plan.hpp"

#include <array>

namespace strata::samplers {

namespace {

constexpr size_t row_count() {
    size_t n = 0;
    for_each_type(registered_families{},
                  [&](auto family, auto) { n += std::size(decltype(family)::rows); });
    return n;
}

/// The rows of every family at their enum position; the family of each.
struct assembled_table {
    std::array<sampler_traits, row_count()> rows{};
    std::array<sampler_prose, row_count()> prose{};
    std::array<uint32_t, row_count()> family{};
    bool complete = true; ///< Every position filled exactly once, prose beside its row.
};

/// The modes a family's kernel policies implement for sampler `kind` (without blue-noise tables:
/// reference_modes speak of those films; a blue-noise film of a mode without its own policy
/// runs on the reference too).
template <class Family>
constexpr uint32_t kernel_modes(sampler_kind kind) {
    uint32_t modes = 0;
    for_each_type(typename Family::policies{}, [&](auto policy, auto) {
        if ((samplers_of<decltype(policy)>() & sampler_bit(kind)) &&
            !reads_blue_noise_tables<decltype(policy)>())
            modes |= decltype(policy)::modes;
    });
    return modes;
}

constexpr assembled_table assemble() {
    assembled_table t;
    std::array<bool, row_count()> filled{};
    for_each_type(registered_families{}, [&](auto family_type, auto index) {
        using Family = decltype(family_type);
        static_assert(std::size(Family::rows) == std::size(Family::prose),
                      "a family describes each of its rows");
        for (size_t r = 0; r < std::size(Family::rows); ++r) {
            const sampler_traits& row = Family::rows[r];
            const auto at = static_cast<size_t>(row.kind);
            if (at >= row_count() || filled[at] || Family::prose[r].kind != row.kind ||
                row.reference_modes != (row.randomize_modes & ~kernel_modes<Family>(row.kind))) {
                t.complete = false;
                continue;
            }
            filled[at] = true;
            t.rows[at] = row;
            t.prose[at] = Family::prose[r];
            t.family[at] = static_cast<uint32_t>(index);
        }
    });
    return t;
}

constexpr assembled_table table = assemble();
static_assert(table.complete,
              "every sampler_kind has one row, with its prose, and its reference_modes are the "
              "modes its family has no kernel policy for (src/samplers/family.hpp)");

} // namespace

uint32_t family_index(sampler_kind kind) noexcept {
    const auto at = static_cast<size_t>(kind);
    return at < table.family.size() ? table.family[at] : 0;
}

} // namespace strata::samplers

namespace strata {

std::span<const sampler_traits> sampler_table() noexcept {
    return samplers::table.rows;
}

std::string_view randomize_description(sampler_kind kind, randomize_mode mode) noexcept {
    const auto at = static_cast<size_t>(kind);
    if (at >= samplers::table.prose.size()) return "";
    const samplers::sampler_prose& p = samplers::table.prose[at];
    switch (mode) {
    case randomize_mode::standard:
        return p.standard;
    case randomize_mode::none:
        return p.raw;
    case randomize_mode::scramble:
        return p.scramble;
    case randomize_mode::fast_owen:
        return p.fast_owen;
    case randomize_mode::owen:
        return p.owen;
    case randomize_mode::xor_shift:
        return p.shift;
    case randomize_mode::shuffle_all:
        return p.shuffle_all;
    case randomize_mode::rotate:
        return p.rotate;
    case randomize_mode::global:
        return p.global;
    }
    return "";
}

} // namespace strata

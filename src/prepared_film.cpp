// SPDX-License-Identifier: MIT
#include "prepared_film.hpp"

#include "divisor.hpp"

#include <string>

namespace strata {

namespace {

/// Position of the first policy of `Family` that implements `mode` for `kind`, reading
/// blue-noise tables or not as `blue_noise` says; `size` when none.
template <class Family>
uint32_t policy_index(sampler_kind kind, randomize_mode mode, bool blue_noise) {
    uint32_t found = Family::policies::size;
    for_each_type(typename Family::policies{}, [&](auto policy, auto index) {
        using Policy = decltype(policy);
        if (found == Family::policies::size && (Policy::modes & randomize_bit(mode)) != 0 &&
            (samplers::samplers_of<Policy>() & sampler_bit(kind)) != 0 &&
            samplers::reads_blue_noise_tables<Policy>() == blue_noise)
            found = static_cast<uint32_t>(index);
    });
    return found;
}

/// The kernel data of builder.columns(), by the film's family and for the film's policy.
void prepare_kernel(samplers::kernel_builder& builder, const reference::film_plan& reference) {
    kernels::kernel_plan& plan = builder.plan();
    const film_config& film = reference.film;
    plan.family = reference.family;
    plan.seed_key = reference.seed_key;
    plan.spp = reference.layout.spp;
    for_each_type(samplers::registered_families{}, [&](auto family_type, auto index) {
        using Family = decltype(family_type);
        if (index != reference.family) return;
        plan.policy = policy_index<Family>(film.sampler, film.randomize, film.blue_noise);
        // A mode without a kernel policy (full Owen scrambling: 31 64-bit hashes per value) is
        // computed by the reference, as the table's reference_modes say.
        if (plan.policy == Family::policies::size)
            builder.run_reference(
                "randomize " + std::string(randomize_name(film.randomize)) +
                (film.blue_noise ? " with blue_noise" : "") +
                " is computed by the scalar reference on every ISA (the sampler table's "
                "reference_modes)");
        Family::prepare_kernel(builder, reference, std::get<index>(reference.family_constants));
    });
    if (!builder.vectorized()) builder.release(); // the reference needs none of the tables
}

std::vector<samplers::placed_column> layout_columns(const sample_layout& layout) {
    std::vector<samplers::placed_column> columns;
    for (uint32_t c = 0; c < layout.columns.size(); ++c)
        columns.push_back({layout.columns[c], c});
    return columns;
}

} // namespace

prepared_film::prepared_film(const film_config& film, const sample_layout& layout)
    : reference_(film, layout), kernel_(reference_, layout_columns(layout)) {
    prepare_kernel(kernel_, reference_);
}

std::vector<samplers::placed_column> draw_columns(std::span<const draw_request> draws) {
    std::vector<samplers::placed_column> columns;
    for (const draw_request& d : draws)
        for (uint32_t component = 0; component < d.size; ++component)
            columns.push_back(reference::draw_column_of(d.dimension, d.size, component));
    return columns;
}

prepared_draws::prepared_draws(const prepared_film& film, std::span<const draw_request> draws)
    : film_(film), kernel_(film.reference(), draw_columns(draws)),
      width_(film.reference().film.width == 1 ? kernels::divisor{1, 0, 0, 0, 0}
                                              : make_divisor(film.reference().film.width)) {
    prepare_kernel(kernel_, film.reference());
}

} // namespace strata

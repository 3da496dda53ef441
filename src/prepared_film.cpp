// SPDX-License-Identifier: MIT
#include "prepared_film.hpp"

#include <string>

namespace strata {

namespace {

/// Position of the first policy of `Family` that implements `mode` for `kind`; `size` when none.
template <class Family>
uint32_t policy_index(sampler_kind kind, randomize_mode mode) {
    uint32_t found = Family::policies::size;
    for_each_type(typename Family::policies{}, [&](auto policy, auto index) {
        using Policy = decltype(policy);
        if (found == Family::policies::size && (Policy::modes & randomize_bit(mode)) != 0 &&
            (samplers::samplers_of<Policy>() & sampler_bit(kind)) != 0)
            found = static_cast<uint32_t>(index);
    });
    return found;
}

} // namespace

prepared_film::prepared_film(const film_config& film, const sample_layout& layout)
    : reference_(film, layout), kernel_(reference_) {
    kernels::kernel_plan& plan = kernel_.plan();
    plan.family = reference_.family;
    plan.seed_key = reference_.seed_key;
    plan.spp = layout.spp;
    for_each_type(samplers::registered_families{}, [&](auto family_type, auto index) {
        using Family = decltype(family_type);
        if (index != reference_.family) return;
        plan.policy = policy_index<Family>(film.sampler, film.randomize);
        // A mode without a kernel policy (full Owen scrambling: 31 64-bit hashes per value) is
        // computed by the reference, as the table's reference_modes say.
        if (plan.policy == Family::policies::size)
            kernel_.run_reference("randomize " + std::string(randomize_name(film.randomize)) +
                                  " is computed by the scalar reference on every ISA (the "
                                  "sampler table's reference_modes)");
        Family::prepare_kernel(kernel_, reference_, std::get<index>(reference_.family_constants));
    });
    if (!vectorized()) kernel_.release(); // the reference needs none of the tables
}

} // namespace strata

// SPDX-License-Identifier: MIT
// The reference's dispatch to the film's family.
#include "samplers/film_plan.hpp"

namespace strata::samplers {

namespace {

template <class Family, size_t index>
uint32_t family_value(const reference::film_plan& plan, uint32_t px, uint32_t py, uint32_t sample,
                      uint32_t column) noexcept {
    return Family::value(plan, std::get<index>(plan.family_constants), px, py, sample, column);
}

} // namespace

} // namespace strata::samplers

namespace strata::reference {

film_plan::film_plan(const film_config& f, const sample_layout& l)
    : samplers::film_basics{f, l, &traits(f.sampler), strata::reference::seed_key(f.seed)},
      family(samplers::family_index(f.sampler)) {
    for_each_type(samplers::registered_families{}, [&](auto family_type, auto index) {
        using Family = decltype(family_type);
        if (index != family) return;
        family_constants.emplace<index>(Family::make_plan(*this));
        value = &samplers::family_value<Family, index>;
    });
}

} // namespace strata::reference

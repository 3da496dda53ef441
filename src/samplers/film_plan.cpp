// SPDX-License-Identifier: MIT
// The reference's dispatch to the film's family.
#include "samplers/film_plan.hpp"

namespace strata::samplers {

namespace {

template <class Family, size_t index>
uint32_t family_value(const reference::film_plan& plan, uint32_t px, uint32_t py, uint32_t sample,
                      const column& col, uint32_t position) noexcept {
    return Family::value(plan, std::get<index>(plan.family_constants), px, py, sample, col,
                         position);
}

} // namespace

} // namespace strata::samplers

namespace strata::reference {

film_plan::film_plan(const film_config& f, const sample_layout& l)
    : samplers::film_basics{f, l, &traits(f.sampler), strata::reference::film_key(f.seed, f.frame)},
      family(samplers::family_index(f.sampler)) {
    for_each_type(samplers::registered_families{}, [&](auto family_type, auto index) {
        using Family = decltype(family_type);
        if (index != family) return;
        if constexpr (requires { Family::blue_noise_table_data; }) {
            static constexpr samplers::blue_noise_table table =
                samplers::table_of(Family::blue_noise_table_data);
            if (film.blue_noise) blue_noise = &table;
        }
        family_constants.emplace<index>(Family::make_plan(*this));
        value = &samplers::family_value<Family, index>;
    });
}

} // namespace strata::reference

namespace strata::reference {

samplers::placed_column draw_column_of(uint32_t dimension, uint32_t size,
                                       uint32_t component) noexcept {
    const uint32_t position = dimension + component;
    if (size == 2 && dimension == draw_dimension_image)
        return {{dimension_kind::image, dimension_id_image, component, 0, 0, 1, ""}, position};
    if (size == 2 && dimension == draw_dimension_lens)
        return {{dimension_kind::lens, dimension_id_lens, component, 0, 0, 1, ""}, position};
    if (size == 1 && dimension == draw_dimension_time)
        return {{dimension_kind::time, dimension_id_time, 0, 0, 0, 1, ""}, position};
    return {{size == 2 ? dimension_kind::path_2d : dimension_kind::path_1d,
             dimension_id_path + dimension, component, 0, 0, 1, ""},
            position};
}

} // namespace strata::reference

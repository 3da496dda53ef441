// SPDX-License-Identifier: MIT
// zero-two: the small shuffles' rows, and for camera dimensions the points each row's slots take.
#include "samplers/kernel_builder.hpp"
#include "samplers/zero_two/family.hpp"

#include "strata/sequences.hpp"

namespace strata::samplers::zero_two {

namespace {

enum table_key : uint64_t { first_points = 1, second_points = 2 };

} // namespace

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan&) {
    const uint32_t spp = film.layout.spp;
    // The shuffled modes: every mode that is randomized but "scramble".
    const bool shuffled = film.film.randomize != randomize_mode::none &&
                          film.film.randomize != randomize_mode::scramble;
    std::vector<kernels::zero_two::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const column& col = builder.columns()[c].col;
        kernels::zero_two::column k{builder.shape_of(c)};
        if (shuffled && reference::is_small_shuffle(spp) && k.path == 0) {
            const bool second = k.two_d && col.component == 1;
            k.shuffled_points = builder.small_shuffle_table(
                spp, uint64_t{second ? second_points : first_points} << 40 | spp,
                [&](uint32_t slot) { return second ? sobol2_32(slot) : van_der_corput32(slot); });
            k.sample_slots = builder.small_shuffle_slots(spp);
        }
        if (shuffled && reference::is_small_shuffle(col.array_size))
            k.element_slots = builder.small_shuffle_slots(col.array_size);
        columns.push_back(k);
    }
    builder.publish(kernels::zero_two::film{builder.film_shape()}, std::move(columns));
}

} // namespace strata::samplers::zero_two

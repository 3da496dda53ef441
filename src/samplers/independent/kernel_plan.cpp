// SPDX-License-Identifier: MIT
// random: the kernel needs only the columns' shapes.
#include "samplers/independent/family.hpp"
#include "samplers/kernel_builder.hpp"

namespace strata::samplers::independent {

void family::prepare_kernel(kernel_builder& builder, const film_basics&, const plan&) {
    std::vector<kernels::independent::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c)
        columns.push_back({builder.shape_of(c)});
    builder.publish(kernels::independent::film{builder.film_shape()}, std::move(columns));
}

} // namespace strata::samplers::independent

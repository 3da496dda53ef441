// SPDX-License-Identifier: MIT
// lattice: per column whether its index is scrambled; no tables.
#include "samplers/kernel_builder.hpp"
#include "samplers/lattice/family.hpp"

namespace strata::samplers::lattice {

void family::prepare_kernel(kernel_builder& builder, const film_basics&, const plan&) {
    std::vector<kernels::lattice::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        kernels::lattice::column k{builder.shape_of(c)};
        k.scrambled_index = builder.columns()[c].col.kind != dimension_kind::image ? 1u : 0u;
        columns.push_back(k);
    }
    builder.publish(kernels::lattice::film{builder.film_shape()}, std::move(columns));
}

} // namespace strata::samplers::lattice

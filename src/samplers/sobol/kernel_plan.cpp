// SPDX-License-Identifier: MIT
// sobol: three tables per Sobol' dimension, from the reference's own index, which is linear:
// index(px, py, f) = index(px, 0, 0) ^ index(0, py, 0) ^ index(0, 0, f).
#include "samplers/kernel_builder.hpp"
#include "samplers/sobol/family.hpp"

#include "reference/sobol.hpp"

namespace strata::samplers::sobol {

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p) {
    std::vector<kernels::sobol::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const column& col = builder.columns()[c].col;
        kernels::sobol::column k{builder.shape_of(c)};
        k.scramble_seed = reference::sobol_scramble_seed(film.seed_key, col);
        k.sample_bits = reference::sobol_slot(film.layout.spp, col, 0).bits;
        const uint32_t dim = sobol_dimension_of(col);
        const uint32_t shift = col.kind == dimension_kind::image ? p.extent_bits : 0;
        auto table = [&](uint64_t part, uint64_t size, auto index_of) {
            return builder.shared_table(uint64_t{dim} << 20 | part, size, [&](uint64_t i) {
                return reference::sobol_unscrambled(index_of(i), dim) << shift;
            });
        };
        k.sobol_x = table(1, film.film.width, [&](uint64_t px) {
            return p.grid.index(static_cast<uint32_t>(px), 0, 0);
        });
        k.sobol_y = table(2, film.film.height, [&](uint64_t py) {
            return p.grid.index(0, static_cast<uint32_t>(py), 0);
        });
        k.sobol_f = table(k.sample_bits + 3, uint64_t{1} << k.sample_bits,
                          [&](uint64_t f) { return p.grid.index(0, 0, f); });
        columns.push_back(k);
    }
    builder.publish(kernels::sobol::film{builder.film_shape()}, std::move(columns));
}

} // namespace strata::samplers::sobol

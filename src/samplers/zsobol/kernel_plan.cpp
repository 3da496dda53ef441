// SPDX-License-Identifier: MIT
// zsobol: per column its scramble seed and digit key; the kernels keep the whole Morton index in
// 32 bits.
#include "samplers/kernel_builder.hpp"
#include "samplers/zsobol/family.hpp"

#include "reference/hash.hpp"
#include "reference/purposes.hpp"

namespace strata::samplers::zsobol {

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p) {
    std::vector<kernels::zsobol::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const column& col = builder.columns()[c].col;
        kernels::zsobol::column k{builder.shape_of(c)};
        k.scramble_seed = reference::sobol_scramble_seed(film.seed_key, col);
        k.digit_key = reference::absorb(reference::sobol_dimension_key(film.seed_key, col),
                                        reference::purpose_zsobol_digits);
        k.sample_bits = reference::sobol_slot(film.layout.spp, col, 0).bits;
        if (2 * p.extent_bits + k.sample_bits > 32)
            builder.run_reference("zsobol's Morton index needs more than the kernel's 32 bits");
        columns.push_back(k);
    }
    builder.publish(kernels::zsobol::film{builder.film_shape(), p.extent_bits}, std::move(columns));
}

} // namespace strata::samplers::zsobol

// SPDX-License-Identifier: MIT
// sobol: three linear parts per Sobol' dimension, from the reference's own index, which is
// linear: index(px, py, f) = index(px, 0, 0) ^ index(0, py, 0) ^ index(0, 0, f), and each part
// is linear in its argument's bits, so it is tabulated by nibbles.
#include "samplers/kernel_builder.hpp"
#include "samplers/sobol/family.hpp"

#include "reference/sobol.hpp"

#include <algorithm>
#include <bit>

namespace strata::samplers::sobol {

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p) {
    std::vector<kernels::sobol::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const column& col = builder.columns()[c].col;
        kernels::sobol::column k{builder.shape_of(c)};
        k.scramble_seed = reference::sobol_scramble_seed(film.seed_key, col);
        k.sample_bits = static_cast<uint32_t>(std::bit_width(reached_samples(film, col)) - 1);
        const uint32_t dim = sobol_dimension_of(col);
        const bool own_sequence = film.blue_noise != nullptr; // blue noise: per-pixel sequences
        const uint32_t shift =
            col.kind == dimension_kind::image && !own_sequence ? p.extent_bits : 0;
        // Part `part` over arguments below `end`: the images of e << 4j for every nibble j of
        // end - 1; entries whose argument reaches `end` are never read (every nibble of an
        // argument below end, alone, is below end) and stay 0.
        auto part = [&](uint64_t part_key, uint64_t end, auto index_of) {
            const auto nibbles =
                static_cast<uint32_t>(std::max<uint64_t>(1, (std::bit_width(end - 1) + 3) / 4));
            const uint32_t* tables = builder.shared_table(
                uint64_t{dim} << 20 | part_key, 16 * uint64_t{nibbles}, [&](uint64_t i) {
                    const uint64_t argument = (i % 16) << (4 * (i / 16));
                    return argument < end
                               ? reference::sobol_unscrambled(index_of(argument), dim) << shift
                               : 0u;
                });
            return kernels::sobol::linear_part{tables, nibbles};
        };
        if (own_sequence) { // sample f of the pixel's own sequence is index f
            k.sample =
                part(k.sample_bits + 3, uint64_t{1} << k.sample_bits, [](uint64_t f) { return f; });
            columns.push_back(k);
            continue;
        }
        k.pixel_x = part(1, film.film.width, [&](uint64_t px) {
            return p.grid.index(static_cast<uint32_t>(px), 0, 0);
        });
        k.pixel_y = part(2, film.film.height, [&](uint64_t py) {
            return p.grid.index(0, static_cast<uint32_t>(py), 0);
        });
        k.sample = part(k.sample_bits + 3, uint64_t{1} << k.sample_bits,
                        [&](uint64_t f) { return p.grid.index(0, 0, f); });
        columns.push_back(k);
    }
    builder.publish(kernels::sobol::film{builder.film_shape()}, std::move(columns));
}

} // namespace strata::samplers::sobol

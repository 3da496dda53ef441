// SPDX-License-Identifier: MIT
// lattice: per column whether its index is scrambled; with blue noise, the film's rank tables
// bit-reversed.
#include "samplers/kernel_builder.hpp"
#include "samplers/lattice/family.hpp"

#include "strata/sequences.hpp"

namespace strata::samplers::lattice {

void family::prepare_kernel(kernel_builder& builder, const film_basics&, const plan&) {
    std::vector<kernels::lattice::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        kernels::lattice::column k{builder.shape_of(c)};
        k.scrambled_index = builder.columns()[c].col.kind != dimension_kind::image ? 1u : 0u;
        columns.push_back(k);
    }
    kernels::lattice::film film{builder.film_shape()};
    if (film.blue_noise_rank_rows != nullptr) {
        // Rank rows hold a rank per entry; pairs a key, then a rank.
        std::vector<uint32_t> rows(film.blue_noise_rank_rows,
                                   film.blue_noise_rank_rows + 2 * blue_noise_entries);
        for (uint32_t& rank : rows)
            rank = reverse_bits32(rank);
        std::vector<uint32_t> pairs(film.blue_noise_table_pairs,
                                    film.blue_noise_table_pairs + 2 * blue_noise_entries);
        for (size_t i = 1; i < pairs.size(); i += 2)
            pairs[i] = reverse_bits32(pairs[i]);
        film.reversed_rank_rows = builder.store(std::move(rows));
        film.reversed_table_pairs = builder.store(std::move(pairs));
    }
    builder.publish(film, std::move(columns));
}

} // namespace strata::samplers::lattice

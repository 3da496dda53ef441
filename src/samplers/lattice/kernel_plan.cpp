// SPDX-License-Identifier: MIT
// lattice: per column whether its index is scrambled; with blue noise, the film's rank tables
// bit-reversed.
#include "samplers/kernel_builder.hpp"
#include "samplers/lattice/family.hpp"

#include "strata/sequences.hpp"

namespace strata::samplers::lattice {

namespace {

/// A column's window tables (kernels::lattice::column::window_keys): a path column's own, placed
/// at its offset (a ray batch reads them for every draw of every ray, measured 6 % faster
/// coherent rays than the film's rows at the offset, whose windows straddle cache lines), shared
/// by the two components of a 2D draw.  Film columns never read them (the film walks read the
/// film's rows through blue_noise_entry_lanes); they keep the film's rows as a plain default.
void place_windows(kernel_builder& builder, const kernels::lattice::film& film,
                   kernels::lattice::column& k) {
    k.window_keys = film.blue_noise_key_rows;
    k.window_ranks = film.reversed_rank_rows;
    k.window_offset = k.blue_noise_offset;
    if (!k.path) return;
    constexpr uint32_t tile_mask = blue_noise_tile - 1, row = 2 * blue_noise_tile;
    const uint32_t oy = k.blue_noise_offset / row, ox = k.blue_noise_offset % row;
    const uint64_t placed_size = 2 * uint64_t{blue_noise_entries}; // the film's doubled rows
    auto placed = [&](const uint32_t* rows, uint64_t which) {
        return builder.shared_table(
            which << 32 | k.blue_noise_offset, placed_size, [&](uint64_t i) {
                const uint32_t r = static_cast<uint32_t>(i) / row,
                               c = static_cast<uint32_t>(i) % row;
                return rows[((r + oy) & tile_mask) * row + ((c + ox) & tile_mask)];
            });
    };
    // A speed-up the film can do without: past the builder's bound the column keeps the film's
    // rows (an offset shared by a 2D draw's components is stored once).
    if (!builder.fits(2 * placed_size)) return; // keys and ranks
    k.window_keys = placed(film.blue_noise_key_rows, 1);
    k.window_ranks = placed(film.reversed_rank_rows, 2);
    k.window_offset = 0;
}

} // namespace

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
        for (kernels::lattice::column& k : columns)
            place_windows(builder, film, k);
    }
    builder.publish(film, std::move(columns));
}

} // namespace strata::samplers::lattice

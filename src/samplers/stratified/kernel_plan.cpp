// SPDX-License-Identifier: MIT
// stratified and lhs: per-film tables of stratum bounds (so the kernels never divide), the 2D
// split's indices, and the small shuffles' rows.
#include "samplers/kernel_builder.hpp"
#include "samplers/stratified/family.hpp"

#include <set>

namespace strata::samplers::stratified {

namespace {

// Table keys (one film, one family: unique within this file).
enum table_key : uint64_t { lows = 1, spans = 2, along_x = 3, along_y = 4, slots = 5 };

constexpr uint64_t key_of(table_key kind, uint32_t n) {
    return uint64_t{kind} << 40 | n;
}

const uint32_t* bounds_table(kernel_builder& builder, uint32_t strata, bool span) {
    return builder.shared_table(key_of(span ? spans : lows, strata), strata, [&](uint64_t i) {
        const stratum_bounds b = bounds_of(static_cast<uint32_t>(i), strata);
        return span ? b.span : b.low;
    });
}

const uint32_t* along_table(kernel_builder& builder, uint32_t set_size, uint32_t component) {
    const uint32_t nx = strata_split(set_size).first;
    return builder.shared_table(
        key_of(component == 0 ? along_x : along_y, set_size), set_size,
        [&](uint64_t t) { return static_cast<uint32_t>(component == 0 ? t % nx : t / nx); });
}

} // namespace

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan&) {
    const sample_layout& layout = film.layout;
    const uint32_t spp = layout.spp;
    // The tables' size, bounded before any is built: at most 4 per stratum of each distinct set
    // size (bounds, spans, the 2D split's two index tables).
    std::set<uint32_t> sizes{spp};
    for (const placed_column& placed : builder.columns())
        sizes.insert(placed.col.array_size);
    uint64_t needed = 0;
    for (uint32_t size : sizes)
        needed += 4 * uint64_t{size};
    if (needed > kernel_builder::max_table_entries)
        builder.run_reference("its kernel tables would pass 64 MiB (max_table_entries)");
    std::vector<kernels::stratified::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const column& col = builder.columns()[c].col;
        kernels::stratified::column k{builder.shape_of(c)};
        k.set_size = k.is_array ? col.array_size : spp;
        k.strata = k.set_size;
        if (splits_2d_strata(*film.sampler) && k.two_d) {
            const auto [nx, ny] = strata_split(k.set_size);
            k.strata = col.component == 0 ? nx : ny;
            k.index_along = along_table(builder, k.set_size, col.component);
        }
        k.low = bounds_table(builder, k.strata, false);
        k.span = bounds_table(builder, k.strata, true);
        // A camera column shuffles the pixel's spp strata, an array column the n strata of
        // each sample.
        if (film.film.randomize != randomize_mode::none && reference::is_small_shuffle(k.set_size))
            (k.is_array ? k.element_slots : k.sample_slots) =
                builder.doubled_small_shuffle_slots(k.set_size);
        columns.push_back(k);
    }
    builder.publish(kernels::stratified::film{builder.film_shape(), film.film.jitter ? 1u : 0u},
                    std::move(columns));
}

} // namespace strata::samplers::stratified

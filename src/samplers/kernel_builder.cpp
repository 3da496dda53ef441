// SPDX-License-Identifier: MIT
#include "samplers/kernel_builder.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace strata::samplers {

namespace {

/// The builder's own table keys sit above every family's.
constexpr uint64_t builder_keys = uint64_t{0xffff} << 40;

/// A placement as the kernels' table offset (kernels::column_shape::blue_noise_offset).
constexpr uint32_t blue_noise_offset(uint32_t placement) {
    constexpr uint32_t mask = blue_noise_tile - 1;
    return ((placement >> 6) & mask) << 7 | (placement & mask);
}

} // namespace

bool kernel_builder::room_for(uint64_t entries) {
    if (!vectorized() || table_entries_ + entries > max_table_entries) {
        run_reference("its kernel tables would pass 64 MiB (max_table_entries)");
        return false;
    }
    table_entries_ += entries;
    return true;
}

const uint32_t* kernel_builder::store(std::vector<uint32_t> table) {
    // Kernels may load a whole vector of a short table (lookup in kernels/*/primitives.hpp), or
    // a vector of pairs from any index (window_pairs): zero entries follow the table.  It starts
    // at the first cache line of its buffer (kernels::table_alignment).
    constexpr size_t line = kernels::table_alignment / sizeof(uint32_t);
    std::vector<uint32_t> stored(line - 1 + table.size() + kernels::table_padding, 0);
    const uintptr_t address = reinterpret_cast<uintptr_t>(stored.data());
    const size_t lead = (kernels::table_alignment - address % kernels::table_alignment) %
                        kernels::table_alignment / sizeof(uint32_t);
    std::copy(table.begin(), table.end(), stored.begin() + static_cast<std::ptrdiff_t>(lead));
    tables_.push_back(std::move(stored));
    return tables_.back().data() + lead;
}

const uint32_t* kernel_builder::small_shuffle_slots(uint32_t n) {
    return small_shuffle_table(n, builder_keys | n, [](uint32_t slot) { return slot; });
}

const uint32_t* kernel_builder::doubled_small_shuffle_slots(uint32_t n) {
    return shared_table(builder_keys | uint64_t{1} << 32 | n,
                        uint64_t{reference::small_shuffle_rows} * 2 * n, [&](uint64_t i) {
                            return reference::small_shuffles.slot[n][i / (2 * n)][i % n];
                        });
}

kernels::column_shape kernel_builder::shape_of(uint32_t index) const {
    const auto& [col, position] = columns_[index];
    const bool path = col.kind == dimension_kind::path_1d || col.kind == dimension_kind::path_2d;
    return {col.dimension_id,
            col.component,
            col.element,
            col.array_size,
            is_array(col) ? 1u : 0u,
            is_two_d(col) ? 1u : 0u,
            position,
            path ? 1u : 0u,
            blue_noise_offset(blue_noise_placement(film_.seed_key, col.dimension_id))};
}

kernels::film_shape kernel_builder::film_shape() {
    if (film_.blue_noise != nullptr && blue_noise_key_rows_ == nullptr) {
        // Row r twice over 128 entries, keys and ranks apart (kernels::film_shape).
        std::vector<uint32_t> key_rows(2 * blue_noise_entries), rank_rows(2 * blue_noise_entries);
        for (uint32_t r = 0; r < blue_noise_tile; ++r)
            for (uint32_t c = 0; c < 2 * blue_noise_tile; ++c) {
                const uint32_t from = r * blue_noise_tile + c % blue_noise_tile;
                const uint32_t to = r * 2 * blue_noise_tile + c;
                key_rows[to] = film_.blue_noise->keys[from];
                rank_rows[to] = film_.blue_noise->ranks[from];
            }
        blue_noise_key_rows_ = store(std::move(key_rows));
        blue_noise_rank_rows_ = store(std::move(rank_rows));
        std::vector<uint32_t> table_pairs(2 * blue_noise_entries);
        for (uint32_t i = 0; i < blue_noise_entries; ++i) {
            table_pairs[2 * i] = film_.blue_noise->keys[i];
            table_pairs[2 * i + 1] = film_.blue_noise->ranks[i];
        }
        blue_noise_table_pairs_ = store(std::move(table_pairs));
    }
    return {film_.layout.spp,     film_.film.width,      film_.film.height,
            blue_noise_key_rows_, blue_noise_rank_rows_, blue_noise_table_pairs_};
}

void kernel_builder::release() {
    tables_.clear();
    shared_.clear();
    blue_noise_key_rows_ = blue_noise_rank_rows_ = blue_noise_table_pairs_ = nullptr;
    data_.reset();
    plan_.film = nullptr;
    plan_.columns = nullptr;
}

} // namespace strata::samplers

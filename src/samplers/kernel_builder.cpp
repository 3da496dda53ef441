// SPDX-License-Identifier: MIT
#include "samplers/kernel_builder.hpp"

namespace strata::samplers {

namespace {

constexpr size_t min_table_entries = 16; // the widest vector: 16 lanes
/// The builder's own table keys sit above every family's.
constexpr uint64_t builder_keys = uint64_t{0xffff} << 40;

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
    // Kernels may load a whole vector of a short table (see lookup in kernels/*/primitives.hpp).
    if (table.size() < min_table_entries) table.resize(min_table_entries, 0);
    tables_.push_back(std::move(table));
    return tables_.back().data();
}

const uint32_t* kernel_builder::small_shuffle_slots(uint32_t n) {
    return small_shuffle_table(n, builder_keys | n, [](uint32_t slot) { return slot; });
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
            blue_noise_placement(film_.seed_key, col.dimension_id)};
}

void kernel_builder::release() {
    tables_.clear();
    shared_.clear();
    data_.reset();
    plan_.film = nullptr;
    plan_.columns = nullptr;
}

} // namespace strata::samplers

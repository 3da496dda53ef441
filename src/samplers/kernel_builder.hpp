// SPDX-License-Identifier: MIT
// What a family's prepare_kernel() builds with: bounded per-film tables (shared by key within
// the film), the shapes of the columns, and the one place its kernel data is published to.  Or
// the reason its kernels cannot run this film, after which the film runs the scalar reference.
#pragma once

#include "kernels/kernel_plan.hpp"
#include "samplers/family.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace strata::samplers {

class kernel_builder {
  public:
    /// Most table entries one film may hold (64 MiB).  A film whose kernel tables would exceed it
    /// builds none and runs the reference, whose memory does not grow with spp.
    static constexpr uint64_t max_table_entries = uint64_t{1} << 24;

    /// A builder for `columns` of `film`: its layout's columns, or the columns of a list of draws.
    kernel_builder(const film_basics& film, std::vector<placed_column> columns)
        : film_(film), columns_(std::move(columns)) {}
    kernel_builder(const kernel_builder&) = delete;
    kernel_builder& operator=(const kernel_builder&) = delete;

    /// Record that the kernels cannot run this film, and why (the first reason is kept).
    void run_reference(std::string reason) {
        if (reason_.empty()) reason_ = std::move(reason);
    }
    /// Whether nothing has sent the film to the reference (yet).
    bool vectorized() const noexcept { return reason_.empty(); }
    /// Why not, when not vectorized(); "" otherwise.
    std::string_view reference_reason() const noexcept { return reason_; }

    /// Reserve `entries` table entries; false (and the film runs the reference) past the bound.
    bool room_for(uint64_t entries);
    /// Whether `entries` more table entries would stay inside the bound (nothing reserved), for
    /// tables a family can do without.
    bool fits(uint64_t entries) const noexcept {
        return vectorized() && table_entries_ + entries <= max_table_entries;
    }
    /// Keep a table for the film's lifetime (followed by kernels::table_padding zero entries).
    const uint32_t* store(std::vector<uint32_t> table);
    /// The table under `key`, built once per film by fill(index) for index < size; nullptr when
    /// there is no room.  Keys are the family's own (one film has one family).
    template <class Fill>
    const uint32_t* shared_table(uint64_t key, uint64_t size, Fill fill) {
        if (auto it = shared_.find(key); it != shared_.end()) return it->second;
        if (!room_for(size)) return nullptr;
        std::vector<uint32_t> table(size);
        for (uint64_t i = 0; i < size; ++i)
            table[i] = fill(i);
        return shared_[key] = store(std::move(table));
    }
    /// The rows of the small shuffles of n elements (src/reference/small_shuffle.hpp), 256 rows of
    /// n slots; `content` maps a slot to what the table holds (the slot itself by default).
    template <class Content>
    const uint32_t* small_shuffle_table(uint32_t n, uint64_t key, Content content);
    const uint32_t* small_shuffle_slots(uint32_t n);
    /// The same rows each stored twice in a row (2n slots), for shuffles whose key rotates its
    /// row's slots (reference::balanced_shuffle): a rotated row is then a run of n entries.
    const uint32_t* doubled_small_shuffle_slots(uint32_t n);

    /// The columns the kernel data is built for, in output order.
    const std::vector<placed_column>& columns() const noexcept { return columns_; }
    /// The shape of column `index` of columns() (what every body reads of a column).
    kernels::column_shape shape_of(uint32_t index) const;
    /// What every body reads of the film (a blue-noise film's table is stored as pairs on the
    /// first call).
    kernels::film_shape film_shape();

    /// Publish the family's kernel data: its film constants and one entry per column, in the
    /// order of columns().  The kernel plan points into them for the builder's lifetime.
    template <class Film, class Column>
    void publish(const Film& film, std::vector<Column> columns) {
        auto data = std::make_shared<published<Film, Column>>(film, std::move(columns));
        plan_.film = &data->film;
        plan_.columns = data->columns.data();
        plan_.column_count = static_cast<uint32_t>(data->columns.size());
        data_ = std::move(data);
    }

    /// The plan the kernels read (family and policy set by the engine).
    kernels::kernel_plan& plan() noexcept { return plan_; }
    const kernels::kernel_plan& plan() const noexcept { return plan_; }
    const film_basics& film() const noexcept { return film_; }
    /// Drop every table and the published data (a film on the reference needs none).
    void release();

  private:
    template <class Film, class Column>
    struct published {
        published(const Film& f, std::vector<Column> c) : film(f), columns(std::move(c)) {}
        Film film;
        std::vector<Column> columns;
    };
    const film_basics& film_;
    std::vector<placed_column> columns_;
    std::vector<std::vector<uint32_t>> tables_; // stable storage (inner buffers never move)
    std::map<uint64_t, const uint32_t*> shared_;
    std::shared_ptr<void> data_;
    kernels::kernel_plan plan_{};
    std::string reason_;
    uint64_t table_entries_ = 0;
    const uint32_t* blue_noise_key_rows_ = nullptr;
    const uint32_t* blue_noise_rank_rows_ = nullptr;
    const uint32_t* blue_noise_table_pairs_ = nullptr;
};

} // namespace strata::samplers

#include "reference/small_shuffle.hpp"

namespace strata::samplers {

template <class Content>
const uint32_t* kernel_builder::small_shuffle_table(uint32_t n, uint64_t key, Content content) {
    return shared_table(key, uint64_t{reference::small_shuffle_rows} * n, [&](uint64_t i) {
        return content(reference::small_shuffles.slot[n][i / n][i % n]);
    });
}

} // namespace strata::samplers

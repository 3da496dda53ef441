// SPDX-License-Identifier: MIT
#include "prepared_film.hpp"

#include "divisor.hpp"
#include "reference/affine_digit_scramble.hpp"
#include "reference/hash.hpp"
#include "reference/purposes.hpp"
#include "reference/small_shuffle.hpp"
#include "reference/sobol.hpp"

#include <set>

namespace strata {

namespace {

constexpr size_t min_table_entries = 16; // the widest vector: 16 lanes

/// The kernel body of a sampler: its family (the strata family has one body per kind).
kernels::kernel_sampler kernel_sampler_of(const sampler_traits& sampler) {
    switch (sampler.family) {
    case sampler_family::independent:
        return kernels::kernel_sampler::random;
    case sampler_family::strata:
        return sampler.latin ? kernels::kernel_sampler::lhs : kernels::kernel_sampler::stratified;
    case sampler_family::zero_two:
        return kernels::kernel_sampler::zero_two;
    case sampler_family::radical_inverse:
        break;
    case sampler_family::sobol:
        return kernels::kernel_sampler::sobol;
    case sampler_family::zsobol:
        return kernels::kernel_sampler::zsobol;
    }
    return kernels::kernel_sampler::radical_inverse;
}

bool is_two_d(dimension_kind k) {
    return k == dimension_kind::image || k == dimension_kind::lens || k == dimension_kind::array_2d;
}

} // namespace

bool prepared_film::room_for(uint64_t entries) {
    if (!vectorized() || table_entries_ + entries > max_table_entries) {
        run_reference("its kernel tables would pass 64 MiB (max_table_entries)");
        return false;
    }
    table_entries_ += entries;
    return true;
}

const uint32_t* prepared_film::store(std::vector<uint32_t> table) {
    // Kernels may load a whole vector of a short table (see lookup in kernels/*/primitives.inl).
    if (table.size() < min_table_entries) table.resize(min_table_entries, 0);
    tables_.push_back(std::move(table));
    return tables_.back().data();
}

const uint32_t* prepared_film::bounds_table(uint32_t strata, bool spans) {
    const uint64_t key = (uint64_t{spans ? 1u : 0u} << 40) | strata;
    if (auto it = shared_.find(key); it != shared_.end()) return it->second;
    if (!room_for(strata)) return nullptr;
    std::vector<uint32_t> table(strata);
    for (uint32_t i = 0; i < strata; ++i) {
        const reference::stratum_bounds b = reference::bounds_of(i, strata);
        table[i] = spans ? b.span : b.low;
    }
    return shared_[key] = store(std::move(table));
}

const uint32_t* prepared_film::along_table(uint32_t set_size, uint32_t component) {
    const uint64_t key = (uint64_t{2u + component} << 40) | set_size;
    if (auto it = shared_.find(key); it != shared_.end()) return it->second;
    if (!room_for(set_size)) return nullptr;
    const uint32_t nx = strata_split(set_size).first;
    std::vector<uint32_t> table(set_size);
    for (uint32_t t = 0; t < set_size; ++t)
        table[t] = component == 0 ? t % nx : t / nx;
    return shared_[key] = store(std::move(table));
}

const uint32_t* prepared_film::small_shuffle_table(uint32_t n, shuffle_content content) {
    const uint64_t key = (uint64_t{10u + static_cast<uint32_t>(content)} << 40) | n;
    if (auto it = shared_.find(key); it != shared_.end()) return it->second;
    const uint64_t size = uint64_t{reference::small_shuffle_rows} * n;
    if (!room_for(size)) return nullptr;
    std::vector<uint32_t> table(size);
    for (uint32_t row = 0; row < reference::small_shuffle_rows; ++row)
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t slot = reference::small_shuffles.slot[n][row][i];
            table[row * n + i] = content == shuffle_content::slots          ? slot
                                 : content == shuffle_content::first_points ? van_der_corput32(slot)
                                                                            : sobol2_32(slot);
        }
    return shared_[key] = store(std::move(table));
}

void prepared_film::prepare_sobol_column(const column& col, kernels::kernel_column& k) {
    const reference::film_plan& plan = reference_;
    k.scramble_seed = reference::sobol_scramble_seed(plan, col);
    k.digit_key = reference::absorb(reference::sobol_dimension_key(plan, col),
                                    reference::purpose_zsobol_digits);
    k.sample_bits = reference::sobol_slot(plan, col, 0).bits;
    if (plan.sampler->family == sampler_family::zsobol) {
        // The kernel keeps the whole index in 32 bits.
        if (2 * plan.extent_bits + k.sample_bits > 32)
            run_reference("zsobol's Morton index needs more than the kernel's 32 bits");
        return;
    }
    // sobol: three tables per Sobol' dimension, from the reference's own index (it is linear:
    // index(px, py, f) = index(px, 0, 0) ^ index(0, py, 0) ^ index(0, 0, f)).
    const uint32_t dim = sobol_dimension_of(col);
    const uint32_t shift = col.kind == dimension_kind::image ? plan.extent_bits : 0;
    auto table = [&](uint64_t key, uint64_t size, auto index_of) -> const uint32_t* {
        if (auto it = shared_.find(key); it != shared_.end()) return it->second;
        if (!room_for(size)) return nullptr;
        std::vector<uint32_t> t(size);
        for (uint64_t i = 0; i < size; ++i)
            t[i] = reference::sobol_unscrambled(index_of(i), dim) << shift;
        return shared_[key] = store(std::move(t));
    };
    const uint64_t samples = uint64_t{1} << k.sample_bits;
    const uint64_t tag = uint64_t{8} << 40 | uint64_t{dim} << 20;
    k.sobol_x = table(tag | 1, plan.film.width, [&](uint64_t px) {
        return plan.grid.index(static_cast<uint32_t>(px), 0, 0);
    });
    k.sobol_y = table(tag | 2, plan.film.height, [&](uint64_t py) {
        return plan.grid.index(0, static_cast<uint32_t>(py), 0);
    });
    k.sobol_f = table(tag | (uint64_t{k.sample_bits + 3}), samples,
                      [&](uint64_t f) { return plan.grid.index(0, 0, f); });
}

prepared_film::prepared_film(const film_config& film, const sample_layout& layout)
    : reference_(film, layout) {
    const uint32_t spp = layout.spp;
    const sampler_traits& sampler = traits(film.sampler);
    const bool strata_sampler = sampler.family == sampler_family::strata;
    const bool radical = sampler.family == sampler_family::radical_inverse;
    // The radical-inverse family's unrotated pattern is the same in every pixel: evaluate it once
    // per film with the reference itself, so the kernels only add each pixel's rotation.
    film_config raw_film = film;
    raw_film.randomize = randomize_mode::none;
    const reference::film_plan raw_plan(raw_film, layout);

    // The halton family's digit scramble: the kernels' digit steps need b^2 + b < 2^32.
    const bool digit_scramble = radical && film.randomize == randomize_mode::scramble;
    if (digit_scramble)
        for (uint32_t base : reference_.column_base)
            if (base >= 65536)
                run_reference("the digit scramble in a base >= 65536 (more than 6542 columns)");
    // Full Owen scrambling (31 64-bit hashes per value) is computed by the reference too.
    if ((sampler.reference_modes & randomize_bit(film.randomize)) != 0)
        run_reference("randomize " + std::string(randomize_name(film.randomize)) +
                      " is computed by the scalar reference on every ISA (the sampler table's "
                      "reference_modes)");
    const bool sobol_family =
        sampler.family == sampler_family::sobol || sampler.family == sampler_family::zsobol;
    // zero-two's shuffled modes: every mode that is randomized but "scramble".
    const bool zero_two_shuffled = sampler.family == sampler_family::zero_two &&
                                   film.randomize != randomize_mode::none &&
                                   film.randomize != randomize_mode::scramble;
    // The tables' size, bounded before any is built: the radical family keeps spp entries per
    // column; stratified and lhs at most 4 per stratum of each distinct set size (bounds, spans,
    // the 2D split's two index tables).
    uint64_t needed = radical ? uint64_t{spp} * layout.columns.size() : 0;
    if (strata_sampler) {
        std::set<uint32_t> sizes{spp};
        for (const column& col : layout.columns)
            sizes.insert(col.array_size);
        for (uint32_t size : sizes)
            needed += 4 * uint64_t{size};
    }
    if (needed > max_table_entries)
        run_reference("its kernel tables would pass 64 MiB (max_table_entries)");
    columns_.reserve(layout.columns.size());
    for (uint32_t c = 0; c < layout.columns.size(); ++c) {
        const column& col = layout.columns[c];
        kernels::kernel_column k{};
        k.dimension_id = col.dimension_id;
        k.component = col.component;
        k.element = col.element;
        k.array_size = col.array_size;
        k.is_array =
            col.kind == dimension_kind::array_1d || col.kind == dimension_kind::array_2d ? 1 : 0;
        k.two_d = is_two_d(col.kind) ? 1 : 0;
        k.column_index = c;
        if (strata_sampler) {
            k.set_size = k.is_array ? col.array_size : spp;
            k.strata = k.set_size;
            if (splits_2d_strata(sampler) && k.two_d) {
                const auto [nx, ny] = strata_split(k.set_size);
                k.strata = col.component == 0 ? nx : ny;

                k.index_along = along_table(k.set_size, col.component);
            }
            k.low = bounds_table(k.strata, false);
            k.span = bounds_table(k.strata, true);
        }
        if (radical && room_for(spp)) {
            std::vector<uint32_t> raw(spp);
            for (uint32_t s = 0; s < spp; ++s)
                raw[s] = reference::sample_fixed(raw_plan, 0, 0, s, c);
            k.raw = store(std::move(raw));
        }
        if (sobol_family) prepare_sobol_column(col, k);
        if (zero_two_shuffled && reference::is_small_shuffle(spp)) {
            const bool second = k.two_d && col.component == 1;
            k.shuffled_points = small_shuffle_table(spp, second ? shuffle_content::second_points
                                                                : shuffle_content::first_points);
            k.sample_slots = small_shuffle_table(spp, shuffle_content::slots);
        }
        if (zero_two_shuffled && reference::is_small_shuffle(col.array_size))
            k.element_slots = small_shuffle_table(col.array_size, shuffle_content::slots);
        // stratified and lhs: a camera column shuffles the pixel's spp strata, an array column
        // the n strata of each sample.
        if (strata_sampler && film.randomize != randomize_mode::none &&
            reference::is_small_shuffle(k.set_size))
            (k.is_array ? k.element_slots : k.sample_slots) =
                small_shuffle_table(k.set_size, shuffle_content::slots);
        if (digit_scramble && vectorized() && reference_.column_base[c] != 0) {
            const uint32_t base = reference_.column_base[c];
            k.radix = make_divisor(base);
            k.scramble_digits = reference::affine_scramble_digits(base);
            for (uint32_t n = spp - 1; base != 2 && n != 0; n /= base)
                ++k.sample_digits;
            k.folded = sampler.folded ? 1 : 0;
        }
        columns_.push_back(k);
    }
    kernel_.sampler = kernel_sampler_of(sampler);
    kernel_.seed_key = reference_.seed_key;
    kernel_.spp = spp;
    kernel_.randomized = film.randomize != randomize_mode::none ? 1 : 0;
    kernel_.shuffled =
        film.randomize != randomize_mode::none && film.randomize != randomize_mode::scramble ? 1
                                                                                             : 0;
    kernel_.fast_owen = film.randomize == randomize_mode::fast_owen ? 1 : 0;
    kernel_.shuffle_image = film.randomize == randomize_mode::shuffle_all ? 1 : 0;
    if (sobol_family) { // the default is the fast Owen scramble; there is no shuffle
        kernel_.fast_owen = reference_.scramble == sobol_scramble::fast_owen ? 1 : 0;
        kernel_.shuffled = 0;
    }
    kernel_.width = film.width;
    kernel_.height = film.height;
    kernel_.extent_bits = reference_.extent_bits;
    if (!vectorized()) { // the reference needs none of the tables
        tables_.clear();
        shared_.clear();
    }
    kernel_.jitter = film.jitter ? 1 : 0;
    kernel_.digit_scramble = digit_scramble ? 1 : 0;
    kernel_.column_count = static_cast<uint32_t>(columns_.size());
    kernel_.columns = columns_.data();
}

} // namespace strata

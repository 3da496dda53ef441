// SPDX-License-Identifier: MIT
// zsobol: per column its scramble seed and digit key; the kernels keep the whole Morton index in
// 32 bits.
#include "samplers/kernel_builder.hpp"
#include "samplers/zsobol/family.hpp"

#include "reference/hash.hpp"
#include "reference/purposes.hpp"
#include "reference/sobol_samplers.hpp"

#include <algorithm>
#include <vector>

namespace strata::samplers::zsobol {

namespace {

/// The most pixel digits whose key chain is tabulated: 4^7 entries of two words (128 KiB) per
/// table, which stays in L2 while the walks read it, and takes about 22 000 hashes to build.
/// (Measured for ray batches: 8 digits made coherent rays 7 % faster and scattered rays 17 %
/// slower, their tables of 512 KiB each reaching past L2.)
constexpr uint32_t max_top_digits = 7;

/// The key chain of the reference (zsobol_index) through `digits` top digits, for every top
/// pixel (tx, ty) < 2^digits, at index (ty << digits) | tx: the key below them and their
/// permuted digits, in the form the kernels go on with (kernels::zsobol::column::top_chain).
/// Depth first, so every prefix is hashed once.
struct top_chain {
    uint32_t digits;
    std::vector<uint32_t> pairs; ///< Two words per top pixel: one read for both

    top_chain(uint32_t digit_key, uint32_t d) : digits(d), pairs(size_t{2} << (2 * d)) {
        visit(0, digit_key, 0, 0, 0);
    }
    void visit(uint32_t level, uint32_t key, uint32_t permuted, uint32_t tx, uint32_t ty) {
        if (level == digits) {
            pairs[2 * ((ty << digits) | tx)] = key ^ (key >> 16);
            pairs[2 * ((ty << digits) | tx) + 1] =
                (permuted << 8) | (reference::digit_permutation_choice(key) << 2);
            return;
        }
        for (uint32_t digit = 0; digit < 4; ++digit)
            visit(level + 1, reference::absorb(key, digit),
                  (permuted << 2) | reference::permute_digit(key, digit), (tx << 1) | (digit & 1),
                  (ty << 1) | (digit >> 1));
    }
};

} // namespace

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p) {
    std::vector<kernels::zsobol::column> columns;
    uint32_t tabulated_digits = 0;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const column& col = builder.columns()[c].col;
        kernels::zsobol::column k{builder.shape_of(c)};
        k.scramble_seed = reference::sobol_scramble_seed(film.seed_key, col);
        k.digit_key = reference::absorb(reference::sobol_dimension_key(film.seed_key, col),
                                        reference::purpose_zsobol_digits);
        k.sample_bits = reference::sobol_slot(film.layout.spp, col, 0).bits;
        if (2 * p.extent_bits + k.sample_bits > 32)
            builder.run_reference("zsobol's Morton index needs more than the kernel's 32 bits");
        const uint32_t digits = std::min(p.extent_bits, max_top_digits);
        if (film.film.randomize != randomize_mode::none && digits != 0) {
            if (!columns.empty() && columns.back().digit_key == k.digit_key) { // a 2D pair
                k.top_chain = columns.back().top_chain;
                k.top_digits = digits;
            } else if (builder.room_for(uint64_t{2} << (2 * digits))) {
                k.top_chain = builder.store(top_chain(k.digit_key, digits).pairs);
                k.top_digits = digits;
            }
            if (k.top_digits != 0) tabulated_digits = digits;
        }
        columns.push_back(k);
    }
    builder.publish(kernels::zsobol::film{builder.film_shape(), p.extent_bits, tabulated_digits},
                    std::move(columns));
}

} // namespace strata::samplers::zsobol

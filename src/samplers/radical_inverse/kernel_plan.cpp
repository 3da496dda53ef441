// SPDX-License-Identifier: MIT
// The halton family: the unrotated pattern, which every pixel shares, evaluated once per film by
// the reference itself (the kernels add each pixel's rotation), and the digit scramble's
// constants per column.
#include "samplers/kernel_builder.hpp"
#include "samplers/radical_inverse/family.hpp"

#include "divisor.hpp"
#include "reference/affine_digit_scramble.hpp"

namespace strata::samplers::radical_inverse {

void family::prepare_kernel(kernel_builder& builder, const film_basics& film, const plan& p) {
    const uint32_t spp = film.layout.spp;
    const bool digit_scramble = digit_scrambled(film.film.randomize);
    // The kernels' digit steps need b^2 + b < 2^32.
    if (digit_scramble)
        for (const placed_column& placed : builder.columns())
            if (base_of(p, placed.position) >= 65536)
                builder.run_reference(
                    "the digit scramble in a base >= 65536 (positions past 6542)");
    // spp entries per column.
    if (uint64_t{spp} * builder.columns().size() > kernel_builder::max_table_entries)
        builder.run_reference("its kernel tables would pass 64 MiB (max_table_entries)");
    film_basics raw_film = film;
    raw_film.film.randomize = randomize_mode::none;
    std::vector<kernels::radical_inverse::column> columns;
    for (uint32_t c = 0; c < builder.columns().size(); ++c) {
        const auto& [col, position] = builder.columns()[c];
        kernels::radical_inverse::column k{builder.shape_of(c)};
        if (builder.room_for(spp)) {
            std::vector<uint32_t> raw(spp);
            for (uint32_t s = 0; s < spp; ++s)
                raw[s] = value(raw_film, p, 0, 0, s, col, position);
            k.raw = builder.store(std::move(raw));
        }
        const uint32_t base = base_of(p, position);
        if (digit_scramble && builder.vectorized() && base != 0) {
            k.radix = make_divisor(base);
            k.scramble_digits = reference::affine_scramble_digits(base);
            for (uint32_t n = spp - 1; base != 2 && n != 0; n /= base)
                ++k.sample_digits;
            k.folded = p.folded ? 1 : 0;
        }
        columns.push_back(k);
    }
    builder.publish(kernels::radical_inverse::film{builder.film_shape()}, std::move(columns));
}

} // namespace strata::samplers::radical_inverse

// SPDX-License-Identifier: MIT
// zsobol, the specification.
#include "samplers/zsobol/family.hpp"

#include "reference/hash.hpp"
#include "reference/purposes.hpp"
#include "reference/sobol.hpp"

namespace strata::samplers::zsobol {

family::plan family::make_plan(const film_basics& film) {
    return {reference::extent_bits_of(film.film),
            reference::sobol_scramble_of(film.film.randomize)};
}

/// Sobol' dimensions 0 and 1 (the (0,2)-sequence) at the dimension's permuted Morton index, 1D
/// dimensions and x from dimension 0, y from dimension 1, as zero-two.
uint32_t family::value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t) noexcept {
    using namespace reference;
    const sobol_sample_slot slot = sobol_slot(film.layout.spp, col, sample);
    const uint32_t digit_key =
        absorb(sobol_dimension_key(film.seed_key, col), purpose_zsobol_digits);
    const uint64_t index = zsobol_index(digit_key, p.extent_bits, px, py, slot.f, slot.bits,
                                        film.film.randomize != randomize_mode::none);
    const uint32_t dim = (is_two_d(col) && col.component == 1) ? 1 : 0;
    return scrambled_value(sobol_unscrambled(index, dim), p.scramble,
                           sobol_scramble_seed(film.seed_key, col));
}

} // namespace strata::samplers::zsobol

// SPDX-License-Identifier: MIT
// sobol, the specification.
#include "samplers/sobol/family.hpp"

#include "reference/sobol.hpp"

namespace strata::samplers::sobol {

family::plan family::make_plan(const film_basics& film) {
    plan p;
    p.extent_bits = reference::extent_bits_of(film.film);
    p.grid = reference::sobol_pixel_grid(p.extent_bits);
    p.scramble = reference::sobol_scramble_of(film.film.randomize);
    return p;
}

/// One global sequence; image columns keep only the offset inside the pixel (the bits below the
/// pixel's m), which the scramble then fills: a nested scramble of those bits alone keeps every
/// pixel's samples in the pixel and every aligned block of pixels a net.
uint32_t family::value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t) noexcept {
    using namespace reference;
    const sobol_sample_slot slot = sobol_slot(film.layout.spp, col, sample);
    uint32_t v = sobol_unscrambled(p.grid.index(px, py, slot.f), sobol_dimension_of(col));
    if (col.kind == dimension_kind::image) v <<= p.extent_bits;
    return scrambled_value(v, p.scramble, sobol_scramble_seed(film.seed_key, col));
}

} // namespace strata::samplers::sobol

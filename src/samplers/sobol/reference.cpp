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
///
/// A blue-noise film gives each pixel its own Sobol' sequence instead (Heitz et al. 2019, "A
/// low-discrepancy sampler that distributes Monte Carlo errors as a blue noise in screen
/// space"): sample s ^ rank of the dimension, scrambled by its table key, the image's first two
/// dimensions a (0,2)-sequence inside the pixel.
///
/// Path draws (dimensions past the camera's) of a scrambled film are padded instead (pbrt-v4's
/// PaddedSobolSampler): each draw its own (0,2)-sequence per pixel, the pixel's samples
/// nested-shuffled by the draw's dimension key and each component scrambled by its own hash of
/// it, as zero-two's Owen path draws (so the two families' fast-owen draws are equal).  The
/// global sequence's points of one pixel are a sub-sequence of stride 4^m, whose projections on
/// a pair of deep dimensions are nets of large t, worse than independent samples there
/// (docs/samplers.md has the figures).  A padded draw is a scrambled (0,m,2)-net in every pixel,
/// so its variance is at most about that of independent samples (Owen 1997) and every prefix of
/// 2^j samples is a net.  `none` keeps the global sequence, the raw pattern, and `global` the
/// scrambled global sequence (pbrt-v4's SobolSampler at every dimension).
uint32_t family::value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t) noexcept {
    using namespace reference;
    const bool path = col.kind == dimension_kind::path_1d || col.kind == dimension_kind::path_2d;
    if (path && film.blue_noise == nullptr && p.scramble != sobol_scramble::none &&
        film.film.randomize != randomize_mode::global) {
        const uint32_t dim_key = dimension_key(pixel_key(film, px, py), col);
        const bool second = is_two_d(col) && col.component == 1;
        return scrambled_value(
            padded_point(nested_shuffle(sample, film.layout.spp, dim_key), second), p.scramble,
            padded_scramble_seed(dim_key, second));
    }
    if (film.blue_noise != nullptr) {
        const auto [key, rank] = randomization_of(film, px, py, col);
        const uint64_t f = sobol_slot(film.layout.spp, col, sample ^ rank).f;
        const uint32_t component = is_two_d(col) ? col.component : 0;
        return scrambled_value(sobol_unscrambled(f, sobol_dimension_of(col)), p.scramble,
                               key * kernels::sobol::blue_noise_seed_multiplier[component]);
    }
    const sobol_sample_slot slot = sobol_slot(film.layout.spp, col, sample);
    uint32_t v = sobol_unscrambled(p.grid.index(px, py, slot.f), sobol_dimension_of(col));
    if (col.kind == dimension_kind::image) v <<= p.extent_bits;
    return scrambled_value(v, p.scramble, sobol_scramble_seed(film.seed_key, col));
}

} // namespace strata::samplers::sobol

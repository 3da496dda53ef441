// SPDX-License-Identifier: MIT
// zero-two, the specification.
#include "samplers/zero_two/family.hpp"

#include "reference/hash.hpp"
#include "reference/purposes.hpp"
#include "reference/small_shuffle.hpp"
#include "reference/sobol.hpp"

#include "strata/sequences.hpp"

namespace strata::samplers::zero_two {

namespace {

/// The sequence point a slot uses.  pbrt-v2's two-level shuffle: the pixel's n * N points form N
/// aligned blocks of n; the sample picks a block, the element a point inside it.
uint32_t sequence_index(uint32_t dim_key, uint32_t spp, uint32_t n, uint32_t sample,
                        uint32_t element, bool shuffled) {
    using namespace reference;
    if (!shuffled) return sample * n + element;
    const uint32_t block = shuffle(sample, spp, absorb(dim_key, purpose_shuffle));
    const uint32_t within =
        n > 1 ? shuffle(element, n, absorb(absorb(dim_key, purpose_shuffle_block), block)) : 0u;
    return block * n + within;
}

} // namespace

/// The randomizations: the per-(pixel, dimension, component) key scrambles each point, by an XOR
/// (Kollig and Keller 2002) or by Owen's nested uniform scrambling (fast: the hash of Laine and
/// Karras 2011; full: one hash per bit), all of which keep every (0,m,2)-net a net; every mode but
/// "scramble" also shuffles the samples of every dimension but the image ("shuffle-all": the
/// image too), which decorrelates the dimensions.
uint32_t family::value(const film_basics& film, const plan&, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t) noexcept {
    using namespace reference;
    const randomize_mode mode = film.film.randomize;
    const uint32_t dim_key = dimension_key(pixel_key(film, px, py), col);
    const bool scrambled = mode != randomize_mode::none;
    // The image stays in sequence order unless every dimension is shuffled (pbrt-v2): shuffling
    // the others against it decorrelates them just as well, and keeps every prefix of 2^j image
    // samples a (0,j,2)-net.
    const bool shuffled =
        scrambled && mode != randomize_mode::scramble &&
        (col.kind != dimension_kind::image || mode == randomize_mode::shuffle_all);
    const bool path = col.kind == dimension_kind::path_1d || col.kind == dimension_kind::path_2d;
    // A path draw (pbrt-v4's padding: each draw its own shuffled, scrambled (0,2) pattern) takes
    // the nested shuffle, which keeps every prefix of 2^j samples a net and needs no table, and
    // derives its shuffle and XOR x scramble from the one dimension key: a ray batch pays one
    // hash per 1D draw instead of two; Owen scrambles take a hash of their own
    // (kernels/samplers/zero_two/plan.hpp says why).
    const uint32_t index =
        !path ? sequence_index(dim_key, film.layout.spp, col.array_size, sample, col.element,
                               shuffled)
              : (shuffled ? nested_shuffle(sample, film.layout.spp, dim_key) : sample);
    const bool owen_scrambled = mode == randomize_mode::fast_owen || mode == randomize_mode::owen;
    const bool second = is_two_d(col) && col.component == 1;
    const uint32_t key = !scrambled ? 0u
                         : path && !second && !owen_scrambled
                             ? dim_key * kernels::zero_two::path_scramble_x_multiplier
                             : padded_scramble_seed(dim_key, second);
    const uint32_t point = padded_point(index, second);
    switch (mode) {
    case randomize_mode::fast_owen:
        return fast_owen{key}(point);
    case randomize_mode::owen:
        return owen{key}(point);
    default:
        return point ^ key;
    }
}

} // namespace strata::samplers::zero_two

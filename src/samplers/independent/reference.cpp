// SPDX-License-Identifier: MIT
// random, the specification: one hash chain per value.
#include "samplers/independent/family.hpp"

#include "reference/hash.hpp"
#include "reference/purposes.hpp"

namespace strata::samplers::independent {

uint32_t family::value(const film_basics& film, const plan&, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t) noexcept {
    using namespace reference;
    // A path draw: one hash for its key, one for the value (kernels/samplers/independent/plan.hpp).
    if (col.kind == dimension_kind::path_1d || col.kind == dimension_kind::path_2d)
        return absorb(absorb(pixel_key(film, px, py),
                             kernels::independent::path_word(col.dimension_id, col.component)),
                      sample);
    const uint32_t dim_key = dimension_key(pixel_key(film, px, py), col);
    return absorb(absorb(absorb(dim_key, purpose_random + col.component), sample), col.element);
}

} // namespace strata::samplers::independent

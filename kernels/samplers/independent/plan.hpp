// SPDX-License-Identifier: MIT
// random: what its kernel body reads (plain data, shared with src/samplers/independent/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::independent {

struct film : film_shape {};
struct column : column_shape {};

/// The word a path draw's key absorbs into the pixel key: 2 dimension_id + component, which lies
/// above every dimension identity (< 2^21), so it never meets another column's dimension key.
/// One hash then gives the draw's key and one more its value: a ray batch pays two hashes per
/// value, as the film walk does, instead of four.
constexpr uint32_t path_word(uint32_t dimension_id, uint32_t component) noexcept {
    return 2 * dimension_id + component;
}

/// The one mode: independent hashed values.
struct hashed {
    static constexpr uint32_t modes = randomize_bit(randomize_mode::standard);
};
using policies = type_list<hashed>;

} // namespace strata::kernels::independent

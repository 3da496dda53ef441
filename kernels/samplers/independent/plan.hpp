// SPDX-License-Identifier: MIT
// random: what its kernel body reads (plain data, shared with src/samplers/independent/).
#pragma once

#include "kernels/kernel_plan.hpp"
#include "type_list.hpp"

#include "strata/sampler.hpp"

namespace strata::kernels::independent {

struct film : film_shape {};
struct column : column_shape {};

/// The one mode: independent hashed values.
struct hashed {
    static constexpr uint32_t modes = randomize_bit(randomize_mode::standard);
};
using policies = type_list<hashed>;

} // namespace strata::kernels::independent

// SPDX-License-Identifier: MIT
// The radical-inverse family without the API boundary's checks, for the reference's inner loops
// (pixel samplers, batch fallbacks), whose specs were validated once when the film or batch was
// set up.  Same values as the public functions in strata/sequences.hpp.
#pragma once

#include "strata/sequences.hpp"

#include <cstdint>

namespace strata::reference {

/// The i-th prime, past the public table: the halton family's draws give position j the j-th
/// prime up to the draws' bound (2^16 positions; the 65536th prime is 821641).
/// @pre i < prime_at_count.
uint32_t prime_at(uint32_t i) noexcept;
/// The primes prime_at() holds: all 82025 below 2^20.
inline constexpr uint32_t prime_at_count = 82025;

/// The API boundary of the radical-inverse family: the functions below trust their spec.
/// @throws std::invalid_argument unless spec.base is a table prime and the enums are valid.
void check_spec(const radical_inverse_spec& spec);

/// strata::radical_inverse_fixed32. @pre is_table_prime(spec.base), valid enums.
uint32_t radical_inverse_fixed32(const radical_inverse_spec& spec, uint64_t index) noexcept;
/// strata::radical_inverse_fixed64. @pre as above.
uint64_t radical_inverse_fixed64(const radical_inverse_spec& spec, uint64_t index) noexcept;
/// strata::hammersley_first_fixed32. @pre i < n.
uint32_t hammersley_first_fixed32(uint64_t i, uint64_t n) noexcept;

} // namespace strata::reference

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

/// The key of a spec's digit randomization (0 for digit_scramble::none): seed and base hashed,
/// so that every base of one seed is randomized independently.
uint32_t digit_key(const radical_inverse_spec& spec) noexcept;

/// Digit k of the fraction from digit k of the index (0 past the index's top digit): the fold
/// (Zaremba: + k mod b), then the randomization keyed by `key` = digit_key(spec).  For each k a
/// bijection of {0, .., b - 1}, which is what lets a batch tabulate it.
/// @pre is_table_prime(spec.base), valid enums.
uint32_t fraction_digit(const radical_inverse_spec& spec, uint32_t key, uint32_t k,
                        uint32_t index_digit) noexcept;

/// strata::radical_inverse_fixed32. @pre is_table_prime(spec.base), valid enums.
uint32_t radical_inverse_fixed32(const radical_inverse_spec& spec, uint64_t index) noexcept;
/// strata::radical_inverse_fixed64. @pre as above.
uint64_t radical_inverse_fixed64(const radical_inverse_spec& spec, uint64_t index) noexcept;
/// strata::hammersley_first_fixed32. @pre i < n.
uint32_t hammersley_first_fixed32(uint64_t i, uint64_t n) noexcept;

} // namespace strata::reference

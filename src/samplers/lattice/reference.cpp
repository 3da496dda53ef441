// SPDX-License-Identifier: MIT
// lattice, the specification.
#include "samplers/lattice/family.hpp"

#include "reference/sobol.hpp"

namespace strata::samplers::lattice {

/// Point i of a pixel's dimension is the lattice point frac(phi(j) g), phi the base-2 radical
/// inverse, in 32-bit fixed point: reverse_bits(j) * g mod 2^32, then shifted by the dimension's
/// key mod 2^32 (the toroidal shift).  For N = 2^k, reverse_bits(j) over j < N is m 2^(32-k) for
/// every m < N, so the first N points are exactly the rank-1 lattice {m g / N} shifted.
///
/// j is i itself for the image; for every other dimension the reversed index goes through the
/// Laine-Karras hash of the fast Owen scramble (keyed by the dimension key), as OpenQMC
/// shuffles its lattice per domain, so that the dimensions of one sample are not the same
/// lattice point under different shifts.  The hash's low bits depend only on the low bits of its
/// input, so the reversed indices of an aligned block of 2^k samples, which share their low
/// 32 - k bits, keep sharing them and cover all 2^k values of their top k bits: every aligned
/// block of 2^k samples is still the lattice of N = 2^k points, shifted.  An array's index is
/// sample * n + element, so one sample's n elements are an aligned block too.
///
/// A blue-noise film takes the key and rank from its table (randomization_of); the rank is XORed
/// into the sample, which keeps every aligned block of samples an aligned block.
uint32_t family::value(const film_basics& film, const plan&, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t) noexcept {
    using namespace reference;
    const uint32_t g = kernels::lattice::generator[is_two_d(col) ? col.component : 0];
    if (film.film.randomize == randomize_mode::none)
        return reverse_bits32(sample * col.array_size + col.element) * g;
    const auto [key, rank] = randomization_of(film, px, py, col);
    const uint32_t index = (sample ^ rank) * col.array_size + col.element;
    const uint32_t point = col.kind == dimension_kind::image
                               ? reverse_bits32(index)
                               : reverse_bits32(fast_owen{key}(index)); // the hash, reversed
    return point * g + key * kernels::lattice::shift_multiplier[col.component];
}

} // namespace strata::samplers::lattice

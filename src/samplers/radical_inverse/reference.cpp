// SPDX-License-Identifier: MIT
// The halton family, the specification.
#include "samplers/radical_inverse/family.hpp"

#include "reference/affine_digit_scramble.hpp"
#include "reference/hash.hpp"
#include "reference/purposes.hpp"
#include "reference/radical_inverse.hpp"

#include "strata/sequences.hpp"

#include <stdexcept>
#include <string>

namespace strata::samplers::radical_inverse {

namespace {

/// The base of position j: Hammersley's column 0 is s / N (base 0), then the primes in order.
/// @pre j <= max_draw_dimension (check_layout keeps a film's columns within prime_count()).
uint32_t base_at(bool hammersley, uint32_t j) noexcept {
    return hammersley && j == 0 ? 0 : reference::prime_at(hammersley ? j - 1 : j);
}

bool is_hammersley(sampler_kind kind) {
    return kind == sampler_kind::hammersley || kind == sampler_kind::hammersley_zaremba;
}

} // namespace

void family::check_layout(const sampler_traits& row, const film_config&,
                          const sample_layout& layout) {
    const uint64_t primes_needed = layout.columns.size() - (is_hammersley(row.kind) ? 1 : 0);
    if (primes_needed > prime_count())
        throw std::invalid_argument(
            std::string(row.name) + " supports at most " + std::to_string(prime_count()) +
            " prime-based columns, the request needs " + std::to_string(primes_needed));
}

family::plan family::make_plan(const film_basics& film) {
    // Column j gets the j-th prime (Hammersley: column 0 is s / N, then the primes).
    plan p;
    const sampler_kind kind = film.film.sampler;
    p.hammersley = is_hammersley(kind);
    p.folded = kind == sampler_kind::halton_zaremba || kind == sampler_kind::hammersley_zaremba;
    const size_t columns = film.layout.columns.size();
    p.column_base.resize(columns);
    for (size_t j = 0; j < columns; ++j)
        p.column_base[j] = base_at(p.hammersley, static_cast<uint32_t>(j));
    return p;
}

uint32_t family::base_of(const plan& p, uint32_t position) noexcept {
    return position < p.column_base.size() ? p.column_base[position]
                                           : base_at(p.hammersley, position);
}

uint32_t family::value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t position) noexcept {
    using namespace reference;
    (void)col; // the family keys columns by position alone
    // A film's columns have their bases in the plan; a draw's position may lie past them.
    const uint32_t base = base_of(p, position);
    const digit_fold fold = p.folded ? digit_fold::zaremba : digit_fold::none;
    const randomize_mode mode = film.film.randomize;
    const uint32_t pixel = pixel_key(film, px, py);
    if (base != 0 && mode == randomize_mode::standard)
        return offset_digits_scrambled_fixed32(base, digit_scramble_key(pixel, position), sample);
    if (base != 0 && digit_scrambled(mode)) {
        // Random digit permutations keep the radical inverse's stratification of every b^k
        // prefix, unlike the rotation, which only shifts it; affine ones give the same variance
        // at a SIMD lane's cost (affine_digit_scramble.hpp says why).  In a base b above spp a
        // pixel's first digits are then a uniform random spp-subset of the b strata in each
        // column, drawn without replacement and independently per column, whose variance is at
        // most independent sampling's; the rotation keeps the line s / b, shifted.
        return affine_scrambled_fixed32(base, fold, digit_scramble_key(pixel, position), sample);
    }
    const uint32_t raw =
        base == 0
            ? reference::hammersley_first_fixed32(sample, film.layout.spp)
            : reference::radical_inverse_fixed32({base, fold, digit_scramble::none, 0}, sample);
    if (mode == randomize_mode::none) return raw;
    // Cranley-Patterson rotation (Cranley and Patterson 1976) modulo 1 in fixed point: each pixel
    // gets a shifted copy of the same point set, which keeps its discrepancy within a factor 2^d
    // and costs one add per value.  Columns are keyed by position because the family packs the
    // lowest primes onto the columns present.
    return raw + absorb(absorb(pixel, purpose_rotation), position);
}

} // namespace strata::samplers::radical_inverse

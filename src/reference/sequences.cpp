// SPDX-License-Identifier: MIT
// Scalar reference definitions of the low-discrepancy sequences (the specification).
#include "strata/sequences.hpp"

#include "exact_fraction.hpp"
#include "hash.hpp"
#include "radical_inverse.hpp"
#include "sobol.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata {

uint32_t reverse_bits32(uint32_t v) noexcept {
    // Swap halves, bytes, nibbles, bit pairs and bits: five mask-and-shift steps.
    v = (v << 16) | (v >> 16);
    v = ((v & 0x00ff00ffu) << 8) | ((v & 0xff00ff00u) >> 8);
    v = ((v & 0x0f0f0f0fu) << 4) | ((v & 0xf0f0f0f0u) >> 4);
    v = ((v & 0x33333333u) << 2) | ((v & 0xccccccccu) >> 2);
    v = ((v & 0x55555555u) << 1) | ((v & 0xaaaaaaaau) >> 1);
    return v;
}

uint64_t reverse_bits64(uint64_t v) noexcept {
    return (static_cast<uint64_t>(reverse_bits32(static_cast<uint32_t>(v))) << 32) |
           reverse_bits32(static_cast<uint32_t>(v >> 32));
}

uint32_t van_der_corput32(uint32_t index, uint32_t scramble) noexcept {
    return reverse_bits32(index) ^ scramble;
}

uint64_t van_der_corput64(uint64_t index, uint32_t scramble) noexcept {
    return reverse_bits64(index) ^ (static_cast<uint64_t>(scramble) << 32);
}

uint32_t sobol2_32(uint32_t index, uint32_t scramble) noexcept {
    uint32_t column = 0x80000000u, result = scramble;
    for (; index != 0; index >>= 1, column ^= column >> 1)
        if (index & 1u) result ^= column;
    return result;
}

uint64_t sobol2_64(uint64_t index, uint32_t scramble) noexcept {
    uint64_t column = uint64_t{1} << 63, result = static_cast<uint64_t>(scramble) << 32;
    for (; index != 0; index >>= 1, column ^= column >> 1)
        if (index & 1u) result ^= column;
    return result;
}

uint32_t sobol32(uint64_t index, uint32_t dimension, sobol_scramble scramble, uint32_t seed) {
    if (dimension >= sobol_dimensions)
        throw std::invalid_argument("Sobol' dimension must be in [0, 1023], got " +
                                    std::to_string(dimension));
    if (index >= sobol_index_limit)
        throw std::invalid_argument("Sobol' index must be below 2^52, got " +
                                    std::to_string(index));
    if (static_cast<uint32_t>(scramble) > static_cast<uint32_t>(sobol_scramble::owen))
        throw std::invalid_argument("sobol_scramble must be none, xor_shift, fast_owen or owen");
    return reference::sobol_scrambled(index, dimension, scramble, seed);
}

namespace reference {

uint32_t scrambled_value(uint32_t v, sobol_scramble scramble, uint32_t seed) noexcept {
    switch (scramble) {
    case sobol_scramble::xor_shift:
        return xor_shift{seed}(v);
    case sobol_scramble::fast_owen:
        return fast_owen{seed}(v);
    case sobol_scramble::owen:
        return owen{seed}(v);
    default:
        return unscrambled{}(v);
    }
}

uint32_t sobol_scrambled(uint64_t index, uint32_t dim, sobol_scramble scramble,
                         uint32_t seed) noexcept {
    return scrambled_value(sobol_unscrambled(index, dim), scramble, seed);
}

} // namespace reference

uint32_t xor_scramble(uint64_t seed, uint32_t dimension) noexcept {
    return reference::absorb(reference::seed_key(seed), dimension + 1);
}

namespace {

/// Every prime below `limit` (the sieve of Eratosthenes).
std::vector<uint32_t> primes_below(uint32_t limit) {
    std::vector<bool> composite(limit, false);
    std::vector<uint32_t> primes;
    for (uint32_t n = 2; n < limit; ++n) {
        if (composite[n]) continue;
        primes.push_back(n);
        for (uint64_t m = uint64_t{n} * n; m < limit; m += n)
            composite[m] = true;
    }
    return primes;
}

/// The public table: every prime below 131072.
const std::vector<uint32_t>& prime_table() {
    static const std::vector<uint32_t> table = primes_below(131072);
    return table;
}

/// Every prime below 2^20, for the halton family's draws past the public table
/// (reference::prime_at).  Sieved on first use only: a film never needs it, and the sieve costs
/// about 30 million instructions.
const std::vector<uint32_t>& draw_prime_table() {
    static const std::vector<uint32_t> table = primes_below(1u << 20);
    return table;
}

/// The digits e_k of a radical-inverse-family fraction, for one (spec, index).
class fraction_digits {
  public:
    fraction_digits(const radical_inverse_spec& spec, uint64_t index)
        : spec_(spec), key_(reference::digit_key(spec)) {
        for (uint64_t n = index; n != 0; n /= spec.base)
            index_digits_[count_++] = static_cast<uint32_t>(n % spec.base);
    }

    /// Digits at positions >= known() are zero unless infinite().
    uint32_t known() const noexcept { return count_; }
    bool infinite() const noexcept {
        return spec_.fold == digit_fold::zaremba || spec_.scramble != digit_scramble::none;
    }

    uint32_t operator()(uint32_t k) const noexcept {
        return reference::fraction_digit(spec_, key_, k, k < count_ ? index_digits_[k] : 0u);
    }

  private:
    radical_inverse_spec spec_;
    uint32_t index_digits_[64] = {};
    uint32_t count_ = 0;
    uint32_t key_ = 0;
};

} // namespace

uint32_t prime_count() noexcept {
    return static_cast<uint32_t>(prime_table().size());
}

uint32_t prime(uint32_t i) {
    if (i >= prime_count())
        throw std::out_of_range("prime index must be in [0, " + std::to_string(prime_count() - 1) +
                                "], got " + std::to_string(i));
    return prime_table()[i];
}

bool is_table_prime(uint32_t b) noexcept {
    const std::vector<uint32_t>& table = prime_table();
    return std::binary_search(table.begin(), table.end(), b);
}

namespace reference {

uint32_t digit_key(const radical_inverse_spec& spec) noexcept {
    if (spec.scramble == digit_scramble::none) return 0;
    return absorb(seed_key(spec.seed), spec.base);
}

uint32_t fraction_digit(const radical_inverse_spec& spec, uint32_t key, uint32_t k,
                        uint32_t index_digit) noexcept {
    const uint32_t b = spec.base;
    uint32_t e = index_digit;
    if (spec.fold == digit_fold::zaremba) e = static_cast<uint32_t>((e + uint64_t{k}) % b);
    switch (spec.scramble) {
    case digit_scramble::none:
        break;
    case digit_scramble::shift:
        e = static_cast<uint32_t>((e + uint64_t{reduce(absorb(key, k), b)}) % b);
        break;
    case digit_scramble::permutation:
        e = permute(e, b, absorb(key ^ 0x9c4f0e6du, k));
        break;
    }
    return e;
}

uint32_t prime_at(uint32_t i) noexcept {
    return i < prime_table().size() ? prime_table()[i] : draw_prime_table()[i];
}

void check_spec(const radical_inverse_spec& spec) {
    if (!is_table_prime(spec.base))
        throw std::invalid_argument("radical inverse base must be a prime below 131072, got " +
                                    std::to_string(spec.base));
    if (spec.fold != digit_fold::none && spec.fold != digit_fold::zaremba)
        throw std::invalid_argument("radical inverse fold must be digit_fold::none or zaremba");
    if (spec.scramble != digit_scramble::none && spec.scramble != digit_scramble::shift &&
        spec.scramble != digit_scramble::permutation)
        throw std::invalid_argument(
            "radical inverse scramble must be digit_scramble::none, shift or permutation");
}

} // namespace reference

namespace {

void check_fraction(uint64_t i, uint64_t n) {
    if (i >= n)
        throw std::invalid_argument("hammersley_first needs i < n, got i = " + std::to_string(i) +
                                    ", n = " + std::to_string(n));
}

} // namespace

namespace reference {

uint32_t radical_inverse_fixed32(const radical_inverse_spec& spec, uint64_t index) noexcept {
    const fraction_digits digits(spec, index);
    return reference::fraction_floor(spec.base, digits, digits.known(), digits.infinite(), 1)[0];
}

uint64_t radical_inverse_fixed64(const radical_inverse_spec& spec, uint64_t index) noexcept {
    const fraction_digits digits(spec, index);
    const auto w =
        reference::fraction_floor(spec.base, digits, digits.known(), digits.infinite(), 2);
    return (static_cast<uint64_t>(w[0]) << 32) | w[1];
}

uint32_t hammersley_first_fixed32(uint64_t i, uint64_t n) noexcept {
    return static_cast<uint32_t>((static_cast<unsigned __int128>(i) << 32) / n);
}

} // namespace reference

uint32_t radical_inverse_fixed32(const radical_inverse_spec& spec, uint64_t index) {
    reference::check_spec(spec);
    return reference::radical_inverse_fixed32(spec, index);
}

uint64_t radical_inverse_fixed64(const radical_inverse_spec& spec, uint64_t index) {
    reference::check_spec(spec);
    return reference::radical_inverse_fixed64(spec, index);
}

float radical_inverse_float(const radical_inverse_spec& spec, uint64_t index) {
    reference::check_spec(spec);
    const fraction_digits digits(spec, index);
    const double v =
        reference::fraction_truncated(spec.base, digits, digits.known(), digits.infinite(), 24);
    // Below the smallest normal float the value is flushed to zero on purpose, so that the output
    // never depends on the FTZ/DAZ state (no strata sequence of a 64-bit index gets near it).
    return v < 0x1p-126 ? 0.0f : static_cast<float>(v);
}

double radical_inverse_double(const radical_inverse_spec& spec, uint64_t index) {
    reference::check_spec(spec);
    const fraction_digits digits(spec, index);
    return reference::fraction_truncated(spec.base, digits, digits.known(), digits.infinite(), 53);
}

uint32_t hammersley_first_fixed32(uint64_t i, uint64_t n) {
    check_fraction(i, n);
    return reference::hammersley_first_fixed32(i, n);
}

float hammersley_first_float(uint64_t i, uint64_t n) {
    check_fraction(i, n);
    if (i == 0) return 0.0f;
    // Long division of i / n, 64 bits at a time, until 24 significant bits are known.
    unsigned __int128 remainder = i;
    int exponent = 0;
    uint64_t bits = 0;
    while (bits < (uint64_t{1} << 23)) {
        remainder <<= 1;
        bits = (bits << 1) | (remainder >= n ? 1u : 0u);
        if (remainder >= n) remainder -= n;
        --exponent;
    }
    return std::ldexp(static_cast<float>(bits), exponent);
}

} // namespace strata

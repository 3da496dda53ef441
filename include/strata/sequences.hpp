// SPDX-License-Identifier: MIT
/// @file sequences.hpp
/// Low-discrepancy sequences as pure, integer-first functions of the point index.
///
/// These are the scalar reference definitions (the specification) of every sequence strata uses.
/// Each returns an unsigned fixed-point fraction (see convert.hpp) or, for the `*_float` and
/// `*_double` forms, the exact value rounded toward zero to the output precision.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace strata {

/// Reverse the order of the 32 bits of `value` (bit 0 becomes bit 31).
uint32_t reverse_bits32(uint32_t value) noexcept;

/// Reverse the order of the 64 bits of `value` (bit 0 becomes bit 63).
uint64_t reverse_bits64(uint64_t value) noexcept;

/// Van der Corput sequence (base-2 radical inverse) with a 32-bit XOR scramble.
/// @param [in] index Point index; only its low 32 bits can contribute.
/// @param [in] scramble XOR mask applied to the fraction (a random digital shift, Kollig and
///             Keller 2002); 0 gives the plain sequence.
/// @return reverse_bits32(index) ^ scramble, a fraction of 2^32.
uint32_t van_der_corput32(uint32_t index, uint32_t scramble = 0) noexcept;

/// Van der Corput at 64-bit precision: reverse_bits64(index) ^ (scramble << 32).
/// For index < 2^32 the top 32 bits equal van_der_corput32(index, scramble).
uint64_t van_der_corput64(uint64_t index, uint32_t scramble = 0) noexcept;

/// Second dimension of the Sobol' sequence, with a 32-bit XOR scramble.
///
/// Generator columns v_0 = 0x80000000, v_{k+1} = v_k ^ (v_k >> 1): the Pascal matrix mod 2.
/// Together with van_der_corput32 it forms the (0,2)-sequence in base 2 (Sobol' 1967); every
/// aligned block of 2^m consecutive points is a (0,m,2)-net, and the XOR scramble keeps that.
/// @return XOR of v_k over the set bits k of `index`, then ^ scramble.
uint32_t sobol2_32(uint32_t index, uint32_t scramble = 0) noexcept;

/// Sobol' second dimension at 64-bit precision (64 Pascal columns from v_0 = 2^63), scrambled by
/// (scramble << 32).  For index < 2^32 the top 32 bits equal sobol2_32(index, scramble); above
/// 2^32 the sequence continues as a (0,2)-sequence at 64-bit resolution.
uint64_t sobol2_64(uint64_t index, uint32_t scramble = 0) noexcept;

/// The 32-bit XOR scramble `strata points --scramble xor` gives coordinate `dimension` (0: the
/// van der Corput one, 1: Sobol's second) of vdc and sobol02 for `seed`: absorb(seed_key(seed),
/// dimension + 1) in the hash functions the README spells out ("Seeds and scrambles"), so that
/// the masks can be reproduced outside strata.
uint32_t xor_scramble(uint64_t seed, uint32_t dimension) noexcept;

/// Dimensions of strata's Sobol' sequence: the first 1024 of Joe and Kuo's new-joe-kuo-6.21201
/// (2008); dimension 0 is van der Corput, dimension 1 the second dimension of sobol2.
inline constexpr uint32_t sobol_dimensions = 1024;
/// Sobol' indices are below 2^52: the generator matrices have 52 columns (as pbrt-v4's).
inline constexpr uint64_t sobol_index_limit = uint64_t{1} << 52;

/// How a Sobol' dimension's 32-bit value is randomized by a 32-bit seed.  Bit for bit pbrt-v4's
/// randomizers of SobolSample.
enum class sobol_scramble {
    none,      ///< The deterministic sequence (pbrt-v4 NoRandomizer).
    xor_shift, ///< v ^ seed, a random digital shift (BinaryPermuteScrambler).
    fast_owen, ///< Hash-based nested uniform scrambling (FastOwenScrambler; Laine-Karras).
    owen,      ///< Full Owen scrambling, 31 hashes per value (OwenScrambler).
};

/// Dimension `dimension` of Sobol' point `index` as a 32-bit fraction, randomized by `scramble`
/// with `seed`.  Convert it with to_unit_float (which never returns 1.0).
/// @throws std::invalid_argument unless dimension < 1024, index < 2^52 and scramble is valid.
uint32_t sobol32(uint64_t index, uint32_t dimension, sobol_scramble scramble = sobol_scramble::none,
                 uint32_t seed = 0);

/// Number of primes in strata's table (all primes below 131072: 12251 of them).
uint32_t prime_count() noexcept;

/// The i-th prime, counting from zero: prime(0) = 2, prime(1) = 3, prime(1023) = 8161.
/// @throws std::out_of_range unless i < prime_count().
uint32_t prime(uint32_t i);

/// Whether `b` is one of the primes in strata's table (the bases the radical inverses take).
bool is_table_prime(uint32_t b) noexcept;

/// How the base-b digits of an index are turned into the digits of the fraction.
enum class digit_fold {
    none,    ///< Radical inverse: digit k of the fraction is digit k of the index.
    zaremba, ///< Folded radical inverse (Zaremba 1968): digit k is (d_k + k) mod b, for every
             ///< k >= 0, also beyond the index's top digit where d_k = 0.
};

/// Randomization applied to the digits after folding.
enum class digit_scramble {
    none,        ///< Deterministic sequence.
    shift,       ///< Random digital shift: digit k becomes (e_k + s_k) mod b with random s_k
                 ///< (for b = 2 this is an XOR with an infinite random bit string).
    permutation, ///< Random digit permutation: digit k becomes pi_k(e_k), an independent random
                 ///< permutation of {0..b-1} per digit position (Faure and Tezuka 2002 style).
};

/// A radical-inverse family member: base, folding and randomization.  Small value type.
struct radical_inverse_spec {
    uint32_t base = 2;                              ///< Prime base, 2 <= base < 131072.
    digit_fold fold = digit_fold::none;             ///< Plain or Zaremba-folded.
    digit_scramble scramble = digit_scramble::none; ///< Digit randomization.
    uint64_t seed = 0; ///< Seed of the randomization (ignored for none).
};

/// The radical inverse as a 32-bit fraction: floor(Phi(index) * 2^32), exact.
///
/// Folded and scrambled fractions have infinitely many non-zero digits (the permuted-zero tail of
/// pbrt-v2 #52, the fold's k mod b tail); they are included: the result is the exact floor of the
/// infinite sum, found by bounding the unevaluated tail (see src/reference/exact_fraction.hpp).
/// @throws std::invalid_argument unless spec.base is a table prime and the enums are valid.
uint32_t radical_inverse_fixed32(const radical_inverse_spec& spec, uint64_t index);

/// The radical inverse as a 64-bit fraction: floor(Phi(index) * 2^64), exact.
/// @throws std::invalid_argument unless spec.base is a table prime and the enums are valid.
uint64_t radical_inverse_fixed64(const radical_inverse_spec& spec, uint64_t index);

/// The radical inverse rounded toward zero to float precision (24 significant bits at every
/// magnitude, so within one ulp of the exact value and always < 1).
/// @throws std::invalid_argument unless spec.base is a table prime and the enums are valid.
float radical_inverse_float(const radical_inverse_spec& spec, uint64_t index);

/// The radical inverse rounded toward zero to double precision (53 significant bits).
/// @throws std::invalid_argument unless spec.base is a table prime and the enums are valid.
double radical_inverse_double(const radical_inverse_spec& spec, uint64_t index);

/// Hammersley's first coordinate, i / n as a 32-bit fraction: floor(i * 2^32 / n).
/// @throws std::invalid_argument unless i < n.
uint32_t hammersley_first_fixed32(uint64_t i, uint64_t n);

/// i / n rounded toward zero to float precision.  @throws std::invalid_argument unless i < n.
float hammersley_first_float(uint64_t i, uint64_t n);

/// A one-dimensional sequence for batch evaluation.
enum class sequence_kind {
    van_der_corput,   ///< van_der_corput32(index, scramble)
    sobol2,           ///< sobol2_32(index, scramble)
    radical_inverse,  ///< radical_inverse_fixed32(radical, index)
    hammersley_first, ///< hammersley_first_fixed32(index, total)
    sobol,            ///< sobol32(index, dimension, sobol_mode, sobol_seed)
};

/// What fill_sequence_fixed32 evaluates.  Small value type.
struct sequence_spec {
    sequence_kind kind = sequence_kind::van_der_corput; ///< Which sequence.
    uint32_t scramble = 0;                              ///< XOR mask (van der Corput, Sobol').
    radical_inverse_spec radical{};                     ///< Base, fold, scramble (radical inverse).
    uint64_t total = 0;                                 ///< N of i / N (hammersley_first).
    uint32_t dimension = 0;                             ///< Sobol' dimension, below 1024.
    sobol_scramble sobol_mode = sobol_scramble::none;   ///< Sobol' randomization.
    uint32_t sobol_seed = 0;                            ///< Its 32-bit seed.
};

/// Batch evaluation: out[i] = the 32-bit fraction of `spec` at index first + i, bit-identical to
/// the scalar functions above.  Runs on the dispatched ISA (see engine.hpp: list_isas) for van der
/// Corput, Sobol', Hammersley's i / N and (folded) radical inverses in bases below 65536 of indices
/// below 2^32, and the 1024-dimensional Sobol' (unscrambled, XOR or fast Owen) of indices below
/// 2^52; full Owen scrambling, larger bases or indices, and digit randomizations of large bases
/// in short batches (more than 4096 table entries, over a quarter of the batch) use the scalar
/// reference.
/// @param isa "auto" or an implementation name.
/// @throws std::invalid_argument when an index leaves the sequence's domain (van der Corput and
///         Sobol': first + count <= 2^32; hammersley_first: first + count <= total; sobol:
///         first + count <= 2^52, dimension < 1024; radical inverses: any 64-bit index, the last
///         one, first + count - 1, up to 2^64 - 1 included) or the base is not a prime below
///         131072.  An empty `out` is valid at any `first`.
void fill_sequence_fixed32(const sequence_spec& spec, uint64_t first, std::span<uint32_t> out,
                           std::string_view isa = "auto");

/// Batch evaluation at 64 bits: out[i] = radical_inverse_fixed64(spec.radical, first + i), bit
/// for bit, for spec.kind == sequence_kind::radical_inverse (what a double needs: 53 significant
/// bits).  Runs on the dispatched ISA for bases below 65536 of indices below 2^32, folded and
/// randomized ones included; other requests use the scalar reference.
/// @throws std::invalid_argument for another kind, a base that is not a prime below 131072, or
///         first + count - 1 past 2^64 - 1.
void fill_sequence_fixed64(const sequence_spec& spec, uint64_t first, std::span<uint64_t> out,
                           std::string_view isa = "auto");

} // namespace strata

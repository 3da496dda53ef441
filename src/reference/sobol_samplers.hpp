// SPDX-License-Identifier: MIT
// The specification of the two Sobol' pixel samplers: where a pixel's samples sit in the
// sequence (sobol: one global sequence over the film; zsobol: a digit-permuted Morton index).
#pragma once

#include "sobol.hpp"

#include "strata/sampler.hpp"
#include "strata/sequences.hpp"

#include <cstdint>

namespace strata::reference {

/// sobol: the global Sobol' index of the f-th sample of a pixel (pbrt-v4's SobolSampler).
///
/// Over a 2^m x 2^m grid of pixels, the points of Sobol' dimensions 0 and 1 with indices in
/// [f 4^m, (f + 1) 4^m) form a (0, 2m, 2)-net, so exactly one of them falls in each pixel: that
/// one is the pixel's sample f.  Its index is f 4^m plus 2m low bits: the low m are the pixel's x
/// reversed (dimension 0 is van der Corput), the next m solve an m x m linear system over GF(2)
/// for y (dimension 1's matrix restricted to those bits is invertible: that is the net property).
/// The solution is linear in (px, py, f), which the kernels use to tabulate it per film.
class sobol_pixel_grid {
  public:
    /// @pre m <= 20 (max_film_side).
    explicit sobol_pixel_grid(uint32_t m) noexcept;

    /// The index of sample f of pixel (px, py).  @pre px, py < 2^m, f < 2^(52 - 2m).
    uint64_t index(uint32_t px, uint32_t py, uint64_t f) const noexcept;

    /// log2 of the grid's side.
    uint32_t extent_bits() const noexcept { return m_; }

  private:
    uint32_t m_;
    /// Column b: the m index bits above the low m that move the top m bits of dimension 1 by
    /// exactly bit b (the inverse of the system's matrix).
    uint32_t inverse_[20] = {};
};

/// zsobol: which of the 24 permutations of a base-4 digit `key` picks (permute_digit): uniform
/// in [0, 24), with a bias below 2^-19.
constexpr uint32_t digit_permutation_choice(uint32_t key) noexcept {
    return ((key >> 8) * 24) >> 24;
}

/// zsobol: one base-4 digit permuted by `key`.  The 24 permutations of {0, 1, 2, 3} are exactly
/// the 24 affine bijections d -> A d + c of GF(2)^2 (6 invertible 2 x 2 matrices A times 4
/// offsets c), so one uniform choice among 24 picks A (the high part) and c (the low two bits).
/// @pre digit < 4.
constexpr uint32_t permute_digit(uint32_t key, uint32_t digit) noexcept {
    const uint32_t choice = digit_permutation_choice(key);
    // The images of 1 and 2 (A's columns), 2 bits each, for the six matrices.
    constexpr uint32_t columns = 0x1 | 0x2 << 2 | 0x2 << 4 | 0x1 << 6 | 0x1 << 8 | 0x3 << 10 |
                                 0x3 << 12 | 0x1 << 14 | 0x2 << 16 | 0x3 << 18 | 0x3 << 20 |
                                 0x2 << 22;
    const uint32_t a = columns >> (4 * (choice >> 2));
    const uint32_t image = ((digit & 1) ? a & 3 : 0) ^ ((digit & 2) ? (a >> 2) & 3 : 0);
    return image ^ (choice & 3);
}

/// zsobol: the Sobol' index of sample f (of 2^sample_bits) in pixel (px, py) of the 2^m x 2^m
/// grid, for the dimension whose digit key is `key` (Ahmed and Wonka 2020).
///
/// The Morton index M = (morton(px, py) << sample_bits) | f (x on the even bits, y on the odd)
/// is rewritten base-4 digit by digit from the top: each digit goes through the permutation
/// chosen by the key of the digits above it (key_top = key, key_next = absorb(key, digit)), and
/// an odd sample_bits leaves a last single bit, flipped by the low bit of its key.  Since every
/// aligned block of 4^j (or 2 x 4^j) indices is permuted into another aligned block, a pixel's
/// samples are an aligned block of the (0,2)-sequence (a net), and so is every aligned block of
/// 4^j pixels; neighbouring pixels get complementary blocks, which spreads their errors as blue
/// noise.  `permuted` false gives plain Morton order.
/// @pre px, py < 2^m, f < 2^sample_bits, 2m + sample_bits <= 52.
uint64_t zsobol_index(uint32_t key, uint32_t m, uint32_t px, uint32_t py, uint64_t f,
                      uint32_t sample_bits, bool permuted) noexcept;

/// The randomize modes of both Sobol' samplers.
inline constexpr uint32_t sobol_sampler_modes =
    randomize_bit(randomize_mode::standard) | randomize_bit(randomize_mode::none) |
    randomize_bit(randomize_mode::xor_shift) | randomize_bit(randomize_mode::fast_owen) |
    randomize_bit(randomize_mode::owen);

/// The scramble a randomize mode names (the default is fast Owen, as pbrt-v4's).
sobol_scramble sobol_scramble_of(randomize_mode mode) noexcept;

/// log2 of the film's power-of-two extent, bit_ceil(max(width, height)).
uint32_t extent_bits_of(const film_config& film) noexcept;

/// The per-film key of a column's dimension, which seeds its scramble (and zsobol's digit
/// permutations): one key for the whole film, as pbrt-v4 seeds its Sobol' samplers.
uint32_t sobol_dimension_key(uint32_t seed_key, const column& col) noexcept;

/// The scramble seed of a column (a function of its dimension and component).
uint32_t sobol_scramble_seed(uint32_t seed_key, const column& col) noexcept;

/// Which of its dimension's samples a value is, and how many bits count them: camera
/// dimensions count the pixel's spp samples; an array of n counts n x spp, sample s's element k
/// being s n + k (pbrt-v3's global samplers).
struct sobol_sample_slot {
    uint64_t f;
    uint32_t bits;
};
sobol_sample_slot sobol_slot(uint32_t spp, const column& col, uint32_t sample) noexcept;

/// Both Sobol' samplers index one sequence by 2m + log2(spp x n) bits: refuse films that need
/// more than max_sobol_index_bits.  @throws std::invalid_argument naming the sizes.
void check_sobol_index_bits(const sampler_traits& row, const film_config& film,
                            const sample_layout& layout);

} // namespace strata::reference

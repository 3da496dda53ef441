// SPDX-License-Identifier: MIT
#include "sobol_samplers.hpp"

#include "hash.hpp"
#include "purposes.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include <utility>

namespace strata::reference {

sobol_pixel_grid::sobol_pixel_grid(uint32_t m) noexcept : m_(m) {
    if (m == 0) return;
    // Gauss-Jordan elimination over GF(2): row i pairs the top m bits of dimension 1 that index
    // bit m + i produces with the index bits that produce them; reduced to single bits, each row
    // says which index bits move exactly that bit.
    uint32_t value[20], combination[20];
    for (uint32_t i = 0; i < m; ++i) {
        value[i] = sobol_matrices[1][m + i] >> (32 - m);
        combination[i] = 1u << i;
    }
    for (uint32_t row = 0; row < m; ++row) {
        const uint32_t bit = 1u << (m - 1 - row);
        uint32_t pivot = row;
        while (pivot < m && !(value[pivot] & bit))
            ++pivot;
        // The (0,2) net property makes the matrix invertible, so a pivot always exists.
        std::swap(value[row], value[pivot]);
        std::swap(combination[row], combination[pivot]);
        for (uint32_t i = 0; i < m; ++i)
            if (i != row && (value[i] & bit)) {
                value[i] ^= value[row];
                combination[i] ^= combination[row];
            }
    }
    for (uint32_t row = 0; row < m; ++row) // row now holds exactly bit m - 1 - row
        inverse_[m - 1 - row] = combination[row];
}

uint64_t sobol_pixel_grid::index(uint32_t px, uint32_t py, uint64_t f) const noexcept {
    const uint32_t m = m_;
    if (m == 0) return f;
    const uint64_t base = (f << (2 * m)) | (reverse_bits32(px) >> (32 - m));
    const uint32_t target = py ^ (sobol_unscrambled(base, 1) >> (32 - m));
    uint64_t middle = 0;
    for (uint32_t b = 0; b < m; ++b)
        if (target & (1u << b)) middle ^= inverse_[b];
    return base | (middle << m);
}

uint64_t zsobol_index(uint32_t key, uint32_t m, uint32_t px, uint32_t py, uint64_t f,
                      uint32_t sample_bits, bool permuted) noexcept {
    uint64_t morton = 0;
    for (uint32_t j = 0; j < m; ++j)
        morton |= uint64_t{(px >> j) & 1u} << (2 * j) | uint64_t{(py >> j) & 1u} << (2 * j + 1);
    const uint64_t index = (morton << sample_bits) | f;
    if (!permuted) return index;
    const uint32_t bits = 2 * m + sample_bits;
    const uint32_t lowest = sample_bits & 1u; // an odd count leaves a single bit at the bottom
    uint64_t out = 0;
    for (uint32_t shift = bits; shift >= lowest + 2; shift -= 2) {
        const auto digit = static_cast<uint32_t>((index >> (shift - 2)) & 3u);
        out |= uint64_t{permute_digit(key, digit)} << (shift - 2);
        key = absorb(key, digit);
    }
    if (lowest) out |= (index & 1u) ^ (key & 1u);
    return out;
}

sobol_scramble sobol_scramble_of(randomize_mode mode) noexcept {
    switch (mode) {
    case randomize_mode::none:
        return sobol_scramble::none;
    case randomize_mode::xor_shift:
        return sobol_scramble::xor_shift;
    case randomize_mode::owen:
        return sobol_scramble::owen;
    default:
        return sobol_scramble::fast_owen;
    }
}

uint32_t extent_bits_of(const film_config& film) noexcept {
    return static_cast<uint32_t>(std::bit_width(std::bit_ceil(std::max(film.width, film.height))) -
                                 1);
}

uint32_t sobol_dimension_key(uint32_t seed_key, const column& col) noexcept {
    return absorb(seed_key, col.dimension_id);
}

uint32_t sobol_scramble_seed(uint32_t seed_key, const column& col) noexcept {
    return absorb(sobol_dimension_key(seed_key, col),
                  col.component == 0 ? purpose_scramble_x : purpose_scramble_y);
}

sobol_sample_slot sobol_slot(uint32_t spp, const column& col, uint32_t sample) noexcept {
    const uint64_t count = uint64_t{spp} * col.array_size; // a power of two
    return {uint64_t{sample} * col.array_size + col.element,
            static_cast<uint32_t>(std::bit_width(count) - 1)};
}

void check_sobol_index_bits(const sampler_traits& row, const film_config& film,
                            const sample_layout& layout) {
    uint64_t largest_array = 1;
    for (const column& col : layout.columns)
        largest_array = std::max<uint64_t>(largest_array, col.array_size);
    // A blue-noise film's pixels have sequences of their own, of every index a rank reaches.
    const uint32_t extent_bits = film.blue_noise ? 0 : extent_bits_of(film);
    const uint64_t samples =
        film.blue_noise ? std::max<uint64_t>(layout.spp, blue_noise_rank_bound) : layout.spp;
    const uint32_t sample_bits = static_cast<uint32_t>(std::bit_width(largest_array * samples) - 1);
    if (2 * extent_bits + sample_bits > max_sobol_index_bits)
        throw std::invalid_argument(
            std::string(row.name) +
            " needs 2m + log2(spp x n) <= " + std::to_string(max_sobol_index_bits) +
            " Sobol' index bits (2^m = " + std::to_string(1u << extent_bits) +
            ", the film's power-of-two extent; n the largest array size): width " +
            std::to_string(film.width) + ", height " + std::to_string(film.height) + ", spp " +
            std::to_string(layout.spp) + " and n " + std::to_string(largest_array) + " need " +
            std::to_string(2 * extent_bits + sample_bits));
}

} // namespace strata::reference

// SPDX-License-Identifier: MIT
#include "sobol_samplers.hpp"

#include "hash.hpp"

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

} // namespace strata::reference

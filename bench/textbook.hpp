// SPDX-License-Identifier: MIT
// "What users would pick instead": the straightforward per-sample scalar code a renderer writer
// would write from the lecture, in the pbrt-v2 style.  One sequential RNG (std::mt19937) per
// film, a bit loop for the Sobol' dimension, Fisher-Yates shuffles driven by that RNG, a call
// per value, and all five camera dimensions drawn whether the scene needs them or not.
// Written by us for the benchmarks; it is a baseline, not part of the library.
#pragma once

#include "strata/sampler.hpp"

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace strata::textbook {

/// Whether the textbook has a form of this sampler (the lecture's samplers; the Sobol' samplers
/// and later ones have none, and their baseline is the scalar reference).
bool has_textbook_form(sampler_kind kind) noexcept;

/// Fills one pixel's samples: spp rows of (5 camera values, then the arrays' values).
class pixel_sampler {
  public:
    pixel_sampler(sampler_kind kind, uint32_t spp, std::vector<uint32_t> arrays_1d,
                  std::vector<uint32_t> arrays_2d, uint32_t seed);

    /// Values per sample row.
    uint32_t row_size() const noexcept { return row_; }

    /// Generate the pixel's spp rows into out (spp * row_size() floats), advancing the RNG.
    void pixel(uint32_t index_offset, float* out);

  private:
    float uniform() { return std::min(static_cast<float>(rng_()) * 0x1p-32f, 0x1.fffffep-1f); }
    template <class T>
    void shuffle(T* values, uint32_t count, uint32_t dims);
    void stratified_1d(float* out, uint32_t n);
    void stratified_2d(float* out, uint32_t nx, uint32_t ny);
    void latin_hypercube(float* out, uint32_t n, uint32_t dims);
    void zero_two_1d(float* out, uint32_t n_per, uint32_t spp);
    void zero_two_2d(float* out, uint32_t n_per, uint32_t spp);

    sampler_kind kind_;
    uint32_t spp_, row_;
    std::vector<uint32_t> arrays_1d_, arrays_2d_;
    std::mt19937 rng_;
    std::vector<float> scratch_;
};

} // namespace strata::textbook

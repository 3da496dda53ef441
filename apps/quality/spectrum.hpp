// SPDX-License-Identifier: MIT
// Pixel-error spectra: how much of an error image's energy sits at low frequencies.  Blue-noise
// samplers (zsobol) push it to high frequencies, where a reconstruction filter or the eye
// averages it away (Ahmed and Wonka 2020; Georgiev and Fajardo 2016).
#pragma once

#include "strata/sampler.hpp"

#include <cstdint>
#include <vector>

namespace strata::quality {

/// Share of the energy of an n x n error image (its mean removed) at radial frequencies below
/// `cutoff` times Nyquist, from its discrete Fourier transform; NaN for a constant image (no
/// energy but rounding).  @throws std::invalid_argument unless error.size() == n * n, n >= 2.
double low_frequency_share(const std::vector<double>& error, uint32_t n, double cutoff);

/// What white noise puts there in expectation: the fraction of the n x n DFT's bins (DC excluded)
/// below the cutoff.
double white_noise_share(uint32_t n, double cutoff);

/// The error image of a smooth integrand (the report's gaussian, over each pixel's image
/// samples) on an n x n film: pixel estimate minus the exact integral, row-major.
std::vector<double> gaussian_error_image(const film_config& film);

/// The blue-noise ratio of a film: low_frequency_share / white_noise_share at a quarter of
/// Nyquist for gaussian_error_image (1: white; below 1: blue).  @pre a square film.
double blue_noise_ratio(const film_config& film);

/// The cutoff blue_noise_ratio uses.
inline constexpr double blue_noise_cutoff = 0.25;

} // namespace strata::quality

// SPDX-License-Identifier: MIT
#include "quality/spectrum.hpp"

#include "quality/integrands.hpp"
#include "strata/convert.hpp"
#include "strata/engine.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace strata::quality {

namespace {

/// Radial frequency of DFT bin (k, l) of an n x n image, as a fraction of Nyquist.
double radial_frequency(uint32_t k, uint32_t l, uint32_t n) {
    const double fx = (k <= n / 2 ? k : n - k) / (n / 2.0);
    const double fy = (l <= n / 2 ? l : n - l) / (n / 2.0);
    return std::hypot(fx, fy);
}

} // namespace

double low_frequency_share(const std::vector<double>& error, uint32_t n, double cutoff) {
    if (error.size() != uint64_t{n} * n || n < 2)
        throw std::invalid_argument("low_frequency_share: the image must be n x n with n >= 2");
    double mean = 0, squares = 0;
    for (double e : error) {
        mean += e;
        squares += e * e;
    }
    mean /= static_cast<double>(error.size());
    // A separable DFT (rows, then columns): n^3 work, a few ms at the report's 64 x 64.
    std::vector<std::complex<double>> twiddle(n), rows(error.size());
    for (uint32_t i = 0; i < n; ++i)
        twiddle[i] = std::polar(1.0, -2 * std::numbers::pi * i / n);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t k = 0; k < n; ++k) {
            std::complex<double> sum = 0;
            for (uint32_t x = 0; x < n; ++x)
                sum += (error[uint64_t{y} * n + x] - mean) * twiddle[(uint64_t{k} * x) % n];
            rows[uint64_t{y} * n + k] = sum;
        }
    double low = 0, total = 0;
    for (uint32_t k = 0; k < n; ++k)
        for (uint32_t l = 0; l < n; ++l) {
            std::complex<double> sum = 0;
            for (uint32_t y = 0; y < n; ++y)
                sum += rows[uint64_t{y} * n + k] * twiddle[(uint64_t{l} * y) % n];
            const double energy = std::norm(sum);
            total += energy;
            if (radial_frequency(k, l, n) < cutoff) low += energy;
        }
    // A constant image (the same pattern in every pixel) has no spectrum, only rounding.
    if (!(total > 1e-20 * squares * n * n)) return std::numeric_limits<double>::quiet_NaN();
    return low / total;
}

double white_noise_share(uint32_t n, double cutoff) {
    uint64_t low = 0;
    for (uint32_t k = 0; k < n; ++k)
        for (uint32_t l = 0; l < n; ++l)
            if ((k | l) != 0 && radial_frequency(k, l, n) < cutoff) ++low;
    return static_cast<double>(low) / static_cast<double>(uint64_t{n} * n - 1);
}

std::vector<double> gaussian_error_image(const film_config& film) {
    const engine e(film, scene_request{});
    const uint32_t spp = e.layout().spp;
    const uint64_t pixels = uint64_t{film.width} * film.height, plane = pixels * spp;
    std::vector<uint32_t> fixed(plane * 2);
    e.fill_tile_fixed({0, 0, film.width, film.height}, fixed);
    const integrand& smooth = integrands()[0]; // gaussian
    std::vector<double> error(pixels);
    for (uint64_t p = 0; p < pixels; ++p) {
        double sum = 0;
        for (uint32_t s = 0; s < spp; ++s) {
            const uint64_t k = p * spp + s;
            sum += smooth.value(
                {to_unit_double(fixed[k]), to_unit_double(fixed[plane + k]), 0.5, 0.5, 0.5});
        }
        error[p] = sum / spp - smooth.exact;
    }
    return error;
}

double blue_noise_ratio(const film_config& film) {
    if (film.width != film.height)
        throw std::invalid_argument("blue_noise_ratio: the film must be square");
    return low_frequency_share(gaussian_error_image(film), film.width, blue_noise_cutoff) /
           white_noise_share(film.width, blue_noise_cutoff);
}

} // namespace strata::quality

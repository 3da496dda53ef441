// SPDX-License-Identifier: MIT
#include "quality/integrands.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace strata::quality {

namespace {

constexpr double gaussian_sigma = 0.25;
constexpr double disk_cx = 0.45, disk_cy = 0.52, disk_r = 0.35; // off-centre: no grid symmetry
constexpr double moving_r = 0.3;

double gaussian(const camera_sample& s) noexcept {
    const double dx = s.x - 0.5, dy = s.y - 0.5;
    return std::exp(-(dx * dx + dy * dy) / (2 * gaussian_sigma * gaussian_sigma));
}

double disk(const camera_sample& s) noexcept {
    const double dx = s.x - disk_cx, dy = s.y - disk_cy;
    return dx * dx + dy * dy < disk_r * disk_r ? 1.0 : 0.0;
}

double bilinear(const camera_sample& s) noexcept {
    return s.x * s.y;
}

/// A disk that moves during the shutter and is seen through a square lens: its centre depends on
/// (t, u, v), but it stays inside the pixel for every (t, u, v) (x in [0.05, 0.95], y in
/// [0.15, 0.85]), so the image integral is pi r^2 whatever the lens and time: the 5D integral is
/// pi r^2 exactly, and the integrand is discontinuous in all five dimensions.
double moving_disk(const camera_sample& s) noexcept {
    const double cx = 0.5 + 0.2 * (s.t - 0.5) + 0.1 * (s.u - 0.5), cy = 0.5 + 0.1 * (s.v - 0.5);
    const double dx = s.x - cx, dy = s.y - cy;
    return dx * dx + dy * dy < moving_r * moving_r ? 1.0 : 0.0;
}

// (sigma sqrt(2 pi) erf(0.5 / (sigma sqrt 2)))^2: the 1D Gaussian integral over [0, 1], squared.
const double gaussian_exact = [] {
    const double one_d = gaussian_sigma * std::sqrt(2 * std::numbers::pi) *
                         std::erf(0.5 / (gaussian_sigma * std::numbers::sqrt2));
    return one_d * one_d;
}();

const std::array<integrand, 4> all{{
    {"gaussian", "exp(-|p - (0.5, 0.5)|^2 / (2 * 0.25^2)) over the image (smooth)", false,
     gaussian_exact, &gaussian},
    {"disk", "indicator of the disk |p - (0.45, 0.52)| < 0.35 over the image (an edge)", false,
     std::numbers::pi* disk_r* disk_r, &disk},
    {"bilinear", "x * y over the image", false, 0.25, &bilinear},
    {"camera-5d",
     "indicator of a disk of radius 0.3 whose centre moves with time and lens "
     "(0.5 + 0.2 (t - 0.5) + 0.1 (u - 0.5), 0.5 + 0.1 (v - 0.5)): 5D, discontinuous",
     true, std::numbers::pi* moving_r* moving_r, &moving_disk},
}};

} // namespace

std::span<const integrand> integrands() noexcept {
    return all;
}

} // namespace strata::quality

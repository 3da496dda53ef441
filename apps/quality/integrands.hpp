// SPDX-License-Identifier: MIT
// Test integrands over one pixel's samples, each with an integral known in closed form, chosen to
// show the lecture's cases: smooth, discontinuous (where stratification pays), bilinear, and a
// 5D camera-like one over image, lens and time.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace strata::quality {

/// Where an integrand reads a camera sample: image (x, y), lens (u, v), time t, all in [0, 1).
struct camera_sample {
    double x, y, u, v, t;
};

/// One test integrand.
struct integrand {
    std::string_view name;    ///< Short name for tables and files ("gaussian", "disk", ...).
    std::string_view formula; ///< What it computes, in words and symbols.
    bool camera;              ///< Reads lens and time too (5D); else image only (2D).
    double exact;             ///< The integral over [0,1)^2 or [0,1)^5.
    double (*value)(const camera_sample&) noexcept; ///< The integrand.
};

/// The four integrands: gaussian, disk, bilinear, camera-5d (in this order).
std::span<const integrand> integrands() noexcept;

} // namespace strata::quality

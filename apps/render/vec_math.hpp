// SPDX-License-Identifier: MIT
// The renderers' vector algebra on strata::vec3 (double precision: scenes are of unit scale).
#pragma once

#include "render/scene.hpp"

#include <cmath>
#include <numbers>

namespace strata::render {

inline vec3 operator+(vec3 a, vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline vec3 operator-(vec3 a, vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline vec3 operator*(double s, vec3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
inline double dot(vec3 a, vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline vec3 cross(vec3 a, vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline vec3 normalize(vec3 a) {
    return (1.0 / std::sqrt(dot(a, a))) * a;
}

/// Two unit tangents completing n to an orthonormal basis (Duff et al. 2017).
inline void tangents(vec3 n, vec3& t1, vec3& t2) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
    t1 = {1 + sign * n.x * n.x * a, sign * b, -sign * n.x};
    t2 = {b, sign + n.y * n.y * a, -n.y};
}

inline constexpr double pi = std::numbers::pi;

} // namespace strata::render

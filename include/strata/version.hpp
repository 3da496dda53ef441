// SPDX-License-Identifier: MIT
/// @file version.hpp
/// Library version.  version_string below is the one place it is written: CMakeLists.txt reads it
/// for project(), and the package files, `strata --version`, the sidecars and the Python module
/// take it from there (a test ties them together).
#pragma once

namespace strata {

/// "major.minor.patch".
inline constexpr const char* version_string = "0.1.0";

namespace detail {
/// Component `k` (0 major, 1 minor, 2 patch) of version_string.
constexpr int version_component(int k) {
    const char* p = version_string;
    for (int dots = 0; dots < k; ++p)
        if (*p == '.') ++dots;
    int value = 0;
    for (; *p >= '0' && *p <= '9'; ++p)
        value = value * 10 + (*p - '0');
    return value;
}
} // namespace detail

/// Major version.
inline constexpr int version_major = detail::version_component(0);
/// Minor version.
inline constexpr int version_minor = detail::version_component(1);
/// Patch version.
inline constexpr int version_patch = detail::version_component(2);

} // namespace strata

// SPDX-License-Identifier: MIT
/// @file version.hpp
/// Library version.
#pragma once

namespace strata {

/// Major version.
inline constexpr int version_major = 0;
/// Minor version.
inline constexpr int version_minor = 1;
/// Patch version.
inline constexpr int version_patch = 0;
/// "major.minor.patch".
inline constexpr const char* version_string = "0.1.0";

} // namespace strata

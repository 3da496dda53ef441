// SPDX-License-Identifier: MIT
/// @file isa.hpp
/// The implementations (ISAs) compiled into strata, as an enum and by name: one spelling each
/// ("avx512icl", "avx512", "avx2", "sse4_2", "scalar"), the one --isa, STRATA_ISA, the sidecars,
/// the benchmarks and the kernel folders use.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// The implementations, best first.  Every build has all of them; whether this CPU runs one is
/// isa_info::supported.
enum class isa_kind {
    avx512icl, ///< AVX-512BW + GFNI + VBMI (Ice Lake / Zen 4 class), 16 lanes.
    avx512,    ///< AVX-512F/BW/DQ/VL/CD, 16 lanes.
    avx2,      ///< AVX2, 8 lanes.
    sse4_2,    ///< SSE4.2, 4 lanes.
    scalar,    ///< The scalar reference itself (the specification).
};

/// The name of an ISA ("sse4_2"); "unknown" outside the enum.
std::string_view isa_name(isa_kind kind) noexcept;

/// The ISA named `name`; std::nullopt for an unknown name (and for "auto").
std::optional<isa_kind> parse_isa(std::string_view name) noexcept;

/// One implementation known to the dispatch registry.
struct isa_info {
    isa_kind id;             ///< The enum value.
    std::string name;        ///< isa_name(id).
    std::string description; ///< Human-readable summary.
    bool supported;          ///< Whether this CPU (and OS) can run it.
};

/// Every implementation compiled into this build, best first.
std::vector<isa_info> list_isas();

/// The implementation "auto" selects on this CPU (honouring the STRATA_ISA environment variable).
std::string default_isa();

} // namespace strata

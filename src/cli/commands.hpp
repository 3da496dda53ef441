// SPDX-License-Identifier: MIT
// Subcommands of `strata` that live in their own files.
#pragma once

#include <string>
#include <vector>

namespace strata::cli {

/// `strata verify [--quick]`; returns the exit status (1 on any mismatch).
int command_verify(const std::vector<std::string>& words);

} // namespace strata::cli

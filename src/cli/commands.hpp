// SPDX-License-Identifier: MIT
// Subcommands of `strata` that live in their own files.
#pragma once

#include <string>
#include <vector>

namespace strata::cli {

/// `strata verify [--quick]`; returns the exit status (1 on any mismatch).
int command_verify(const std::vector<std::string>& words);

/// `strata quality --out DIR [--pixels P] [--max-spp N] [--seed S] [--no-plots]`: integration
/// error, discrepancy and cost of every sampler, as DIR/quality.md, quality.csv, patterns.csv and
/// PNG figures; returns the exit status.
int command_quality(const std::vector<std::string>& words);

/// `strata render --scene FILE --out IMAGE.png [...]`: render a scene with the example renderer
/// and report its time and RMSE against a cached converged reference; returns the exit status.
int command_render(const std::vector<std::string>& words);

} // namespace strata::cli

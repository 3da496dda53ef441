// SPDX-License-Identifier: MIT
// Fuzz target: the real command parsers of `strata` (generate, points, render, quality, verify,
// info), exactly as the executable runs them before doing anything.  The input is a command line,
// words separated by NUL, the first word the command.  Every malformed line must end in a
// usage_error; anything else escaping, a crash or undefined behaviour is a finding.
#include "cli/arguments.hpp"
#include "cli/commands.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> words(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0)
            words.emplace_back();
        else
            words.back() += static_cast<char>(data[i]);
    }
    try {
        strata::cli::parse_command_line(words);
    } catch (const strata::cli::usage_error&) {
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// The `strata` executable: everything else is in the CLI library (the fuzzer links it too).
#include "commands.hpp"

int main(int argc, char** argv) {
    return strata::cli::run(argc, argv);
}

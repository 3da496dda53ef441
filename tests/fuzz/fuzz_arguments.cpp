// SPDX-License-Identifier: MIT
// Fuzz target: the command-line parser.  The input is a command line, words separated by NUL.
// Every malformed line must end in a usage_error (or std::invalid_argument from the layout
// validation); anything else escaping, a crash or undefined behaviour is a finding.
#include "cli/arguments.hpp"
#include "strata/sampler.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace strata;
    using namespace strata::cli;
    std::vector<std::string> words(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0)
            words.emplace_back();
        else
            words.back() += static_cast<char>(data[i]);
    }
    try {
        const arguments args(words,
                             {"--sampler", "--width", "--height", "--spp", "--seed", "--lens",
                              "--time", "--array1d", "--array2d", "--randomize", "--no-jitter",
                              "--tile", "--out"},
                             {"--lens", "--time", "--no-jitter"});
        film_config film;
        if (auto v = args.value("--sampler"))
            film.sampler = *parse_sampler(parse_choice("--sampler", *v, sampler_names_list()));
        if (auto v = args.value("--width"))
            film.width = static_cast<uint32_t>(parse_unsigned("--width", *v, 1, max_film_side));
        if (auto v = args.value("--height"))
            film.height = static_cast<uint32_t>(parse_unsigned("--height", *v, 1, max_film_side));
        if (auto v = args.value("--spp"))
            film.spp = static_cast<uint32_t>(parse_unsigned("--spp", *v, 1, max_spp));
        if (auto v = args.value("--seed")) film.seed = parse_unsigned("--seed", *v, 0, UINT64_MAX);
        if (auto v = args.value("--randomize"))
            film.randomize =
                *parse_randomize(parse_choice("--randomize", *v, {"default", "none", "scramble"}));
        if (auto v = args.value("--tile")) parse_tile(*v);
        scene_request request;
        request.lens = args.flag("--lens");
        request.time = args.flag("--time");
        request.arrays_1d = parse_sizes(args, "--array1d", max_array_size);
        request.arrays_2d = parse_sizes(args, "--array2d", max_array_size);
        (void)args.value("--out");
        resolve_layout(film, request);
    } catch (const usage_error&) {
    } catch (const std::invalid_argument&) {
    }
    return 0;
}

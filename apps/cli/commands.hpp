// SPDX-License-Identifier: MIT
// The subcommands of `strata`.  Each is a parser (the whole command line to a job, every check
// made, nothing written: what the argument fuzzer drives) and a runner.
#pragma once

#include "quality/report.hpp"
#include "render/scene.hpp"
#include "strata/sampler.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace strata::cli {

/// Memory the generate and points commands give their buffers in all (tiles, rows, the streaming
/// window), split between the workers, so that it does not grow with --threads, spp or the film.
inline constexpr uint64_t buffer_budget_bytes = uint64_t{48} << 20;

/// `strata generate`, parsed.
struct generate_job {
    film_config film;                      ///< The film (scene, then options).
    scene_request request;                 ///< The dimensions.
    std::optional<std::string> scene_file; ///< --scene.
    std::string isa = "auto";              ///< --isa.
    uint32_t threads = 0;                  ///< --threads (0: all cores).
    uint32_t tile_width = 16;              ///< --tile W (an upper bound: see engine.hpp).
    uint32_t tile_height = 16;             ///< --tile H.
    std::string out;                       ///< --out: FILE.npy or "-".
    std::string sidecar;                   ///< FILE.json beside it, --sidecar, or "" (none).
};
/// @throws usage_error naming the option and its allowed range.
generate_job parse_generate(const std::vector<std::string>& words);
/// Exit status.  @throws std::runtime_error (exit 1) on I/O failure.
int run_generate(const generate_job& job);

/// `strata points`, parsed.
struct points_job {
    std::string sequence;                  ///< vdc, sobol02, halton, ...
    uint64_t count = 0;                    ///< Points, [1, 2^40].
    uint64_t start = 0;                    ///< First index.
    uint64_t dims = 1;                     ///< Coordinates per point.
    std::string scramble;                  ///< none, xor, digit-permutation.
    uint64_t seed = 0;                     ///< --seed.
    std::optional<uint32_t> scramble_seed; ///< sobol --scramble-seed: one raw seed for every dim.
    std::string out;                       ///< FILE.npy.
};
/// @throws usage_error naming the option and its allowed range.
points_job parse_points(const std::vector<std::string>& words);
/// Exit status.
int run_points(const points_job& job);

/// Most rays `strata draw` takes (a file's rows, or a generated queue's pixels): 2^26, whose
/// input and output stay below 2 GiB for the seven values of one depth.
inline constexpr uint64_t max_draw_rays = uint64_t{1} << 26;
/// Most --draw options.
inline constexpr uint64_t max_draw_requests = 1024;

/// `strata draw`, parsed.
struct draw_job {
    film_config film;                     ///< The film (--sampler ... --no-jitter).
    std::string isa = "auto";             ///< --isa.
    uint32_t threads = 0;                 ///< --threads.
    std::optional<std::string> rays_file; ///< --rays FILE.npy; else a generated queue.
    std::string queue;                    ///< --queue coherent|scattered.
    uint32_t sample = 0;                  ///< --sample: the coherent queue's sample index.
    std::vector<draw_request> draws;      ///< --draw D[:S]... or --depth K.
    std::string out;                      ///< --out FILE.npy.
};
/// @throws usage_error naming the option and its allowed range.
draw_job parse_draw(const std::vector<std::string>& words);
/// Exit status.
int run_draw(const draw_job& job);

/// `strata trace`, parsed.
struct trace_job {
    std::string scene;      ///< --scene: a built-in path-traced scene.
    film_config film;       ///< --sampler ... (size: --width, --height).
    uint32_t max_depth = 1; ///< --max-depth (the scene's by default).
    std::string isa = "auto";
    uint32_t threads = 0;
    uint64_t batch = 0;    ///< --batch: rays per engine::draw call (0: a whole queue).
    std::string reference; ///< --reference IMAGE.raw: report the RMSE against it.
    std::string raw;       ///< --raw IMAGE.raw: the float image (render::encode_image).
    std::string out;       ///< --out IMAGE.png.
};
/// @throws usage_error naming the option and its allowed range.
trace_job parse_trace(const std::vector<std::string>& words);
/// Exit status.
int run_trace(const trace_job& job);

/// `strata render`, parsed (the scene read and validated).
struct render_job {
    scene scene_description;       ///< With the command line's film overrides.
    std::string scene_file;        ///< --scene.
    std::string scene_text;        ///< Its text (the reference cache key).
    std::string out;               ///< IMAGE.png.
    std::string isa = "auto";      ///< --isa.
    uint32_t threads = 0;          ///< --threads.
    uint32_t reference_spp = 1024; ///< --reference-spp (0: no reference).
    std::string reference_cache;   ///< --reference-cache or the default directory.
};
/// @throws usage_error naming the option and its allowed range.
render_job parse_render(const std::vector<std::string>& words);
/// Exit status.
int run_render(const render_job& job);

/// `strata quality`, parsed: integration error, discrepancy and cost of every sampler, as
/// DIR/quality.md, quality.csv, patterns.csv and PNG figures.
struct quality_job {
    quality::quality_options options; ///< Film side, spp ladder, seed.
    std::string out;                  ///< --out DIR.
    bool plots = true;                ///< Not --no-plots.
};
/// @throws usage_error naming the option and its allowed range.
quality_job parse_quality(const std::vector<std::string>& words);
/// Exit status.
int run_quality(const quality_job& job);

/// `strata verify [--quick]`; returns the exit status (1 on any mismatch).
int command_verify(const std::vector<std::string>& words);

/// Parse any command line (the words after `strata`) without running it: what the argument
/// fuzzer drives.  @throws usage_error for anything a real run would refuse with exit status 2.
void parse_command_line(const std::vector<std::string>& words);

/// The usage of one command ("generate", ...), or of all for "".
std::string usage(std::string_view command);

/// The whole command line (argv[1..]) run: the exit status.
int run(int argc, char** argv);

/// The commands, in the order the usage lists them.
const std::vector<std::string>& command_names();

} // namespace strata::cli

// SPDX-License-Identifier: MIT
// `strata generate`: a film's samples as a float32 .npy with a JSON sidecar, or streamed to stdout.
#include "arguments.hpp"
#include "commands.hpp"
#include "common/json_text.hpp"
#include "common/staged_file.hpp"
#include "npy.hpp"
#include "progress.hpp"

#include "strata/strata.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <unistd.h>

namespace strata::cli {

namespace {

/// Bytes one float array of `elements` takes on disk, refusing what 64-bit offsets cannot hold.
uint64_t checked_bytes(unsigned __int128 elements, const std::string& what) {
    const unsigned __int128 bytes = elements * 4 + 4096;
    if (bytes > (static_cast<unsigned __int128>(1) << 62))
        throw usage_error(what + " would need more than 2^62 bytes, beyond 64-bit file offsets");
    return static_cast<uint64_t>(bytes);
}

std::string ends_with_or_fail(const std::string& path, std::string_view suffix,
                              std::string_view option) {
    if (path.size() <= suffix.size() ||
        path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0)
        throw usage_error(std::string(option) + " must name a file ending in " +
                          std::string(suffix) + ", got '" + apps::clip_for_message(path) + "'");
    return path;
}

/// Row y of a tile in the .npy order (pixel, sample, column): the tile holds one plane per
/// column, the file interleaves the columns of each sample.
void interleave_row(const tile_buffer& tile, uint32_t y, std::vector<float>& row) {
    const uint64_t columns = tile.columns, per_row = uint64_t{tile.rect.width} * tile.spp;
    row.resize(per_row * columns);
    for (uint32_t c = 0; c < columns; ++c) {
        const float* plane = tile.plane(c) + y * per_row;
        for (uint64_t k = 0; k < per_row; ++k)
            row[k * columns + c] = plane[k];
    }
}

/// Element offset in the (H, W, spp, D) array of pixel (x, y)'s held sample 0 of `tile`.
uint64_t element_of(const tile_buffer& tile, uint32_t film_width, uint32_t spp, uint32_t x,
                    uint32_t y) {
    const uint64_t pixel = (uint64_t{tile.rect.y0} + y) * film_width + tile.rect.x0 + x;
    return (pixel * spp + tile.first_sample) * tile.columns;
}

nlohmann::ordered_json sidecar(const generate_job& job, const engine& eng,
                               const file_checksum& sum) {
    const sample_layout& layout = eng.layout();
    nlohmann::ordered_json j;
    j["version"] = version_string;
    j["sampler"] = sampler_name(job.film.sampler);
    j["seed"] = job.film.seed;
    j["frame"] = job.film.frame;
    j["blue_noise"] = job.film.blue_noise;
    j["width"] = job.film.width;
    j["height"] = job.film.height;
    j["spp"] = layout.spp;
    j["requested_spp"] = job.film.spp;
    j["randomize"] = randomize_name(job.film.randomize);
    j["jitter"] = job.film.jitter;
    if (job.scene_file) j["scene"] = *job.scene_file;
    if (splits_2d_strata(traits(job.film.sampler)))
        j["strata"] = {layout.strata_x, layout.strata_y};
    j["isa"] = eng.isa();
    j["vectorized"] = eng.vectorized();
    if (!eng.vectorized()) j["reference_reason"] = eng.reference_reason();
    j["dtype"] = "float32";
    j["shape"] = {job.film.height, job.film.width, layout.spp, layout.columns.size()};
    auto& names = j["columns"] = nlohmann::ordered_json::array();
    for (const column& c : layout.columns)
        names.push_back(c.name);
    j["warnings"] = layout.warnings;
    j["data_bytes"] = sum.data_bytes;
    j["data_crc32"] = crc_hex(sum.data_crc);
    j["file_bytes"] = sum.file_bytes;
    j["file_crc32"] = crc_hex(sum.file_crc);
    return j;
}

/// --out -: the .npy stream on stdout, in pixel order: engine::generate in film order over tiles
/// that are pieces of one row (or sample ranges of one pixel too large for a piece), so memory is
/// the window of buffers whatever the film.  Returns the CRC-32s of what was written.
file_checksum stream_film(const engine& eng, uint32_t threads) {
    const film_config& film = eng.film();
    const sample_layout& layout = eng.layout();
    const uint64_t spp = layout.spp, columns = layout.columns.size();
    std::signal(SIGPIPE, SIG_IGN); // a closed reader becomes EPIPE, reported below
    auto write_all = [](const void* data, size_t size) {
        const char* p = static_cast<const char*>(data);
        while (size > 0) {
            const ssize_t n = ::write(1, p, size);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0)
                throw std::runtime_error(std::string("cannot write to stdout: ") +
                                         std::strerror(errno));
            p += n;
            size -= static_cast<size_t>(n);
        }
    };
    const std::string header = npy_header({film.height, film.width, spp, columns});
    write_all(header.data(), header.size());

    generate_options options;
    options.threads = threads;
    options.in_order = true;
    options.tile_width = film.width;
    options.tile_height = 1;
    // The engine holds 2 buffers per worker and the row below one more of the same size.
    options.max_tile_values = std::max<uint64_t>(
        1, buffer_budget_bytes / sizeof(float) / (2 * uint64_t{effective_workers(threads)} + 1));
    progress_meter meter("generate", "chunks");
    options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
    file_checksum sum;
    std::vector<float> row;
    eng.generate(options, [&](const tile_buffer& tile) {
        interleave_row(tile, 0, row);
        const size_t size = row.size() * sizeof(float);
        sum.data_crc = crc32_of(sum.data_crc, row.data(), size);
        write_all(row.data(), size);
        sum.data_bytes += size;
    });
    sum.file_bytes = header.size() + sum.data_bytes;
    sum.file_crc =
        crc32_after(crc32_of(0, header.data(), header.size()), sum.data_crc, sum.data_bytes);
    return sum;
}

void check_disk(const std::string& path, uint64_t bytes) {
    // Test hook: skip the up-front check so that a full filesystem fails mid-write for real.
    if (const char* skip = std::getenv("STRATA_TEST_IGNORE_FREE_SPACE"); skip && *skip == '1')
        return;
    uint64_t free_bytes = 0;
    if (apps::free_bytes_near(path, free_bytes) && bytes > free_bytes)
        throw std::runtime_error("output needs " + std::to_string(bytes) + " bytes but only " +
                                 std::to_string(free_bytes) + " are free at '" +
                                 apps::clip_for_message(path) + "'");
}

} // namespace

generate_job parse_generate(const std::vector<std::string>& words) {
    std::vector<std::string> allowed = film_option_names;
    allowed.insert(allowed.end(), {"--lens", "--time", "--array1d", "--array2d", "--threads",
                                   "--tile", "--isa", "--out", "--scene", "--sidecar"});
    const arguments args(words, allowed, {"--lens", "--time", "--no-jitter", "--blue-noise"});
    generate_job job;
    film_config base;
    base.width = base.height = 64;
    base.spp = 16;
    // A scene file decides the film and the dimensions; options may still override the film.
    if (const auto file = args.value("--scene")) {
        for (const char* effect : {"--lens", "--time", "--array1d", "--array2d"})
            if (args.flag(effect) || !args.values(effect).empty())
                throw usage_error(std::string(effect) +
                                  " cannot be combined with --scene: the scene decides which "
                                  "dimensions exist");
        try {
            const scene s = load_scene(*file);
            base = s.film;
            job.request = sampling_for(s).request;
        } catch (const scene_error& e) {
            throw usage_error(std::string("invalid scene: ") + e.what());
        }
        job.scene_file = *file;
    } else {
        job.request = parse_effects(args);
    }
    job.film = parse_film_options(args, base);
    job.threads = parse_threads(args);
    job.isa = parse_isa_option(args);
    if (const auto tile = args.value("--tile"))
        std::tie(job.tile_width, job.tile_height) = parse_tile(*tile);
    job.out = args.required("--out");
    const bool to_stdout = job.out == "-";
    if (!to_stdout && args.value("--sidecar"))
        throw usage_error("--sidecar is for --out - (a file output has FILE.json beside it)");
    if (to_stdout) {
        job.sidecar = args.value("--sidecar").value_or("");
        if (!job.sidecar.empty()) ends_with_or_fail(job.sidecar, ".json", "--sidecar");
    } else {
        ends_with_or_fail(job.out, ".npy", "--out");
        job.sidecar = job.out.substr(0, job.out.size() - 4) + ".json";
        refuse_input_as_output("--out", job.out);
    }
    if (!job.sidecar.empty())
        refuse_input_as_output(to_stdout ? "--sidecar" : "the sidecar", job.sidecar,
                               to_stdout ? ""
                                         : "the sidecar of --out X.npy is X.json, so name "
                                           "the output differently");
    try {
        const sample_layout layout = resolve_layout(job.film, job.request);
        checked_bytes(static_cast<unsigned __int128>(job.film.width) * job.film.height *
                          layout.spp * layout.columns.size(),
                      "this film");
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }
    return job;
}

int run_generate(const generate_job& job) {
    const bool to_stdout = job.out == "-";
    if (to_stdout && isatty(1))
        throw usage_error("--out - writes binary .npy data to stdout; redirect it to a file or a "
                          "pipe");
    std::optional<engine> maybe_engine;
    try {
        maybe_engine.emplace(job.film, job.request, job.isa);
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what()); // e.g. an ISA this CPU lacks
    }
    const engine& eng = *maybe_engine;
    const sample_layout& layout = eng.layout();
    const uint64_t columns = layout.columns.size(), spp = layout.spp;
    for (const std::string& w : layout.warnings)
        std::fprintf(stderr, "strata: warning: %s\n", w.c_str());

    if (to_stdout) {
        // The sidecar's temporary first: a directory that is missing or not writable fails the
        // run before the first byte reaches stdout.
        std::optional<apps::staged_file> json;
        if (!job.sidecar.empty()) json.emplace(job.sidecar);
        const file_checksum sum = stream_film(eng, job.threads);
        if (json) {
            const std::string text = apps::json_document(sidecar(job, eng, sum));
            json->write(text.data(), text.size());
            apps::publish({&*json});
        }
        return 0;
    }
    check_disk(job.out, checked_bytes(static_cast<unsigned __int128>(job.film.width) *
                                          job.film.height * spp * columns,
                                      "this film"));

    // Each worker holds one tile buffer and one interleaved row of at most the tile's size.
    generate_options options;
    options.threads = job.threads;
    options.tile_width = job.tile_width;
    options.tile_height = job.tile_height;
    options.max_tile_values = std::max<uint64_t>(1, buffer_budget_bytes / (2 * sizeof(float)) /
                                                        effective_workers(job.threads));
    npy_output data(job.out, {job.film.height, job.film.width, spp, columns});
    apps::staged_file json(job.sidecar);
    progress_meter meter("generate", "tiles");
    options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
    eng.generate(options, [&](const tile_buffer& tile) {
        thread_local std::vector<float> row; // per worker, reused: no allocation per tile
        const uint64_t pixel_values = uint64_t{tile.spp} * columns;
        for (uint32_t y = 0; y < tile.rect.height; ++y) {
            interleave_row(tile, y, row);
            if (tile.spp == spp) { // whole pixels: the row is contiguous in the file
                data.write(element_of(tile, job.film.width, layout.spp, 0, y), row.data(),
                           row.size());
                continue;
            }
            for (uint32_t x = 0; x < tile.rect.width; ++x)
                data.write(element_of(tile, job.film.width, layout.spp, x, y),
                           row.data() + x * pixel_values, pixel_values);
        }
    });
    const std::string text = apps::json_document(sidecar(job, eng, data.checksum()));
    json.write(text.data(), text.size());
    apps::publish({&data.file(), &json});
    return 0;
}

} // namespace strata::cli

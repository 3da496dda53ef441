// SPDX-License-Identifier: MIT
// `strata`: generate sample patterns and sequences, and report the build.
//
// Exit status: 0 success, 2 usage error (the message names the option and its allowed range),
// 1 runtime failure.  Output files appear only complete (see npy.hpp).
#include "arguments.hpp"
#include "commands.hpp"
#include "npy.hpp"
#include "progress.hpp"

#include "reference/hash.hpp"
#include "strata/strata.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>
#include <sstream>
#include <unistd.h>

namespace strata::cli {

namespace {

constexpr const char* usage_text = R"(usage:
  strata points   --sequence vdc|sobol02|halton|hammersley|halton-zaremba|hammersley-zaremba
                  --count N [--start I] [--dims D] [--scramble none|xor|digit-permutation]
                  [--seed S] --out FILE.npy
  strata generate [--sampler random|stratified|lhs|zero-two|halton|hammersley|halton-zaremba|
                   hammersley-zaremba] [--width W] [--height H] [--spp N] [--seed S]
                  [--lens] [--time] [--array1d n]... [--array2d n]...
                  [--randomize default|none|scramble] [--no-jitter] [--threads T] [--tile WxH]
                  [--isa auto|scalar|...] [--scene FILE.json] --out FILE.npy
                  # --scene: the scene's film and only the dimensions its effects need
  strata verify   [--quick]   # every vectorized ISA against the scalar reference, bit for bit
  strata quality  --out DIR [--pixels P] [--max-spp N] [--seed S] [--no-plots]
                  # error, discrepancy and cost of every sampler: DIR/quality.md, .csv, PNGs
  strata render   --scene FILE.json --out IMAGE.png [--sampler S] [--spp N] [--seed S]
                  [--randomize R] [--no-jitter] [--width W] [--height H] [--threads T]
                  [--isa I] [--reference-spp N] [--reference-cache DIR]
                  # the example renderer; prints time and RMSE against a converged reference
  strata info
  strata help

generate defaults: --sampler zero-two --width 64 --height 64 --spp 16 --seed 0, all cores,
16x16 tiles.  Output: float32 .npy of shape (H, W, spp, D) and FILE.json beside it.
)";

/// Bytes one float array of `elements` takes on disk, refusing what 64-bit offsets cannot hold.
uint64_t checked_bytes(unsigned __int128 elements, const std::string& what) {
    const unsigned __int128 bytes = elements * 4 + 4096;
    if (bytes > (static_cast<unsigned __int128>(1) << 62))
        throw usage_error(what + " would need more than 2^62 bytes, beyond 64-bit file offsets");
    return static_cast<uint64_t>(bytes);
}

void check_disk(const std::string& path, uint64_t bytes) {
    // Test hook: skip the up-front check so that a full filesystem fails mid-write for real.
    if (const char* skip = std::getenv("STRATA_TEST_IGNORE_FREE_SPACE"); skip && *skip == '1')
        return;
    uint64_t free_bytes = 0;
    if (free_bytes_near(path, free_bytes) && bytes > free_bytes)
        throw std::runtime_error("output needs " + std::to_string(bytes) + " bytes but only " +
                                 std::to_string(free_bytes) + " are free at '" + path + "'");
}

std::string sidecar_path(const std::string& npy) {
    if (npy.size() < 5 || npy.compare(npy.size() - 4, 4, ".npy") != 0)
        throw usage_error("--out must name a file ending in .npy, got '" + npy + "'");
    return npy.substr(0, npy.size() - 4) + ".json";
}

std::string json_string(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string json_strings(const std::vector<std::string>& items) {
    std::string out = "[";
    for (size_t i = 0; i < items.size(); ++i)
        out += (i ? ", " : "") + json_string(items[i]);
    return out + "]";
}

/// Row y of a tile in the .npy order (pixel, sample, column): the tile holds one plane per
/// column, the file interleaves the columns of each sample.  Pixels of a tile row are contiguous
/// in the (H, W, N, D) array, so each row is a single write.
void interleave_row(const tile_buffer& tile, uint32_t y, std::vector<float>& row) {
    const uint64_t columns = tile.columns, per_row = uint64_t{tile.rect.width} * tile.spp;
    row.resize(per_row * columns);
    for (uint32_t c = 0; c < columns; ++c) {
        const float* plane = tile.plane(c) + y * per_row;
        for (uint64_t k = 0; k < per_row; ++k)
            row[k * columns + c] = plane[k];
    }
}

/// --out -: the .npy stream on stdout, in pixel order, with memory bounded independently of the
/// film: chunks of at most 4 MiB of one pixel row are generated a window at a time (in parallel),
/// then written in order.  Returns the data bytes and their CRC-32.
std::pair<uint64_t, uint32_t> stream_film(const engine& eng, uint32_t threads) {
    const film_config& film = eng.film();
    const sample_layout& layout = eng.layout();
    const uint64_t spp = layout.spp, columns = layout.columns.size();
    const uint64_t pixel_values = spp * columns;
    const auto chunk_width = static_cast<uint32_t>(
        std::clamp<uint64_t>((uint64_t{4} << 20) / (pixel_values * sizeof(float)), 1, film.width));
    const uint64_t chunks_per_row = (film.width + chunk_width - 1) / chunk_width;
    const uint64_t chunks = chunks_per_row * film.height;
    const int workers = threads == 0 ? tbb::info::default_concurrency() : static_cast<int>(threads);
    const uint64_t window = 2 * static_cast<uint64_t>(workers);
    std::vector<std::vector<float>> interleaved(window);
    tbb::enumerable_thread_specific<tile_buffer> tiles;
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
    uLong crc = crc32(0L, Z_NULL, 0);
    uint64_t data_bytes = 0;
    progress_meter meter("generate", "chunks");
    tbb::task_arena arena(workers);
    for (uint64_t first = 0; first < chunks; first += window) {
        const uint64_t count = std::min(window, chunks - first);
        arena.execute([&] {
            tbb::parallel_for(uint64_t{0}, count, [&](uint64_t i) {
                const uint64_t chunk = first + i;
                tile_rect rect;
                rect.y0 = static_cast<uint32_t>(chunk / chunks_per_row);
                rect.x0 = static_cast<uint32_t>(chunk % chunks_per_row) * chunk_width;
                rect.width = std::min(chunk_width, film.width - rect.x0);
                rect.height = 1;
                tile_buffer& tile = tiles.local();
                eng.fill_tile(rect, tile);
                interleave_row(tile, 0, interleaved[i]);
            });
        });
        for (uint64_t i = 0; i < count; ++i) {
            const std::vector<float>& row = interleaved[i];
            const size_t size = row.size() * sizeof(float);
            crc = crc32(crc, reinterpret_cast<const Bytef*>(row.data()), static_cast<uInt>(size));
            write_all(row.data(), size);
            data_bytes += size;
        }
        meter.update(first + count, chunks);
    }
    return {data_bytes, static_cast<uint32_t>(crc)};
}

int command_generate(const std::vector<std::string>& words) {
    const arguments args(words,
                         {"--sampler", "--width", "--height", "--spp", "--seed", "--lens", "--time",
                          "--array1d", "--array2d", "--randomize", "--no-jitter", "--threads",
                          "--tile", "--isa", "--out", "--scene", "--sidecar"},
                         {"--lens", "--time", "--no-jitter"});
    // A scene file decides the film and the dimensions; options may still override the film.
    std::optional<scene> from_scene;
    if (const auto file = args.value("--scene")) {
        for (const char* effect : {"--lens", "--time", "--array1d", "--array2d"})
            if (args.flag(effect) || !args.values(effect).empty())
                throw usage_error(std::string(effect) +
                                  " cannot be combined with --scene: the scene decides which "
                                  "dimensions exist");
        try {
            from_scene = load_scene(*file);
        } catch (const scene_error& e) {
            throw usage_error(std::string("invalid scene: ") + e.what());
        }
    }
    const film_config scene_film = from_scene ? from_scene->film : film_config{};
    auto film_default = [&](uint64_t plain, uint64_t from_file) {
        return std::to_string(from_scene ? from_file : plain);
    };
    film_config film;
    film.sampler = *parse_sampler(parse_choice(
        "--sampler",
        args.value("--sampler")
            .value_or(from_scene ? std::string(sampler_name(scene_film.sampler)) : "zero-two"),
        sampler_names_list()));
    film.width = static_cast<uint32_t>(parse_unsigned(
        "--width", args.value("--width").value_or(film_default(64, scene_film.width)), 1,
        max_film_side));
    film.height = static_cast<uint32_t>(parse_unsigned(
        "--height", args.value("--height").value_or(film_default(64, scene_film.height)), 1,
        max_film_side));
    film.spp = static_cast<uint32_t>(parse_unsigned(
        "--spp", args.value("--spp").value_or(film_default(16, scene_film.spp)), 1, max_spp));
    film.seed = parse_unsigned(
        "--seed", args.value("--seed").value_or(film_default(0, scene_film.seed)), 0, UINT64_MAX);
    const std::string randomize =
        parse_choice("--randomize", args.value("--randomize").value_or("default"),
                     {"default", "none", "scramble"});
    film.randomize = *parse_randomize(randomize);
    film.jitter = !args.flag("--no-jitter"); // sampler/randomize pairs: checked by the engine
    scene_request request = from_scene ? sampling_for(*from_scene).request : scene_request{};
    request.lens = request.lens || args.flag("--lens");
    request.time = request.time || args.flag("--time");
    for (uint32_t n : parse_sizes(args, "--array1d", max_array_size))
        request.arrays_1d.push_back(n); // after the scene's arrays, if any (refused above)
    for (uint32_t n : parse_sizes(args, "--array2d", max_array_size))
        request.arrays_2d.push_back(n);
    const uint32_t threads = static_cast<uint32_t>(
        parse_unsigned("--threads", args.value("--threads").value_or("0"), 0, 1024));
    const std::string isa = args.value("--isa").value_or("auto");
    const std::string out = args.required("--out");
    const bool to_stdout = out == "-";
    const std::string sidecar =
        to_stdout ? args.value("--sidecar").value_or("") : sidecar_path(out);
    if (!to_stdout && args.value("--sidecar"))
        throw usage_error("--sidecar is for --out - (a file output has FILE.json beside it)");
    if (!sidecar.empty() &&
        (sidecar.size() < 6 || sidecar.compare(sidecar.size() - 5, 5, ".json") != 0))
        throw usage_error("--sidecar must name a file ending in .json, got '" + sidecar + "'");
    if (to_stdout && isatty(1))
        throw usage_error("--out - writes binary .npy data to stdout; redirect it to a file or a "
                          "pipe");

    std::optional<engine> maybe_engine;
    try {
        maybe_engine.emplace(film, request, isa);
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }
    const engine& eng = *maybe_engine;
    const sample_layout& layout = eng.layout();
    const uint64_t columns = layout.columns.size();
    const unsigned __int128 elements =
        static_cast<unsigned __int128>(film.width) * film.height * layout.spp * columns;
    const uint64_t bytes = checked_bytes(elements, "this film");
    for (const std::string& w : layout.warnings)
        std::fprintf(stderr, "strata: warning: %s\n", w.c_str());

    // Tiles: bounded memory.  8 bytes per value in flight (fractions and floats).
    const uint64_t pixel_bytes = uint64_t{layout.spp} * columns * 8;
    constexpr uint64_t tile_budget = uint64_t{64} << 20, tile_limit = uint64_t{1} << 30;
    if (pixel_bytes > (uint64_t{2} << 30))
        throw usage_error("one pixel needs " + std::to_string(pixel_bytes) +
                          " bytes of tile memory (spp x columns x 8); lower --spp or the arrays");
    generate_options options;
    options.threads = threads;
    if (const auto tile = args.value("--tile")) {
        std::tie(options.tile_width, options.tile_height) = parse_tile(*tile);
        if (uint64_t{options.tile_width} * options.tile_height * pixel_bytes > tile_limit)
            throw usage_error("--tile " + *tile +
                              " needs more than 1 GiB per tile at this spp; "
                              "use a smaller tile");
    } else {
        while ((options.tile_width > 1 || options.tile_height > 1) &&
               uint64_t{options.tile_width} * options.tile_height * pixel_bytes > tile_budget) {
            if (options.tile_width >= options.tile_height)
                options.tile_width /= 2;
            else
                options.tile_height /= 2;
        }
    }
    std::vector<std::string> names;
    for (const column& c : layout.columns)
        names.push_back(c.name);
    auto sidecar_json = [&](const std::string& checksum) {
        std::ostringstream json;
        json << "{\n";
        json << "  \"version\": " << json_string(version_string) << ",\n";
        json << "  \"sampler\": " << json_string(sampler_name(film.sampler)) << ",\n";
        json << "  \"seed\": " << film.seed << ",\n";
        json << "  \"width\": " << film.width << ",\n";
        json << "  \"height\": " << film.height << ",\n";
        json << "  \"spp\": " << layout.spp << ",\n";
        json << "  \"requested_spp\": " << film.spp << ",\n";
        json << "  \"randomize\": " << json_string(randomize) << ",\n";
        json << "  \"jitter\": " << (film.jitter ? "true" : "false") << ",\n";
        if (const auto file = args.value("--scene"))
            json << "  \"scene\": " << json_string(*file) << ",\n";
        if (film.sampler == sampler_kind::stratified)
            json << "  \"strata\": [" << layout.strata_x << ", " << layout.strata_y << "],\n";
        json << "  \"isa\": " << json_string(eng.isa()) << ",\n";
        json << "  \"dtype\": \"float32\",\n";
        json << "  \"shape\": [" << film.height << ", " << film.width << ", " << layout.spp << ", "
             << columns << "],\n";
        json << "  \"columns\": " << json_strings(names) << ",\n";
        json << "  \"warnings\": " << json_strings(layout.warnings) << ",\n";
        json << checksum << "\n}\n";
        return json.str();
    };
    if (to_stdout) {
        const auto [data_bytes, crc] = stream_film(eng, threads);
        if (!sidecar.empty())
            write_text_atomically(sidecar, sidecar_json(checksum_json(data_bytes, crc)));
        return 0;
    }
    check_disk(out, bytes);

    install_interrupt_cleanup();
    atomic_output file(out, sidecar, {film.height, film.width, layout.spp, columns});
    progress_meter meter("generate", "tiles");
    options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
    const uint64_t spp = layout.spp;
    eng.generate(options, [&](const tile_buffer& tile) {
        thread_local std::vector<float> row; // per worker, reused: no allocation per tile
        for (uint32_t y = 0; y < tile.rect.height; ++y) {
            interleave_row(tile, y, row);
            const uint64_t first =
                ((uint64_t{tile.rect.y0} + y) * film.width + tile.rect.x0) * spp * columns;
            file.write(first, row.data(), row.size());
        }
    });

    file.commit(sidecar_json(file.checksum_fields()));
    return 0;
}

int command_points(const std::vector<std::string>& words) {
    const arguments args(
        words, {"--sequence", "--count", "--start", "--dims", "--scramble", "--seed", "--out"});
    const std::string sequence = parse_choice(
        "--sequence", args.required("--sequence"),
        {"vdc", "sobol02", "halton", "hammersley", "halton-zaremba", "hammersley-zaremba"});
    const uint64_t count =
        parse_unsigned("--count", args.required("--count"), 1, uint64_t{1} << 40);
    const uint64_t start =
        parse_unsigned("--start", args.value("--start").value_or("0"), 0, UINT64_MAX - (count - 1));
    const bool binary = sequence == "vdc" || sequence == "sobol02";
    const bool hammersley = sequence.rfind("hammersley", 0) == 0;
    const std::string scramble =
        parse_choice("--scramble", args.value("--scramble").value_or("none"),
                     binary ? std::vector<std::string>{"none", "xor"}
                            : std::vector<std::string>{"none", "xor", "digit-permutation"});
    const uint64_t seed =
        parse_unsigned("--seed", args.value("--seed").value_or("0"), 0, UINT64_MAX);
    uint64_t dims = sequence == "sobol02" ? 2 : sequence == "vdc" ? 1 : 2;
    if (const auto d = args.value("--dims")) {
        // vdc and sobol02 have a fixed dimension; the parse only accepts that value.
        dims = binary ? parse_unsigned("--dims", *d, dims, dims)
                      : parse_unsigned("--dims", *d, 1, prime_count() + (hammersley ? 1 : 0));
    }
    const std::string out = args.required("--out");
    const std::string sidecar = sidecar_path(out);
    const uint64_t bytes = checked_bytes(static_cast<unsigned __int128>(count) * dims, "--count");
    check_disk(out, bytes);

    radical_inverse_spec spec;
    spec.fold =
        sequence.find("zaremba") != std::string::npos ? digit_fold::zaremba : digit_fold::none;
    spec.scramble = scramble == "none"  ? digit_scramble::none
                    : scramble == "xor" ? digit_scramble::shift
                                        : digit_scramble::permutation;
    spec.seed = seed;
    const uint32_t key = reference::seed_key(seed);
    const uint32_t xor_x = scramble == "xor" ? reference::absorb(key, 1) : 0u;
    const uint32_t xor_y = scramble == "xor" ? reference::absorb(key, 2) : 0u;

    install_interrupt_cleanup();
    atomic_output file(out, sidecar, {count, dims});
    progress_meter meter("points", "points");
    constexpr uint64_t chunk_rows = 1 << 16;
    std::vector<float> chunk;
    for (uint64_t first = 0; first < count; first += chunk_rows) {
        const uint64_t rows = std::min(chunk_rows, count - first);
        chunk.assign(rows * dims, 0.0f);
        for (uint64_t r = 0; r < rows; ++r) {
            const uint64_t row = first + r, index = start + row;
            float* p = chunk.data() + r * dims;
            if (sequence == "vdc") {
                p[0] = to_unit_float(van_der_corput64(index, xor_x));
            } else if (sequence == "sobol02") {
                p[0] = to_unit_float(van_der_corput64(index, xor_x));
                p[1] = to_unit_float(sobol2_64(index, xor_y));
            } else {
                for (uint64_t j = 0; j < dims; ++j) {
                    if (hammersley && j == 0) {
                        p[0] = hammersley_first_float(row, count);
                        continue;
                    }
                    spec.base = prime(static_cast<uint32_t>(hammersley ? j - 1 : j));
                    p[j] = radical_inverse_float(spec, index);
                }
            }
        }
        file.write(first * dims, chunk.data(), chunk.size());
        meter.update(first + rows, count);
    }
    std::ostringstream json;
    json << "{\n  \"version\": " << json_string(version_string) << ",\n";
    json << "  \"sequence\": " << json_string(sequence) << ",\n";
    json << "  \"count\": " << count << ",\n  \"start\": " << start << ",\n";
    json << "  \"dims\": " << dims << ",\n  \"scramble\": " << json_string(scramble) << ",\n";
    json << "  \"seed\": " << seed << ",\n  \"dtype\": \"float32\",\n";
    json << "  \"shape\": [" << count << ", " << dims << "],\n";
    json << file.checksum_fields() << "\n}\n";
    file.commit(json.str());
    return 0;
}

int command_info() {
    std::printf("strata %s\n", version_string);
    std::printf("isas compiled in:\n");
    for (const isa_info& isa : list_isas())
        std::printf("  %-10s %-9s %s\n", isa.name.c_str(), isa.supported ? "supported" : "no-cpu",
                    isa.description.c_str());
    std::printf("dispatch picks: %s\n", default_isa().c_str());
    return 0;
}

} // namespace

int run(int argc, char** argv) {
    if (argc < 2) {
        std::fputs(usage_text, stderr);
        return 2;
    }
    const std::string command = argv[1];
    const std::vector<std::string> words(argv + 2, argv + argc);
    for (const std::string& w : words)
        if (w == "--help" || w == "-h") {
            std::fputs(usage_text, stdout);
            return 0;
        }
    try {
        if (command == "generate") return command_generate(words);
        if (command == "points") return command_points(words);
        if (command == "verify") return command_verify(words);
        if (command == "quality") return command_quality(words);
        if (command == "render") return command_render(words);
        if (command == "info") {
            if (!words.empty()) throw usage_error("info takes no options");
            return command_info();
        }
        if (command == "help" || command == "--help" || command == "-h") {
            std::fputs(usage_text, stdout);
            return 0;
        }
        if (command == "--version") {
            std::printf("strata %s\n", version_string);
            return 0;
        }
        throw usage_error("unknown command '" + command +
                          "' (commands: points generate verify info help)");
    } catch (const usage_error& e) {
        std::fprintf(stderr, "strata: error: %s\n(run 'strata help' for usage)\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "strata: error: %s\n", e.what());
        return 1;
    }
}

} // namespace strata::cli

int main(int argc, char** argv) {
    return strata::cli::run(argc, argv);
}

// SPDX-License-Identifier: MIT
// `strata render`: the example renderer, with its RMSE against a cached converged reference.
#include "arguments.hpp"
#include "commands.hpp"
#include "common/json_text.hpp"
#include "common/staged_file.hpp"
#include "progress.hpp"
#include "render/renderer.hpp"
#include "strata/version.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>

namespace strata::cli {

namespace {

/// FNV-1a over the bytes: a cache key, not a security measure (the cache is private: see
/// make_private_directory and read_own_file).
uint64_t fnv1a(const std::string& bytes) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 0x100000001b3ull;
    }
    return h;
}

std::string default_cache_directory() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
        return std::string(xdg) + "/strata";
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
        return std::string(home) + "/.cache/strata";
    return ".strata-cache";
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Render, turning the library's argument errors (an ISA this CPU lacks, a film beyond the
/// renderer's limits) into usage errors.
render::image render_or_refuse(const scene& s, const render::render_options& options) {
    try {
        return render::render_scene(s, options);
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }
}

} // namespace

render_job parse_render(const std::vector<std::string>& words) {
    std::vector<std::string> allowed = film_option_names;
    allowed.insert(allowed.end(), {"--scene", "--out", "--threads", "--isa", "--reference-spp",
                                   "--reference-cache"});
    const arguments args(words, allowed, {"--no-jitter", "--blue-noise"});
    render_job job;
    job.scene_file = args.required("--scene");
    job.out = args.required("--out");
    if (job.out.size() <= 4 || job.out.compare(job.out.size() - 4, 4, ".png") != 0)
        throw usage_error("--out must name a file ending in .png, got '" +
                          apps::clip_for_message(job.out) + "'");
    try {
        // Read once: the same text is parsed and keys the reference cache.
        job.scene_text = read_scene_file(job.scene_file);
    } catch (const scene_error& e) {
        throw usage_error(std::string("invalid scene: ") + e.what());
    }
    try {
        job.scene_description = parse_scene(job.scene_text);
    } catch (const scene_error& e) {
        throw usage_error(std::string("invalid scene: ") + e.what() + " (in '" +
                          apps::clip_for_message(job.scene_file) + "')");
    }
    scene& s = job.scene_description;
    s.film = parse_film_options(args, s.film);
    job.threads = parse_threads(args);
    job.isa = parse_isa_option(args);
    job.reference_spp = static_cast<uint32_t>(parse_unsigned(
        "--reference-spp", args.value("--reference-spp").value_or("1024"), 0, 1u << 16));
    job.reference_cache = args.value("--reference-cache").value_or(default_cache_directory());
    refuse_input_as_output("--out", job.out);
    // What the encoder accepts, checked before the minutes of rendering.
    for (const auto& [option, side] :
         {std::pair{"--width", s.film.width}, std::pair{"--height", s.film.height}})
        if (side > render::max_png_side())
            throw usage_error(std::string("render: ") + option + " must be at most " +
                              std::to_string(render::max_png_side()) +
                              " (the longest side libpng writes), got " + std::to_string(side));
    try {
        const sample_layout layout = resolve_layout(s.film, sampling_for(s).request);
        if (uint64_t{s.film.width} * s.film.height > render::max_image_pixels)
            throw usage_error("render: --width x --height must be at most 2^28 pixels (16384 x "
                              "16384), got " +
                              std::to_string(uint64_t{s.film.width} * s.film.height));
        if (uint64_t{layout.spp} * layout.columns.size() > render::max_pixel_values)
            throw usage_error("render: spp x columns must be at most 2^24 (one pixel's samples "
                              "in one buffer), got " +
                              std::to_string(uint64_t{layout.spp} * layout.columns.size()));
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }
    return job;
}

int run_render(const render_job& job) {
    const scene& s = job.scene_description;
    // Every destination is checked before the minutes of rendering: the cache directory, and
    // the PNG's directory (its temporary is created now, published last, after the reference).
    if (job.reference_spp > 0) apps::make_private_directory(job.reference_cache);
    apps::staged_file png(job.out);
    render::render_options options;
    options.threads = job.threads;
    options.isa = job.isa;

    render::image img;
    double seconds = 0;
    {
        progress_meter meter("render", "tiles");
        options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
        const auto start = std::chrono::steady_clock::now();
        img = render_or_refuse(s, options);
        seconds = seconds_since(start);
    }

    // The converged reference: zero-two at reference_spp with an independent seed, cached by the
    // scene's text, size and sample count.
    double error = -1;
    if (job.reference_spp > 0) {
        const uint64_t key =
            fnv1a(job.scene_text + "|" + std::to_string(s.film.width) + "x" +
                  std::to_string(s.film.height) + "|" + std::to_string(job.reference_spp) + "|" +
                  version_string + "|renderer " + std::to_string(render::renderer_revision));
        char name[40];
        std::snprintf(name, sizeof name, "/reference-%016llx.bin",
                      static_cast<unsigned long long>(key));
        const std::string reference_path = job.reference_cache + name;
        render::image reference;
        const auto cached =
            apps::read_own_file(reference_path, 16 + uint64_t{img.width} * img.height * 4);
        if (!cached || !render::decode_image(*cached, reference) || reference.width != img.width ||
            reference.height != img.height) {
            scene ref = s;
            ref.film.sampler = sampler_kind::zero_two;
            ref.film.randomize = randomize_mode::standard;
            ref.film.jitter = true;
            ref.film.spp = job.reference_spp;
            ref.film.seed = s.film.seed ^ 0x5eed5eed5eedull;
            ref.film.frame = 0;          // converged: no frame of its own (the cache key has none)
            ref.film.blue_noise = false; // zero-two has no tables
            progress_meter meter("reference", "tiles");
            options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
            reference = render_or_refuse(ref, options);
            apps::write_file_atomically(reference_path, render::encode_image(reference));
        }
        error = render::rmse(img, reference);
    }
    const std::string bytes = render::encode_png(img);
    png.write(bytes.data(), bytes.size());
    apps::publish({&png});

    nlohmann::ordered_json line;
    line["scene"] = job.scene_file;
    line["sampler"] = sampler_name(s.film.sampler);
    line["randomize"] = randomize_name(s.film.randomize);
    line["jitter"] = s.film.jitter;
    line["frame"] = s.film.frame;
    line["blue_noise"] = s.film.blue_noise;
    line["spp"] = resolve_layout(s.film, sampling_for(s).request).spp;
    line["width"] = s.film.width;
    line["height"] = s.film.height;
    line["seconds"] = seconds;
    line["rmse"] = error >= 0 ? nlohmann::ordered_json(error) : nlohmann::ordered_json(nullptr);
    line["reference_spp"] = job.reference_spp;
    line["out"] = job.out;
    std::cout << apps::json_document(line, -1);
    return 0;
}

} // namespace strata::cli

// SPDX-License-Identifier: MIT
// `strata render`: the example renderer, with its RMSE against a cached converged reference.
#include "arguments.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "render/renderer.hpp"
#include "strata/version.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace strata::cli {

namespace {

/// FNV-1a over the bytes: a cache key, not a security measure.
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

std::string json_number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

} // namespace

int command_render(const std::vector<std::string>& words) {
    const arguments args(words,
                         {"--scene", "--out", "--sampler", "--spp", "--seed", "--randomize",
                          "--no-jitter", "--width", "--height", "--threads", "--isa",
                          "--reference-spp", "--reference-cache"},
                         {"--no-jitter"});
    const std::string scene_file = args.required("--scene");
    const std::string out = args.required("--out");
    if (out.size() < 5 || out.compare(out.size() - 4, 4, ".png") != 0)
        throw usage_error("--out must name a file ending in .png, got '" + out + "'");
    // Read once: the same text is parsed and keys the reference cache.
    std::ifstream in(scene_file, std::ios::binary);
    if (!in) throw usage_error("cannot read scene file '" + scene_file + "'");
    const std::string scene_text((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
    scene s;
    try {
        s = parse_scene(scene_text);
    } catch (const scene_error& e) {
        throw usage_error(std::string("invalid scene: ") + e.what() + " (in '" + scene_file + "')");
    }
    // Command-line overrides of the scene's film.
    if (auto v = args.value("--sampler")) {
        s.film.sampler = *parse_sampler(parse_choice("--sampler", *v, sampler_names_list()));
    }
    if (auto v = args.value("--spp"))
        s.film.spp = static_cast<uint32_t>(parse_unsigned("--spp", *v, 1, 1u << 16));
    if (auto v = args.value("--seed")) s.film.seed = parse_unsigned("--seed", *v, 0, UINT64_MAX);
    if (auto v = args.value("--randomize"))
        s.film.randomize =
            *parse_randomize(parse_choice("--randomize", *v, {"default", "none", "scramble"}));
    if (args.flag("--no-jitter")) s.film.jitter = false;
    if (auto v = args.value("--width"))
        s.film.width = static_cast<uint32_t>(parse_unsigned("--width", *v, 1, 16384));
    if (auto v = args.value("--height"))
        s.film.height = static_cast<uint32_t>(parse_unsigned("--height", *v, 1, 16384));
    render::render_options options;
    options.threads = static_cast<uint32_t>(
        parse_unsigned("--threads", args.value("--threads").value_or("0"), 0, 1024));
    options.isa = args.value("--isa").value_or("auto");
    const auto reference_spp = static_cast<uint32_t>(parse_unsigned(
        "--reference-spp", args.value("--reference-spp").value_or("1024"), 0, 1u << 16));
    try {
        resolve_layout(s.film, sampling_for(s).request);
    } catch (const std::invalid_argument& e) {
        throw usage_error(e.what());
    }

    render::image img;
    double seconds = 0;
    {
        progress_meter meter("render", "tiles");
        options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
        const auto start = std::chrono::steady_clock::now();
        try {
            img = render::render_scene(s, options);
        } catch (const std::invalid_argument& e) {
            throw usage_error(e.what()); // e.g. an ISA this CPU lacks
        }
        seconds = seconds_since(start);
    }
    render::write_png(out, img);

    // The converged reference: zero-two at reference_spp with an independent seed, cached by the
    // scene's text, size and sample count.
    std::string reference_path;
    double error = -1;
    if (reference_spp > 0) {
        const std::string cache =
            args.value("--reference-cache").value_or(default_cache_directory());
        std::filesystem::create_directories(cache);
        const uint64_t key =
            fnv1a(scene_text + "|" + std::to_string(s.film.width) + "x" +
                  std::to_string(s.film.height) + "|" + std::to_string(reference_spp) + "|" +
                  version_string + "|renderer " + std::to_string(render::renderer_revision));
        char name[40];
        std::snprintf(name, sizeof name, "/reference-%016llx.bin",
                      static_cast<unsigned long long>(key));
        reference_path = cache + name;
        render::image reference;
        if (!render::load_image(reference_path, reference) || reference.width != img.width ||
            reference.height != img.height) {
            scene ref = s;
            ref.film.sampler = sampler_kind::zero_two;
            ref.film.randomize = randomize_mode::standard;
            ref.film.jitter = true;
            ref.film.spp = reference_spp;
            ref.film.seed = s.film.seed ^ 0x5eed5eed5eedull;
            progress_meter meter("reference", "tiles");
            options.progress = [&](uint64_t done, uint64_t total) { meter.update(done, total); };
            reference = render::render_scene(ref, options);
            render::save_image(reference_path, reference);
        }
        error = render::rmse(img, reference);
    }
    std::cout << "{\"scene\": \"" << scene_file << "\", \"sampler\": \""
              << sampler_name(s.film.sampler) << "\", \"randomize\": \""
              << randomize_name(s.film.randomize)
              << "\", \"jitter\": " << (s.film.jitter ? "true" : "false")
              << ", \"spp\": " << resolve_layout(s.film, sampling_for(s).request).spp
              << ", \"width\": " << s.film.width << ", \"height\": " << s.film.height
              << ", \"seconds\": " << json_number(seconds)
              << ", \"rmse\": " << (error >= 0 ? json_number(error) : "null")
              << ", \"reference_spp\": " << reference_spp << ", \"out\": \"" << out << "\"}\n";
    return 0;
}

} // namespace strata::cli

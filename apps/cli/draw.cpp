// SPDX-License-Identifier: MIT
// `strata draw`: the values a path tracer draws for a batch of rays (engine::draw), as a float32
// .npy of shape (components, n) with its JSON sidecar.
#include "arguments.hpp"
#include "commands.hpp"
#include "common/json_text.hpp"
#include "npy.hpp"

#include "strata/strata.hpp"

#include <algorithm>
#include <numeric>
#include <random>

namespace strata::cli {

namespace {

/// pbrt-v4's wavefront draws of depth k: light uc (1D) and u (2D), BSDF uc and u, roulette.
std::vector<draw_request> depth_draws(uint32_t depth) {
    const uint32_t d = 6 + 7 * depth;
    return {{d, 1}, {d + 1, 2}, {d + 3, 1}, {d + 4, 2}, {d + 6, 1}};
}

/// "D" or "D:S" (S in {1, 2}).
draw_request parse_draw(const std::string& text) {
    const size_t colon = text.find(':');
    const std::string d = text.substr(0, colon);
    const uint32_t size =
        colon == std::string::npos
            ? 1
            : static_cast<uint32_t>(parse_unsigned("--draw's size", text.substr(colon + 1), 1, 2));
    const auto dimension = static_cast<uint32_t>(
        parse_unsigned("--draw's dimension", d, 0, max_draw_dimension - size));
    return {dimension, size};
}

} // namespace

draw_job parse_draw(const std::vector<std::string>& words) {
    const arguments args(words,
                         {"--sampler", "--width", "--height", "--spp", "--seed", "--randomize",
                          "--no-jitter", "--blue-noise", "--frame", "--rays", "--queue", "--sample",
                          "--draw", "--depth", "--threads", "--isa", "--out"},
                         {"--no-jitter", "--blue-noise"});
    draw_job job;
    film_config defaults;
    defaults.width = defaults.height = 256;
    defaults.spp = 16;
    job.film = parse_film_options(args, defaults);
    job.isa = parse_isa_option(args);
    job.threads = parse_threads(args);
    job.rays_file = args.value("--rays");
    if (job.rays_file && (args.value("--queue") || args.value("--sample")))
        throw usage_error("--rays and --queue/--sample exclude each other: the rays come from "
                          "the file or from a generated queue");
    job.queue = parse_choice("--queue", args.value("--queue").value_or("coherent"),
                             {"coherent", "scattered"});
    job.sample = static_cast<uint32_t>(
        parse_unsigned("--sample", args.value("--sample").value_or("0"), 0, max_spp - 1));
    for (const std::string& d : args.values("--draw"))
        job.draws.push_back(parse_draw(d));
    if (const auto depth = args.value("--depth")) {
        if (!job.draws.empty()) throw usage_error("--draw and --depth exclude each other");
        job.draws = depth_draws(static_cast<uint32_t>(
            parse_unsigned("--depth", *depth, 0, (max_draw_dimension - 13) / 7)));
    }
    if (job.draws.empty()) job.draws = depth_draws(0);
    if (job.draws.size() > max_draw_requests)
        throw usage_error("--draw may be given at most " + std::to_string(max_draw_requests) +
                          " times");
    const uint64_t pixels = uint64_t{job.film.width} * job.film.height;
    if (!job.rays_file && pixels > max_draw_rays)
        throw usage_error("a generated queue holds every pixel: --width x --height must be at "
                          "most " +
                          std::to_string(max_draw_rays) + ", got " + std::to_string(pixels));
    job.out = args.required("--out");
    if (job.out.size() <= 4 || job.out.compare(job.out.size() - 4, 4, ".npy") != 0)
        throw usage_error("--out must name a file ending in .npy, got '" +
                          apps::clip_for_message(job.out) + "'");
    return job;
}

int run_draw(const draw_job& job) {
    const engine e(job.film, {}, job.isa);
    ray_columns rays;
    if (job.rays_file) {
        rays = read_rays_npy(*job.rays_file, max_draw_rays, "--rays");
    } else {
        if (job.sample >= e.layout().spp)
            throw usage_error("--sample must be in [0, " + std::to_string(e.layout().spp - 1) +
                              "] (the effective spp), got " + std::to_string(job.sample));
        const uint32_t pixels = job.film.width * job.film.height;
        rays.pixels.resize(pixels);
        std::iota(rays.pixels.begin(), rays.pixels.end(), 0u);
        rays.samples.assign(pixels, job.sample);
        if (job.queue == "scattered") {
            std::mt19937_64 rng(job.film.seed);
            std::shuffle(rays.pixels.begin(), rays.pixels.end(), rng);
            for (uint32_t& s : rays.samples)
                s = static_cast<uint32_t>(rng() % e.layout().spp);
        }
    }
    refuse_input_as_output("--out", job.out, "write the draws to another file");
    uint64_t components = 0;
    for (const draw_request& d : job.draws)
        components += d.size;
    const uint64_t n = rays.pixels.size();
    std::vector<float> values(components * n);
    try { // the engine checks every ray before it writes anything
        e.draw(rays.pixels, rays.samples, job.draws, values, job.threads);
    } catch (const std::invalid_argument& bad) {
        if (!job.rays_file) throw; // a generated queue is valid by construction
        throw usage_error("--rays '" + apps::clip_for_message(*job.rays_file) +
                          "' (rows: " + bad.what() + ")");
    }

    const std::string sidecar_path = job.out.substr(0, job.out.size() - 4) + ".json";
    refuse_input_as_output("the sidecar", sidecar_path, "name --out differently");
    npy_output data(job.out, {components, n});
    apps::staged_file json(sidecar_path);
    data.write(0, values.data(), values.size());
    const file_checksum sum = data.checksum();
    nlohmann::ordered_json j;
    j["version"] = version_string;
    j["sampler"] = sampler_name(job.film.sampler);
    j["randomize"] = randomize_name(job.film.randomize);
    j["seed"] = job.film.seed;
    j["frame"] = job.film.frame;
    j["blue_noise"] = job.film.blue_noise;
    j["width"] = job.film.width;
    j["height"] = job.film.height;
    j["spp"] = e.layout().spp;
    j["isa"] = e.isa();
    j["vectorized"] = e.vectorized();
    j["rays"] = job.rays_file ? nlohmann::ordered_json(*job.rays_file)
                              : nlohmann::ordered_json(job.queue + " queue");
    nlohmann::ordered_json planes = nlohmann::ordered_json::array();
    for (const draw_request& d : job.draws)
        for (uint32_t c = 0; c < d.size; ++c)
            planes.push_back({{"dimension", d.dimension + c},
                              {"draw", d.dimension},
                              {"size", d.size},
                              {"component", c}});
    j["planes"] = planes;
    describe_npy(j, {components, n}, sum);
    const std::string text = apps::json_document(j);
    json.write(text.data(), text.size());
    apps::publish({&data.file(), &json});
    return 0;
}

} // namespace strata::cli

// SPDX-License-Identifier: MIT
// `strata points`: the first points of a low-discrepancy sequence as a float32 .npy.
#include "common/points.hpp"
#include "arguments.hpp"
#include "commands.hpp"
#include "common/json_text.hpp"
#include "npy.hpp"
#include "progress.hpp"

#include "strata/strata.hpp"

#include <algorithm>

namespace strata::cli {

namespace {

bool is_binary(const std::string& sequence) {
    return sequence == "vdc" || sequence == "sobol02";
}

} // namespace

points_job parse_points(const std::vector<std::string>& words) {
    const arguments args(words, {"--sequence", "--count", "--start", "--dims", "--scramble",
                                 "--seed", "--scramble-seed", "--out"});
    points_job job;
    job.sequence = parse_choice("--sequence", args.required("--sequence"), apps::point_sequences());
    job.count = parse_unsigned("--count", args.required("--count"), 1, uint64_t{1} << 40);
    job.start = parse_unsigned("--start", args.value("--start").value_or("0"), 0,
                               UINT64_MAX - (job.count - 1));
    const bool binary = is_binary(job.sequence);
    const bool hammersley = job.sequence.rfind("hammersley", 0) == 0;
    const bool sobol = job.sequence == "sobol";
    job.scramble = parse_choice("--scramble", args.value("--scramble").value_or("none"),
                                apps::point_scrambles(job.sequence));
    job.seed = parse_unsigned("--seed", args.value("--seed").value_or("0"), 0, UINT64_MAX);
    if (const auto raw = args.value("--scramble-seed")) {
        if (!sobol) throw usage_error("--scramble-seed is for --sequence sobol");
        if (args.value("--seed"))
            throw usage_error("--scramble-seed and --seed exclude each other: the first gives "
                              "every dimension one raw 32-bit seed, the second derives one per "
                              "dimension");
        job.scramble_seed =
            static_cast<uint32_t>(parse_unsigned("--scramble-seed", *raw, 0, UINT32_MAX));
    }
    job.dims = job.sequence == "vdc" ? 1 : 2;
    if (const auto d = args.value("--dims")) {
        // vdc and sobol02 have a fixed dimension; the parse only accepts that value.
        job.dims = binary  ? parse_unsigned("--dims", *d, job.dims, job.dims)
                   : sobol ? parse_unsigned("--dims", *d, 1, sobol_dimensions)
                           : parse_unsigned("--dims", *d, 1, prime_count() + (hammersley ? 1 : 0));
    }
    if (sobol && (job.start >= sobol_index_limit || job.count > sobol_index_limit - job.start))
        throw usage_error("--start + --count must be at most 2^52 for --sequence sobol (its "
                          "generator matrices have 52 columns), got --start " +
                          std::to_string(job.start));
    job.out = args.required("--out");
    if (job.out.size() <= 4 || job.out.compare(job.out.size() - 4, 4, ".npy") != 0)
        throw usage_error("--out must name a file ending in .npy, got '" +
                          apps::clip_for_message(job.out) + "'");
    if ((static_cast<unsigned __int128>(job.count) * job.dims * 4) >
        (static_cast<unsigned __int128>(1) << 62))
        throw usage_error("--count would need more than 2^62 bytes, beyond 64-bit file offsets");
    return job;
}

int run_points(const points_job& job) {
    const uint64_t count = job.count, dims = job.dims;
    uint64_t free_bytes = 0;
    const uint64_t bytes = count * dims * 4 + 4096;
    if (const char* skip = std::getenv("STRATA_TEST_IGNORE_FREE_SPACE");
        !(skip && *skip == '1') && apps::free_bytes_near(job.out, free_bytes) && bytes > free_bytes)
        throw std::runtime_error("output needs " + std::to_string(bytes) + " bytes but only " +
                                 std::to_string(free_bytes) + " are free at '" +
                                 apps::clip_for_message(job.out) + "'");
    apps::points_request request;
    request.sequence = job.sequence;
    request.count = count;
    request.start = job.start;
    request.dims = dims;
    request.scramble = job.scramble;
    request.seed = job.seed;
    request.scramble_seed = job.scramble_seed;
    apps::check_points(request, "--"); // parse_points checked the same; kept as the contract

    const std::string sidecar_path = job.out.substr(0, job.out.size() - 4) + ".json";
    npy_output data(job.out, {count, dims});
    apps::staged_file json(sidecar_path);
    progress_meter meter("points", "points");
    const uint64_t chunk_rows = std::max<uint64_t>(1, (uint64_t{1} << 20) / dims);
    std::vector<float> chunk;
    for (uint64_t first = 0; first < count; first += chunk_rows) {
        const uint64_t rows = std::min(chunk_rows, count - first);
        chunk.resize(rows * dims);
        apps::fill_points(request, first, rows, chunk.data());
        data.write(first * dims, chunk.data(), chunk.size());
        meter.update(first + rows, count);
    }
    const file_checksum sum = data.checksum();
    nlohmann::ordered_json j;
    j["version"] = version_string;
    j["sequence"] = job.sequence;
    j["count"] = count;
    j["start"] = job.start;
    j["dims"] = dims;
    j["scramble"] = job.scramble;
    j["seed"] = job.seed;
    if (job.scramble_seed) j["scramble_seed"] = *job.scramble_seed;
    describe_npy(j, {count, dims}, sum);
    const std::string text = apps::json_document(j);
    json.write(text.data(), text.size());
    apps::publish({&data.file(), &json});
    return 0;
}

} // namespace strata::cli

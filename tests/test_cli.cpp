// SPDX-License-Identifier: MIT
// The `strata` command line: outputs, sidecars, and every error path (exit codes, messages, no
// files left behind).
#include "cli_fixture.hpp"
#include "sampler_test_util.hpp"

#include "quality/report.hpp"
#include "strata/convert.hpp"
#include "strata/sequences.hpp"
#include "strata/version.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <zlib.h>

namespace {

namespace fs = std::filesystem;

TEST_F(Cli, GenerateWritesTheEngineOutputAndSidecar) {
    const result r = run("generate --sampler stratified --width 5 --height 3 --spp 6 --seed 9 "
                         "--lens --time --array1d 2 --array2d 3 --tile 2x2 --threads 2 --out " +
                         path("film.npy"));
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<uint64_t> shape;
    const auto data = read_npy(path("film.npy"), shape);
    ASSERT_EQ(shape, (std::vector<uint64_t>{3, 5, 6, 13}));
    ASSERT_EQ(data.size(), 3u * 5 * 6 * 13);

    strata::film_config f = strata::test::film_of(strata::sampler_kind::stratified, 6, 5, 3, 9);
    strata::scene_request req;
    req.lens = req.time = true;
    req.arrays_1d = {2};
    req.arrays_2d = {3};
    const strata::engine e(f, req);
    for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 5; ++x) {
            const auto p = strata::test::fetch_pixel(e, x, y);
            for (uint32_t s = 0; s < 6; ++s)
                for (uint32_t c = 0; c < 13; ++c)
                    ASSERT_EQ(data[((y * 5 + x) * 6 + s) * 13 + c],
                              strata::to_unit_float(p.values[c][s]));
        }
    const auto json = nlohmann::json::parse(slurp(path("film.json")));
    EXPECT_EQ(json["sampler"], "stratified");
    EXPECT_EQ(json["seed"], 9);
    EXPECT_EQ(json["width"], 5);
    EXPECT_EQ(json["height"], 3);
    EXPECT_EQ(json["spp"], 6);
    EXPECT_EQ(json["strata"], nlohmann::json::array({3, 2}));
    EXPECT_EQ(json["randomize"], "default");
    EXPECT_EQ(json["version"], "0.1.0");
    EXPECT_EQ(json["isa"], strata::default_isa());
    const std::vector<std::string> first{"image.x",       "image.y",        "lens.u",
                                         "lens.v",        "time",           "array1d[0][0]",
                                         "array1d[0][1]", "array2d[0][0].x"};
    ASSERT_GE(json["columns"].size(), first.size());
    for (size_t i = 0; i < first.size(); ++i)
        EXPECT_EQ(json["columns"][i], first[i]);
    EXPECT_EQ(outputs().size(), 2u); // no temporaries left
}

TEST_F(Cli, GenerateDefaultsAndZeroTwoRounding) {
    result r = run("generate --out " + path("d.npy"));
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<uint64_t> shape;
    read_npy(path("d.npy"), shape);
    EXPECT_EQ(shape, (std::vector<uint64_t>{64, 64, 16, 2}));
    r = run("generate --sampler zero-two --spp 100 --width 2 --height 2 --out " + path("z.npy"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("warning: zero-two needs a power-of-two spp: 100 rounded up to 128"),
              std::string::npos);
    const std::string json = slurp(path("z.json"));
    EXPECT_NE(json.find("\"spp\": 128"), std::string::npos);
    EXPECT_NE(json.find("\"requested_spp\": 100"), std::string::npos);
    EXPECT_NE(json.find("rounded up to 128"), std::string::npos);
}

TEST_F(Cli, RawPatternOption) {
    std::vector<uint64_t> shape;
    const auto d = produce("generate --sampler lhs --spp 4 --width 1 --height 1 --randomize none",
                           "l.npy", shape);
    ASSERT_EQ(shape, (std::vector<uint64_t>{1, 1, 4, 2}));
    for (int s = 0; s < 4; ++s)
        EXPECT_NEAR(d[s * 2], (s + 0.5) / 4, 1e-7);
}

TEST_F(Cli, UsageErrorsNameTheOptionAndRange) {
    expect_usage_error("generate --width 0", "--width must be in [1, 1048576]");
    expect_usage_error("generate --height 1048577", "--height must be in [1, 1048576]");
    expect_usage_error("generate --spp abc", "--spp must be an integer in [1, 16777216]");
    expect_usage_error("generate --spp 16777217", "--spp must be in [1, 16777216]");
    expect_usage_error("generate --sampler pmj03", "--sampler must be one of random|stratified");
    expect_usage_error("generate --seed -1",
                       "--seed must be an integer in [0, 18446744073709551615]");
    expect_usage_error("generate --seed 18446744073709551616", "--seed must be an integer");
    expect_usage_error("generate --frame 4294967296", "--frame must be in [0, 4294967295]");
    expect_usage_error("trace --frame -2 --out x.png", "--frame must be an integer");
    expect_usage_error("generate --sampler zero-two --blue-noise --out x.npy",
                       "blue_noise is not available for the zero-two sampler; samplers with "
                       "tables: sobol, lattice, pmj02");
    expect_usage_error("generate --sampler lattice --randomize none --blue-noise --out x.npy",
                       "blue_noise needs a randomized pattern");
    expect_usage_error("generate --sampler random --randomize none",
                       "randomize 'none' is not available for the random sampler");
    expect_usage_error("generate --sampler lhs --randomize scramble", "it takes default|none");
    expect_usage_error("generate --randomize some",
                       "--randomize must be one of default|none|scramble");
    expect_usage_error("generate --tile 0x4", "--tile must be WxH with W and H in [1, 4096]");
    expect_usage_error("generate --tile 16", "--tile must be WxH");
    expect_usage_error("generate --threads 5000", "--threads must be in [0, 1024]");
    expect_usage_error("generate --array1d 0", "--array1d must be in [1, 65536]");
    expect_usage_error("generate --isa avx9000", "--isa must be one of auto|");
    expect_usage_error("generate --bogus 1", "unknown option '--bogus'");
    expect_usage_error("generate --lens=1", "--lens takes no value");
    expect_usage_error("generate extra", "unexpected argument 'extra'");
    expect_usage_error("generate --width", "option --width needs a value");
    expect_usage_error("points --sequence vdc --count 4 --dims 2", "--dims must be in [1, 1]");
    expect_usage_error("points --sequence sobol02 --count 4 --scramble digit-permutation",
                       "--scramble must be one of none|xor");
    expect_usage_error("points --sequence halton", "missing required option --count");
    expect_usage_error("points --sequence halton --count 0", "--count must be in [1, ");
    expect_usage_error("points --sequence halton --count 2 --start 18446744073709551615",
                       "--start must be in [0, 18446744073709551614]");
    expect_usage_error("points --count 2 --sequence sobol3",
                       "--sequence must be one of vdc|sobol02");
    expect_usage_error("frobnicate", "unknown command 'frobnicate' (commands: points generate "
                                     "draw verify quality render trace info help)");

    result r = run("generate");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("missing required option --out"), std::string::npos);
    r = run("generate --out " + path("film.txt"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--out must name a file ending in .npy"), std::string::npos);
    r = run("");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("usage:"), std::string::npos);
    EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, HugeRequestsAreRefusedUpFront) {
    // 2^20 x 2^20 pixels x 2^24 spp x 2 columns is 2^69 bytes: beyond 64-bit offsets (usage).
    expect_usage_error("generate --width 1048576 --height 1048576 --spp 16777216", "2^62 bytes");
    // 2^40 samples x 2 columns x 4 bytes = 8 TiB: more than the disk holds (runtime failure).
    const result r =
        run("generate --width 1048576 --height 1048576 --spp 1 --out " + path("h.npy"));
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("are free"), std::string::npos) << r.err;
    EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, RuntimeFailureLeavesNoFiles) {
    const result r = run("generate --out " + path("missing/dir/film.npy"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot write '" + path("missing/dir/film.npy") + "'"), std::string::npos)
        << r.err;
    EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, SidecarChecksumIdentifiesTheCompleteData) {
    for (const std::string& args :
         {std::string("generate --width 5 --height 3 --spp 4 --lens --out "),
          std::string("points --sequence halton --dims 3 --count 100 --out ")}) {
        const std::string out = path("c.npy");
        ASSERT_EQ(run(args + out).status, 0) << args;
        const std::string bytes = slurp(out), json = slurp(path("c.json"));
        const size_t header = 10 + (static_cast<unsigned char>(bytes[8]) |
                                    (static_cast<unsigned char>(bytes[9]) << 8));
        const std::string data = bytes.substr(header);
        char hex[16];
        std::snprintf(hex, sizeof hex, "%08lx",
                      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(data.data()),
                            static_cast<uInt>(data.size())));
        EXPECT_NE(json.find("\"data_crc32\": \"" + std::string(hex) + "\""), std::string::npos)
            << json;
        EXPECT_NE(json.find("\"data_bytes\": " + std::to_string(data.size())), std::string::npos);
        fs::remove(out);
        fs::remove(path("c.json"));
    }
}

TEST_F(Cli, FullFilesystemFailsCleanly) {
    // A real full disk: a 256 KiB tmpfs (needs root; skipped where mounting is not allowed).
    const std::string mnt = path("small-fs");
    fs::create_directories(mnt);
    if (std::system(("mount -t tmpfs -o size=256k tmpfs " + mnt + " 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
    struct unmount_at_exit {
        std::string dir;
        ~unmount_at_exit() { std::system(("umount " + dir).c_str()); }
    } unmount{mnt}; // also when an assertion below fails
    const std::string args = "generate --width 64 --height 64 --spp 16 --out " + mnt + "/f.npy";
    // Refused up front: 1.3 MB do not fit.
    result r = run(args);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bytes but only"), std::string::npos) << r.err;
    // With the up-front check disabled the write itself hits ENOSPC mid-film.
    r = run(args, "STRATA_TEST_IGNORE_FREE_SPACE=1");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(mnt)) << "no partial file, no temporary";
}

TEST_F(Cli, StreamedOutputHasBoundedMemoryAndTheSameBytes) {
    // --out - streams the .npy in pixel order: the bytes equal the file output's, and peak memory
    // does not grow with the film (16x more pixels here, 1.3 GB of output).
    const std::string film = "--spp 16 --lens --time --seed 3";
    ASSERT_EQ(run("generate --width 40 --height 30 " + film + " --out " + path("f.npy")).status, 0);
    const std::string streamed = path("s.npy");
    ASSERT_EQ(std::system((std::string(STRATA_CLI_PATH) + " generate --width 40 --height 30 " +
                           film + " --out - --sidecar " + path("s.json") + " > " + streamed)
                              .c_str()),
              0);
    EXPECT_EQ(slurp(streamed), slurp(path("f.npy")));
    const std::string a = slurp(path("s.json")), b = slurp(path("f.json"));
    EXPECT_EQ(a.substr(a.find("\"data_bytes\"")), b.substr(b.find("\"data_bytes\"")));

    auto rss = [&](const char* side_x, const char* side_y) {
        return peak_rss_kib({"generate", "--width", side_x, "--height", side_y, "--spp", "16",
                             "--lens", "--time", "--out", "-"});
    };
    const long small = rss("512", "256"), large = rss("2048", "2048");
    ASSERT_GT(small, 0);
    ASSERT_GT(large, 0);
    EXPECT_LT(large, small + 16 * 1024) << "peak RSS " << small << " KiB vs " << large << " KiB";
#if !defined(__SANITIZE_ADDRESS__) // AddressSanitizer's shadow and quarantine alone take ~60 MiB
    EXPECT_LT(large, 64 * 1024);
#endif
    const result bad = run("generate --out - --sidecar " + path("x.npy"));
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--sidecar must name a file ending in .json"), std::string::npos);
    EXPECT_FALSE(fs::exists(path("x.npy")));
}

TEST_F(Cli, KilledRunLeavesNoFileUnderTheFinalName) {
    // SIGKILL cannot be caught: the temporary stays behind, but the final names never appear.
    const std::string out = path("killed.npy");
    const int status = signal_long_run(out, SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(path("killed.json")));
}

TEST_F(Cli, InterruptedRunLeavesNoFiles) {
    // SIGINT must remove the temporaries.
    const int status = signal_long_run(path("big.npy"), SIGINT);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
    EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, PointsXorMasksAreTheReadmesFormula) {
    // The masks of README "Seeds and scrambles", computed there in Python from the formula:
    // point 0 of vdc and sobol02 is 0, so its coordinates are the masks themselves.
    const std::pair<uint64_t, std::pair<uint32_t, uint32_t>> expected[] = {
        {0, {0x0fd73283u, 0xc09ea249u}}, {1, {0xd44d22e1u, 0xc4e37643u}}};
    for (const auto& [seed, masks] : expected) {
        std::vector<uint64_t> shape;
        const auto d = produce("points --sequence sobol02 --count 1 --scramble xor --seed " +
                                   std::to_string(seed),
                               "m.npy", shape);
        ASSERT_EQ(d.size(), 2u);
        EXPECT_EQ(d[0], strata::to_unit_float(masks.first)) << seed;
        EXPECT_EQ(d[1], strata::to_unit_float(masks.second)) << seed;
    }
}

TEST_F(Cli, PointsSobolTakesRawOrDerivedSeeds) {
    // --scramble-seed X: every dimension's raw 32-bit seed (pbrt-v4's scramblers take it so);
    // --seed S: dimension d's seed is xor_scramble(S, d), the README's formula, so sobol's first
    // two dimensions with xor equal sobol02 with the same --seed.
    std::vector<uint64_t> shape;
    const auto raw = produce("points --sequence sobol --count 64 --dims 5 --scramble owen "
                             "--scramble-seed 0x1234abcd",
                             "raw.npy", shape);
    ASSERT_EQ(shape, (std::vector<uint64_t>{64, 5}));
    for (uint64_t i = 0; i < 64; ++i)
        for (uint32_t d = 0; d < 5; ++d)
            ASSERT_EQ(raw[i * 5 + d], strata::to_unit_float(strata::sobol32(
                                          i, d, strata::sobol_scramble::owen, 0x1234abcdu)));
    const auto derived = produce(
        "points --sequence sobol --count 64 --dims 2 --scramble xor --seed 7", "d.npy", shape);
    const auto sobol02 =
        produce("points --sequence sobol02 --count 64 --scramble xor --seed 7", "s.npy", shape);
    EXPECT_EQ(derived, sobol02);
}

TEST_F(Cli, PointsSobolRefusesWhatItCannotServe) {
    expect_usage_error("points --sequence sobol --count 2 --dims 1025",
                       "--dims must be in [1, 1024]");
    expect_usage_error("points --sequence sobol --count 2 --scramble-seed 1 --seed 2",
                       "--scramble-seed and --seed exclude each other");
    expect_usage_error("points --sequence halton --count 2 --scramble-seed 1",
                       "--scramble-seed is for --sequence sobol");
    expect_usage_error("points --sequence sobol --count 2 --scramble digit-permutation",
                       "--scramble must be one of none|xor|fast-owen|owen");
    expect_usage_error("points --sequence sobol --count 2 --start 4503599627370495",
                       "at most 2^52");
}

TEST_F(Cli, PointsMatchTheSequences) {
    std::vector<uint64_t> shape;
    auto d = produce("points --sequence halton --count 50 --start 1000 --dims 4", "h.npy", shape);
    ASSERT_EQ(shape, (std::vector<uint64_t>{50, 4}));
    for (uint64_t row = 0; row < 50; ++row)
        for (uint32_t j = 0; j < 4; ++j)
            ASSERT_EQ(d[row * 4 + j],
                      strata::radical_inverse_float({strata::prime(j)}, 1000 + row));

    d = produce("points --sequence hammersley-zaremba --count 7 --dims 3", "z.npy", shape);
    for (uint64_t row = 0; row < 7; ++row) {
        EXPECT_EQ(d[row * 3], strata::hammersley_first_float(row, 7));
        EXPECT_EQ(d[row * 3 + 2],
                  strata::radical_inverse_float({3, strata::digit_fold::zaremba}, row));
    }

    // Crosses 2^32: handled at 64-bit precision.
    d = produce("points --sequence sobol02 --count 16 --start 4294967288", "s.npy", shape);
    ASSERT_EQ(shape, (std::vector<uint64_t>{16, 2}));
    for (uint64_t row = 0; row < 16; ++row) {
        EXPECT_EQ(d[row * 2], strata::to_unit_float(strata::van_der_corput64(4294967288 + row)));
        EXPECT_EQ(d[row * 2 + 1], strata::to_unit_float(strata::sobol2_64(4294967288 + row)));
    }

    d = produce("points --sequence vdc --count 16 --scramble xor --seed 5", "v.npy", shape);
    std::set<int> cells;
    for (float v : d)
        cells.insert(static_cast<int>(v * 16));
    EXPECT_EQ(cells.size(), 16u); // a scrambled vdc prefix of 2^k is still stratified
    EXPECT_NE(d[0], 0.0f);
}

TEST_F(Cli, VerifyComparesEveryIsaAndCanFail) {
    result r = run("verify --quick");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(
        r.out.find("| sampler | isa | values compared | mismatches | of them on the reference |"),
        std::string::npos);
    EXPECT_NE(r.out.find("OK: "), std::string::npos) << r.out;
    for (const strata::isa_info& isa : strata::list_isas()) {
        if (isa.supported && isa.name != "scalar") {
            EXPECT_NE(r.out.find("| zero-two | " + isa.name + " |"), std::string::npos) << isa.name;
        }
    }
    // The test hook flips one bit of every vector result: the sweep must notice and exit 1.
    r = run("verify --quick", "STRATA_VERIFY_CORRUPT=1");
    bool any_vector = false;
    for (const strata::isa_info& isa : strata::list_isas())
        any_vector = any_vector || (isa.supported && isa.name != "scalar");
    if (any_vector) {
        EXPECT_EQ(r.status, 1) << r.out;
        EXPECT_NE(r.out.find("FAIL: "), std::string::npos);
        EXPECT_NE(r.out.find("first mismatch"), std::string::npos);
    }
    EXPECT_EQ(run("verify --slow").status, 2);
}

TEST_F(Cli, QualityWritesEveryNumberAndTheFigures) {
    const std::string out = path("q");
    const result r = run("quality --pixels 2 --max-spp 4 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string md = slurp(out + "/quality.md"), csv = slurp(out + "/quality.csv");
    for (const char* heading : {"### Integration error", "### Discrepancy", "### Cost",
                                "### Error per unit of time", "### What precision costs"})
        EXPECT_NE(md.find(heading), std::string::npos) << heading;
    // One RMSE row per (sampler and randomization level, spp): 1 and 4.
    const size_t configs = strata::quality::all_configs().size();
    size_t rows = 0;
    for (size_t at = csv.find(",rmse_disk,"); at != std::string::npos;
         at = csv.find(",rmse_disk,", at + 1))
        ++rows;
    EXPECT_EQ(rows, 2 * configs);
    EXPECT_NE(csv.find("zero-two/scramble,zero-two,scramble,1,4,ns_per_value_camera,"),
              std::string::npos);
    for (const char* png : {"convergence.png", "error_vs_time.png", "discrepancy.png",
                            "patterns.png", "patterns_lecture.png"})
        EXPECT_EQ(slurp(out + "/" + png).substr(0, 8), "\x89PNG\r\n\x1a\n") << png;
    for (const auto& entry : fs::directory_iterator(out))
        EXPECT_NE(entry.path().filename().string().front(), '.') << "a temporary was left";
}

TEST_F(Cli, QualityRefusesBadOptionsBeforeMeasuring) {
    const std::string file = path("plain-file");
    std::ofstream(file) << "x";
    for (auto [args, needle] :
         {std::pair<std::string, std::string>{"quality --max-spp 12 --out " + path("a"),
                                              "--max-spp must be a power of two in [1, 65536]"},
          {"quality --pixels 0 --out " + path("a"), "--pixels must be in [1, 256]"},
          {"quality --out " + file, "--out must name a writable directory"},
          {"quality --pixels 4", "missing required option --out"}}) {
        const result r = run(args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    }
    EXPECT_FALSE(fs::exists(path("a/quality.md")));
}

TEST_F(Cli, RenderWritesTheImageAndItsErrorAgainstACachedReference) {
    const std::string scene = std::string(STRATA_SOURCE_DIR) + "/examples/scenes/soft-shadows.json";
    const std::string args = "render --scene " + scene +
                             " --width 24 --height 16 --spp 4 --reference-spp 16 "
                             "--reference-cache " +
                             path("cache") + " --out ";
    result r = run(args + path("a.png"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(path("a.png")).substr(0, 8), "\x89PNG\r\n\x1a\n");
    const auto line = nlohmann::json::parse(r.out);
    EXPECT_EQ(line["spp"], 4) << r.out;
    const double error = line["rmse"].get<double>();
    EXPECT_GT(error, 0.0);
    EXPECT_LT(error, 0.5);
    std::vector<std::string> cached;
    for (const auto& entry : fs::directory_iterator(path("cache")))
        cached.push_back(entry.path().string());
    ASSERT_EQ(cached.size(), 1u);
    const auto stamp = fs::last_write_time(cached[0]);
    r = run(args + path("b.png"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(fs::last_write_time(cached[0]), stamp) << "the reference is computed once";
    EXPECT_EQ(slurp(path("a.png")), slurp(path("b.png"))) << "same scene, same image";
}

TEST_F(Cli, GenerateFromASceneHasOnlyItsDimensions) {
    const std::string dir = std::string(STRATA_SOURCE_DIR) + "/examples/scenes/";
    expect_usage_error("generate --scene " + dir + "defocus.json --lens",
                       "--lens cannot be combined with --scene");
    expect_usage_error("generate --scene " + path("none.json"), "cannot read scene file");
    std::vector<uint64_t> shape;
    produce("generate --scene " + dir + "soft-shadows.json --width 3 --height 2", "s.npy", shape);
    // Image (2) and one 2D array of 4 light samples (8); no lens, no time; spp from the file.
    EXPECT_EQ(shape, (std::vector<uint64_t>{2, 3, 16, 10}));
    const std::string json = slurp(path("s.json"));
    EXPECT_NE(json.find("\"scene\": "), std::string::npos);
    EXPECT_EQ(json.find("lens.u"), std::string::npos);
    produce("generate --scene " + dir + "checkerboard.json --width 2 --height 2 --spp 4", "c.npy",
            shape);
    EXPECT_EQ(shape, (std::vector<uint64_t>{2, 2, 4, 2})) << "a pinhole scene: image only";
}

TEST_F(Cli, RenderRefusesInvalidScenesAndWritesNothing) {
    std::ofstream(path("bad.json")) << R"({"lights": [{"type": "point", "position": [0, 1, 0]}],
               "surfaces": [{"type": "sphere", "center": [0, 0, 0], "radius": 0}]})";
    result r = run("render --scene " + path("bad.json") + " --out " + path("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("surfaces[0].radius: expected a number in"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("x.png")));
    r = run("render --scene " + path("missing.json") + " --out " + path("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("cannot read scene file"), std::string::npos) << r.err;
    r = run("render --scene " + path("bad.json") + " --out " + path("x.jpg"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--out must name a file ending in .png"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(Cli, IsaOverrideFromEnvironment) {
    result r = run("generate --width 2 --height 2 --out " + path("e.npy"), "STRATA_ISA=scalar");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(slurp(path("e.json")).find("\"isa\": \"scalar\""), std::string::npos);
    r = run("generate --width 2 --height 2 --out " + path("f.npy"), "STRATA_ISA=mmx");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("STRATA_ISA must be auto|"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("f.npy")));
}

TEST_F(Cli, InfoListsImplementations) {
    const result r = run("info");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("strata 0.1.0"), std::string::npos);
    EXPECT_NE(r.out.find("scalar"), std::string::npos);
    EXPECT_NE(r.out.find("dispatch picks: " + strata::default_isa()), std::string::npos);
    EXPECT_EQ(run("info --x").status, 2);
    const result help = run("generate --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("usage:"), std::string::npos);
}

} // namespace

namespace {

TEST_F(Cli, OneVersionEverywhere) {
    // version.hpp's version_string is the only place the version is written: project() reads
    // it, and everything else takes it from there.
    const std::string version = STRATA_PROJECT_VERSION;
    EXPECT_EQ(version, strata::version_string);
    EXPECT_EQ(version, std::to_string(strata::version_major) + "." +
                           std::to_string(strata::version_minor) + "." +
                           std::to_string(strata::version_patch));
    EXPECT_EQ(run("--version").out, "strata " + version + "\n");
    EXPECT_NE(run("info").out.find("strata " + version + "\n"), std::string::npos);
    const std::string binary = STRATA_BINARY_DIR;
    EXPECT_NE(slurp(binary + "/strataConfigVersion.cmake").find("PACKAGE_VERSION \"" + version),
              std::string::npos);
    EXPECT_NE(slurp(binary + "/strata.pc").find("Version: " + version + "\n"), std::string::npos);
    ASSERT_EQ(run("generate --width 2 --height 2 --out " + path("v.npy")).status, 0);
    EXPECT_EQ(nlohmann::json::parse(slurp(path("v.json"))).at("version"), version);
}

} // namespace

namespace {

TEST_F(Cli, DocsCliReferenceIsTheHelpText) {
    // docs/cli.md quotes `strata help` between two markers: the manual cannot drift from the
    // binary (regenerate the block from `strata help` when the usage changes).
    const std::string doc = slurp(std::string(STRATA_SOURCE_DIR) + "/docs/cli.md");
    const std::string begin = "<!-- strata help: begin -->\n```\n",
                      end = "```\n<!-- strata help: end -->";
    const size_t from = doc.find(begin), to = doc.find(end);
    ASSERT_NE(from, std::string::npos) << "docs/cli.md has no help block";
    ASSERT_NE(to, std::string::npos);
    const std::string quoted = doc.substr(from + begin.size(), to - from - begin.size());
    const result r = run("help");
    ASSERT_EQ(r.status, 0);
    EXPECT_EQ(quoted, r.out) << "docs/cli.md's help block differs from `strata help`";
    // And every command's own --help is its part of that text.
    for (const std::string command :
         {"points", "generate", "draw", "verify", "quality", "render", "trace", "info"}) {
        const std::string own = run(command + " --help").out;
        ASSERT_EQ(own.rfind("usage:\n", 0), 0u) << command;
        EXPECT_NE(r.out.find(own.substr(7)), std::string::npos) << command;
    }
}

} // namespace

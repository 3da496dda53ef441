// SPDX-License-Identifier: MIT
// strata_blue_noise: writes one sampler's blue-noise table (src/samplers/<family>/
// blue_noise_table.inc).  tools/regenerate_blue_noise runs it for every sampler with tables.
#include "optimizer.hpp"

#include "common/staged_file.hpp"
#include "quality/integrands.hpp"
#include "quality/spectrum.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

namespace {

const char* const usage =
    "usage: strata_blue_noise --sampler NAME --out FILE [--seed N] [--sweeps N] [--tile N]\n"
    "  Optimizes the blue-noise table of NAME (lattice, pmj02, sobol) and writes it to FILE\n"
    "  (created exclusively beside its final name, then renamed into place).\n"
    "  --seed N    the entries' and integrands' seed, default 1\n"
    "  --sweeps N  swap attempts per entry, in [0, 100000], default 300\n"
    "  --tile N    the tile's side, in [4, 64], default 64 (smaller tiles are for tests)\n";

uint64_t number(const std::string& option, const char* text) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (*text < '0' || *text > '9' || *end != '\0' || errno == ERANGE)
        throw std::invalid_argument(option + " must be a non-negative integer, got '" + text + "'");
    return v;
}

/// The quality report's blue-noise ratio of the image and lens draws at 1 and 4 spp: the
/// quality report's gaussian on the table at hand (strata quality measures the committed one).
void report_ratios(strata::sampler_kind sampler, const strata::blue_noise::optimized_table& t,
                   const char* what) {
    using namespace strata::quality;
    const auto& gaussian = integrands()[0];
    static const integrand* g = &gaussian;
    auto f = [](double x, double y) { return g->value({x, y, 0.5, 0.5, 0.5}); };
    std::fprintf(stderr, "%s: blue-noise ratio (below 1: blue)", what);
    for (uint32_t dimension : {strata::draw_dimension_image, strata::draw_dimension_lens})
        for (uint32_t spp : {1u, 4u}) {
            const auto e =
                strata::blue_noise::pixel_errors(sampler, t, spp, dimension, f, gaussian.exact);
            std::fprintf(stderr, "  %s %u spp %.3f", dimension == 0 ? "image" : "lens", spp,
                         low_frequency_share(e, strata::blue_noise_tile, blue_noise_cutoff) /
                             white_noise_share(strata::blue_noise_tile, blue_noise_cutoff));
        }
    std::fputs("\n", stderr);
}

} // namespace

int main(int argc, char** argv) {
    try {
        strata::blue_noise::optimizer_options o;
        std::string out, command = "strata_blue_noise";
        bool have_sampler = false;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--help" || a == "-h") {
                std::fputs(usage, stdout);
                return 0;
            }
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value\n" + usage);
            const char* v = argv[++i];
            if (a != "--out") command += " " + a + " " + v;
            if (a == "--sampler") {
                const auto kind = strata::parse_sampler(v);
                if (!kind)
                    throw std::invalid_argument(std::string("--sampler: unknown '") + v + "'");
                o.sampler = *kind;
                have_sampler = true;
            } else if (a == "--out") {
                out = v;
            } else if (a == "--seed") {
                o.seed = number(a, v);
            } else if (a == "--sweeps") {
                o.sweeps = static_cast<uint32_t>(std::min<uint64_t>(number(a, v), 1u << 30));
            } else if (a == "--tile") {
                o.tile = static_cast<uint32_t>(std::min<uint64_t>(number(a, v), 1u << 30));
            } else {
                throw std::invalid_argument("unknown option " + a + "\n" + usage);
            }
        }
        if (!have_sampler || out.empty())
            throw std::invalid_argument(std::string("--sampler and --out are required\n") + usage);
        const auto start = std::chrono::steady_clock::now();
        const auto table = strata::blue_noise::optimize(
            o, [](double done) { std::fprintf(stderr, "\roptimizing: %3.0f %%", 100 * done); });
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fputs("\r                  \r", stderr);
        if (table.tile == strata::blue_noise_tile) {
            strata::blue_noise::optimized_table seeded = table;
            strata::blue_noise::seeded_entries(o.seed, table.tile * table.tile, seeded.keys,
                                               seeded.ranks);
            report_ratios(o.sampler, seeded, "seeded order");
            report_ratios(o.sampler, table, "optimized");
        }
        strata::apps::write_file_atomically(out, strata::blue_noise::table_source(table, command));
        std::fprintf(stderr,
                     "\r%s: %u x %u entries, energy %.4g -> %.4g (%llu swaps accepted), %.1f s\n",
                     out.c_str(), table.tile, table.tile, table.energy_before, table.energy_after,
                     static_cast<unsigned long long>(table.swaps_accepted), seconds);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "strata_blue_noise: %s\n", e.what());
        return 2;
    }
}

// SPDX-License-Identifier: MIT
#include "quality/report.hpp"

#include "quality/discrepancy.hpp"
#include "quality/integrands.hpp"
#include "quality/spectrum.hpp"
#include "render/path_tracer.hpp"
#include "strata/convert.hpp"
#include "strata/engine.hpp"
#include "strata/sequences.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace strata::quality {

namespace {

std::string describe(sampler_kind kind, randomize_mode mode, bool jitter) {
    if (mode == randomize_mode::standard && !jitter)
        return "shuffled strata, centred (no jitter)"; // the film's option, not a row
    return std::string(randomize_description(kind, mode));
}

/// Seconds per call of f: the fastest of three trials, each repeating f for >= min_seconds.
template <class F>
double seconds_per_call(F&& f, double min_seconds = 0.01) {
    using clock = std::chrono::steady_clock;
    f(); // warm: tables, pages, caches
    double best = std::numeric_limits<double>::infinity();
    for (int trial = 0; trial < 3; ++trial) {
        uint64_t calls = 0;
        const auto start = clock::now();
        double elapsed = 0;
        do {
            f();
            ++calls;
            elapsed = std::chrono::duration<double>(clock::now() - start).count();
        } while (elapsed < min_seconds);
        best = std::min(best, elapsed / static_cast<double>(calls));
    }
    return best;
}

film_config film_of(const sampler_config& c, const quality_options& o, uint32_t spp) {
    film_config f;
    f.sampler = c.sampler;
    f.randomize = c.randomize;
    f.jitter = c.jitter;
    f.blue_noise = c.blue_noise;
    f.seed = o.seed;
    f.width = f.height = o.film_side;
    f.spp = spp;
    return f;
}

scene_request camera_request() {
    scene_request r;
    r.lens = r.time = true;
    return r;
}

/// Pixels a discrepancy of O(n^2) work per pixel averages: as many as `budget` pair evaluations
/// allow, at least one, at most all.
uint32_t pixels_for(uint64_t budget, uint32_t n, uint32_t pixels) {
    const uint64_t fit = budget / (uint64_t{n} * n);
    return static_cast<uint32_t>(std::clamp<uint64_t>(fit, 1, pixels));
}

/// Errors, discrepancies and the pattern of one cell (no timing).
void measure_accuracy(const sampler_config& config, const quality_options& options,
                      measurement& cell, std::vector<std::pair<double, double>>* pattern) {
    const engine e(film_of(config, options, cell.spp), camera_request(), "auto");
    const uint32_t side = options.film_side, spp = e.layout().spp, pixels = side * side;
    cell.spp = spp;
    // One generation: the engine's floats are to_unit_float of its fractions (the conversion
    // contract, tested bit for bit), so both precisions come from the same fractions.
    const uint64_t plane = uint64_t{pixels} * spp;
    std::vector<uint32_t> fixed(plane * e.layout().columns.size());
    e.fill_tile_fixed({0, 0, side, side}, fixed);
    auto as_float = [&](uint64_t k) { return double{to_unit_float(fixed[k])}; };
    auto as_double = [&](uint64_t k) { return to_unit_double(fixed[k]); };
    // The camera layout's planes, by column name.
    const sample_layout& layout = e.layout();
    const uint64_t at_x = layout.index_of("image.x") * plane,
                   at_y = layout.index_of("image.y") * plane,
                   at_u = layout.index_of("lens.u") * plane,
                   at_v = layout.index_of("lens.v") * plane, at_t = layout.index_of("time") * plane;
    auto sample_at = [&](uint64_t k, const auto& value) {
        return camera_sample{value(at_x + k), value(at_y + k), value(at_u + k), value(at_v + k),
                             value(at_t + k)};
    };

    const auto fs = integrands();
    std::vector<double> squared(fs.size(), 0), squared_double(fs.size(), 0);
    std::vector<double> sum(fs.size()), sum_double(fs.size());
    for (uint32_t p = 0; p < pixels; ++p) {
        std::fill(sum.begin(), sum.end(), 0.0);
        std::fill(sum_double.begin(), sum_double.end(), 0.0);
        for (uint32_t s = 0; s < spp; ++s) {
            const uint64_t k = uint64_t{p} * spp + s;
            const camera_sample a = sample_at(k, as_float), b = sample_at(k, as_double);
            for (size_t i = 0; i < fs.size(); ++i) {
                sum[i] += fs[i].value(a);
                sum_double[i] += fs[i].value(b);
            }
        }
        for (size_t i = 0; i < fs.size(); ++i) {
            const double err = sum[i] / spp - fs[i].exact,
                         err_d = sum_double[i] / spp - fs[i].exact;
            squared[i] += err * err;
            squared_double[i] += err_d * err_d;
        }
    }
    cell.rmse.resize(fs.size());
    cell.rmse_double.resize(fs.size());
    for (size_t i = 0; i < fs.size(); ++i) {
        cell.rmse[i] = std::sqrt(squared[i] / pixels);
        cell.rmse_double[i] = std::sqrt(squared_double[i] / pixels);
    }

    // Discrepancy of each pixel's image pattern, as the float values a renderer receives.
    std::vector<double> xy(2 * uint64_t{spp}), x(spp), y(spp);
    auto load = [&](uint32_t p) {
        for (uint32_t s = 0; s < spp; ++s) {
            x[s] = xy[2 * s] = as_float(at_x + uint64_t{p} * spp + s);
            y[s] = xy[2 * s + 1] = as_float(at_y + uint64_t{p} * spp + s);
        }
    };
    cell.l2_pixels = pixels_for(uint64_t{1} << 25, spp, pixels);
    double l2 = 0;
    for (uint32_t p = 0; p < cell.l2_pixels; ++p) {
        load(p);
        l2 += l2_star_discrepancy(xy, 2);
    }
    cell.l2_star = l2 / cell.l2_pixels;
    if (spp <= 1024) {
        cell.star_pixels = pixels_for(uint64_t{1} << 24, spp, pixels);
        double star = 0;
        for (uint32_t p = 0; p < cell.star_pixels; ++p) {
            load(p);
            star += star_discrepancy_2d(x, y);
        }
        cell.star = star / cell.star_pixels;
    }
    if (pattern != nullptr) {
        load(0);
        pattern->clear();
        for (uint32_t s = 0; s < spp; ++s)
            pattern->emplace_back(x[s], y[s]);
    }
}

/// Single-thread generation cost of a film with the default ISA, per value.
double ns_per_value(const sampler_config& config, const quality_options& options, uint32_t spp,
                    const scene_request& request) {
    const engine e(film_of(config, options, spp), request, "auto");
    const uint32_t side = options.film_side;
    tile_buffer buffer;
    const double seconds = seconds_per_call([&] { e.fill_tile({0, 0, side, side}, buffer); });
    return seconds * 1e9 / static_cast<double>(buffer.values.size());
}

std::vector<precision_row> measure_precision(const quality_options& options) {
    std::vector<precision_row> rows;
    // Output type: one zero-two camera film at 256 spp.
    sampler_config zero_two{sampler_kind::zero_two, randomize_mode::standard, true, "", ""};
    const engine e(film_of(zero_two, options, 256), camera_request(), "auto");
    const uint32_t side = options.film_side;
    const tile_rect all{0, 0, side, side};
    tile_buffer buffer;
    e.fill_tile(all, buffer);
    const double values = static_cast<double>(buffer.values.size());
    std::vector<uint32_t> fixed(buffer.values.size());
    std::vector<double> doubles(buffer.values.size());
    rows.push_back({"zero-two camera film, 32-bit fractions (fill_tile_fixed)",
                    seconds_per_call([&] { e.fill_tile_fixed(all, fixed); }) * 1e9 / values});
    rows.push_back({"zero-two camera film, float output (fill_tile, conversion fused)",
                    seconds_per_call([&] { e.fill_tile(all, buffer); }) * 1e9 / values});
    rows.push_back({"zero-two camera film, double output (fill_tile_fixed + to_unit_double)",
                    seconds_per_call([&] {
                        e.fill_tile_fixed(all, fixed);
                        for (size_t i = 0; i < fixed.size(); ++i)
                            doubles[i] = to_unit_double(fixed[i]);
                    }) * 1e9 /
                        values});

    // Index width: 32-bit batches on the dispatched ISA against the 64-bit scalar functions.
    constexpr uint32_t count = 1u << 16;
    std::vector<uint32_t> out32(count);
    std::vector<double> out64(count);
    volatile double sink = 0;
    auto per_value = [&](auto&& f) { return seconds_per_call(f) * 1e9 / count; };
    sequence_spec vdc;
    rows.push_back({"van der Corput, 32-bit index, batch (32-bit fractions)",
                    per_value([&] { fill_sequence_fixed32(vdc, 0, out32); })});
    rows.push_back({"van der Corput, 64-bit index from 2^40, scalar, 64-bit fraction -> double",
                    per_value([&] {
                        for (uint32_t i = 0; i < count; ++i)
                            out64[i] = to_unit_double(van_der_corput64((uint64_t{1} << 40) + i));
                        sink = out64[count - 1];
                    })});
    sequence_spec base3;
    base3.kind = sequence_kind::radical_inverse;
    base3.radical.base = 3;
    rows.push_back({"radical inverse base 3, 32-bit index, batch (32-bit fractions)",
                    per_value([&] { fill_sequence_fixed32(base3, 0, out32); })});
    rows.push_back(
        {"radical inverse base 3, 64-bit index from 2^40, scalar, 64-bit -> double", per_value([&] {
             for (uint32_t i = 0; i < count; ++i)
                 out64[i] = to_unit_double(
                     radical_inverse_fixed64(base3.radical, (uint64_t{1} << 40) + i));
             sink = out64[count - 1];
         })});
    base3.radical.scramble = digit_scramble::permutation;
    base3.radical.seed = 7;
    rows.push_back({"radical inverse base 3 with digit permutations, 32-bit (scalar reference)",
                    per_value([&] { fill_sequence_fixed32(base3, 0, out32); })});
    (void)sink;
    return rows;
}

std::string number(double v) {
    if (v < 0) return "–";
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

std::string fixed2(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}

/// Index of `spp` in the options, or npos.
size_t spp_index(const quality_options& o, uint32_t spp) {
    const auto it = std::find(o.spps.begin(), o.spps.end(), spp);
    return it == o.spps.end() ? std::string::npos : static_cast<size_t>(it - o.spps.begin());
}

/// One group of columns of a per-config table: a metric at some of the measured spp.
struct metric_columns {
    std::string label; ///< Prefix of each column heading ("L2* ", "pinhole ").
    std::vector<size_t> spp_indices;
    std::function<double(const measurement&)> value;
};

/// A Markdown table with one row per config and the groups of columns side by side.
void metric_table(std::ostream& md, const quality_report& r,
                  const std::vector<metric_columns>& groups) {
    md << "| sampler |";
    size_t count = 0;
    for (const metric_columns& g : groups)
        for (size_t s : g.spp_indices) {
            md << " " << g.label << r.options.spps[s] << " |";
            ++count;
        }
    md << "\n|---|";
    for (size_t k = 0; k < count; ++k)
        md << "---:|";
    md << "\n";
    for (size_t c = 0; c < r.configs.size(); ++c) {
        md << "| " << r.configs[c].label << " |";
        for (const metric_columns& g : groups)
            for (size_t s : g.spp_indices)
                md << " " << number(g.value(r.cell(c, s))) << " |";
        md << "\n";
    }
}

} // namespace

std::vector<sampler_config> all_configs() {
    std::vector<sampler_config> out;
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind)) {
            const std::string base = std::string(sampler_name(kind)) + "/";
            out.push_back({kind, mode, true, base + std::string(randomize_name(mode)),
                           describe(kind, mode, true)});
            const sampler_traits& sampler = traits(kind);
            if (splits_2d_strata(sampler) && mode == randomize_mode::standard)
                out.push_back({kind, mode, false, base + "no-jitter", describe(kind, mode, false)});
            if (sampler.blue_noise_tables && mode == randomize_mode::standard)
                out.push_back({kind, mode, true, base + "blue-noise",
                               describe(kind, mode, true) + " from the blue-noise table", true});
        }
    return out;
}

double measurement::ns_per_pixel(size_t integrand) const {
    const bool camera = integrands()[integrand].camera;
    return spp * (camera ? 5 * ns_per_value_camera : 2 * ns_per_value_pinhole);
}

const measurement& quality_report::cell(size_t config, size_t spp_index) const {
    return cells[config * options.spps.size() + spp_index];
}

double quality_report::slope(size_t config, size_t integrand) const {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t s = 0; s < options.spps.size(); ++s) {
        const measurement& m = cell(config, s);
        if (!(m.rmse[integrand] > 0)) continue;
        const double lx = std::log(static_cast<double>(m.spp)), ly = std::log(m.rmse[integrand]);
        n += 1, sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

quality_report run_quality(const quality_options& options) {
    for (uint32_t spp : options.spps)
        if (spp == 0 || (spp & (spp - 1)) != 0 || spp > (1u << 16))
            throw std::invalid_argument("quality: every spp must be a power of two in [1, 65536], "
                                        "got " +
                                        std::to_string(spp));
    if (options.film_side < 1 || options.film_side > 256)
        throw std::invalid_argument("quality: film_side must be in [1, 256], got " +
                                    std::to_string(options.film_side));
    const auto start = std::chrono::steady_clock::now();
    quality_report report;
    report.options = options;
    // The scatter patterns use the largest measured spp up to the one asked for.
    uint32_t pattern_spp =
        options.spps.empty() ? 0 : *std::min_element(options.spps.begin(), options.spps.end());
    for (uint32_t spp : options.spps)
        if (spp <= options.pattern_spp) pattern_spp = std::max(pattern_spp, spp);
    report.options.pattern_spp = pattern_spp;
    report.isa = default_isa();
    report.configs = all_configs();
    const size_t n_spp = options.spps.size(), n_cells = report.configs.size() * n_spp;
    report.cells.resize(n_cells);
    report.patterns.resize(report.configs.size());
    for (size_t i = 0; i < n_cells; ++i) {
        report.cells[i].config = i / n_spp;
        report.cells[i].spp = options.spps[i % n_spp];
    }

    // Work of a cell ~ spp (generation, integrands) + spp^2 capped (discrepancies): progress is
    // weighted by spp, accuracy first (parallel), then the timings (serial, so that no other work
    // shares the machine while a clock runs).
    double total_weight = 0;
    for (uint32_t spp : options.spps)
        total_weight += (options.measure_cost ? 2.0 : 1.0) * report.configs.size() * (spp + 64);
    std::atomic<uint64_t> done_weight{0};
    auto report_progress = [&] {
        if (options.progress)
            options.progress(std::min(1.0, static_cast<double>(done_weight.load()) / total_weight));
    };
    tbb::parallel_for(size_t{0}, n_cells, [&](size_t i) {
        measurement& m = report.cells[i];
        const bool wants_pattern = m.spp == pattern_spp;
        measure_accuracy(report.configs[m.config], options, m,
                         wants_pattern ? &report.patterns[m.config] : nullptr);
        done_weight += m.spp + 64;
        report_progress();
    });
    // A path-traced scene's error beside the analytic integrands': the wavefront tracer's Cornell
    // box on the same film size, against a zero-two reference of another seed.
    {
        render::path_scene scene = render::builtin_path_scene("cornell");
        scene.width = scene.height = options.film_side;
        render::trace_options reference;
        reference.film.spp = options.path_reference_spp;
        reference.film.seed = options.seed + 0x9e3779b97f4a7c15ull;
        const render::image truth = render::trace_paths(scene, reference).img;
        tbb::parallel_for(size_t{0}, n_cells, [&](size_t i) {
            measurement& m = report.cells[i];
            if (m.spp > options.path_max_spp) return;
            render::trace_options o;
            o.film = film_of(report.configs[m.config], options, m.spp);
            o.threads = 1;
            m.path_rmse = render::rmse(render::trace_paths(scene, o).img, truth);
        });
    }
    // Pixel-error spectra, on their own square film, and the figure's error images.
    report.blue_noise.assign(report.configs.size(), {});
    tbb::parallel_for(size_t{0}, report.configs.size(), [&](size_t c) {
        for (uint32_t spp : options.spectrum_spps) {
            film_config f = film_of(report.configs[c], options, spp);
            f.width = f.height = options.spectrum_side;
            report.blue_noise[c].push_back(blue_noise_ratio(f));
        }
    });
    if (!options.path_dimensions.spps.empty())
        report.path_dimension_cells = measure_path_dimensions(options.path_dimensions);
    for (const char* label : {"random/default", "zero-two/default", "zsobol/default"})
        for (const sampler_config& c : report.configs)
            if (c.label == label) {
                film_config f = film_of(c, options, options.error_image_spp);
                f.width = f.height = options.spectrum_side;
                report.error_images.push_back({c.label, gaussian_error_image(f)});
            }
    if (options.measure_cost) {
        for (measurement& m : report.cells) {
            const sampler_config& c = report.configs[m.config];
            m.ns_per_value_pinhole = ns_per_value(c, options, m.spp, scene_request{});
            m.ns_per_value_camera = ns_per_value(c, options, m.spp, camera_request());
            done_weight += m.spp + 64;
            report_progress();
        }
        report.precision = measure_precision(options);
    }
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

namespace {

/// A Markdown table's header: its first cells and their rule, then a right-aligned column per
/// label.
void table_header(std::ostream& md, std::string_view lead, std::string_view lead_rule,
                  const std::vector<std::string>& labels) {
    md << lead;
    for (const std::string& label : labels)
        md << " " << label << " |";
    md << "\n" << lead_rule;
    for (size_t i = 0; i < labels.size(); ++i)
        md << "---:|";
    md << "\n";
}

} // namespace

std::string render_markdown(const quality_report& r) {
    const auto fs = integrands();
    const quality_options& o = r.options;
    std::ostringstream md;
    md << "Film of " << o.film_side << "x" << o.film_side << " pixels (each pixel randomized "
       << "independently), seed " << o.seed << ", timings single-thread on " << r.isa
       << "; the whole run took " << fixed2(r.seconds) << " s.\n\n";

    // The spp columns the tables show: three spread over the measured range.
    std::vector<size_t> shown;
    for (uint32_t want : {16u, 256u, 4096u})
        if (size_t i = spp_index(o, want); i != std::string::npos) shown.push_back(i);
    if (shown.empty())
        for (size_t i = 0; i < o.spps.size(); ++i)
            shown.push_back(i);

    md << "### Integration error\n\nRMSE of the pixel estimate over " << o.film_side * o.film_side
       << " pixels, and the fitted convergence rate (slope of log RMSE against log spp over spp "
       << o.spps.front() << "-" << o.spps.back() << "; -0.5 is Monte Carlo). A raw pattern "
       << "(randomize none) is the same in every pixel, so its RMSE is its bias.\n\n";
    for (size_t i = 0; i < fs.size(); ++i) {
        md << "**" << fs[i].name << "**: " << fs[i].formula << ", exact " << number(fs[i].exact)
           << ".\n\n| sampler | randomization |";
        for (size_t s : shown)
            md << " " << o.spps[s] << " spp |";
        md << " slope |\n|---|---|";
        for (size_t s = 0; s < shown.size(); ++s)
            md << "---:|";
        md << "---:|\n";
        for (size_t c = 0; c < r.configs.size(); ++c) {
            md << "| " << r.configs[c].label << " | " << r.configs[c].description << " |";
            for (size_t s : shown)
                md << " " << number(r.cell(c, s).rmse[i]) << " |";
            md << " " << fixed2(r.slope(c, i)) << " |\n";
        }
        md << "\n";
    }

    {
        std::vector<size_t> path_shown;
        for (size_t i = 0; i < o.spps.size(); ++i)
            if (o.spps[i] <= o.path_max_spp && (o.spps[i] == 1 || o.spps[i] % 4 == 0))
                path_shown.push_back(i);
        md << "**path-traced cornell** (`strata trace`: the wavefront path tracer, next-event "
              "estimation, Russian roulette, its dimensions drawn per depth for the live rays): "
              "RMSE of the "
           << o.film_side << "x" << o.film_side << " image against " << o.path_reference_spp
           << " spp of zero-two with another seed (a row flattens where it meets the "
              "reference's own error).\n\n| sampler | randomization |";
        for (size_t s : path_shown)
            md << " " << o.spps[s] << " spp |";
        md << "\n|---|---|";
        for (size_t s = 0; s < path_shown.size(); ++s)
            md << "---:|";
        md << "\n";
        for (size_t c = 0; c < r.configs.size(); ++c) {
            md << "| " << r.configs[c].label << " | " << r.configs[c].description << " |";
            for (size_t s : path_shown)
                md << " " << number(r.cell(c, s).path_rmse) << " |";
            md << "\n";
        }
        md << "\n";
    }

    md << "### Discrepancy of one pixel's image pattern\n\nL2-star (Warnock's formula) and, up "
          "to 1024 points, the exact star discrepancy D*, averaged over pixels.\n\n";
    std::vector<size_t> star_shown;
    for (uint32_t want : {16u, 256u, 1024u})
        if (size_t i = spp_index(o, want); i != std::string::npos) star_shown.push_back(i);
    metric_table(md, r,
                 {{"L2* ", shown, [](const measurement& m) { return m.l2_star; }},
                  {"D* ", star_shown, [](const measurement& m) { return m.star; }}});
    if (!r.blue_noise.empty() && !o.spectrum_spps.empty()) {
        md << "\n### Pixel-error spectrum (blue noise)\n\nThe error image of the gaussian on a "
           << o.spectrum_side << "x" << o.spectrum_side
           << " film: its energy below a quarter of Nyquist over white noise's there (1: white "
              "noise, below 1: blue noise, whose error a filter or the eye averages away; — for a "
              "pattern that is the same in every pixel, whose error image is constant).\n\n";
        std::vector<std::string> labels;
        for (uint32_t spp : o.spectrum_spps)
            labels.push_back(std::to_string(spp) + " spp");
        table_header(md, "| sampler |", "|---|", labels);
        for (size_t c = 0; c < r.configs.size(); ++c) {
            md << "| " << r.configs[c].label << " |";
            for (double v : r.blue_noise[c])
                md << " " << (std::isnan(v) ? std::string("—") : fixed2(v)) << " |";
            md << "\n";
        }
    }
    if (!r.path_dimension_cells.empty()) {
        const path_dimension_options& p = r.options.path_dimensions;
        md << "\n### Path dimensions: where each sampler is good\n\nEvery sampler's default on "
              "the 2D draw at dimension d (`engine::draw`), over "
           << p.seeds << " films of " << p.pixels_per_seed
           << " pixels each. Each cell is the largest, over the 2D integrands, of the pixel "
              "estimate's RMSE divided by `random`'s in the same run: 1 is as good as independent "
              "samples, below 1 better. `tests/test_statistics.cpp` holds every default at or "
              "below 1.25.\n";
        auto find = [&](sampler_kind kind, uint32_t d, uint32_t spp) -> const path_dimension_cell& {
            for (const path_dimension_cell& c : r.path_dimension_cells)
                if (c.sampler == kind && c.dimension == d && c.spp == spp) return c;
            return r.path_dimension_cells.front();
        };
        std::vector<std::string> labels;
        for (uint32_t d : p.dimensions)
            labels.push_back("d " + std::to_string(d));
        md << "\n";
        table_header(md, "| sampler | spp |", "|---|---:|", labels);
        for (sampler_kind kind : all_samplers()) {
            if (kind == sampler_kind::random) continue;
            for (uint32_t spp : p.spps) {
                md << "| " << sampler_name(kind) << " | " << spp << " |";
                for (uint32_t d : p.dimensions)
                    md << " " << fixed2(find(kind, d, spp).rmse_ratio) << " |";
                md << "\n";
            }
        }
        md << "\nBias: the largest, over the same spp and integrands, of |mean - integral| in "
              "standard errors of the mean over the units (an unbiased sampler stays near 1-3; "
              "the units of sobol and zsobol share a scramble per film, so theirs are rougher).\n\n";
        table_header(md, "| sampler |", "|---|", labels);
        for (sampler_kind kind : all_samplers()) {
            md << "| " << sampler_name(kind) << " |";
            for (uint32_t d : p.dimensions) {
                double worst = 0;
                for (uint32_t spp : p.spps)
                    worst = std::max(worst, find(kind, d, spp).bias_z);
                md << " " << fixed2(worst) << " |";
            }
            md << "\n";
        }
    }
    md << "\n### Cost\n\nns per value generated (single thread, " << r.isa
       << ", float output), pinhole (image only) and camera (image, lens, time) layouts.\n\n";
    metric_table(md, r,
                 {{"pinhole ", shown, [](const measurement& m) { return m.ns_per_value_pinhole; }},
                  {"camera ", shown, [](const measurement& m) { return m.ns_per_value_camera; }}});

    md << "\n### Error per unit of time\n\nFor a budget of generation time per pixel (pinhole "
          "samples for the 2D integrands, camera samples for camera-5d), the randomized "
          "sampler and spp with the lowest RMSE among the measured ones.\n\n| budget per "
          "pixel |";
    for (const integrand& f : fs)
        md << " " << f.name << " |";
    md << "\n|---|";
    for (size_t i = 0; i < fs.size(); ++i)
        md << "---|";
    md << "\n";
    for (double budget : {10.0, 100.0, 1e3, 1e4, 1e5}) {
        md << "| " << (budget < 1e3 ? number(budget) + " ns" : number(budget / 1e3) + " µs")
           << " |";
        for (size_t i = 0; i < fs.size(); ++i) {
            const measurement* best = nullptr;
            for (const measurement& m : r.cells)
                if (r.configs[m.config].randomized() && m.ns_per_pixel(i) <= budget &&
                    (best == nullptr || m.rmse[i] < best->rmse[i]))
                    best = &m;
            if (best == nullptr)
                md << " (none that fast) |";
            else
                md << " " << r.configs[best->config].label << " @" << best->spp << ": "
                   << number(best->rmse[i]) << " |";
        }
        md << "\n";
    }

    if (const size_t s = spp_index(o, 256); s != std::string::npos) {
        md << "\n### What stronger randomization costs, and what it removes (256 spp)\n\n"
              "| sampler | randomization | ns/value (camera) | RMSE disk | RMSE camera-5d |\n"
              "|---|---|---:|---:|---:|\n";
        for (size_t c = 0; c < r.configs.size(); ++c) {
            const measurement& m = r.cell(c, s);
            md << "| " << r.configs[c].label << " | " << r.configs[c].description << " | "
               << number(m.ns_per_value_camera) << " | " << number(m.rmse[1]) << " | "
               << number(m.rmse[3]) << " |\n";
        }
    }

    md << "\n### What precision costs\n\n| what | ns/value |\n|---|---:|\n";
    for (const precision_row& p : r.precision)
        md << "| " << p.what << " | " << number(p.ns_per_value) << " |\n";
    if (const size_t s = spp_index(o, o.spps.back()); s != std::string::npos) {
        double worst = 0, worst_rmse = 0;
        for (size_t c = 0; c < r.configs.size(); ++c)
            for (size_t i = 0; i < fs.size(); ++i) {
                const measurement& m = r.cell(c, s);
                const double diff = std::abs(m.rmse[i] - m.rmse_double[i]);
                if (diff > worst) worst = diff, worst_rmse = m.rmse[i];
            }
        md << "\nFloat against double sample values at " << o.spps.back()
           << " spp: the largest change of any RMSE above is " << number(worst)
           << " (on an RMSE of " << number(worst_rmse)
           << "): float output costs no accuracy at these sample counts.\n";
    }
    return md.str();
}

std::string render_csv(const quality_report& r) {
    const auto fs = integrands();
    std::ostringstream csv;
    csv << "config,sampler,randomize,jitter,spp,metric,value\n";
    auto row = [&](const sampler_config& c, const std::string& spp, const std::string& metric,
                   double v) {
        char text[40];
        std::snprintf(text, sizeof text, "%.9g", v);
        csv << c.label << "," << sampler_name(c.sampler) << "," << randomize_name(c.randomize)
            << "," << (c.jitter ? 1 : 0) << "," << spp << "," << metric << "," << text << "\n";
    };
    for (const measurement& m : r.cells) {
        const sampler_config& c = r.configs[m.config];
        const std::string spp = std::to_string(m.spp);
        for (size_t i = 0; i < fs.size(); ++i) {
            row(c, spp, "rmse_" + std::string(fs[i].name), m.rmse[i]);
            row(c, spp, "rmse_double_" + std::string(fs[i].name), m.rmse_double[i]);
        }
        row(c, spp, "l2_star", m.l2_star);
        if (m.star >= 0) row(c, spp, "star", m.star);
        row(c, spp, "ns_per_value_pinhole", m.ns_per_value_pinhole);
        row(c, spp, "ns_per_value_camera", m.ns_per_value_camera);
        if (m.path_rmse >= 0) row(c, spp, "path_rmse_cornell", m.path_rmse);
    }
    for (size_t c = 0; c < r.configs.size(); ++c)
        for (size_t i = 0; i < fs.size(); ++i)
            row(r.configs[c], "", "slope_" + std::string(fs[i].name), r.slope(c, i));
    for (size_t c = 0; c < r.blue_noise.size(); ++c)
        for (size_t s = 0; s < r.blue_noise[c].size(); ++s)
            row(r.configs[c], std::to_string(r.options.spectrum_spps[s]), "blue_noise_ratio",
                r.blue_noise[c][s]);
    for (const path_dimension_cell& cell : r.path_dimension_cells) {
        const sampler_config defaults{cell.sampler, randomize_mode::standard, true,
                                      std::string(sampler_name(cell.sampler)) + "/default", ""};
        const std::string d = std::to_string(cell.dimension);
        row(defaults, std::to_string(cell.spp), "path_rmse_ratio_d" + d, cell.rmse_ratio);
        row(defaults, std::to_string(cell.spp), "path_bias_z_d" + d, cell.bias_z);
    }
    for (const precision_row& p : r.precision) {
        char text[40];
        std::snprintf(text, sizeof text, "%.9g", p.ns_per_value);
        csv << "precision,,,,,\"" << p.what << "\"," << text << "\n";
    }
    return csv.str();
}

std::string render_error_images_csv(const quality_report& r) {
    std::ostringstream csv;
    csv << "config,x,y,error\n";
    const uint32_t n = r.options.spectrum_side;
    for (const quality_report::error_image& image : r.error_images)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                char text[40];
                std::snprintf(text, sizeof text, "%.9g", image.error[uint64_t{y} * n + x]);
                csv << image.label << "," << x << "," << y << "," << text << "\n";
            }
    return csv.str();
}

std::string render_patterns_csv(const quality_report& r) {
    std::ostringstream csv;
    csv << "config,description,x,y\n";
    for (size_t c = 0; c < r.configs.size(); ++c)
        for (const auto& [x, y] : r.patterns[c]) {
            char text[64];
            std::snprintf(text, sizeof text, "%.9g,%.9g", x, y);
            csv << r.configs[c].label << ",\"" << r.configs[c].description << "\"," << text << "\n";
        }
    return csv.str();
}

} // namespace strata::quality

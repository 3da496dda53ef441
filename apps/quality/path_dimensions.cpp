// SPDX-License-Identifier: MIT
#include "quality/path_dimensions.hpp"

#include "quality/integrands.hpp"

#include "strata/engine.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strata::quality {

namespace {

/// Per 2D integrand, the pixel estimates of one (sampler, dimension, spp) over every unit.
std::vector<std::vector<double>> estimates_of(sampler_kind kind, uint32_t d, uint32_t spp,
                                              const path_dimension_options& o) {
    std::vector<const integrand*> flat;
    for (const integrand& f : integrands())
        if (!f.camera) flat.push_back(&f);
    const uint32_t pixels = o.pixels_per_seed;
    const uint64_t rays = uint64_t{pixels} * spp;
    std::vector<uint32_t> pixel_of(rays), sample_of(rays);
    for (uint64_t i = 0; i < rays; ++i) {
        pixel_of[i] = static_cast<uint32_t>(i / spp);
        sample_of[i] = static_cast<uint32_t>(i % spp);
    }
    std::vector<std::vector<double>> out(flat.size());
    std::vector<float> values(2 * rays);
    const draw_request draw[] = {{d, 2}};
    for (uint32_t seed = 0; seed < o.seeds; ++seed) {
        film_config film;
        film.sampler = kind;
        film.spp = spp;
        film.width = film.height = 64;
        film.seed = o.first_seed + seed;
        const engine e(film, scene_request{});
        e.draw(pixel_of, sample_of, draw, values, 1);
        for (size_t k = 0; k < flat.size(); ++k)
            for (uint32_t p = 0; p < pixels; ++p) {
                double sum = 0;
                for (uint32_t s = 0; s < spp; ++s) {
                    const uint64_t ray = uint64_t{p} * spp + s;
                    sum += flat[k]->value({values[ray], values[rays + ray], 0, 0, 0});
                }
                out[k].push_back(sum / spp);
            }
    }
    return out;
}

struct summary {
    double rmse, bias_z;
};

summary summarize(const std::vector<double>& estimates, double exact) {
    double mean = 0, square = 0;
    for (double e : estimates)
        mean += e;
    mean /= static_cast<double>(estimates.size());
    double spread = 0;
    for (double e : estimates) {
        square += (e - exact) * (e - exact);
        spread += (e - mean) * (e - mean);
    }
    const double n = static_cast<double>(estimates.size());
    const double se = std::sqrt(spread / (n - 1) / n);
    const double bias = std::abs(mean - exact);
    return {std::sqrt(square / n), se > 0 ? bias / se : (bias > 1e-9 ? 1e9 : 0.0)};
}

} // namespace

std::vector<path_dimension_cell> measure_path_dimensions(const path_dimension_options& o,
                                                         const std::function<void(double)>& progress) {
    for (uint32_t spp : o.spps)
        if (spp == 0 || (spp & (spp - 1)) != 0 || spp > 4096)
            throw std::invalid_argument("path dimensions: every spp must be a power of two in [1, "
                                        "4096], got " + std::to_string(spp));
    for (uint32_t d : o.dimensions)
        if (d > max_draw_dimension - 2)
            throw std::invalid_argument("path dimensions: a dimension must be at most " +
                                        std::to_string(max_draw_dimension - 2) + ", got " +
                                        std::to_string(d));
    if (o.seeds == 0 || o.pixels_per_seed == 0 || o.pixels_per_seed > 4096)
        throw std::invalid_argument("path dimensions: seeds must be at least 1 and pixels per "
                                    "seed in [1, 4096]");
    std::vector<const integrand*> flat;
    for (const integrand& f : integrands())
        if (!f.camera) flat.push_back(&f);
    const std::vector<sampler_kind>& samplers = all_samplers();
    const size_t per_sampler = o.dimensions.size() * o.spps.size();
    // random's RMSE per (dimension, spp, integrand) first: every ratio divides by it.
    std::vector<std::vector<double>> random_rmse(per_sampler);
    std::vector<path_dimension_cell> cells(samplers.size() * per_sampler);
    std::atomic<size_t> done{0};
    const size_t total = cells.size() + per_sampler;
    auto tick = [&] {
        const size_t d = ++done;
        if (progress) progress(static_cast<double>(d) / static_cast<double>(total));
    };
    auto place = [&](size_t i) {
        return std::pair{o.dimensions[i / o.spps.size()], o.spps[i % o.spps.size()]};
    };
    tbb::parallel_for(size_t{0}, per_sampler, [&](size_t i) {
        const auto [d, spp] = place(i);
        const auto est = estimates_of(sampler_kind::random, d, spp, o);
        for (size_t k = 0; k < flat.size(); ++k)
            random_rmse[i].push_back(summarize(est[k], flat[k]->exact).rmse);
        tick();
    });
    tbb::parallel_for(size_t{0}, cells.size(), [&](size_t c) {
        const sampler_kind kind = samplers[c / per_sampler];
        const size_t i = c % per_sampler;
        const auto [d, spp] = place(i);
        path_dimension_cell cell{kind, d, spp};
        const auto est = estimates_of(kind, d, spp, o);
        for (size_t k = 0; k < flat.size(); ++k) {
            const summary s = summarize(est[k], flat[k]->exact);
            cell.rmse_ratio = std::max(cell.rmse_ratio, s.rmse / random_rmse[i][k]);
            cell.bias_z = std::max(cell.bias_z, s.bias_z);
        }
        cells[c] = cell;
        tick();
    });
    return cells;
}

} // namespace strata::quality

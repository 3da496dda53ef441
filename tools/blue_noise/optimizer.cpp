// SPDX-License-Identifier: MIT
#include "optimizer.hpp"

#include "samplers/film_plan.hpp"
#include "strata/convert.hpp"
#include "strata/engine.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace strata::blue_noise {

namespace {

uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/// A uniform double in [0, 1) from 53 random bits.
double uniform(uint64_t& state) {
    return static_cast<double>(splitmix64(state) >> 11) * 0x1p-53;
}

/// A test integrand on [0, 1)^2: a Heaviside across a random line (the integrands Belcour and
/// Heitz 2021 train on: their errors are what low spp shows at edges) or a random Gaussian bump.
struct test_integrand {
    bool heaviside;
    double cx, cy, nx, ny, inverse_width;
    double operator()(double x, double y) const {
        const double dx = x - cx, dy = y - cy;
        if (heaviside) return dx * nx + dy * ny > 0 ? 1.0 : 0.0;
        return std::exp(-(dx * dx + dy * dy) * inverse_width);
    }
};

std::vector<test_integrand> test_integrands(uint64_t seed, uint32_t count) {
    uint64_t state = seed ^ 0x5bd1e9955bd1e995ull;
    std::vector<test_integrand> out;
    for (uint32_t i = 0; i < count; ++i) {
        test_integrand f{};
        f.heaviside = i % 2 == 0;
        f.cx = uniform(state);
        f.cy = uniform(state);
        const double angle = 2 * 3.141592653589793 * uniform(state);
        f.nx = std::cos(angle);
        f.ny = std::sin(angle);
        const double sigma = 0.1 + 0.4 * uniform(state);
        f.inverse_width = 1 / (2 * sigma * sigma);
        out.push_back(f);
    }
    return out;
}

/// The 2D draws whose errors the energy sees: the image (a pixel's own offsets) and the lens
/// (the first draw past the image, which every later draw resembles), each at 1 and 4 samples:
/// the spp where blue noise shows most.
constexpr uint32_t prefix_sizes[] = {1, 4};
/// The 4-sample errors weigh a little more: of the weights 1, 1.3, 1.6, 2 and 3 tried, 1.3 gave
/// pmj02 and sobol the most even ratios at 1 and 4 spp (4 samples of a net have small errors,
/// which unit variance alone over-weighs less than the single samples' spread).
constexpr double prefix_weights[] = {1.0, 1.3};
constexpr uint32_t integrands_per_draw = 16;
constexpr uint32_t features =
    2 * static_cast<uint32_t>(std::size(prefix_sizes)) * integrands_per_draw;

/// Each entry's errors, centred and scaled per feature to unit variance over the entries, in
/// fixed point (8 fraction bits), so that energies are exact integers.
std::vector<int32_t> entry_errors(const optimizer_options& o, const std::vector<uint32_t>& keys,
                                  const std::vector<uint32_t>& ranks) {
    const uint32_t count = o.tile * o.tile;
    // The library's reference, on a film of one full tile, with the entries as its table: entry
    // e is read by exactly one pixel per dimension (a placement is a bijection of the tile).
    std::vector<uint32_t> full_keys(samplers::blue_noise_entries),
        full_ranks(samplers::blue_noise_entries);
    std::copy(keys.begin(), keys.end(), full_keys.begin());
    std::copy(ranks.begin(), ranks.end(), full_ranks.begin());
    const samplers::blue_noise_table table{full_keys.data(), full_ranks.data()};
    film_config film;
    film.sampler = o.sampler;
    film.width = film.height = blue_noise_tile;
    film.spp = 4;
    film.blue_noise = true;
    scene_request request;
    request.lens = true;
    const sample_layout layout = resolve_layout(film, request);
    reference::film_plan plan(film, layout);
    plan.blue_noise = &table;

    const std::vector<test_integrand> fs = test_integrands(o.seed, integrands_per_draw);
    std::vector<double> errors(uint64_t{count} * features);
    const uint32_t draws[2][2] = {{layout.index_of("image.x"), layout.index_of("image.y")},
                                  {layout.index_of("lens.u"), layout.index_of("lens.v")}};
    for (uint32_t d = 0; d < 2; ++d) {
        const column& col = layout.columns[draws[d][0]];
        const uint32_t placement = samplers::blue_noise_placement(plan.seed_key, col.dimension_id);
        for (uint32_t py = 0; py < blue_noise_tile; ++py)
            for (uint32_t px = 0; px < blue_noise_tile; ++px) {
                const uint32_t e = samplers::blue_noise_entry(placement, px, py);
                if (e >= count) continue; // an entry past a small tile
                double sums[integrands_per_draw] = {};
                uint32_t taken = 0;
                for (uint32_t p = 0; p < std::size(prefix_sizes); ++p) {
                    for (; taken < prefix_sizes[p]; ++taken) {
                        const double x = to_unit_double(
                            reference::sample_fixed(plan, px, py, taken, draws[d][0]));
                        const double y = to_unit_double(
                            reference::sample_fixed(plan, px, py, taken, draws[d][1]));
                        for (uint32_t i = 0; i < integrands_per_draw; ++i)
                            sums[i] += fs[i](x, y);
                    }
                    for (uint32_t i = 0; i < integrands_per_draw; ++i)
                        errors[uint64_t{e} * features +
                               (d * std::size(prefix_sizes) + p) * integrands_per_draw + i] =
                            sums[i] / prefix_sizes[p];
                }
            }
    }
    // The mean over the entries stands for the integral: the entries' keys are uniform.
    std::vector<int32_t> fixed(errors.size());
    for (uint32_t f = 0; f < features; ++f) {
        double mean = 0, squares = 0;
        for (uint32_t e = 0; e < count; ++e)
            mean += errors[uint64_t{e} * features + f];
        mean /= count;
        for (uint32_t e = 0; e < count; ++e) {
            const double c = errors[uint64_t{e} * features + f] - mean;
            squares += c * c;
        }
        const uint32_t prefix = (f / integrands_per_draw) % std::size(prefix_sizes);
        const double scale =
            squares > 0 ? prefix_weights[prefix] * 256 / std::sqrt(squares / count) : 0;
        for (uint32_t e = 0; e < count; ++e) {
            const double v = (errors[uint64_t{e} * features + f] - mean) * scale;
            fixed[uint64_t{e} * features + f] =
                static_cast<int32_t>(std::lround(std::clamp(v, -4096.0, 4096.0)));
        }
    }
    return fixed;
}

/// The energy's neighbourhood: offsets within radius 4 and their weights, a Gaussian of
/// sigma 2 pixels in fixed point (Georgiev and Fajardo 2016 weigh by distance alike).  Of radii
/// 2 to 5 (sigma half the radius) 4 gave the lowest blue-noise ratios.
struct neighbour {
    int dx, dy;
    int64_t weight;
};
std::vector<neighbour> neighbourhood() {
    std::vector<neighbour> out;
    constexpr int radius = 4;
    constexpr double sigma = 2;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (dx != 0 || dy != 0)
                out.push_back(
                    {dx, dy,
                     std::lround(256 * std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma)))});
    return out;
}

class tile_energy {
  public:
    tile_energy(uint32_t tile, const std::vector<int32_t>& errors)
        : tile_(tile), errors_(errors), near_(neighbourhood()) {
        at_.resize(uint64_t{tile} * tile);
        for (uint32_t p = 0; p < at_.size(); ++p)
            at_[p] = p;
    }
    /// sum_p sum_{q near p} w(q - p) <e_p, e_q>.
    int64_t total() const {
        int64_t sum = 0;
        for (uint32_t p = 0; p < at_.size(); ++p)
            sum += dot(p, weighted_sum(p));
        return sum;
    }
    /// Swap the entries at p and q when that lowers total() (greedy: with these energies,
    /// threshold accepting and swaps within a window ended no bluer).
    bool try_swap(uint32_t p, uint32_t q) {
        if (p == q) return false;
        int64_t sp[features], sq[features];
        weighted(p, sp);
        weighted(q, sq);
        const int64_t w = weight_between(p, q);
        const int32_t* ep = entry(at_[p]);
        const int32_t* eq = entry(at_[q]);
        // The terms with p or q: 2 <e_p, S_p> + 2 <e_q, S_q> - 2 w <e_p, e_q>; after the swap p
        // holds e_q, q holds e_p, and each one's neighbour sum sees the other's new entry.
        int64_t before = 0, after = 0;
        for (uint32_t f = 0; f < features; ++f) {
            const int64_t a = ep[f], b = eq[f];
            before += a * sp[f] + b * sq[f];
            after += b * (sp[f] + w * (a - b)) + a * (sq[f] + w * (b - a));
        }
        if (after >= before) return false;
        std::swap(at_[p], at_[q]);
        return true;
    }
    /// Which entry each tile position holds.
    const std::vector<uint32_t>& order() const { return at_; }

  private:
    const int32_t* entry(uint32_t e) const { return errors_.data() + uint64_t{e} * features; }
    uint32_t shifted(uint32_t p, int dx, int dy) const {
        const int t = static_cast<int>(tile_);
        const int x = (static_cast<int>(p % tile_) + dx + t) % t;
        const int y = (static_cast<int>(p / tile_) + dy + t) % t;
        return static_cast<uint32_t>(y * t + x);
    }
    int64_t weight_between(uint32_t p, uint32_t q) const {
        int64_t w = 0; // small tiles: q may be p's neighbour by several offsets
        for (const neighbour& n : near_)
            if (shifted(p, n.dx, n.dy) == q) w += n.weight;
        return w;
    }
    void weighted(uint32_t p, int64_t* out) const {
        std::fill(out, out + features, 0);
        for (const neighbour& n : near_) {
            const int32_t* e = entry(at_[shifted(p, n.dx, n.dy)]);
            for (uint32_t f = 0; f < features; ++f)
                out[f] += n.weight * e[f];
        }
    }
    std::vector<int64_t> weighted_sum(uint32_t p) const {
        std::vector<int64_t> s(features);
        weighted(p, s.data());
        return s;
    }
    int64_t dot(uint32_t p, const std::vector<int64_t>& s) const {
        const int32_t* e = entry(at_[p]);
        int64_t sum = 0;
        for (uint32_t f = 0; f < features; ++f)
            sum += e[f] * s[f];
        return sum;
    }

    uint32_t tile_;
    const std::vector<int32_t>& errors_;
    std::vector<neighbour> near_;
    std::vector<uint32_t> at_;
};

} // namespace

void seeded_entries(uint64_t seed, uint32_t count, std::vector<uint32_t>& keys,
                    std::vector<uint32_t>& ranks) {
    uint64_t state = seed;
    keys.resize(count);
    ranks.resize(count);
    for (uint32_t i = 0; i < count; ++i) {
        const uint64_t r = splitmix64(state);
        keys[i] = static_cast<uint32_t>(r);
        ranks[i] = static_cast<uint32_t>(r >> 32) % blue_noise_rank_bound;
    }
}

optimized_table optimize(const optimizer_options& o, const std::function<void(double)>& progress) {
    if (o.tile < 4 || o.tile > blue_noise_tile)
        throw std::invalid_argument("tile must be in [4, " + std::to_string(blue_noise_tile) +
                                    "], got " + std::to_string(o.tile));
    if (o.sweeps > 100000)
        throw std::invalid_argument("sweeps must be in [0, 100000], got " +
                                    std::to_string(o.sweeps));
    if (!traits(o.sampler).blue_noise_tables)
        throw std::invalid_argument("sampler " + std::string(sampler_name(o.sampler)) +
                                    " has no blue-noise tables");
    const uint32_t count = o.tile * o.tile;
    std::vector<uint32_t> keys, ranks;
    seeded_entries(o.seed, count, keys, ranks);
    const std::vector<int32_t> errors = entry_errors(o, keys, ranks);
    tile_energy energy(o.tile, errors);
    optimized_table t;
    t.tile = o.tile;
    t.energy_before = static_cast<double>(energy.total());
    uint64_t state = o.seed ^ 0x2545f4914f6cdd1dull;
    const uint64_t attempts = uint64_t{o.sweeps} * count;
    for (uint64_t a = 0; a < attempts; ++a) {
        const uint64_t r = splitmix64(state);
        const auto p = static_cast<uint32_t>((r & 0xffffffffu) % count);
        const auto q = static_cast<uint32_t>((r >> 32) % count);
        if (energy.try_swap(p, q)) ++t.swaps_accepted;
        if (progress && (a + 1) % (uint64_t{count} * 10) == 0)
            progress(static_cast<double>(a + 1) / static_cast<double>(attempts));
    }
    t.energy_after = static_cast<double>(energy.total());
    for (uint32_t at : energy.order()) {
        t.keys.push_back(keys[at]);
        t.ranks.push_back(ranks[at]);
    }
    return t;
}

std::vector<double> pixel_errors(sampler_kind sampler, const optimized_table& t, uint32_t spp,
                                 uint32_t dimension, double (*f)(double, double), double exact) {
    if (t.tile != blue_noise_tile) throw std::invalid_argument("pixel_errors needs a full tile");
    const samplers::blue_noise_table table{t.keys.data(), t.ranks.data()};
    film_config film;
    film.sampler = sampler;
    film.width = film.height = blue_noise_tile;
    film.spp = spp;
    film.blue_noise = true;
    const sample_layout layout = resolve_layout(film, scene_request{});
    reference::film_plan plan(film, layout);
    plan.blue_noise = &table;
    std::vector<double> errors;
    for (uint32_t py = 0; py < blue_noise_tile; ++py)
        for (uint32_t px = 0; px < blue_noise_tile; ++px) {
            double sum = 0;
            for (uint32_t s = 0; s < layout.spp; ++s)
                sum += f(to_unit_double(reference::draw_fixed(plan, px, py, s, dimension, 2, 0)),
                         to_unit_double(reference::draw_fixed(plan, px, py, s, dimension, 2, 1)));
            errors.push_back(sum / layout.spp - exact);
        }
    return errors;
}

std::string table_source(const optimized_table& t, const std::string& command) {
    std::string s = "// Generated by tools/blue_noise (" + command + "); do not edit.\n// " +
                    std::to_string(t.tile) + " x " + std::to_string(t.tile) +
                    " entries, row-major: the keys, then the ranks (samplers::blue_noise_table).\n";
    char word[16];
    auto emit = [&](const std::vector<uint32_t>& values) {
        for (size_t i = 0; i < values.size(); ++i) {
            std::snprintf(word, sizeof word, "0x%08x,", values[i]);
            s += word;
            s += (i % 8 == 7) ? "\n" : " ";
        }
    };
    emit(t.keys);
    emit(t.ranks);
    return s;
}

} // namespace strata::blue_noise

// SPDX-License-Identifier: MIT
// The quality measurements: discrepancy formulas against closed forms and brute force, the test
// integrands against quadrature, and the report against what the lecture says samplers do.
#include "quality/discrepancy.hpp"
#include "quality/integrands.hpp"
#include "quality/report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace strata;
using namespace strata::quality;

/// D* by its definition at every corner of the coordinate grid, counting by a full scan: O(n^3),
/// nothing shared with the sweep under test.
double brute_force_star(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> ax = x, by = y;
    ax.push_back(1.0);
    by.push_back(1.0);
    const double n = static_cast<double>(x.size());
    double worst = 0;
    for (double a : ax)
        for (double b : by) {
            double open = 0, closed = 0;
            for (size_t i = 0; i < x.size(); ++i) {
                open += x[i] < a && y[i] < b;
                closed += x[i] <= a && y[i] <= b;
            }
            worst = std::max({worst, a * b - open / n, closed / n - a * b});
        }
    return worst;
}

TEST(Discrepancy, SinglePointClosedForms) {
    // One point p: the box [0,1) x [0, p_y] misses it (D >= p_y), so does [0, p_x] x [0,1), and
    // the closed box [0, p] holds it with area p_x p_y.  The L2 form integrates
    // (ab - [a > p_x][b > p_y])^2 over the unit square by hand.
    for (auto [px, py] : {std::pair{0.5, 0.5}, {0.9, 0.2}, {0.1, 0.3}, {0.0, 0.0}}) {
        const std::vector<double> x{px}, y{py}, xy{px, py};
        EXPECT_DOUBLE_EQ(star_discrepancy_2d(x, y), std::max({px, py, 1 - px * py}));
        const double t2 = 1.0 / 9 - (1 - px * px) * (1 - py * py) / 2 + (1 - px) * (1 - py);
        EXPECT_NEAR(l2_star_discrepancy(xy, 2), std::sqrt(t2), 1e-15);
    }
}

TEST(Discrepancy, CentredPointsInOneDimension) {
    // The midpoints (2i + 1) / 2n have T*^2 = 1 / (12 n^2) (the midpoint rule's error).
    for (size_t n : {1u, 7u, 64u}) {
        std::vector<double> x(n);
        for (size_t i = 0; i < n; ++i)
            x[i] = (2.0 * i + 1) / (2.0 * n);
        EXPECT_NEAR(l2_star_discrepancy(x, 1), 1 / (std::sqrt(12.0) * n), 1e-14);
    }
}

TEST(Discrepancy, StarSweepEqualsBruteForceWithTies) {
    std::mt19937 rng(5);
    for (int trial = 0; trial < 40; ++trial) {
        const size_t n = 1 + trial % 23;
        const double grid = trial % 2 ? 8.0 : 4096.0; // coarse grids force ties in x and y
        std::uniform_int_distribution<int> cell(0, static_cast<int>(grid) - 1);
        std::vector<double> x(n), y(n);
        for (size_t i = 0; i < n; ++i)
            x[i] = cell(rng) / grid, y[i] = cell(rng) / grid;
        const double d = star_discrepancy_2d(x, y);
        EXPECT_DOUBLE_EQ(d, brute_force_star(x, y)) << "trial " << trial;
        // The supremum may not be below any box's local discrepancy (a check independent of
        // the corner argument): boxes [0, i/64) x [0, j/64).
        for (int i = 1; i <= 64; ++i)
            for (int j = 1; j <= 64; ++j) {
                double count = 0;
                for (size_t k = 0; k < n; ++k)
                    count += x[k] < i / 64.0 && y[k] < j / 64.0;
                ASSERT_LE(std::abs(count / n - i * j / 4096.0), d + 1e-12);
            }
    }
}

TEST(Discrepancy, L2StarMatchesQuadratureOfTheLocalDiscrepancy) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> xy(2 * 12);
    for (double& v : xy)
        v = u(rng);
    const int m = 1000; // midpoint rule over the anchor a
    double sum = 0;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            const double a = (i + 0.5) / m, b = (j + 0.5) / m;
            double count = 0;
            for (size_t k = 0; k < 12; ++k)
                count += xy[2 * k] < a && xy[2 * k + 1] < b;
            const double local = count / 12 - a * b;
            sum += local * local;
        }
    EXPECT_NEAR(l2_star_discrepancy(xy, 2), std::sqrt(sum / (double{m} * m)), 2e-3);
}

TEST(Discrepancy, RejectsMalformedInput) {
    const std::vector<double> three{0.1, 0.2, 0.3}, two{0.1, 0.2};
    EXPECT_THROW(l2_star_discrepancy(three, 2), std::invalid_argument);
    EXPECT_THROW(l2_star_discrepancy({}, 2), std::invalid_argument);
    EXPECT_THROW(star_discrepancy_2d(three, two), std::invalid_argument);
}

TEST(Integrands, ExactValuesMatchQuadrature) {
    const int m = 3000;
    for (const integrand& f : integrands()) {
        // The 5D integrand's image integral must be pi r^2 for every lens and time: check it at
        // the extremes of (u, v, t), where the disk comes closest to the pixel's edges.
        std::vector<std::array<double, 3>> uvt{{0.5, 0.5, 0.5}};
        if (f.camera)
            for (double u : {0.0, 0.999999})
                for (double v : {0.0, 0.999999})
                    for (double t : {0.0, 0.999999})
                        uvt.push_back({u, v, t});
        for (const auto& [u, v, t] : uvt) {
            double sum = 0;
            for (int i = 0; i < m; ++i)
                for (int j = 0; j < m; ++j)
                    sum += f.value({(i + 0.5) / m, (j + 0.5) / m, u, v, t});
            EXPECT_NEAR(sum / (double{m} * m), f.exact, 3e-4) << f.name << " at " << u << v << t;
        }
    }
}

TEST(QualityReport, ShowsWhatTheLectureClaims) {
    quality_options o;
    o.spps = {1, 4, 16, 64, 256};
    o.film_side = 12; // 144 independently randomized pixels
    o.measure_cost = false;
    o.path_dimensions.dimensions = {5, 1000};
    o.path_dimensions.spps = {16};
    o.path_dimensions.seeds = 8;
    o.path_dimensions.pixels_per_seed = 128;
    const quality_report r = run_quality(o);
    // The path-dimension map: a cell per sampler x dimension x spp; halton's default (digit
    // permutations) stays near random's at dimension 1000, where a rotation is far above it
    // (1024 units: an RMSE's relative noise near 3 %, the bound 25 %).
    ASSERT_EQ(r.path_dimension_cells.size(), all_samplers().size() * 2);
    for (const path_dimension_cell& c : r.path_dimension_cells) {
        if (c.sampler == sampler_kind::halton) {
            EXPECT_LT(c.rmse_ratio, 1.25) << c.dimension;
        }
        EXPECT_LT(c.bias_z, 6.0) << sampler_name(c.sampler) << " d " << c.dimension;
    }
    ASSERT_EQ(r.cells.size(), r.configs.size() * o.spps.size());
    auto config = [&](const std::string& label) {
        for (size_t c = 0; c < r.configs.size(); ++c)
            if (r.configs[c].label == label) return c;
        ADD_FAILURE() << "no config " << label;
        return size_t{0};
    };
    const size_t random = config("random/default"), jittered = config("stratified/default"),
                 zero_two = config("zero-two/default"), hammersley_raw = config("hammersley/none");
    const size_t gaussian = 0, disk = 1;
    // Monte Carlo converges as N^-1/2.
    EXPECT_NEAR(r.slope(random, gaussian), -0.5, 0.15);
    EXPECT_NEAR(r.slope(random, disk), -0.5, 0.15);
    // Jittering beats it on an edge (N^-3/4 in 2D), (0,2) scrambling on a smooth function.
    EXPECT_LT(r.slope(jittered, disk), -0.6);
    EXPECT_LT(r.slope(zero_two, gaussian), -0.8);
    EXPECT_LT(r.cell(jittered, 4).rmse[disk], 0.5 * r.cell(random, 4).rmse[disk]);
    // Low-discrepancy patterns are more uniform than random ones.
    EXPECT_LT(r.cell(hammersley_raw, 4).l2_star, 0.5 * r.cell(random, 4).l2_star);
    EXPECT_LT(r.cell(zero_two, 3).star, r.cell(random, 3).star);
    // Float output costs no accuracy at these counts.
    for (const measurement& m : r.cells)
        for (size_t i = 0; i < m.rmse.size(); ++i)
            EXPECT_NEAR(m.rmse[i], m.rmse_double[i], 1e-6 + 1e-3 * m.rmse[i]);
    // One 64-point pattern per config for the scatter figures.
    for (const auto& p : r.patterns)
        EXPECT_EQ(p.size(), 64u);
    // The path-traced rows: every cell up to path_max_spp has one, its error falls with spp, and
    // at 256 spp the (0,2) sampler's is well below random's (its path dimensions are padded
    // (0,2) patterns, not white noise).
    for (const measurement& m : r.cells)
        EXPECT_EQ(m.path_rmse >= 0, m.spp <= o.path_max_spp);
    EXPECT_LT(r.cell(random, 4).path_rmse, 0.3 * r.cell(random, 0).path_rmse);
    EXPECT_LT(r.cell(zero_two, 4).path_rmse, 0.7 * r.cell(random, 4).path_rmse);
}

TEST(QualityReport, RefusesSppThatAreNotPowersOfTwo) {
    quality_options o;
    o.spps = {1, 12};
    o.measure_cost = false;
    EXPECT_THROW(run_quality(o), std::invalid_argument);
}

} // namespace

// SPDX-License-Identifier: MIT
#include "quality/discrepancy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace strata::quality {

namespace {

/// Neumaier's compensated sum (an improved Kahan summation, Neumaier 1974): the rounding error
/// of each addition is carried along, so millions of terms lose no more than a few ulps.
class compensated_sum {
  public:
    void add(long double x) {
        const long double t = sum_ + x;
        compensation_ += std::fabs(sum_) >= std::fabs(x) ? (sum_ - t) + x : (x - t) + sum_;
        sum_ = t;
    }
    long double value() const { return sum_ + compensation_; }

  private:
    long double sum_ = 0, compensation_ = 0;
};

} // namespace

double l2_star_discrepancy(std::span<const double> points, uint32_t dims) {
    if (dims == 0 || points.size() % dims != 0)
        throw std::invalid_argument(
            "l2_star_discrepancy: points.size() must be a multiple of dims");
    const size_t n = points.size() / dims;
    if (n == 0) throw std::invalid_argument("l2_star_discrepancy: no points");
    compensated_sum single, pairs;
    for (size_t i = 0; i < n; ++i) {
        const double* xi = points.data() + i * dims;
        long double p = 1, diagonal = 1;
        for (uint32_t k = 0; k < dims; ++k) {
            p *= 1.0L - static_cast<long double>(xi[k]) * xi[k];
            diagonal *= 1.0L - xi[k];
        }
        single.add(p);
        pairs.add(diagonal);
        compensated_sum row; // this point's pairs: summed apart, then added once
        for (size_t j = i + 1; j < n; ++j) {
            const double* xj = points.data() + j * dims;
            double q = 1;
            for (uint32_t k = 0; k < dims; ++k)
                q *= 1.0 - std::max(xi[k], xj[k]);
            row.add(q);
        }
        pairs.add(2.0L * row.value());
    }
    const long double nn = static_cast<long double>(n);
    const long double t2 = std::pow(3.0L, -static_cast<long double>(dims)) -
                           std::pow(2.0L, 1.0L - dims) / nn * single.value() +
                           pairs.value() / (nn * nn);
    return static_cast<double>(std::sqrt(std::max(t2, 0.0L))); // rounding can dip below 0
}

double star_discrepancy_2d(std::span<const double> x, std::span<const double> y) {
    if (x.size() != y.size() || x.empty())
        throw std::invalid_argument("star_discrepancy_2d: x and y must be non-empty, same size");
    const size_t n = x.size();
    // Grid values: the distinct coordinates and 1 (boxes reaching the far edge).
    auto grid_of = [](std::span<const double> v) {
        std::vector<double> g(v.begin(), v.end());
        g.push_back(1.0);
        std::sort(g.begin(), g.end());
        g.erase(std::unique(g.begin(), g.end()), g.end());
        return g;
    };
    const std::vector<double> gx = grid_of(x), gy = grid_of(y);
    std::vector<size_t> row(n); // index of each point's y in gy
    for (size_t i = 0; i < n; ++i)
        row[i] = static_cast<size_t>(std::lower_bound(gy.begin(), gy.end(), y[i]) - gy.begin());
    std::vector<size_t> by_x(n);
    std::iota(by_x.begin(), by_x.end(), size_t{0});
    std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });

    // Per row of gy: points of the open (x < a) and closed (x <= a) column sets.
    std::vector<uint32_t> open_rows(gy.size(), 0), closed_rows(gy.size(), 0);
    size_t next_open = 0, next_closed = 0;
    const double inv_n = 1.0 / static_cast<double>(n);
    double worst = 0;
    for (const double a : gx) {
        for (; next_open < n && x[by_x[next_open]] < a; ++next_open)
            ++open_rows[row[by_x[next_open]]];
        for (; next_closed < n && x[by_x[next_closed]] <= a; ++next_closed)
            ++closed_rows[row[by_x[next_closed]]];
        uint64_t below = 0, at_or_below = 0; // #open with y < b, #closed with y <= b
        for (size_t r = 0; r < gy.size(); ++r) {
            const double b = gy[r], area = a * b;
            at_or_below += closed_rows[r];
            worst = std::max({worst, area - static_cast<double>(below) * inv_n,
                              static_cast<double>(at_or_below) * inv_n - area});
            below += open_rows[r];
        }
    }
    return worst;
}

} // namespace strata::quality

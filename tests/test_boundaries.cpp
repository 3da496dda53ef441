// SPDX-License-Identifier: MIT
// The library's API boundary: every public function either handles every value of its parameter
// types or throws its documented exception (never a crash, never a silent wrong answer), and every
// documented limit works at the limit.
#include "sampler_test_util.hpp"

#include "quality/discrepancy.hpp"
#include "strata/convert.hpp"
#include "strata/sequences.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <oneapi/tbb/info.h>

#include <atomic>
#include <climits>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>

namespace {

using namespace strata;
using test::film_of;

TEST(Boundaries, PrimeIndexPastTheTableThrows) {
    // Guard: prime() checks its index (it read past the table: a crash at 1000000).
    EXPECT_EQ(prime(prime_count() - 1), 131071u);
    EXPECT_THROW(prime(prime_count()), std::out_of_range);
    EXPECT_THROW(prime(1000000), std::out_of_range);
    EXPECT_THROW(prime(UINT32_MAX), std::out_of_range);
    EXPECT_TRUE(is_table_prime(2));
    EXPECT_TRUE(is_table_prime(131071));
    for (uint32_t b : {0u, 1u, 4u, 9u, 131073u, UINT32_MAX})
        EXPECT_FALSE(is_table_prime(b)) << b;
}

TEST(Boundaries, RadicalInverseRefusesBasesThatAreNotTablePrimes) {
    // Guard: check_spec at the API boundary (base 0 raised SIGFPE, base 1 looped for ever or
    // crashed, base 4 returned a value).
    for (uint32_t base : {0u, 1u, 4u, 6u, 65536u, 131073u, UINT32_MAX}) {
        const radical_inverse_spec spec{base, digit_fold::none, digit_scramble::none, 0};
        EXPECT_THROW(radical_inverse_fixed32(spec, 5), std::invalid_argument) << base;
        EXPECT_THROW(radical_inverse_fixed64(spec, 5), std::invalid_argument) << base;
        EXPECT_THROW(radical_inverse_float(spec, 5), std::invalid_argument) << base;
        EXPECT_THROW(radical_inverse_double(spec, 5), std::invalid_argument) << base;
    }
    radical_inverse_spec bad_enum{3, static_cast<digit_fold>(7), digit_scramble::none, 0};
    EXPECT_THROW(radical_inverse_fixed32(bad_enum, 1), std::invalid_argument);
    bad_enum = {3, digit_fold::none, static_cast<digit_scramble>(9), 0};
    EXPECT_THROW(radical_inverse_float(bad_enum, 1), std::invalid_argument);
    // The largest table prime still works: 1 in base 131071 is 1/131071.
    const radical_inverse_spec top{131071, digit_fold::none, digit_scramble::none, 0};
    EXPECT_EQ(radical_inverse_fixed32(top, 1), static_cast<uint32_t>((uint64_t{1} << 32) / 131071));
    sequence_spec batch;
    batch.kind = sequence_kind::radical_inverse;
    batch.radical.base = 1;
    std::vector<uint32_t> out(4);
    EXPECT_THROW(fill_sequence_fixed32(batch, 0, out), std::invalid_argument);
    batch.kind = static_cast<sequence_kind>(42);
    EXPECT_THROW(fill_sequence_fixed32(batch, 0, out), std::invalid_argument);
}

TEST(Boundaries, HammersleyFractionNeedsIBelowN) {
    EXPECT_EQ(hammersley_first_fixed32(1, 2), 0x80000000u);
    EXPECT_THROW(hammersley_first_fixed32(2, 2), std::invalid_argument);
    EXPECT_THROW(hammersley_first_fixed32(0, 0), std::invalid_argument);
    EXPECT_THROW(hammersley_first_float(5, 3), std::invalid_argument);
}

TEST(Boundaries, EnumValuesOutsideTheirTypeAreRefused) {
    // Guard: resolve_layout checks the enums (sampler_kind{99} was accepted and ran a
    // switch with no case).
    film_config f = film_of(sampler_kind::random, 1);
    f.sampler = static_cast<sampler_kind>(99);
    EXPECT_THROW(resolve_layout(f, {}), std::invalid_argument);
    EXPECT_THROW(engine(f, {}), std::invalid_argument);
    f = film_of(sampler_kind::zero_two, 1);
    f.randomize = static_cast<randomize_mode>(-3);
    EXPECT_THROW(engine(f, {}), std::invalid_argument);
}

TEST(Boundaries, MovedFromEngineAccessorsThrow) {
    // Guard: every accessor checks impl_ (isa() dereferenced a null pointer).
    engine moved(film_of(sampler_kind::random, 1), {});
    const engine taken(std::move(moved));
    EXPECT_THROW(moved.isa(), std::logic_error);
    EXPECT_THROW(moved.film(), std::logic_error);
    EXPECT_THROW(moved.layout(), std::logic_error);
    tile_buffer t;
    EXPECT_THROW(moved.fill_samples({0, 0, 1, 1}, 0, 1, t), std::logic_error);
    EXPECT_EQ(taken.layout().spp, 1u);
}

TEST(Boundaries, HugeTileSizesCoverTheFilm) {
    // Guard: tile counts in 64 bits after clipping (UINT32_MAX wrapped to zero tiles, and the
    // film was silently not generated).
    const engine e(film_of(sampler_kind::zero_two, 4, 37, 5), {});
    for (uint32_t side : {UINT32_MAX, UINT32_MAX - 1, 1u << 31}) {
        generate_options o;
        o.tile_width = side;
        o.tile_height = side;
        std::atomic<uint64_t> pixels{0};
        e.generate(o,
                   [&](const tile_buffer& t) { pixels += uint64_t{t.rect.width} * t.rect.height; });
        EXPECT_EQ(pixels.load(), 37u * 5) << side;
    }
    generate_options zero;
    zero.max_tile_values = 0;
    EXPECT_THROW(e.generate(zero, [](const tile_buffer&) {}), std::invalid_argument);
}

TEST(Boundaries, SampleRangesAreChecked) {
    const engine e(film_of(sampler_kind::lhs, 10, 4, 4), {});
    tile_buffer t;
    EXPECT_THROW(e.fill_samples({0, 0, 1, 1}, 0, 0, t), std::invalid_argument);
    EXPECT_THROW(e.fill_samples({0, 0, 1, 1}, 10, 1, t), std::invalid_argument);
    EXPECT_THROW(e.fill_samples({0, 0, 1, 1}, 3, 8, t), std::invalid_argument);
    EXPECT_THROW(e.fill_samples({0, 0, 1, 1}, UINT32_MAX, 2, t), std::invalid_argument);
    EXPECT_THROW(e.fill_samples({3, 3, 2, 1}, 0, 1, t), std::invalid_argument);
    e.fill_samples({0, 0, 1, 1}, 3, 7, t);
    EXPECT_EQ(t.spp, 7u);
}

TEST(Boundaries, PixelsLargerThanABufferArriveInSampleRanges) {
    // Guard: generate() splits a pixel above max_tile_values into sample ranges, so its memory is
    // one bounded buffer per worker however large spp is; the pieces are the pixel's samples.
    const engine e(film_of(sampler_kind::zero_two, 256, 3, 2), test::full_request());
    const uint64_t columns = e.layout().columns.size();
    generate_options o;
    o.max_tile_values = 64 * columns; // a quarter of a pixel
    std::mutex m;
    std::map<std::pair<uint32_t, uint32_t>, std::set<uint32_t>> seen;
    e.generate(o, [&](const tile_buffer& t) {
        ASSERT_LE(t.values.size(), o.max_tile_values);
        ASSERT_EQ(t.rect.width * t.rect.height, 1u);
        tile_buffer whole;
        e.fill_tile(t.rect, whole);
        for (uint32_t c = 0; c < t.columns; ++c)
            for (uint32_t s = 0; s < t.spp; ++s)
                ASSERT_EQ(t.at(0, 0, s, c), whole.at(0, 0, t.first_sample + s, c));
        std::lock_guard lock(m);
        for (uint32_t s = 0; s < t.spp; ++s)
            EXPECT_TRUE((seen[{t.rect.x0, t.rect.y0}].insert(t.first_sample + s).second));
    });
    ASSERT_EQ(seen.size(), 6u);
    for (const auto& [pixel, samples] : seen)
        EXPECT_EQ(samples.size(), 256u);
}

TEST(Boundaries, ColumnLimitWorksAtTheLimitAndRefusesOnePast) {
    // Guard: max_columns, checked before any column is built; and the halton primes are only
    // looked up for the halton family (every sampler looked one up per column: a crash past the
    // prime table at 65536 columns).
    scene_request r;
    r.arrays_1d = {65536, 65536, 65536, 65534}; // 2 + 262142 = 2^18 columns
    const engine at_limit(film_of(sampler_kind::random, 1, 1, 1), r);
    EXPECT_EQ(at_limit.layout().columns.size(), max_columns);
    tile_buffer t;
    at_limit.fill_tile({0, 0, 1, 1}, t);
    for (float v : t.values)
        ASSERT_TRUE(v >= 0.0f && v < 1.0f);
    r.arrays_1d.back() = 65535;
    EXPECT_THROW(engine(film_of(sampler_kind::random, 1, 1, 1), r), std::invalid_argument);
    // 2D arrays: 2 values a column pair.
    scene_request two_d;
    two_d.arrays_2d = {32768};
    EXPECT_NO_THROW(engine(film_of(sampler_kind::lhs, 1, 1, 1), two_d));
    // Prime columns: 12251 for halton (image + 12249 array values), 12252 for hammersley.
    scene_request primes;
    primes.arrays_1d = {12249};
    EXPECT_NO_THROW(engine(film_of(sampler_kind::halton, 1, 1, 1), primes));
    EXPECT_NO_THROW(engine(film_of(sampler_kind::hammersley, 1, 1, 1),
                           scene_request{false, false, {12250}, {}}));
    primes.arrays_1d = {12250};
    EXPECT_THROW(engine(film_of(sampler_kind::halton, 1, 1, 1), primes), std::invalid_argument);
    EXPECT_NO_THROW(resolve_layout(film_of(sampler_kind::random, 1, 1, 1), primes));
    // Arrays: 1024 of each kind, n * spp <= 2^32 for zero-two.
    scene_request many;
    many.arrays_1d.assign(max_arrays, 1);
    many.arrays_2d.assign(max_arrays, 1);
    EXPECT_NO_THROW(resolve_layout(film_of(sampler_kind::zero_two, 4), many));
    many.arrays_2d.push_back(1);
    EXPECT_THROW(resolve_layout(film_of(sampler_kind::zero_two, 4), many), std::invalid_argument);
    scene_request big;
    big.arrays_1d = {65536};
    EXPECT_NO_THROW(resolve_layout(film_of(sampler_kind::zero_two, 65536), big));
    EXPECT_THROW(resolve_layout(film_of(sampler_kind::zero_two, 65537), big),
                 std::invalid_argument);
}

TEST(Boundaries, HugeSppBuildsNoSppSizedTables) {
    // Guard: prepared_film::max_table_entries (the halton family kept spp entries per column and
    // stratified / lhs spp-sized bound tables: gigabytes at spp 2^24).  Over the bound the film
    // runs the reference on every ISA, which gives the same values.
    for (sampler_kind kind : {sampler_kind::halton, sampler_kind::stratified, sampler_kind::lhs}) {
        const film_config f = film_of(kind, 1u << 24, 1, 1, 5);
        const engine vector(f, test::full_request()), scalar(f, test::full_request(), "scalar");
        tile_buffer a, b;
        for (uint32_t first : {0u, (1u << 24) - 1000}) {
            vector.fill_samples({0, 0, 1, 1}, first, 1000, a);
            scalar.fill_samples({0, 0, 1, 1}, first, 1000, b);
            EXPECT_EQ(a.values, b.values) << sampler_name(kind);
        }
    }
}

// Exact L2-star discrepancy of 2D points on the dyadic grid a / 2^24, from Warnock's formula in
// integers and rationals: every product of (1 - x) terms is an integer over a power of two.
double exact_l2_star_2d(const std::vector<uint32_t>& a) {
    constexpr uint32_t k = 24;
    constexpr uint64_t one = uint64_t{1} << k;
    const size_t n = a.size() / 2;
    unsigned __int128 single = 0, pairs = 0; // scaled by 2^(4k) and 2^(2k)
    for (size_t i = 0; i < n; ++i) {
        const uint64_t x = a[2 * i], y = a[2 * i + 1];
        single += static_cast<unsigned __int128>(one * one - x * x) * (one * one - y * y);
        for (size_t j = 0; j < n; ++j)
            pairs += (one - std::max<uint64_t>(x, a[2 * j])) *
                     (one - std::max<uint64_t>(y, a[2 * j + 1]));
    }
    auto big = [](unsigned __int128 v) {
        const mpz_class hi(static_cast<unsigned long>(static_cast<uint64_t>(v >> 64)));
        const mpz_class lo(static_cast<unsigned long>(static_cast<uint64_t>(v)));
        return mpz_class((hi << 64) + lo);
    };
    const mpq_class nn(static_cast<unsigned long>(n));
    // Warnock (1972): T^2 = 3^-d - 2^(1-d)/n sum_i prod (1 - x^2) + 1/n^2 sum_ij prod (1 - max).
    mpq_class t2 = mpq_class(1, 9) -
                   mpq_class(1, 2) / nn * mpq_class(big(single), mpz_class(1) << (4 * k)) +
                   mpq_class(big(pairs), mpz_class(1) << (2 * k)) / (nn * nn);
    t2.canonicalize();
    return std::sqrt(t2.get_d());
}

TEST(Boundaries, L2StarSumIsAccurateAtThousandsOfPoints) {
    // Guard: compensated (Neumaier) sums in l2_star_discrepancy.  One long-double running sum over
    // the 8M pair terms of a 4096-sample zero-two pixel (an L2-star near 2e-4, so the formula's
    // terms cancel to 1e-7 of their size) lost about 1e-7 relative.  The points are that pixel's
    // image samples on the 2^-24 grid, where the exact value is a rational.
    for (uint32_t spp : {64u, 4096u}) {
        const engine e(film_of(sampler_kind::zero_two, spp, 1, 1, 1), {});
        std::vector<uint32_t> fixed(2 * uint64_t{spp});
        e.fill_tile_fixed({0, 0, 1, 1}, fixed);
        std::vector<uint32_t> grid(2 * spp);
        std::vector<double> points(2 * spp);
        for (uint32_t s = 0; s < spp; ++s)
            for (uint32_t c = 0; c < 2; ++c) {
                grid[2 * s + c] = fixed[c * spp + s] >> 8;
                points[2 * s + c] = std::ldexp(grid[2 * s + c], -24);
            }
        const double exact = exact_l2_star_2d(grid);
        EXPECT_NEAR(quality::l2_star_discrepancy(points, 2) / exact, 1.0, 1e-11) << spp;
    }
}

} // namespace

namespace {

TEST(Boundaries, IsasHaveOneSpellingAndAnEnum) {
    const auto all = strata::list_isas();
    ASSERT_EQ(all.size(), 5u);
    for (const strata::isa_info& i : all) {
        EXPECT_EQ(strata::isa_name(i.id), i.name);
        EXPECT_EQ(strata::parse_isa(i.name), i.id);
        EXPECT_EQ(i.name.find('.'), std::string::npos) << "one spelling: the kernels' namespace";
    }
    EXPECT_EQ(strata::isa_name(strata::isa_kind::sse4_2), "sse4_2");
    EXPECT_FALSE(strata::parse_isa("sse4.2"));
    EXPECT_FALSE(strata::parse_isa("auto"));
    EXPECT_EQ(strata::isa_name(static_cast<strata::isa_kind>(77)), "unknown");
    const strata::engine e(strata::test::film_of(strata::sampler_kind::lhs, 4), {},
                           strata::isa_kind::scalar);
    EXPECT_EQ(e.isa_id(), strata::isa_kind::scalar);
    EXPECT_EQ(e.isa(), "scalar");
    EXPECT_THROW(strata::engine(strata::test::film_of(strata::sampler_kind::lhs, 4), {},
                                static_cast<strata::isa_kind>(77)),
                 std::invalid_argument);
}

TEST(Boundaries, LayoutFindsColumnsByName) {
    strata::scene_request r;
    r.lens = true;
    r.arrays_2d = {3};
    const strata::sample_layout l =
        strata::resolve_layout(strata::test::film_of(strata::sampler_kind::random, 1), r);
    EXPECT_EQ(l.index_of("image.x"), 0u);
    EXPECT_EQ(l.index_of("lens.v"), 3u);
    EXPECT_EQ(l.index_of("array2d[0][2].y"), 9u);
    EXPECT_EQ(l.columns[l.index_of("array2d[0][1].x")].element, 1u);
    EXPECT_FALSE(l.find("time"));
    EXPECT_THROW(l.index_of("time"), std::out_of_range);
}

TEST(Boundaries, TheIsaListIsTheRegistry) {
    // kernels/isa_list.hpp is the one list of ISAs: CMake compiles a unit per line, and the
    // registry (what --isa, STRATA_ISA, strata info and every ISA test use) must hold exactly
    // those lines, in order, with their descriptions, and the scalar reference last.
    std::ifstream list(std::string(STRATA_SOURCE_DIR) + "/kernels/isa_list.hpp");
    ASSERT_TRUE(list) << "kernels/isa_list.hpp";
    std::vector<std::pair<std::string, std::string>> listed; // name, description
    for (std::string line; std::getline(list, line);) {
        if (line.rfind("STRATA_ISA(", 0) != 0) continue;
        const size_t name_end = line.find(',');
        const size_t open = line.find('"'), close = line.find('"', open + 1);
        ASSERT_NE(close, std::string::npos) << line;
        listed.emplace_back(line.substr(11, name_end - 11),
                            line.substr(open + 1, close - open - 1));
    }
    const std::vector<strata::isa_info> registry = strata::list_isas();
    ASSERT_EQ(registry.size(), listed.size() + 1);
    for (size_t i = 0; i < listed.size(); ++i) {
        EXPECT_EQ(registry[i].name, listed[i].first);
        EXPECT_EQ(registry[i].description, listed[i].second);
    }
    EXPECT_EQ(registry.back().name, "scalar");
}

TEST(Boundaries, EverySamplerHasOneTableRow) {
    // The table is the single registration: names, enum order and mode lists come from it.
    std::set<std::string_view> names;
    const auto table = strata::sampler_table();
    for (size_t i = 0; i < table.size(); ++i) {
        const strata::sampler_traits& row = table[i];
        EXPECT_EQ(static_cast<size_t>(row.kind), i);
        EXPECT_TRUE(names.insert(row.name).second) << row.name;
        EXPECT_EQ(strata::parse_sampler(row.name), row.kind);
        EXPECT_EQ(&strata::traits(row.kind), &row);
        EXPECT_NE(row.randomize_modes & strata::randomize_bit(strata::randomize_mode::standard), 0u)
            << "every sampler has a default randomization";
        for (int m = 0; m <= static_cast<int>(strata::randomize_mode::global); ++m) {
            const auto mode = static_cast<strata::randomize_mode>(m);
            EXPECT_EQ(strata::randomize_description(row.kind, mode).empty(),
                      (row.randomize_modes & strata::randomize_bit(mode)) == 0)
                << row.name << ": randomize " << strata::randomize_name(mode)
                << " needs its description and the other way round";
        }
    }
    EXPECT_EQ(strata::all_samplers().size(), table.size());
    EXPECT_THROW(strata::traits(static_cast<strata::sampler_kind>(table.size())),
                 std::invalid_argument);
}

} // namespace

namespace size_products {

/// The films at the documented maximum (2^20 x 2^20 pixels, 2^24 spp) of every sampler that
/// accepts one, with 2 and 5 columns: whole films of 2^65 and more values.
std::vector<engine> films_at_the_maximum() {
    std::vector<engine> out;
    scene_request camera;
    camera.lens = camera.time = true;
    for (sampler_kind kind : all_samplers())
        for (const scene_request& request : {scene_request{}, camera}) {
            film_config f = film_of(kind, max_spp, max_film_side, max_film_side);
            try {
                out.emplace_back(f, request);
            } catch (const std::invalid_argument&) {
                // sobol and zsobol bound their index bits (2m + log2 spp <= 52)
            }
        }
    return out;
}

} // namespace size_products

TEST(Boundaries, SizeProductsAtTheDocumentedMaximumAreRefusedNotWrapped) {
    // Guard: every product of rows, width, spp and columns is overflow-checked
    // (src/checked_size.hpp).  rows x width x spp x columns wrapped to 0 in 64 bits, so
    // fill_interleaved(0, 2^20, empty span) wrote through an empty span (SIGSEGV), fill_tile_fixed
    // of the whole film into an empty span returned, and generate() with huge tiles delivered one
    // whole-film tile of 0 values.
    const std::vector<engine> films = size_products::films_at_the_maximum();
    ASSERT_GE(films.size(), 8u) << "too few samplers accept the maximum film to test the class";
    const tile_rect whole{0, 0, max_film_side, max_film_side};
    for (const engine& e : films) {
        SCOPED_TRACE(std::string(sampler_name(e.film().sampler)) + " with " +
                     std::to_string(e.layout().columns.size()) + " columns");
        const uint64_t columns = e.layout().columns.size();
        EXPECT_THROW(e.fill_interleaved(0, max_film_side, std::span<float>()),
                     std::invalid_argument);
        EXPECT_THROW(e.fill_interleaved_fixed(0, max_film_side, std::span<uint32_t>()),
                     std::invalid_argument);
        EXPECT_THROW(e.fill_interleaved(0, 1, std::span<float>()), std::invalid_argument);
        EXPECT_THROW(e.fill_tile_fixed(whole, std::span<uint32_t>()), std::invalid_argument);
        tile_buffer t;
        EXPECT_THROW(e.fill_tile(whole, t), std::invalid_argument);
        EXPECT_THROW(e.fill_samples(whole, 0, max_spp, t), std::invalid_argument);
        // One pixel of the film: representable, and exactly that many values.
        e.fill_samples({max_film_side - 1, max_film_side - 1, 1, 1}, max_spp - 64, 64, t);
        EXPECT_EQ(t.values.size(), 64 * columns);
        // Huge tiles are split until one fits the buffer bound: the first tile delivered holds
        // what its rectangle and sample range say, never a wrapped count.
        for (uint32_t side : {UINT32_MAX, max_film_side}) {
            generate_options o;
            o.tile_width = o.tile_height = side;
            o.threads = 1;
            o.max_tile_values = 4096; // small first tiles: the test is the split, not the speed
            struct stop {};
            try {
                e.generate(o, [&](const tile_buffer& tile) {
                    const uint64_t expected =
                        uint64_t{tile.rect.width} * tile.rect.height * tile.spp * tile.columns;
                    EXPECT_GT(tile.values.size(), 0u);
                    EXPECT_EQ(tile.values.size(), expected);
                    EXPECT_LE(tile.values.size(), o.max_tile_values);
                    throw stop{};
                });
                ADD_FAILURE() << "generate delivered no tile";
            } catch (const stop&) {
            }
        }
        // A work list longer than 2^64 items (one value per buffer) cannot be represented.
        generate_options tiny;
        tiny.max_tile_values = 1;
        if (columns > 1) {
            EXPECT_THROW(e.generate(tiny, [](const tile_buffer&) {}), std::invalid_argument);
        }
    }
}

TEST(Boundaries, BuffersAreBoundedByTheCoresWhateverThreadsAsks) {
    // Guard: the worker count is min(threads, cores) in 64 bits.  threads above INT_MAX became
    // negative as an int, and the in-order window held the whole film (530 MB for 2048^2 x 16 spp).
    const engine e(film_of(sampler_kind::halton, 4, 64, 64), {});
    const uint64_t cores = std::max(1, tbb::info::default_concurrency());
    for (uint32_t threads : {0u, 1u, 2u, static_cast<uint32_t>(cores) + 1, 1024u,
                             uint32_t{INT32_MAX}, uint32_t{INT32_MAX} + 1, UINT32_MAX})
        for (bool in_order : {true, false}) {
            generate_options o;
            o.threads = threads;
            o.in_order = in_order;
            o.tile_width = 64;
            o.tile_height = 1;
            std::mutex m;
            std::set<const tile_buffer*> buffers;
            uint64_t tiles = 0;
            e.generate(o, [&](const tile_buffer& t) {
                std::lock_guard lock(m);
                buffers.insert(&t);
                ++tiles;
            });
            EXPECT_EQ(tiles, 64u);
            // in order: a window of two buffers per worker; otherwise one per worker.
            EXPECT_LE(buffers.size(), (in_order ? 2 : 1) * cores)
                << "threads " << threads << (in_order ? " in order" : "");
        }
}

TEST(Boundaries, SequenceBatchesReachTheLastIndexOfTheirDomain) {
    // Guard: the domain checks never form first + count.  fill_sequence_fixed32(first = 2^64 - 1,
    // count = 1), a radical inverse's valid last index, was refused as an overflow.
    struct domain {
        sequence_spec spec;
        uint64_t end; // one past the last index; 0 for 2^64
        std::function<uint32_t(uint64_t)> scalar;
    };
    std::vector<domain> domains;
    sequence_spec vdc;
    vdc.kind = sequence_kind::van_der_corput;
    domains.push_back({vdc, uint64_t{1} << 32,
                       [](uint64_t i) { return van_der_corput32(static_cast<uint32_t>(i)); }});
    sequence_spec s2;
    s2.kind = sequence_kind::sobol2;
    domains.push_back(
        {s2, uint64_t{1} << 32, [](uint64_t i) { return sobol2_32(static_cast<uint32_t>(i)); }});
    sequence_spec hf;
    hf.kind = sequence_kind::hammersley_first;
    hf.total = 1000;
    domains.push_back({hf, 1000, [](uint64_t i) { return hammersley_first_fixed32(i, 1000); }});
    sequence_spec sob;
    sob.kind = sequence_kind::sobol;
    sob.dimension = 3;
    domains.push_back({sob, sobol_index_limit, [](uint64_t i) { return sobol32(i, 3); }});
    for (uint32_t base : {2u, 3u, 7u, 65521u, 131071u})
        for (digit_fold fold : {digit_fold::none, digit_fold::zaremba}) {
            sequence_spec r;
            r.kind = sequence_kind::radical_inverse;
            r.radical.base = base;
            r.radical.fold = fold;
            domains.push_back(
                {r, 0, [r](uint64_t i) { return radical_inverse_fixed32(r.radical, i); }});
        }
    for (const domain& d : domains) {
        SCOPED_TRACE("kind " + std::to_string(static_cast<int>(d.spec.kind)) + " base " +
                     std::to_string(d.spec.radical.base));
        const uint64_t last = d.end - 1; // 2^64 - 1 for end 0
        for (const std::string& isa : {std::string("scalar"), default_isa()}) {
            std::vector<uint32_t> out(3);
            ASSERT_NO_THROW(fill_sequence_fixed32(d.spec, last, std::span(out).first(1), isa));
            EXPECT_EQ(out[0], d.scalar(last)) << isa;
            ASSERT_NO_THROW(fill_sequence_fixed32(d.spec, last - 2, out, isa));
            for (uint64_t k = 0; k < 3; ++k)
                EXPECT_EQ(out[k], d.scalar(last - 2 + k)) << isa;
            EXPECT_THROW(fill_sequence_fixed32(d.spec, last, std::span(out).first(2), isa),
                         std::invalid_argument);
            EXPECT_THROW(fill_sequence_fixed32(d.spec, last - 1, out, isa), std::invalid_argument);
            EXPECT_NO_THROW(fill_sequence_fixed32(d.spec, UINT64_MAX, std::span<uint32_t>(), isa));
        }
    }
    // First principles: base 2 reverses the bits, so index 2^64 - 1 is 0.111...1 (32 ones).
    sequence_spec base2;
    base2.kind = sequence_kind::radical_inverse;
    base2.radical.base = 2;
    uint32_t v = 0;
    fill_sequence_fixed32(base2, UINT64_MAX, std::span(&v, 1));
    EXPECT_EQ(v, 0xFFFFFFFFu);
}

TEST(Boundaries, AStopTokenCancelsWithinATilePerWorker) {
    // Guard: generate() and fill_interleaved() check their stop token before every tile or
    // segment (what Python's Ctrl-C uses).  Before, nothing could stop a long call.
    const engine e(film_of(sampler_kind::stratified, 4, 64, 64), {});
    for (bool in_order : {false, true})
        for (uint32_t threads : {1u, 2u}) {
            std::stop_source stop;
            generate_options o;
            o.in_order = in_order;
            o.threads = threads;
            o.tile_width = o.tile_height = 4; // 256 tiles
            o.stop = stop.get_token();
            std::atomic<uint64_t> delivered{0};
            EXPECT_THROW(e.generate(o,
                                    [&](const tile_buffer&) {
                                        if (++delivered == 3) stop.request_stop();
                                    }),
                         cancelled);
            // The tiles already in flight may still arrive, no more.
            EXPECT_LE(delivered.load(), 3u + 2 * threads) << in_order << threads;
            // An untriggered token changes nothing.
            generate_options plain = o;
            plain.stop = std::stop_source().get_token();
            delivered = 0;
            e.generate(plain, [&](const tile_buffer&) { ++delivered; });
            EXPECT_EQ(delivered.load(), 256u);
        }
    std::vector<float> out(uint64_t{64} * 64 * 4 * 2, -1.0f);
    std::stop_source stopped;
    stopped.request_stop();
    EXPECT_THROW(e.fill_interleaved(0, 64, out, 1, stopped.get_token()), cancelled);
    EXPECT_EQ(out.front(), -1.0f) << "a stop requested before the call writes nothing";
    std::vector<uint32_t> fixed(out.size());
    EXPECT_THROW(e.fill_interleaved_fixed(0, 64, fixed, 2, stopped.get_token()), cancelled);
    EXPECT_NO_THROW(e.fill_interleaved(0, 64, out, 2, std::stop_source().get_token()));
    EXPECT_GE(out.front(), 0.0f);
}

TEST(Boundaries, FilmsTheTableCallsVectorizedRunOnTheKernels) {
    // Guard: engine::vectorized() and reference_reason() make the kernels' fallback visible.  A
    // film the kernels could not run used to run the reference silently while isa() still named
    // the vector ISA.  The table's reference_modes are the only modes on the reference.
    const std::string best = default_isa();
    if (best == "scalar") GTEST_SKIP() << "no vector ISA on this CPU";
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind))
            for (uint32_t spp : {1u, 16u, 33u}) {
                film_config f = film_of(kind, spp, 9, 7);
                f.randomize = mode;
                const engine vector(f, test::full_request(), best);
                const bool on_reference = (traits(kind).reference_modes & randomize_bit(mode)) != 0;
                SCOPED_TRACE(std::string(sampler_name(kind)) + " " +
                             std::string(randomize_name(mode)) + " spp " + std::to_string(spp));
                EXPECT_EQ(vector.vectorized(), !on_reference) << vector.reference_reason();
                EXPECT_EQ(vector.reference_reason().empty(), vector.vectorized());
                EXPECT_EQ(vector.isa(), best);
                const engine scalar(f, test::full_request(), "scalar");
                EXPECT_FALSE(scalar.vectorized());
                EXPECT_EQ(scalar.reference_reason(), "the scalar ISA was selected");
            }
    // The size limits are reported with their reason.
    film_config wide = film_of(sampler_kind::halton, 4, 2, 2);
    wide.randomize = randomize_mode::scramble;
    scene_request many;
    many.arrays_1d.assign(7, 1024); // 2 + 7168 columns: bases past 65536
    const engine past_bases(wide, many, best);
    EXPECT_FALSE(past_bases.vectorized());
    EXPECT_NE(past_bases.reference_reason().find("base >= 65536"), std::string::npos);
    const engine big_tables(film_of(sampler_kind::stratified, 1u << 23, 1, 1), {}, best);
    EXPECT_FALSE(big_tables.vectorized());
    EXPECT_NE(big_tables.reference_reason().find("64 MiB"), std::string::npos);
}

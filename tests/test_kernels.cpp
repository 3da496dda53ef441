// SPDX-License-Identifier: MIT
// Every vectorized implementation against the scalar reference, bit for bit, on every ISA this
// CPU has (the others are skipped with the reason): all samplers, raw and randomized, awkward
// films, spp values around the lane counts, tiles that do not divide the film, and every tail
// length from 1 to 17 values.
#include "sampler_test_util.hpp"

#include "dispatch.hpp"
#include "strata/convert.hpp"
#include "strata/sequences.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <xmmintrin.h>

namespace {

using namespace strata;
using test::film_bits;
using test::film_of;
using test::full_request;

std::vector<std::string> compiled_isas(bool with_scalar) {
    std::vector<std::string> names;
    for (const isa_info& i : list_isas())
        if (with_scalar || i.name != "scalar") names.push_back(i.name);
    return names;
}

bool cpu_has(const std::string& isa) {
    for (const isa_info& i : list_isas())
        if (i.name == isa) return i.supported;
    return false;
}

class IsaMatchesReference : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {

        if (!cpu_has(GetParam()))
            GTEST_SKIP() << GetParam() << " is compiled in but this CPU lacks it";
    }

    /// Compare every tile of a tiling of the film between this ISA and the scalar reference.
    void compare(const film_config& f, const scene_request& r, uint32_t tile_w, uint32_t tile_h) {
        const engine vector(f, r, GetParam()), scalar(f, r, "scalar");
        const uint64_t columns = scalar.layout().columns.size(), spp = scalar.layout().spp;
        for (uint32_t y0 = 0; y0 < f.height; y0 += tile_h)
            for (uint32_t x0 = 0; x0 < f.width; x0 += tile_w) {
                const tile_rect rect{x0, y0, std::min(tile_w, f.width - x0),
                                     std::min(tile_h, f.height - y0)};
                const uint64_t n = uint64_t{rect.width} * rect.height * spp * columns;
                std::vector<uint32_t> a(n, 0xDEADBEEFu), b(n, 0xDEADBEEFu);
                vector.fill_tile_fixed(rect, a);
                scalar.fill_tile_fixed(rect, b);
                ASSERT_EQ(a, b) << GetParam() << " " << sampler_name(f.sampler) << " spp " << f.spp
                                << " film " << f.width << "x" << f.height << " tile " << rect.x0
                                << "," << rect.y0 << " " << rect.width << "x" << rect.height;
                tile_buffer fa, fb;
                vector.fill_tile(rect, fa);
                scalar.fill_tile(rect, fb);
                ASSERT_EQ(0, std::memcmp(fa.values.data(), fb.values.data(), n * sizeof(float)));
            }
    }
};

TEST_P(IsaMatchesReference, EverySamplerLayoutAndSize) {
    scene_request camera;
    camera.lens = camera.time = true;
    scene_request odd_arrays;
    odd_arrays.arrays_1d = {1, 7};
    odd_arrays.arrays_2d = {3};
    for (const film_config& variant : test::every_sampler_mode_and_tables())
        for (const scene_request& r : {scene_request{}, camera, full_request(), odd_arrays})
            for (uint32_t spp : {1u, 3u, 16u, 17u})
                for (auto [w, h] : {std::pair{1u, 1u}, {7u, 3u}, {17u, 5u}, {67u, 2u}}) {
                    film_config f = film_of(variant.sampler, spp, w, h, 0x9e3779b97f4a7c15ull);
                    f.randomize = variant.randomize;
                    f.blue_noise = variant.blue_noise;
                    compare(f, r, 3, 2);
                    if (HasFatalFailure()) return;
                }
}

TEST_P(IsaMatchesReference, EveryTailLength) {
    // One pixel of spp 1..33 values per plane: every remainder modulo 4, 8 and 16 lanes.
    for (sampler_kind kind : all_samplers())
        for (uint32_t spp = 1; spp <= 33; ++spp) {
            film_config f = film_of(kind, spp, 1, 1, spp);
            compare(f, full_request(), 1, 1);
            f.blue_noise = traits(kind).blue_noise_tables;
            if (f.blue_noise) compare(f, full_request(), 1, 1);
            if (HasFatalFailure()) return;
        }
}

TEST_P(IsaMatchesReference, NoJitterLargeSppAndFarPixels) {
    for (sampler_kind kind : {sampler_kind::stratified, sampler_kind::lhs}) {
        film_config f = film_of(kind, 100, 5, 3, 1);
        f.jitter = false;
        compare(f, full_request(), 4, 4);
    }
    for (sampler_kind kind : all_samplers()) {
        const film_config f = film_of(kind, 1024, 2, 1, ~0ull);
        compare(f, {}, 2, 1);
    }
    // Pixels past 2^16 in x and y (hash inputs are full 32-bit coordinates).
    for (sampler_kind kind : all_samplers()) {
        const film_config f = film_of(kind, 4, 1u << 20, 1u << 20, 3);
        const engine vector(f, full_request(), GetParam()), scalar(f, full_request(), "scalar");
        const tile_rect rect{(1u << 20) - 5, (1u << 20) - 2, 5, 2};
        std::vector<uint32_t> a(5 * 2 * 4 * scalar.layout().columns.size()), b(a.size());
        vector.fill_tile_fixed(rect, a);
        scalar.fill_tile_fixed(rect, b);
        EXPECT_EQ(a, b) << sampler_name(kind);
    }
}

TEST_P(IsaMatchesReference, ZeroTwoOneVectorPerPixel) {
    // zero-two's walk for spp equal to the lane count (4, 8 or 16, by ISA): keys per chunk of
    // 256 pixels, so tiles of more than 256 pixels and tiles narrower than a vector, every mode,
    // with and without arrays.
    scene_request camera;
    camera.lens = camera.time = true;
    for (randomize_mode mode : randomize_modes(sampler_kind::zero_two))
        for (uint32_t spp : {4u, 8u, 16u})
            for (const scene_request& r : {camera, full_request()})
                for (auto [tw, th] : {std::pair{3u, 2u}, {33u, 9u}, {40u, 1u}}) {
                    film_config f = film_of(sampler_kind::zero_two, spp, 40, 9, 0x5151ull + spp);
                    f.randomize = mode;
                    compare(f, r, tw, th);
                    if (HasFatalFailure()) return;
                }
}

TEST_P(IsaMatchesReference, HaltonScrambleEveryDigitCountAndBase) {
    // The digit scrambles' kernel (offsets from one word, the default, or hashed, scramble) keeps
    // the maps of the first sample digits in key slots and derives the rest per value: spp up to 3^7 crosses that line in base 3.  Its digit steps
    // hold for bases below 2^16 (6542 columns); past that the film runs the reference.
    scene_request camera;
    camera.lens = camera.time = true;
    for (sampler_kind kind : {sampler_kind::halton, sampler_kind::halton_zaremba,
                              sampler_kind::hammersley, sampler_kind::hammersley_zaremba})
        for (randomize_mode mode : {randomize_mode::standard, randomize_mode::scramble})
            for (uint32_t spp : {2u, 9u, 81u, 244u, 729u, 2187u}) { // past b^5 digits in base 3
                film_config f = film_of(kind, spp, 3, 2, 0xfeedull + spp);
                f.randomize = mode;
                compare(f, camera, 2, 2);
                if (HasFatalFailure()) return;
            }
    for (uint32_t arrays : {102u, 103u}) { // 6530 and 6594 columns: bases past 65521
        scene_request wide;
        wide.arrays_1d = std::vector<uint32_t>(arrays, 64);
        film_config f = film_of(sampler_kind::halton, 16, 2, 1, 9);
        f.randomize = randomize_mode::scramble;
        compare(f, wide, 2, 1);
        if (HasFatalFailure()) return;
    }
}

TEST_P(IsaMatchesReference, SampleRangesEqualTheWholePixelsSamples) {
    // fill_samples (a pixel too large for one buffer, delivered in pieces) must give exactly the
    // values of the whole-pixel fill, for every sampler and mode, ranges starting anywhere and of
    // every length around the lane counts, on multi-pixel tiles too.
    for (sampler_kind kind : all_samplers())
        for (randomize_mode mode : randomize_modes(kind))
            for (uint32_t spp : {7u, 16u, 64u, 100u}) {
                film_config f = film_of(kind, spp, 5, 3, 77);
                f.randomize = mode;
                const engine vector(f, full_request(), GetParam());
                const uint32_t n = vector.layout().spp;
                const auto columns = static_cast<uint32_t>(vector.layout().columns.size());
                const tile_rect rect{1, 1, 3, 2};
                tile_buffer whole, part;
                vector.fill_tile(rect, whole);
                for (uint32_t first : {0u, 1u, 5u, n / 2, n - 1})
                    for (uint32_t count : {1u, 3u, 15u, 16u, 17u, n}) {
                        if (first >= n || count > n - first) continue;
                        vector.fill_samples(rect, first, count, part);
                        ASSERT_EQ(part.spp, count);
                        ASSERT_EQ(part.first_sample, first);
                        for (uint32_t c = 0; c < columns; ++c)
                            for (uint32_t y = 0; y < rect.height; ++y)
                                for (uint32_t x = 0; x < rect.width; ++x)
                                    for (uint32_t s = 0; s < count; ++s)
                                        ASSERT_EQ(part.at(x, y, s, c), whole.at(x, y, first + s, c))
                                            << GetParam() << " " << sampler_name(kind) << " spp "
                                            << n << " range " << first << "+" << count;
                    }
            }
}

TEST_P(IsaMatchesReference, SobolBatchesEveryModeStartAndTail) {
    // The 1024-dimensional Sobol' batches: blocks of 256 entered at any offset, 64-bit starts up
    // to the 2^52 limit, tails shorter than a vector, and each randomization the kernel takes
    // (and full Owen, which the batch hands to the reference).
    for (sobol_scramble mode : {sobol_scramble::none, sobol_scramble::xor_shift,
                                sobol_scramble::fast_owen, sobol_scramble::owen})
        for (uint32_t d : {0u, 1u, 2u, 31u, 517u, 1023u})
            for (uint64_t first : {uint64_t{0}, uint64_t{1}, uint64_t{255}, uint64_t{1} << 32,
                                   sobol_index_limit - 700})
                for (uint64_t count : {1u, 7u, 16u, 17u, 255u, 513u}) {
                    sequence_spec s;
                    s.kind = sequence_kind::sobol;
                    s.dimension = d;
                    s.sobol_mode = mode;
                    s.sobol_seed = 0x9e3779b9u ^ d;
                    std::vector<uint32_t> got(count), want(count);
                    fill_sequence_fixed32(s, first, got, GetParam());
                    for (uint64_t i = 0; i < count; ++i)
                        want[i] = sobol32(first + i, d, mode, s.sobol_seed);
                    ASSERT_EQ(got, want)
                        << GetParam() << " dim " << d << " mode " << static_cast<int>(mode)
                        << " first " << first << " count " << count;
                }
    sequence_spec past;
    past.kind = sequence_kind::sobol;
    std::vector<uint32_t> two(2);
    EXPECT_THROW(fill_sequence_fixed32(past, sobol_index_limit - 1, two, GetParam()),
                 std::invalid_argument);
    past.dimension = sobol_dimensions;
    EXPECT_THROW(fill_sequence_fixed32(past, 0, two, GetParam()), std::invalid_argument);
}

TEST_P(IsaMatchesReference, SequenceBatchesEveryBaseStartAndTail) {
    auto expect_same = [&](const sequence_spec& spec, uint64_t first, uint64_t count,
                           const std::string& what) {
        std::vector<uint32_t> got(count), want(count);
        fill_sequence_fixed32(spec, first, got, GetParam());
        fill_sequence_fixed32(spec, first, want, "scalar");
        ASSERT_EQ(got, want) << GetParam() << " " << what << " first " << first << " count "
                             << count;
    };
    const std::vector<uint64_t> starts = {0, 1, 12345, (uint64_t{1} << 31) - 5,
                                          (uint64_t{1} << 32) - 40};
    for (auto kind : {sequence_kind::van_der_corput, sequence_kind::sobol2})
        for (uint32_t scramble : {0u, 0x9e3779b9u})
            for (uint64_t first : starts)
                for (uint64_t count : {1u, 2u, 3u, 5u, 15u, 16u, 17u, 33u, 40u, 300u, 1000u}) {
                    if (first + count > (uint64_t{1} << 32)) continue;
                    sequence_spec s;
                    s.kind = kind;
                    s.scramble = scramble;
                    expect_same(s, first, count, "base 2");
                }
    std::vector<uint32_t> bases;
    for (uint32_t i = 0; i < 64; ++i)
        bases.push_back(prime(i));
    for (uint32_t i : {1023u, 4095u, 6541u, 6542u, 12250u})
        bases.push_back(prime(i)); // 65521, 65537
    for (uint32_t b : bases)
        for (auto fold : {digit_fold::none, digit_fold::zaremba})
            for (uint64_t first : starts) {
                sequence_spec s;
                s.kind = sequence_kind::radical_inverse;
                s.radical = {b, fold};
                expect_same(s, first, 37, "base " + std::to_string(b));
                if (HasFatalFailure()) return;
            }
    // Digit randomizations run on tabulated digits (base 2 as an XOR): every base above, both
    // folds, both randomizations, three seeds, every start and tails; a table above 4096
    // entries only for a long batch (base 8161: 3 digits).  Expected: the scalar ISA, which
    // evaluates the reference's digits one value at a time.
    for (uint32_t b : bases)
        for (auto fold : {digit_fold::none, digit_fold::zaremba})
            for (auto scramble : {digit_scramble::shift, digit_scramble::permutation})
                for (uint64_t seed : {uint64_t{0}, uint64_t{7}, (uint64_t{1} << 63) + 5})
                    for (uint64_t first : starts) {
                        sequence_spec s;
                        s.kind = sequence_kind::radical_inverse;
                        s.radical = {b, fold, scramble, seed};
                        const std::string what = "base " + std::to_string(b) + " scramble " +
                                                 std::to_string(static_cast<int>(scramble)) +
                                                 " seed " + std::to_string(seed);
                        for (uint64_t count : {1u, 17u, 40u})
                            expect_same(s, first, count, what);
                        if (HasFatalFailure()) return;
                    }
    sequence_spec scrambled;
    scrambled.kind = sequence_kind::radical_inverse;
    scrambled.radical = {8161, digit_fold::zaremba, digit_scramble::permutation, 3};
    expect_same(scrambled, 12345, 100003, "base 8161, a long batch");
    scrambled.radical = {5, digit_fold::zaremba, digit_scramble::permutation, 7};
    expect_same(scrambled, 0, 20, "scrambled"); // 64-bit indices take the reference path
    scrambled.radical = {3};
    expect_same(scrambled, (uint64_t{1} << 32) - 8, 16, "crossing 2^32");
    for (uint64_t total : {uint64_t{1}, uint64_t{7}, uint64_t{1000}, (uint64_t{1} << 32) - 1,
                           uint64_t{1} << 32, uint64_t{1} << 40}) {
        sequence_spec h;
        h.kind = sequence_kind::hammersley_first;
        h.total = total;
        const uint64_t count = std::min<uint64_t>(total, 77);
        expect_same(h, 0, count, "hammersley");
        expect_same(h, total - count, count, "hammersley tail");
    }
}

TEST_P(IsaMatchesReference, WideSequenceBatchesAreTheSixtyFourBitRadicalInverse) {
    // fill_sequence_fixed64 against radical_inverse_fixed64 value by value: bases 2 to 65537
    // (the kernel's long division below 65536, the reference above), both folds, every
    // randomization, starts up to and across 2^32, counts across its 4096-value pieces and
    // vector tails.
    const std::vector<uint32_t> bases = {2, 3, 5, 7, 13, 19, 31, 1021, 8161, 65521, 65537};
    for (uint32_t b : bases)
        for (auto fold : {digit_fold::none, digit_fold::zaremba})
            for (auto scramble :
                 {digit_scramble::none, digit_scramble::shift, digit_scramble::permutation})
                for (uint64_t first : {uint64_t{0}, uint64_t{777}, (uint64_t{1} << 32) - 21,
                                       (uint64_t{1} << 40) + 3}) {
                    sequence_spec s;
                    s.kind = sequence_kind::radical_inverse;
                    s.radical = {b, fold, scramble, 0x5eedull * b};
                    const uint64_t count = b < 100 && first == 777 ? 9000 : 41;
                    std::vector<uint64_t> got(count);
                    fill_sequence_fixed64(s, first, got, GetParam());
                    for (uint64_t i = 0; i < count; ++i)
                        ASSERT_EQ(got[i], radical_inverse_fixed64(s.radical, first + i))
                            << GetParam() << " base " << b << " fold " << static_cast<int>(fold)
                            << " scramble " << static_cast<int>(scramble) << " index " << first + i;
                }
    sequence_spec sobol;
    sobol.kind = sequence_kind::sobol;
    std::vector<uint64_t> one(1);
    EXPECT_THROW(fill_sequence_fixed64(sobol, 0, one, GetParam()), std::invalid_argument);
    sequence_spec composite;
    composite.kind = sequence_kind::radical_inverse;
    composite.radical.base = 9;
    EXPECT_THROW(fill_sequence_fixed64(composite, 0, one, GetParam()), std::invalid_argument);
}

TEST(SequenceBatch, RejectsIndicesOutsideTheDomain) {
    // Guard: the batch's domain check.  The 32-bit kernels would silently wrap van der Corput and
    // Sobol' indices past 2^32 (the 64-bit scalar functions handle them; the batch refuses).
    std::vector<uint32_t> out(8);
    sequence_spec s;
    EXPECT_THROW(fill_sequence_fixed32(s, (uint64_t{1} << 32) - 4, out), std::invalid_argument);
    s.kind = sequence_kind::hammersley_first;
    s.total = 5;
    EXPECT_THROW(fill_sequence_fixed32(s, 0, out), std::invalid_argument);
    s.kind = sequence_kind::radical_inverse;
    s.radical.base = 9;
    EXPECT_THROW(fill_sequence_fixed32(s, 0, out), std::invalid_argument);
}

/// Runs for every ISA, scalar included: thread count, tiling and FP state never change the bits.
class IsaDeterministic : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        if (!cpu_has(GetParam()))
            GTEST_SKIP() << GetParam() << " is compiled in but this CPU lacks it";
    }
};

TEST_P(IsaDeterministic, AcrossThreadsTilesAndFloatingPointEnvironment) {
    for (sampler_kind kind : {sampler_kind::zero_two, sampler_kind::stratified, sampler_kind::lhs,
                              sampler_kind::halton_zaremba, sampler_kind::random,
                              sampler_kind::sobol, sampler_kind::zsobol, sampler_kind::lattice,
                              sampler_kind::pmj02, sampler_kind::pmj02bn}) {
        for (bool blue_noise : {false, true}) {
            if (blue_noise && !traits(kind).blue_noise_tables) continue;
            film_config f = film_of(kind, 16, 23, 13, 77);
            f.blue_noise = blue_noise;
            const engine vector(f, full_request(), GetParam()), scalar(f, full_request(), "scalar");
            const auto expected = film_bits(scalar, 16, 16, 1);
            EXPECT_EQ(film_bits(vector, 16, 16, 1), expected);
            EXPECT_EQ(film_bits(vector, 5, 3, 2), expected);
            EXPECT_EQ(film_bits(vector, 64, 1, 8), expected);
            const unsigned int saved = _mm_getcsr();
            for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
                std::fesetround(mode);
                _mm_setcsr(_mm_getcsr() | 0x8040); // flush-to-zero and denormals-are-zero
                EXPECT_EQ(film_bits(vector, 7, 7, 1), expected) << "rounding mode " << mode;
            }
            _mm_setcsr(saved);
        }
    }
}

std::string isa_test_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (c == '.') c = '_';
    return name;
}

// The reference is not compared with itself; it does take part in the determinism tests.
INSTANTIATE_TEST_SUITE_P(AllIsas, IsaMatchesReference, ::testing::ValuesIn(compiled_isas(false)),
                         isa_test_name);
INSTANTIATE_TEST_SUITE_P(AllIsas, IsaDeterministic, ::testing::ValuesIn(compiled_isas(true)),
                         isa_test_name);

} // namespace

TEST(Conversion, EveryIsaMatchesReferenceOnAll32BitInputs) {
    // All 2^32 inputs, in chunks, through every supported ISA's vector conversion, against the
    // scalar reference computed once per chunk, which is itself checked on every input to lie in
    // [0, 1) and be monotone.  Guard: the truncation to 24 significant bits before converting
    // (float(u) * 2^-32 rounds to nearest and gives 1.0f from u = 0xFFFFFF80 on).
    std::vector<const dispatch::implementation*> isas;
    for (const dispatch::implementation& impl : dispatch::registry())
        if (impl.supported() && impl.name != "scalar") isas.push_back(&impl);
    const dispatch::implementation& scalar = dispatch::select("scalar");
    constexpr uint64_t chunk = uint64_t{1} << 22;
    std::vector<uint32_t> in(chunk);
    std::vector<float> expected(chunk), got(chunk);
    float previous_chunk_last = 0.0f;
    for (uint64_t first = 0; first < (uint64_t{1} << 32); first += chunk) {
        for (uint64_t i = 0; i < chunk; ++i)
            in[i] = static_cast<uint32_t>(first + i);
        scalar.convert(in.data(), expected.data(), chunk);
        float previous = first == 0 ? 0.0f : previous_chunk_last;
        for (uint64_t i = 0; i < chunk; ++i) {
            if (!(expected[i] >= previous && expected[i] < 1.0f))
                FAIL() << "to_unit_float(" << in[i] << ") = " << expected[i]
                       << ": not monotone or not below 1";
            previous = expected[i];
        }
        previous_chunk_last = previous;
        for (const dispatch::implementation* impl : isas) {
            // Odd split once, so the vector tail path is covered too.
            const uint64_t head = first == 0 ? chunk - 3 : chunk;
            impl->convert(in.data(), got.data(), head);
            impl->convert(in.data() + head, got.data() + head, chunk - head);
            ASSERT_EQ(0, std::memcmp(expected.data(), got.data(), chunk * sizeof(float)))
                << impl->name << " differs in inputs [" << first << ", " << first + chunk << ")";
        }
    }
    EXPECT_FALSE(isas.empty());
}

TEST(Interleave, EveryIsaPutsValueKOfColumnCAtKTimesColumnsPlusC) {
    // Every column count 1-20 (the vector path covers 2-16; gcd(16, D) from 1 to 16 changes its
    // period) and counts from 0 through several periods past a vector, on planes further apart
    // than their length.  Expected from the definition itself: each value names its own
    // (column, index), so a misplaced one says where it came from.
    for (const dispatch::implementation& impl : dispatch::registry()) {
        if (!impl.supported()) continue;
        for (uint32_t columns = 1; columns <= 20; ++columns)
            for (uint64_t count : {0u, 1u, 7u, 15u, 16u, 17u, 33u, 80u, 255u, 256u, 257u, 1000u}) {
                const uint64_t plane_size = count + 5;
                std::vector<uint32_t> planes(plane_size * columns, 0xdeadbeefu);
                for (uint32_t c = 0; c < columns; ++c)
                    for (uint64_t k = 0; k < count; ++k)
                        planes[c * plane_size + k] = static_cast<uint32_t>(c << 24 | k);
                std::vector<uint32_t> out(count * columns + 3, 0x5eed5eedu);
                impl.interleave(planes.data(), plane_size, columns, count, out.data());
                for (uint64_t k = 0; k < count; ++k)
                    for (uint32_t c = 0; c < columns; ++c)
                        ASSERT_EQ(out[k * columns + c], static_cast<uint32_t>(c << 24 | k))
                            << impl.name << ": " << columns << " columns, " << count
                            << " values, value " << k << " of column " << c;
                for (uint64_t i = count * columns; i < out.size(); ++i)
                    ASSERT_EQ(out[i], 0x5eed5eedu) << impl.name << " wrote past the rows";
            }
    }
}

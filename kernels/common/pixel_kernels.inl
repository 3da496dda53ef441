// SPDX-License-Identifier: MIT
// The vectorized pixel samplers, written once against xsimd and compiled once per ISA.
//
// Include this file from exactly one translation unit per ISA after defining
//   STRATA_KERNEL_NS    the namespace of that ISA (sse4_2, avx2, avx512, avx512icl),
//   STRATA_KERNEL_ARCH  the xsimd architecture tag,
//   STRATA_KERNEL_AVX2  (optional) 1 for AVX2 helpers (hardware gather, vpermd, vpmuludq),
//   STRATA_KERNEL_AVX512 (optional) 1 for AVX-512 helpers (the above plus masked stores and
//                       conversion with an embedded rounding mode),
//   STRATA_KERNEL_GFNI  (optional) 1 to reverse bits with GFNI + a byte shuffle.
// The helpers under those macros are small raw-intrinsic siblings of portable xsimd code that sits
// right next to them.
// Everything it defines lives in strata::kernels::STRATA_KERNEL_NS, so no inline function compiled
// with one ISA's flags can be merged with another's by the linker.
//
// Each function mirrors one function of src/reference/ lane by lane; the reference is the
// specification and tests/test_kernels.cpp compares every bit.
#include "kernels/kernel_plan.hpp"
#include "reference/purposes.hpp"

#include <xsimd/xsimd.hpp>

#include <cstdint>
#include <cstring>

#if defined(STRATA_KERNEL_GFNI) || defined(STRATA_KERNEL_AVX512) || defined(STRATA_KERNEL_AVX2)
#include <immintrin.h>
#endif

/// Every helper of the hot loops is forced inline: an out-of-line call passes each 64-byte vector
/// through the stack.
#define STRATA_INLINE __attribute__((always_inline)) inline

namespace strata::kernels::STRATA_KERNEL_NS {

namespace {

using arch = STRATA_KERNEL_ARCH;
using vec = xsimd::batch<uint32_t, arch>;
using mask = xsimd::batch_bool<uint32_t, arch>;
constexpr int lanes = static_cast<int>(vec::size);

using namespace strata::reference; // purpose tags and permutation constants only

// --- hashing (reference: src/reference/hash.hpp) ---------------------------------------------

STRATA_INLINE vec mix32(vec x) {
    x ^= x >> 16;
    x *= vec(0x7feb352du);
    x ^= x >> 15;
    x *= vec(0x846ca68bu);
    x ^= x >> 16;
    return x;
}

STRATA_INLINE vec absorb(vec key, vec word) {
    return mix32(key ^ (word * vec(0x9e3779b9u) + vec(0x7f4a7c15u)));
}

STRATA_INLINE vec absorb(vec key, uint32_t word) {
    return mix32(key ^ vec(word * 0x9e3779b9u + 0x7f4a7c15u));
}

/// The round keys of one hash permutation, derived once from its key (reference: permute).
struct permutation_keys {
    vec k0, odd1, k2, k1s, odd0;
};

STRATA_INLINE permutation_keys permutation_keys_of(vec key) {
    const vec k0 = absorb(key, permute_round_0), k1 = absorb(key, permute_round_1),
              k2 = absorb(key, permute_round_2);
    return {k0, k1 | vec(1u), k2, k1 >> 7, (k0 >> 3) | vec(1u)};
}

/// Cycle-walking hash permutation of [0, n), lane by lane: lanes that land outside [0, n) walk
/// again while the others keep their result (reference: permute).
/// One pass of the keyed w-bit bijection.  The reference masks after every step; here only the
/// xorshifts need a clean value, because the low w bits of a xor, add or multiply depend only on
/// the low w bits of its operands, so the results are identical.
STRATA_INLINE vec permutation_round(vec x, vec m, int half, const permutation_keys& k) {
    vec y = ((x ^ k.k0) * k.odd1) & m;
    y ^= y >> half;
    y = ((y + k.k2) * vec(permute_multiplier)) & m;
    y ^= y >> half;
    y = ((y ^ k.k1s) * k.odd0) & m;
    return y ^ (y >> half);
}

STRATA_INLINE vec permute(vec index, uint32_t n, const permutation_keys& k) {
    if (n <= 1) return vec(0u);
    const int width = 32 - __builtin_clz(n - 1);
    const vec m(width == 32 ? ~0u : (1u << width) - 1u);
    const int half = (width + 1) / 2;
    vec x = permutation_round(index, m, half, k);
    if ((n & (n - 1)) == 0) return x; // a power of two: already a bijection of [0, n)
    const vec limit(n);
    for (mask walking = x >= limit; xsimd::any(walking); walking = walking & (x >= limit))
        x = xsimd::select(walking, permutation_round(x, m, half, k), x);
    return x;
}

STRATA_INLINE vec permute(vec index, uint32_t n, vec key) {
    if (n <= 1) return vec(0u);
    return permute(index, n, permutation_keys_of(key));
}

// --- base-2 sequences (reference: src/reference/sequences.cpp) -------------------------------

STRATA_INLINE vec reverse_bits(vec v) {
#if defined(STRATA_KERNEL_GFNI)
    // Reverse the bits of every byte with one affine transform over GF(2), then the bytes of each
    // 32-bit lane with one shuffle: 2 instructions for 16 lanes.
    const __m512i bytes =
        _mm512_gf2p8affine_epi64_epi8(v, _mm512_set1_epi64(0x8040201008040201), 0);
    return _mm512_shuffle_epi8(bytes,
                               _mm512_set4_epi32(0x0c0d0e0f, 0x08090a0b, 0x04050607, 0x00010203));
#else
    v = (v << 16) | (v >> 16);
    v = ((v & vec(0x00ff00ffu)) << 8) | ((v >> 8) & vec(0x00ff00ffu));
    v = ((v & vec(0x0f0f0f0fu)) << 4) | ((v >> 4) & vec(0x0f0f0f0fu));
    v = ((v & vec(0x33333333u)) << 2) | ((v >> 2) & vec(0x33333333u));
    v = ((v & vec(0x55555555u)) << 1) | ((v >> 1) & vec(0x55555555u));
    return v;
#endif
}

/// Sobol' second dimension.  Column k has bit 31 - j set iff binomial(k, j) is odd iff j is a
/// submask of k (Lucas), so the bit-reversed result is the superset-XOR (zeta) transform of the
/// index: five shift/mask/xor stages and one bit reversal replace the 32-step column loop.
STRATA_INLINE vec sobol2(vec index) {
    vec z = index;
    z ^= (z >> 1) & vec(0x55555555u);
    z ^= (z >> 2) & vec(0x33333333u);
    z ^= (z >> 4) & vec(0x0f0f0f0fu);
    z ^= (z >> 8) & vec(0x00ff00ffu);
    z ^= (z >> 16) & vec(0x0000ffffu);
    return reverse_bits(z);
}

/// High 32 bits of a * b per lane.
STRATA_INLINE vec mulhi32(vec a, vec b) {
#if defined(STRATA_KERNEL_AVX512)
    // 32 x 32 -> 64-bit products of the even lanes, then of the odd lanes shifted down; keep the
    // high halves.
    const __m512i even = _mm512_srli_epi64(_mm512_mul_epu32(a, b), 32);
    const __m512i odd = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), _mm512_srli_epi64(b, 32));
    return _mm512_mask_blend_epi32(0xAAAA, even, odd);
#elif defined(STRATA_KERNEL_AVX2)
    const __m256i even = _mm256_srli_epi64(_mm256_mul_epu32(a, b), 32);
    const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), _mm256_srli_epi64(b, 32));
    return _mm256_blend_epi32(even, odd, 0xAA);
#else
    // Four 16 x 16-bit partial products, exact in 32 bits.
    const vec lo16(0xffffu);
    const vec al = a & lo16, ah = a >> 16, bl = b & lo16, bh = b >> 16;
    const vec ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    const vec middle = (ll >> 16) + (lh & lo16) + (hl & lo16);
    return hh + (lh >> 16) + (hl >> 16) + (middle >> 16);
#endif
}

/// table[index] per lane.  Tables hold at least `lanes` entries (padded by the engine), so a
/// table of at most `lanes` entries is one in-register permutation instead of a gather.
STRATA_INLINE vec lookup(const uint32_t* table, uint32_t size, vec index) {
#if defined(STRATA_KERNEL_AVX512)
    if (size <= 16) return _mm512_permutexvar_epi32(index, vec::load_unaligned(table));
    return _mm512_i32gather_epi32(index, table, 4);
#elif defined(STRATA_KERNEL_AVX2)
    if (size <= 8) return _mm256_permutevar8x32_epi32(vec::load_unaligned(table), index);
    return _mm256_i32gather_epi32(reinterpret_cast<const int*>(table), index, 4);
#else
    (void)size;
    alignas(64) uint32_t idx[lanes], out[lanes];
    index.store_aligned(idx);
    for (int i = 0; i < lanes; ++i)
        out[i] = table[idx[i]];
    return vec::load_aligned(out);
#endif
}

// --- per-sampler bodies (reference: src/reference/pixel_samplers.cpp) ------------------------
//
// Each body splits its work in two: keys() derives everything that depends only on (pixel,
// column) from the pixel's key, and value() finishes with what depends on the sample.  The walk
// either evaluates keys() per lane (any spp) or once per pixel, 16 pixels per vector, and
// broadcasts them to the pixel's sample vectors (spp a multiple of the lane count).

/// Per-(pixel, column) keys; which slot means what is up to each body.
struct column_keys {
    static constexpr int count = 7;
    vec v[count];
    STRATA_INLINE vec operator[](int i) const { return v[i]; }
};

/// Keys of lane `lane` of a stored column_keys, broadcast on use (one load-broadcast each, which
/// AVX-512 folds into the instruction that uses it).
struct broadcast_keys {
    const uint32_t* table; ///< column_keys::count rows of `lanes` values
    uint32_t lane;
    STRATA_INLINE vec operator[](int i) const { return vec(table[i * lanes + lane]); }
};

template <class K>
STRATA_INLINE permutation_keys keys_at(const K& k, int first) {
    return {k[first], k[first + 1], k[first + 2], k[first + 3], k[first + 4]};
}

STRATA_INLINE void set_permutation_keys(column_keys& k, int first, vec key) {
    const permutation_keys p = permutation_keys_of(key);
    k.v[first] = p.k0;
    k.v[first + 1] = p.odd1;
    k.v[first + 2] = p.k2;
    k.v[first + 3] = p.k1s;
    k.v[first + 4] = p.odd0;
}

STRATA_INLINE vec stratum_value(const kernel_column& col, vec stratum, vec jitter) {
    return lookup(col.low, col.strata, stratum) +
           mulhi32(jitter, lookup(col.span, col.strata, stratum));
}

struct random_body {
    STRATA_INLINE void keys(const kernel_plan&, const kernel_column& col, vec pixel_key,
                            column_keys& k) const {
        k.v[0] = absorb(absorb(pixel_key, col.dimension_id), purpose_random + col.component);
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan&, const kernel_column& col, const K& k, vec s) const {
        return absorb(absorb(k[0], s), col.element);
    }
};

/// Van der Corput and Sobol' of indices below 16, as tables (the first 16 points of each).
struct small_tables {
    alignas(64) uint32_t vdc[16];
    alignas(64) uint32_t sobol[16];
};

constexpr small_tables make_small_tables() {
    small_tables t{};
    for (uint32_t i = 0; i < 16; ++i) {
        uint32_t r = 0, y = 0, column = 0x80000000u;
        for (uint32_t b = 0; b < 4; ++b, column ^= column >> 1)
            if (i & (1u << b)) {
                r |= 1u << (31 - b);
                y ^= column;
            }
        t.vdc[i] = r;
        t.sobol[i] = y;
    }
    return t;
}

constexpr small_tables first_points = make_small_tables();

/// Whether every index a zero-two column uses (below spp * n) fits one in-register table.
STRATA_INLINE bool small_index_space(const kernel_plan& plan, const kernel_column& col) {
#if defined(STRATA_KERNEL_AVX512)
    return uint64_t{plan.spp} * col.array_size <= 16;
#elif defined(STRATA_KERNEL_AVX2)
    return uint64_t{plan.spp} * col.array_size <= 8;
#else
    (void)plan;
    (void)col;
    return false;
#endif
}

/// zero-two.  Keys: 0-4 the sample shuffle, 5 the XOR scramble, 6 the array-block shuffle base.
/// Randomization is a template parameter so that the hot loops carry no test for it.
template <bool scrambled, bool shuffled>
struct zero_two_body {
    static_assert(scrambled || !shuffled, "the shuffle comes with the scrambles");
    STRATA_INLINE static vec shared_keys(const kernel_column& col, vec pixel_key, column_keys& k) {
        const vec dim_key = absorb(pixel_key, col.dimension_id);
        if (!shuffled) return dim_key;
        set_permutation_keys(k, 0, absorb(dim_key, purpose_shuffle));
        if (col.array_size > 1) k.v[6] = absorb(dim_key, purpose_shuffle_block); // arrays only
        return dim_key;
    }
    STRATA_INLINE void keys(const kernel_plan&, const kernel_column& col, vec pixel_key,
                            column_keys& k) const {
        if (!scrambled) return;
        const vec dim_key = shared_keys(col, pixel_key, k);
        k.v[5] = absorb(dim_key, col.component == 0 ? purpose_scramble_x : purpose_scramble_y);
    }
    /// Keys of both components of a 2D dimension for pair(): the components share the dimension
    /// key and the shuffle, so only the scrambles are derived twice (pair() reads only slot 5 of
    /// ky; the reference derives the same values per component).
    STRATA_INLINE void pair_keys(const kernel_plan&, const kernel_column& cx, vec pixel_key,
                                 column_keys& kx, column_keys& ky) const {
        if (!scrambled) return;
        const vec dim_key = shared_keys(cx, pixel_key, kx);
        kx.v[5] = absorb(dim_key, purpose_scramble_x);
        ky.v[5] = absorb(dim_key, purpose_scramble_y);
    }
    /// The sequence index a sample uses (the same for both components of a 2D dimension).
    template <class K>
    STRATA_INLINE static vec index_of(const kernel_plan& plan, const kernel_column& col, const K& k,
                                      vec s) {
        if (!shuffled) return s * vec(col.array_size) + vec(col.element);
        const vec block = permute(s, plan.spp, keys_at(k, 0));
        if (col.array_size == 1) return block; // camera dimensions: no array block
        vec index = block * vec(col.array_size);
        if (col.array_size > 1)
            index += permute(vec(col.element), col.array_size, absorb(k[6], block));
        return index;
    }
    STRATA_INLINE static vec first(const kernel_plan& plan, const kernel_column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.vdc, 16, index);
        return reverse_bits(index);
    }
    STRATA_INLINE static vec second(const kernel_plan& plan, const kernel_column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.sobol, 16, index);
        return sobol2(index);
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            vec s) const {
        const vec index = index_of(plan, col, k, s);
        const vec point =
            (col.two_d && col.component == 1) ? second(plan, col, index) : first(plan, col, index);
        return scrambled ? point ^ k[5] : point;
    }
    /// Both components of a 2D dimension: one permuted index serves both (their keys differ only
    /// in the scramble).
    template <class K>
    STRATA_INLINE void pair(const kernel_plan& plan, const kernel_column& cx,
                            const kernel_column& cy, const K& kx, const K& ky, vec s, vec& x,
                            vec& y) const {
        const vec index = index_of(plan, cx, kx, s);
        x = first(plan, cx, index);
        y = second(plan, cy, index);
        if (scrambled) {
            x ^= kx[5];
            y ^= ky[5];
        }
    }
};

/// stratified and lhs differ only in which permutation picks the stratum.  Keys: 0-4 the stratum
/// permutation and 5 the jitter base (camera dimensions), 6 the per-sample set base (arrays).
template <bool latin>
struct strata_body {
    static uint32_t permutation_tag(const kernel_column& col) {
        return latin ? purpose_strata + col.component : purpose_strata;
    }
    STRATA_INLINE void keys(const kernel_plan&, const kernel_column& col, vec pixel_key,
                            column_keys& k) const {
        const vec dim_key = absorb(pixel_key, col.dimension_id);
        if (col.is_array) {
            k.v[6] = absorb(dim_key, purpose_array_set);
            return;
        }
        set_permutation_keys(k, 0, absorb(dim_key, permutation_tag(col)));
        k.v[5] = absorb(dim_key, purpose_jitter + col.component);
    }
    /// Keys for pair(): the components share the stratum permutation (and an array's set key),
    /// so only the camera jitter is derived for y.
    STRATA_INLINE void pair_keys(const kernel_plan& plan, const kernel_column& cx, vec pixel_key,
                                 column_keys& kx, column_keys& ky) const requires(!latin) {
        keys(plan, cx, pixel_key, kx);
        if (!cx.is_array) ky.v[5] = absorb(absorb(pixel_key, cx.dimension_id), purpose_jitter + 1);
    }
    /// The stratum a sample's value falls in, and what its jitter is keyed by.  Camera
    /// dimensions stratify the pixel's samples; an array stratifies the n values of one sample,
    /// so its keys depend on the sample.
    struct slot_state {
        vec stratum, set_key, slot;
    };
    template <class K>
    STRATA_INLINE static slot_state stratum_of(const kernel_plan& plan, const kernel_column& col,
                                               const K& k, vec s) {
        slot_state st{s, vec(0u), s};
        if (col.is_array) {
            st.set_key = absorb(k[6], s);
            st.slot = vec(col.element);
            st.stratum = plan.randomized ? permute(st.slot, col.set_size,
                                                   absorb(st.set_key, permutation_tag(col)))
                                         : st.slot;
        } else if (plan.randomized) {
            st.stratum = permute(s, col.set_size, keys_at(k, 0));
        }
        return st;
    }
    template <class K>
    STRATA_INLINE static vec jitter_of(const kernel_plan& plan, const kernel_column& col,
                                       const K& k, const slot_state& st) {
        if (!(plan.randomized && plan.jitter)) return vec(0x80000000u); // the stratum's centre
        return col.is_array ? absorb(absorb(st.set_key, purpose_jitter + col.component), st.slot)
                            : absorb(k[5], st.slot);
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            vec s) const {
        const slot_state st = stratum_of(plan, col, k, s);
        const vec along = (!latin && col.index_along != nullptr)
                              ? lookup(col.index_along, col.set_size, st.stratum)
                              : st.stratum;
        return stratum_value(col, along, jitter_of(plan, col, k, st));
    }
    /// stratified 2D: both components share the stratum (lhs permutes them independently, so it
    /// has no pair form).
    template <class K>
    STRATA_INLINE void pair(const kernel_plan& plan, const kernel_column& cx,
                            const kernel_column& cy, const K& kx, const K& ky, vec s, vec& x,
                            vec& y) const requires(!latin) {
        const slot_state st = stratum_of(plan, cx, kx, s);
        x = stratum_value(cx, lookup(cx.index_along, cx.set_size, st.stratum),
                          jitter_of(plan, cx, kx, st));
        y = stratum_value(cy, lookup(cy.index_along, cy.set_size, st.stratum),
                          jitter_of(plan, cy, ky, st));
    }
};

/// The radical-inverse family: the film's pattern plus one rotation per (pixel, column).
struct radical_inverse_body {
    STRATA_INLINE void keys(const kernel_plan& plan, const kernel_column& col, vec pixel_key,
                            column_keys& k) const {
        k.v[0] = plan.randomized ? absorb(absorb(pixel_key, purpose_rotation), col.column_index)
                                 : vec(0u);
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            vec s) const {
        return lookup(col.raw, plan.spp, s) + k[0];
    }
};

/// to_unit_float lane by lane: the largest float <= u / 2^32 (reference:
/// include/strata/convert.hpp).
STRATA_INLINE xsimd::batch<float, arch> unit_float(vec u) {
    const xsimd::batch<float, arch> scale(0x1p-32f);
#if defined(STRATA_KERNEL_AVX512)
    // AVX-512 converts with an explicit rounding mode: toward zero is exactly the definition, and
    // the embedded mode ignores MXCSR, so FTZ/DAZ and the current rounding mode cannot interfere.
    return xsimd::batch<float, arch>(
               _mm512_cvt_roundepu32_ps(u, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC)) *
           scale;
#else
    // Clear the bits below the 24 most significant: smear the top bit down, shift the smear past
    // the 24 bits that stay, and mask.  The conversion of what is left is then exact.
    vec smear = u | (u >> 1);
    smear |= smear >> 2;
    smear |= smear >> 4;
    smear |= smear >> 8;
    smear |= smear >> 16;
    const vec kept = u & ~(smear >> 24);
    return xsimd::batch_cast<float>(kept) * scale;
#endif
}

// --- the tile walks --------------------------------------------------------------------------

/// Store the first `count` lanes of v at element `offset` of the tile's planes: as 32-bit
/// fractions, or converted to float right here (integers first, floats last, converted once).
template <bool to_float>
STRATA_INLINE void store(void* out, uint64_t offset, vec v, uint32_t count) {
    if constexpr (to_float) {
        const xsimd::batch<float, arch> f = unit_float(v);
        float* dst = static_cast<float*>(out) + offset;
        if (count == static_cast<uint32_t>(lanes)) {
            f.store_unaligned(dst);
            return;
        }
#if defined(STRATA_KERNEL_AVX512)
        _mm512_mask_storeu_ps(dst, static_cast<__mmask16>((1u << count) - 1u), f);
#else
        // Tail: the full vector was computed by the same code; only `count` lanes land.
        alignas(64) float lanes_out[lanes];
        f.store_aligned(lanes_out);
        std::memcpy(dst, lanes_out, count * sizeof(float));
#endif
    } else {
        uint32_t* dst = static_cast<uint32_t*>(out) + offset;
        if (count == static_cast<uint32_t>(lanes)) {
            v.store_unaligned(dst);
            return;
        }
#if defined(STRATA_KERNEL_AVX512)
        _mm512_mask_storeu_epi32(dst, static_cast<__mmask16>((1u << count) - 1u), v);
#else
        alignas(64) uint32_t lanes_out[lanes];
        v.store_aligned(lanes_out);
        std::memcpy(dst, lanes_out, count * sizeof(uint32_t));
#endif
    }
}

STRATA_INLINE vec lane_indices() {
    alignas(64) uint32_t iota[lanes];
    for (int i = 0; i < lanes; ++i)
        iota[i] = static_cast<uint32_t>(i);
    return vec::load_aligned(iota);
}

/// Any spp or sample range: walk the tile's (pixel, sample) pairs `lanes` at a time in output
/// order, with keys per lane.  Pixel coordinates and sample positions advance by constant steps
/// with one conditional wrap each, so no lane needs a division.  A lane's sample index is its
/// position in the pixel's range plus the range's first sample.
template <bool to_float, class Body>
void walk_lanes(const kernel_plan& shared_plan, const kernel_tile& shared_tile, Body body) {
    const kernel_plan plan = shared_plan; // local copies, as in walk_pixels
    const kernel_tile tile = shared_tile;
    const uint32_t spp = tile.sample_count; // positions per pixel; plan.spp stays the film's
    const uint64_t total = tile.plane_size;
    const uint32_t ds = lanes % spp, dp = lanes / spp;
    const uint32_t dpx = dp % tile.width, dpy = dp / tile.width;
    alignas(64) uint32_t s0[lanes], px0[lanes], py0[lanes];
    for (int i = 0; i < lanes; ++i) {
        const uint32_t p = static_cast<uint32_t>(i) / spp;
        s0[i] = static_cast<uint32_t>(i) % spp;
        px0[i] = p % tile.width;
        py0[i] = p / tile.width;
    }
    vec s = vec::load_aligned(s0), px = vec::load_aligned(px0), py = vec::load_aligned(py0);
    const vec spp_v(spp), width_v(tile.width), seed(plan.seed_key);
    const vec x0(tile.x0), y0(tile.y0), first_sample(tile.sample_first);
    for (uint64_t first = 0; first < total; first += lanes) {
        const auto count = static_cast<uint32_t>(
            total - first < static_cast<uint64_t>(lanes) ? total - first : lanes);
        const vec pixel_key = absorb(absorb(seed, x0 + px), y0 + py);
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            const kernel_column col = plan.columns[c];
            column_keys k;
            for (vec& v : k.v)
                v = vec(0u);
            body.keys(plan, col, pixel_key, k);
            store<to_float>(tile.out, c * tile.plane_size + first, body.value(plan, col, k, s + first_sample),
                            count);
        }
        // Advance every lane by `lanes` positions: s += lanes mod spp, with carry into the pixel.
        s += vec(ds);
        const mask carry = s >= spp_v;
        s = xsimd::select(carry, s - spp_v, s);
        px += vec(dpx) + xsimd::select(carry, vec(1u), vec(0u));
        py += vec(dpy);
        const mask wrap = px >= width_v;
        px = xsimd::select(wrap, px - width_v, px);
        py = xsimd::select(wrap, py + vec(1u), py);
    }
}

template <class Body>
constexpr bool has_pair = requires(const Body& b, const kernel_plan& p, const kernel_column& c,
                                   const column_keys& k, vec s, vec& out) {
    b.pair(p, c, c, k, k, s, out, out);
};

/// Whether columns c and c + 1 are the two components of one 2D dimension (or array element).
STRATA_INLINE bool pairs_with_next(const kernel_plan& plan, uint32_t c) {
    if (c + 1 >= plan.column_count) return false;
    const kernel_column &x = plan.columns[c], &y = plan.columns[c + 1];
    return x.two_d && x.component == 0 && y.component == 1 && x.dimension_id == y.dimension_id &&
           x.element == y.element;
}

/// walk_pixels for a pair of columns: both components of each sample from one pair() call.
template <bool to_float, class Body>
STRATA_INLINE void walk_pair(const kernel_plan& plan, const kernel_tile& tile, const Body& body,
                             uint32_t c, vec pixel_key, uint32_t first_pixel, uint32_t batch) {
    const uint32_t spp = plan.spp, vectors_per_pixel = spp / lanes;
    // Local copies: the output stores cannot alias them, so per-column work leaves the loop.
    const kernel_column cx = plan.columns[c], cy = plan.columns[c + 1];
    column_keys kx, ky;
    for (int i = 0; i < column_keys::count; ++i)
        kx.v[i] = ky.v[i] = vec(0u);
    body.pair_keys(plan, cx, pixel_key, kx, ky);
    alignas(64) uint32_t store_x[column_keys::count * lanes], store_y[column_keys::count * lanes];
    for (int i = 0; i < column_keys::count; ++i) {
        kx.v[i].store_aligned(store_x + i * lanes);
        ky.v[i].store_aligned(store_y + i * lanes);
    }
    const vec iota = lane_indices();
    uint64_t offset = uint64_t{first_pixel} * spp;
    uint32_t q = 0;
    if (vectors_per_pixel == 1) {
        // Two pixels per step: two independent permutation chains in flight.
        for (; q + 2 <= batch; q += 2, offset += 2 * lanes) {
            const broadcast_keys ax{store_x, q}, ay{store_y, q}, bx{store_x, q + 1},
                by{store_y, q + 1};
            vec x0, y0, x1, y1;
            body.pair(plan, cx, cy, ax, ay, iota, x0, y0);
            body.pair(plan, cx, cy, bx, by, iota, x1, y1);
            store<to_float>(tile.out, c * tile.plane_size + offset, x0, lanes);
            store<to_float>(tile.out, (c + 1) * tile.plane_size + offset, y0, lanes);
            store<to_float>(tile.out, c * tile.plane_size + offset + lanes, x1, lanes);
            store<to_float>(tile.out, (c + 1) * tile.plane_size + offset + lanes, y1, lanes);
        }
    }
    for (; q < batch; ++q) {
        const broadcast_keys mx{store_x, q}, my{store_y, q};
        for (uint32_t j = 0; j < vectors_per_pixel; ++j, offset += lanes) {
            vec x, y;
            body.pair(plan, cx, cy, mx, my, vec(j * lanes) + iota, x, y);
            store<to_float>(tile.out, c * tile.plane_size + offset, x, lanes);
            store<to_float>(tile.out, (c + 1) * tile.plane_size + offset, y, lanes);
        }
    }
}

/// spp a multiple of the lane count: every sample vector lies inside one pixel.  Keys are
/// derived for `lanes` pixels at once (one pixel per lane), then broadcast to each pixel's
/// sample vectors, so their cost is shared by all of a pixel's samples.
template <bool to_float, class Body>
void walk_pixels(const kernel_plan& shared_plan, const kernel_tile& shared_tile, Body body) {
    // Local copies: intrinsic stores may alias anything, so fields read through references would
    // be reloaded after every store; locals whose address stays here cannot be hit by them.
    const kernel_plan plan = shared_plan;
    const kernel_tile tile = shared_tile;
    const uint32_t spp = plan.spp, vectors_per_pixel = spp / lanes;
    const uint32_t pixels = tile.width * tile.height;
    const vec iota = lane_indices(), seed(plan.seed_key);
    alignas(64) uint32_t px_store[lanes], py_store[lanes];
    alignas(64) uint32_t key_store[column_keys::count * lanes];
    uint32_t cursor_x = 0, cursor_y = 0; // tile-local coordinates of the batch's next pixel
    for (uint32_t first_pixel = 0; first_pixel < pixels; first_pixel += lanes) {
        const uint32_t batch = pixels - first_pixel < static_cast<uint32_t>(lanes)
                                   ? pixels - first_pixel
                                   : static_cast<uint32_t>(lanes);
        // Walk the pixels' coordinates with a cursor: no division per pixel.
        for (int i = 0; i < lanes; ++i) {
            px_store[i] = tile.x0 + cursor_x;
            py_store[i] = tile.y0 + cursor_y;
            if (++cursor_x == tile.width) {
                cursor_x = 0;
                ++cursor_y;
            }
        }
        const vec pixel_key =
            absorb(absorb(seed, vec::load_aligned(px_store)), vec::load_aligned(py_store));
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            if constexpr (has_pair<Body>) {
                if (pairs_with_next(plan, c)) {
                    walk_pair<to_float>(plan, tile, body, c, pixel_key, first_pixel, batch);
                    ++c;
                    continue;
                }
            }
            const kernel_column col = plan.columns[c];
            column_keys k;
            for (vec& v : k.v)
                v = vec(0u);
            body.keys(plan, col, pixel_key, k);
            for (int i = 0; i < column_keys::count; ++i)
                k.v[i].store_aligned(key_store + i * lanes);
            uint64_t offset = c * tile.plane_size + uint64_t{first_pixel} * spp;
            uint32_t q = 0;
            if (vectors_per_pixel == 1) // two pixels per step, as in walk_pair
                for (; q + 2 <= batch; q += 2, offset += 2 * lanes) {
                    const vec a = body.value(plan, col, broadcast_keys{key_store, q}, iota);
                    const vec b = body.value(plan, col, broadcast_keys{key_store, q + 1}, iota);
                    store<to_float>(tile.out, offset, a, lanes);
                    store<to_float>(tile.out, offset + lanes, b, lanes);
                }
            for (; q < batch; ++q) {
                const broadcast_keys mine{key_store, q};
                for (uint32_t j = 0; j < vectors_per_pixel; ++j, offset += lanes)
                    store<to_float>(tile.out, offset,
                                    body.value(plan, col, mine, vec(j * lanes) + iota), lanes);
            }
        }
    }
}

template <bool to_float, class Body>
void walk(const kernel_plan& plan, const kernel_tile& tile, Body body) {
    if (tile.sample_count == plan.spp && plan.spp % lanes == 0)
        walk_pixels<to_float>(plan, tile, body);
    else
        walk_lanes<to_float>(plan, tile, body);
}

template <bool to_float>
void fill(const kernel_plan& plan, const kernel_tile& tile) {
    switch (plan.sampler) {
    case kernel_sampler::random:
        walk<to_float>(plan, tile, random_body{});
        break;
    case kernel_sampler::stratified:
        walk<to_float>(plan, tile, strata_body<false>{});
        break;
    case kernel_sampler::lhs:
        walk<to_float>(plan, tile, strata_body<true>{});
        break;
    case kernel_sampler::zero_two:
        if (plan.shuffled)
            walk<to_float>(plan, tile, zero_two_body<true, true>{});
        else if (plan.randomized)
            walk<to_float>(plan, tile, zero_two_body<true, false>{});
        else
            walk<to_float>(plan, tile, zero_two_body<false, false>{});
        break;
    case kernel_sampler::radical_inverse:
        walk<to_float>(plan, tile, radical_inverse_body{});
        break;
    }
}

} // namespace

/// Convert `count` fractions to floats (see convert.hpp); `in` and `out` may not overlap.
void convert_to_float(const uint32_t* in, float* out, uint64_t count) {
    uint64_t i = 0;
    for (; i + lanes <= count; i += lanes)
        unit_float(vec::load_unaligned(in + i)).store_unaligned(out + i);
    if (i < count) {
        alignas(64) uint32_t tail_in[lanes] = {};
        alignas(64) float tail_out[lanes];
        std::memcpy(tail_in, in + i, (count - i) * sizeof(uint32_t));
        unit_float(vec::load_aligned(tail_in)).store_aligned(tail_out);
        std::memcpy(out + i, tail_out, (count - i) * sizeof(float));
    }
}

/// out[i] = the sequence's 32-bit fraction at index first + i, for i < count.
/// @pre first + count <= 2^32 (hammersley_first: <= total).
/// Van der Corput or Sobol' (both linear over GF(2)) of consecutive indices.  Inside an aligned
/// block of 256 indices, f(base + k) = f(base) ^ f(k): one scalar evaluation per block, then one
/// XOR with a table of the first 256 points per vector (limits.md, kernel (f)).  Blocks the range
/// only partly covers are evaluated lane by lane.
template <bool sobol>
void fill_linear_sequence(uint32_t scramble, uint64_t first, uint32_t* out, uint64_t count) {
    constexpr uint32_t block = 256;
    const vec iota = lane_indices();
    auto point = [](vec index) { return sobol ? sobol2(index) : reverse_bits(index); };
    alignas(64) uint32_t table[block];
    for (uint32_t k = 0; k < block; k += lanes)
        point(vec(k) + iota).store_aligned(table + k);
    uint64_t done = 0;
    while (done < count) {
        const uint64_t index = first + done;
        const uint64_t in_block = index % block;
        // No std::min here: kernel TUs keep to their own namespace (no shared inline code).
        const uint64_t take = block - in_block < count - done ? block - in_block : count - done;
        if (in_block == 0 && take == block) {
            // f(base) for the block: its lowest lane (the table's entry 0 is f(0) = 0).
            alignas(64) uint32_t head[lanes];
            point(vec(static_cast<uint32_t>(index))).store_aligned(head);
            const vec base(head[0] ^ scramble);
            for (uint32_t k = 0; k < block; k += lanes)
                (base ^ vec::load_aligned(table + k)).store_unaligned(out + done + k);
        } else {
            for (uint64_t k = 0; k < take; k += lanes) {
                const vec v = point(vec(static_cast<uint32_t>(index + k)) + iota) ^ vec(scramble);
                const uint64_t left = take - k;
                store<false>(out, done + k, v,
                             left < static_cast<uint64_t>(lanes) ? static_cast<uint32_t>(left)
                                                                 : lanes);
            }
        }
        done += take;
    }
}

void fill_sequence(const sequence_plan& plan, uint64_t first, uint32_t* out, uint64_t count) {
    if (plan.kind == sequence_kind::van_der_corput)
        return fill_linear_sequence<false>(plan.scramble, first, out, count);
    if (plan.kind == sequence_kind::sobol2)
        return fill_linear_sequence<true>(plan.scramble, first, out, count);
    const vec iota = lane_indices();
    vec index = vec(static_cast<uint32_t>(first)) + iota;
    // Hammersley's i / N advances by lanes / N per vector: an exact fixed-point step with carry.
    vec ham_value(0u), ham_rem(0u);
    uint32_t step_q = 0, step_r = 0;
    if (plan.kind == sequence_kind::hammersley_first) {
        alignas(64) uint32_t v0[lanes], r0[lanes];
        for (int i = 0; i < lanes; ++i) {
            const unsigned __int128 num = static_cast<unsigned __int128>(first + i) << 32;
            v0[i] = static_cast<uint32_t>(num / plan.total);
            r0[i] = static_cast<uint32_t>(num % plan.total);
        }
        ham_value = vec::load_aligned(v0);
        ham_rem = vec::load_aligned(r0);
        const unsigned __int128 step = static_cast<unsigned __int128>(lanes) << 32;
        step_q = static_cast<uint32_t>(step / plan.total);
        step_r = static_cast<uint32_t>(step % plan.total);
    }
    const vec base(plan.base), magic(plan.magic), quotient(plan.quotient),
        remainder(plan.remainder);
    auto divide = [&](vec n) { // floor(n / base), exact for every 32-bit n
        const vec t = mulhi32(magic, n);
        return (t + ((n - t) >> 1)) >> static_cast<int>(plan.shift);
    };
    for (uint64_t done = 0; done < count;
         done += lanes, index += vec(static_cast<uint32_t>(lanes))) {
        vec v;
        switch (plan.kind) {
        case sequence_kind::van_der_corput:
            v = reverse_bits(index) ^ vec(plan.scramble);
            break;
        case sequence_kind::sobol2:
            v = sobol2(index) ^ vec(plan.scramble);
            break;
        case sequence_kind::hammersley_first:
            v = ham_value;
            break;
        case sequence_kind::radical_inverse: {
            // Digits of the index, least significant first, then the exact nested floor
            // F_k = floor((e_k 2^32 + F_{k+1}) / b) from the deepest digit up (reference: the
            // identity floor((a + floor(y)) / b) = floor((a + y) / b)).  The product e_k 2^32 is
            // split as e_k (Q b + R) so every step stays in 32 bits: b < 2^16.
            vec digit[32];
            vec n = index;
            for (uint32_t k = 0; k < plan.digits; ++k) {
                const vec q = divide(n);
                digit[k] = n - q * base;
                n = q;
            }
            vec f(plan.folded ? plan.tail : 0u);
            for (uint32_t k = plan.digits; k-- > 0;) {
                vec e = digit[k];
                if (plan.folded) {
                    e += vec(k % plan.base);
                    e = xsimd::select(e >= base, e - base, e);
                }
                const vec f_div = divide(f);
                const vec f_mod = f - f_div * base;
                f = e * quotient + f_div + divide(e * remainder + f_mod);
            }
            v = f;
            break;
        }
        }
        const uint64_t left = count - done;
        store<false>(out, done, v,
                     left < static_cast<uint64_t>(lanes) ? static_cast<uint32_t>(left) : lanes);
        if (plan.kind == sequence_kind::hammersley_first) {
            ham_value += vec(step_q);
            ham_rem += vec(step_r);
            const mask carry = (ham_rem >= vec(static_cast<uint32_t>(plan.total))) |
                               (ham_rem < vec(step_r)); // wrapped past 2^32
            ham_rem =
                xsimd::select(carry, ham_rem - vec(static_cast<uint32_t>(plan.total)), ham_rem);
            ham_value = xsimd::select(carry, ham_value + vec(1u), ham_value);
        }
    }
}

/// The store ceiling: fill dst[0, count) with `value` as fast as this ISA stores (4 vectors per
/// step), the roof that benchmarks divide generation speed by.
void store_ceiling(float* dst, uint64_t count, float value) {
    const xsimd::batch<float, arch> v(value);
    uint64_t i = 0;
    for (; i + 4 * lanes <= count; i += 4 * lanes) {
        v.store_unaligned(dst + i);
        v.store_unaligned(dst + i + lanes);
        v.store_unaligned(dst + i + 2 * lanes);
        v.store_unaligned(dst + i + 3 * lanes);
    }
    for (; i + lanes <= count; i += lanes)
        v.store_unaligned(dst + i);
    for (; i < count; ++i) // the benchmarks' sizes are whole vectors; this only keeps it correct
        dst[i] = value;
}

/// Fill every column of one tile with 32-bit fractions (see kernel_plan.hpp).
void fill_tile(const kernel_plan& plan, const kernel_tile& tile) {
    fill<false>(plan, tile);
}

/// Fill every column of one tile with floats: the fractions converted as to_unit_float does.
void fill_tile_float(const kernel_plan& plan, const kernel_tile& tile) {
    fill<true>(plan, tile);
}

} // namespace strata::kernels::STRATA_KERNEL_NS

#undef STRATA_INLINE

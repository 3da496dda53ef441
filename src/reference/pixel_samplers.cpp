// SPDX-License-Identifier: MIT
// Scalar reference of the pixel samplers.
//
// Keys.  A pixel's key absorbs (seed key, x, y); a dimension's key absorbs the dimension's stable
// identity into it; every random choice absorbs a purpose tag and then the counters it depends on
// (sample, element).  Nothing is sequential, so any value can be computed alone.
#include "pixel_samplers.hpp"

#include "affine_digit_scramble.hpp"
#include "hash.hpp"
#include "purposes.hpp"
#include "radical_inverse.hpp"
#include "small_shuffle.hpp"
#include "sobol.hpp"
#include "sobol_samplers.hpp"
#include "strata/sequences.hpp"

#include <algorithm>
#include <bit>

namespace strata::reference {

namespace {

bool is_two_d(const column& col) {
    return col.kind == dimension_kind::image || col.kind == dimension_kind::lens ||
           col.kind == dimension_kind::array_2d;
}

/// zero-two: the sequence point a slot uses.  pbrt-v2's two-level shuffle: the pixel's n * N points
/// form N aligned blocks of n; the sample picks a block, the element a point inside it.
uint32_t zero_two_index(uint32_t dim_key, uint32_t spp, uint32_t n, uint32_t sample,
                        uint32_t element, bool shuffled) {
    if (!shuffled) return sample * n + element;
    const uint32_t block = shuffle(sample, spp, absorb(dim_key, purpose_shuffle));
    const uint32_t within =
        n > 1 ? shuffle(element, n, absorb(absorb(dim_key, purpose_shuffle_block), block)) : 0u;
    return block * n + within;
}

/// The randomizations of zero-two: the per-(pixel, dimension, component) key scrambles each
/// point, by an XOR (Kollig and Keller 2002) or by Owen's nested uniform scrambling (fast: the
/// hash of Laine and Karras 2011; full: one hash per bit), all of which keep every (0,m,2)-net a
/// net; every mode but "scramble" also shuffles the samples of every dimension but the image
/// ("shuffle-all": the image too), which decorrelates the dimensions.
uint32_t zero_two(const column& col, uint32_t dim_key, uint32_t spp, uint32_t sample,
                  randomize_mode mode) {
    const bool scrambled = mode != randomize_mode::none;
    // The image stays in sequence order unless every dimension is shuffled (pbrt-v2): shuffling
    // the others against it decorrelates them just as well, and keeps every prefix of 2^j image
    // samples a (0,j,2)-net.
    const bool shuffled =
        scrambled && mode != randomize_mode::scramble &&
        (col.kind != dimension_kind::image || mode == randomize_mode::shuffle_all);
    const uint32_t index =
        zero_two_index(dim_key, spp, col.array_size, sample, col.element, shuffled);
    const bool two_d = is_two_d(col);
    const uint32_t key =
        scrambled ? absorb(dim_key, col.component == 0 ? purpose_scramble_x : purpose_scramble_y)
                  : 0u;
    // 1D dimensions and the x of 2D ones use van der Corput, y the Sobol' second dimension.
    const uint32_t point =
        (!two_d || col.component == 0) ? van_der_corput32(index) : sobol2_32(index);
    switch (mode) {
    case randomize_mode::fast_owen:
        return fast_owen{key}(point);
    case randomize_mode::owen:
        return owen{key}(point);
    default:
        return point ^ key;
    }
}

/// stratified and lhs: which set a value belongs to and its place in it.  Camera dimensions
/// stratify the pixel's N samples; an array stratifies the n values of one camera sample (pbrt-v3
/// stratified, pbrt-v2 LHS arrays), so each sample's array is stratified by itself.
struct stratification_set {
    uint32_t key, size, slot;
};

stratification_set set_of(const column& col, uint32_t dim_key, uint32_t spp, uint32_t sample) {
    if (col.kind == dimension_kind::array_1d || col.kind == dimension_kind::array_2d)
        return {absorb(absorb(dim_key, purpose_array_set), sample), col.array_size, col.element};
    return {dim_key, spp, sample};
}

/// stratified and lhs: the same body; they differ in which permutation picks the stratum.
/// Latin hypercube permutes each component with its own key (that is what makes it Latin rather
/// than diagonal) over 1D strata; stratified shares one stratum between the components of a 2D
/// dimension and splits it into nx x ny.
uint32_t strata_sample(const column& col, uint32_t dim_key, uint32_t spp, uint32_t sample,
                       bool randomized, bool jitter, bool latin, uint32_t nx) {
    const stratification_set set = set_of(col, dim_key, spp, sample);
    const uint32_t tag = latin ? purpose_strata + col.component : purpose_strata;
    const uint32_t stratum =
        randomized ? shuffle(set.slot, set.size, absorb(set.key, tag)) : set.slot;
    const uint32_t u = (randomized && jitter)
                           ? absorb(absorb(set.key, purpose_jitter + col.component), set.slot)
                           : 0x80000000u;
    const bool two_d = is_two_d(col);
    if (latin || !two_d) return stratum_point(stratum, set.size, u);
    const uint32_t ny = set.size / nx; // nx x ny = strata_split(set.size)
    return col.component == 0 ? stratum_point(stratum % nx, nx, u)
                              : stratum_point(stratum / nx, ny, u);
}

/// sobol and zsobol: the scramble a randomize mode names (the default is fast Owen, as pbrt-v4's).
sobol_scramble sobol_scramble_of(randomize_mode mode) {
    switch (mode) {
    case randomize_mode::none:
        return sobol_scramble::none;
    case randomize_mode::xor_shift:
        return sobol_scramble::xor_shift;
    case randomize_mode::owen:
        return sobol_scramble::owen;
    default:
        return sobol_scramble::fast_owen;
    }
}

/// sobol: one global sequence; image columns keep only the offset inside the pixel (the bits
/// below the pixel's m), which the scramble then fills: a nested scramble of those bits alone
/// keeps every pixel's samples in the pixel and every aligned block of pixels a net.
uint32_t global_sobol(const film_plan& plan, const column& col, uint32_t px, uint32_t py,
                      uint32_t sample) {
    const sobol_sample_slot slot = sobol_slot(plan, col, sample);
    uint32_t v = sobol_unscrambled(plan.grid.index(px, py, slot.f), sobol_dimension_of(col));
    if (col.kind == dimension_kind::image) v <<= plan.extent_bits;
    return scrambled_value(v, plan.scramble, sobol_scramble_seed(plan, col));
}

/// zsobol: Sobol' dimensions 0 and 1 (the (0,2)-sequence) at the dimension's permuted Morton
/// index, 1D dimensions and x from dimension 0, y from dimension 1, as zero-two.
uint32_t z_sobol(const film_plan& plan, const column& col, uint32_t px, uint32_t py,
                 uint32_t sample) {
    const sobol_sample_slot slot = sobol_slot(plan, col, sample);
    const uint32_t digit_key = absorb(sobol_dimension_key(plan, col), purpose_zsobol_digits);
    const uint64_t index = zsobol_index(digit_key, plan.extent_bits, px, py, slot.f, slot.bits,
                                        plan.film.randomize != randomize_mode::none);
    const uint32_t dim = (is_two_d(col) && col.component == 1) ? 1 : 0;
    return scrambled_value(sobol_unscrambled(index, dim), plan.scramble,
                           sobol_scramble_seed(plan, col));
}

} // namespace

uint32_t sobol_dimension_key(const film_plan& plan, const column& col) noexcept {
    return absorb(plan.seed_key, col.dimension_id);
}

uint32_t sobol_scramble_seed(const film_plan& plan, const column& col) noexcept {
    return absorb(sobol_dimension_key(plan, col),
                  col.component == 0 ? purpose_scramble_x : purpose_scramble_y);
}

sobol_sample_slot sobol_slot(const film_plan& plan, const column& col, uint32_t sample) noexcept {
    const uint64_t count = uint64_t{plan.layout.spp} * col.array_size; // a power of two
    return {uint64_t{sample} * col.array_size + col.element,
            static_cast<uint32_t>(std::bit_width(count) - 1)};
}

film_plan::film_plan(const film_config& f, const sample_layout& l)
    : film(f), layout(l), sampler(&traits(f.sampler)),
      seed_key(strata::reference::seed_key(f.seed)) {
    // Halton family: column j gets the j-th prime (Hammersley: column 0 is s/N, then primes).
    const sampler_traits& sampler = *this->sampler;
    const bool hammersley = sampler.hammersley;
    if (splits_2d_strata(sampler)) {
        column_nx.resize(l.columns.size());
        for (size_t j = 0; j < l.columns.size(); ++j) {
            const column& col = l.columns[j];
            const bool array =
                col.kind == dimension_kind::array_1d || col.kind == dimension_kind::array_2d;
            column_nx[j] = strata_split(array ? col.array_size : l.spp).first;
        }
    }
    if (sampler.family == sampler_family::sobol || sampler.family == sampler_family::zsobol) {
        extent_bits =
            static_cast<uint32_t>(std::bit_width(std::bit_ceil(std::max(f.width, f.height))) - 1);
        scramble = sobol_scramble_of(f.randomize);
        if (sampler.family == sampler_family::sobol) grid = sobol_pixel_grid(extent_bits);
    }
    // Only that family has bases: other samplers may have more columns than there are primes.
    if (sampler.family != sampler_family::radical_inverse) return;
    column_base.resize(l.columns.size());
    for (size_t j = 0; j < l.columns.size(); ++j) {
        if (hammersley && j == 0)
            column_base[j] = 0;
        else
            column_base[j] = prime(static_cast<uint32_t>(hammersley ? j - 1 : j));
    }
}

uint32_t sample_fixed(const film_plan& plan, uint32_t px, uint32_t py, uint32_t sample,
                      uint32_t column_index) noexcept {
    const film_config& film = plan.film;
    const column& col = plan.layout.columns[column_index];
    const uint32_t spp = plan.layout.spp;
    const bool randomized = film.randomize != randomize_mode::none;
    const uint32_t pixel_key = absorb(absorb(plan.seed_key, px), py);
    const uint32_t dim_key = absorb(pixel_key, col.dimension_id);

    const sampler_traits& sampler = *plan.sampler;
    switch (sampler.family) {
    case sampler_family::independent:
        return absorb(absorb(absorb(dim_key, purpose_random + col.component), sample), col.element);
    case sampler_family::strata:
        return strata_sample(col, dim_key, spp, sample, randomized, film.jitter, sampler.latin,
                             sampler.latin ? 1 : plan.column_nx[column_index]);
    case sampler_family::zero_two:
        return zero_two(col, dim_key, spp, sample, film.randomize);
    case sampler_family::radical_inverse: {
        const uint32_t base = plan.column_base[column_index];
        const digit_fold fold = sampler.folded ? digit_fold::zaremba : digit_fold::none;
        if (base != 0 && film.randomize == randomize_mode::scramble) {
            // Random digit permutations keep the radical inverse's stratification of every b^k
            // prefix, unlike the rotation, which only shifts it; affine ones give the same
            // variance at a SIMD lane's cost (affine_digit_scramble.hpp says why).
            return affine_scrambled_fixed32(base, fold, digit_scramble_key(pixel_key, column_index),
                                            sample);
        }
        const uint32_t raw =
            base == 0
                ? reference::hammersley_first_fixed32(sample, spp)
                : reference::radical_inverse_fixed32({base, fold, digit_scramble::none, 0}, sample);
        if (!randomized) return raw;
        // Cranley-Patterson rotation (Cranley and Patterson 1976) modulo 1 in fixed point: each
        // pixel gets a shifted copy of the same point set, which keeps its discrepancy within a
        // factor 2^d and costs one add per value.  Columns are keyed by position because the
        // family packs the lowest primes onto the columns present.
        return raw + absorb(absorb(pixel_key, purpose_rotation), column_index);
    }
    case sampler_family::sobol:
        return global_sobol(plan, col, px, py, sample);
    case sampler_family::zsobol:
        return z_sobol(plan, col, px, py, sample);
    }
    return 0;
}

} // namespace strata::reference

// SPDX-License-Identifier: MIT
// stratified and lhs, the specification.
#include "samplers/stratified/family.hpp"

#include "reference/hash.hpp"
#include "reference/purposes.hpp"
#include "reference/small_shuffle.hpp"

namespace strata::samplers::stratified {

namespace {

/// Which set a value belongs to and its place in it.  Camera dimensions stratify the pixel's N
/// samples; an array stratifies the n values of one camera sample (pbrt-v3 stratified, pbrt-v2
/// LHS arrays), so each sample's array is stratified by itself.
struct stratification_set {
    uint32_t key, size, slot;
};

stratification_set set_of(const column& col, uint32_t dim_key, uint32_t spp, uint32_t sample) {
    using namespace reference;
    if (is_array(col))
        return {absorb(absorb(dim_key, purpose_array_set), sample), col.array_size, col.element};
    return {dim_key, spp, sample};
}

} // namespace

family::plan family::make_plan(const film_basics& film) {
    plan p;
    p.latin = film.film.sampler == sampler_kind::lhs;
    p.camera_nx = strata_split(film.layout.spp).first;
    if (splits_2d_strata(*film.sampler))
        for (const column& col : film.layout.columns)
            p.column_nx.push_back(
                strata_split(is_array(col) ? col.array_size : film.layout.spp).first);
    return p;
}

/// stratified and lhs: the same body; they differ in which permutation picks the stratum.
/// Latin hypercube permutes each component with its own key (that is what makes it Latin rather
/// than diagonal) over 1D strata; stratified shares one stratum between the components of a 2D
/// dimension and splits it into nx x ny.
uint32_t family::value(const film_basics& film, const plan& p, uint32_t px, uint32_t py,
                       uint32_t sample, const column& col, uint32_t position) noexcept {
    using namespace reference;
    const bool randomized = film.film.randomize != randomize_mode::none;
    const uint32_t dim_key = dimension_key(pixel_key(film, px, py), col);
    const stratification_set set = set_of(col, dim_key, film.layout.spp, sample);
    const uint32_t tag = p.latin ? purpose_strata + col.component : purpose_strata;
    // Path draws: the dimension key alone keys the shuffle (path_shuffle, up to 16 strata) and,
    // through an odd multiple, the jitter; films derive a key per purpose once per pixel.
    const bool path = col.kind == dimension_kind::path_1d || col.kind == dimension_kind::path_2d;
    const uint32_t c = p.latin ? col.component : 0; // the shuffle's component
    uint32_t stratum = set.slot;
    if (randomized)
        stratum = path && is_small_shuffle(set.size)
                      ? path_shuffle(set.slot, set.size, dim_key, c)
                      : balanced_shuffle(set.slot, set.size, absorb(set.key, tag));
    uint32_t u = 0x80000000u; // the stratum's centre
    if (randomized && film.film.jitter)
        u = path ? absorb(dim_key * path_jitter_multiplier[col.component], set.slot)
                 : absorb(absorb(set.key, purpose_jitter + col.component), set.slot);
    if (p.latin || !is_two_d(col)) return stratum_point(stratum, set.size, u);
    // Arrays exist only in films, where position is the layout's; camera and path dimensions
    // split the pixel's spp strata.
    const uint32_t nx = is_array(col) ? p.column_nx[position] : p.camera_nx;
    const uint32_t ny = set.size / nx; // nx x ny = strata_split(set.size)
    return col.component == 0 ? stratum_point(stratum % nx, nx, u)
                              : stratum_point(stratum / nx, ny, u);
}

} // namespace strata::samplers::stratified

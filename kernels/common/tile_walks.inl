// SPDX-License-Identifier: MIT
// The tile walks: which (pixel, sample) pairs each vector holds, the keys per pixel or per lane,
// and the stores (integers first, floats last, converted once).
namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Store the first `count` lanes of v at element `offset` of the tile's planes: as 32-bit
/// fractions, or converted to float right here (integers first, floats last, converted once).
template <bool to_float>
STRATA_INLINE void store(void* out, uint64_t offset, vec v, uint32_t count) {
    if constexpr (to_float) {
        const fvec f = unit_float(v, tag{});
        float* dst = static_cast<float*>(out) + offset;
        if (count == static_cast<uint32_t>(lanes))
            f.store_unaligned(dst);
        else
            store_tail(dst, f, count, tag{});
    } else {
        uint32_t* dst = static_cast<uint32_t*>(out) + offset;
        if (count == static_cast<uint32_t>(lanes))
            v.store_unaligned(dst);
        else
            store_tail(dst, v, count, tag{});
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
        const pixel_lanes pixel{absorb(absorb(seed, x0 + px), y0 + py), x0 + px, y0 + py};
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            const kernel_column col = plan.columns[c];
            column_keys k;
            for (vec& v : k.v)
                v = vec(0u);
            body.keys(plan, col, pixel, k);
            store<to_float>(tile.out, c * tile.plane_size + first,
                            body.value(plan, col, k, s + first_sample), count);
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

template <class Body>
struct is_zero_two : std::false_type {};
template <bool scrambled, bool shuffled, bool owen>
struct is_zero_two<zero_two_body<scrambled, shuffled, owen>> : std::true_type {};

/// spp a multiple of the lane count: every sample vector lies inside one pixel.  A chunk of 256
/// pixels at a time: first the chunk's keys, lanes pixels per vector (one pixel per lane), one
/// column (or 2D pair) after the other; then that column's values, the keys broadcast to each
/// pixel's sample vectors.  A key is a chain of dependent multiplies: derived for 256 pixels in
/// a row, the chains of different vectors overlap instead of stalling the column's stores.
/// Pixel coordinates advance in registers, and only the key slots a loop reads are stored.
/// zero-two's camera dimensions with at most 16 samples take one load (a table row of shuffled
/// points) or in-register points per sample vector, and their scramble.
template <bool to_float, bool one_vector, class Body>
void walk_pixels(const kernel_plan& shared_plan, const kernel_tile& shared_tile, Body body) {
    // Local copies: intrinsic stores may alias anything, so fields read through references would
    // be reloaded after every store; locals whose address stays here cannot be hit by them.
    const kernel_plan plan = shared_plan;
    const kernel_tile tile = shared_tile;
    // one_vector (spp == lanes, the common case) fixes the inner loops' trip count at 1.
    const uint32_t spp = plan.spp, vectors_per_pixel = one_vector ? 1 : spp / lanes;
    const uint32_t pixels = tile.width * tile.height;
    const vec iota = lane_indices(), seed(plan.seed_key);
    constexpr uint32_t chunk = 256, batches = chunk / lanes;
    // lanes pixels on: x advances by lanes mod width with one conditional wrap (the step is
    // below the width), y by lanes / width plus the wrap.
    const uint32_t step_x = static_cast<uint32_t>(lanes) % tile.width,
                   step_y = static_cast<uint32_t>(lanes) / tile.width;
    alignas(64) uint32_t px0[lanes], py0[lanes];
    for (int i = 0; i < lanes; ++i) {
        px0[i] = static_cast<uint32_t>(i) % tile.width;
        py0[i] = static_cast<uint32_t>(i) / tile.width;
    }
    vec local_x = vec::load_aligned(px0), local_y = vec::load_aligned(py0);
    const vec width_v(tile.width), x0(tile.x0), y0(tile.y0);
    pixel_lanes pixel[batches];
    alignas(64) uint32_t keys_x[column_keys::count][chunk], keys_y[column_keys::count][chunk];
    for (uint32_t chunk_first = 0; chunk_first < pixels; chunk_first += chunk) {
        const uint32_t count = pixels - chunk_first < chunk ? pixels - chunk_first : chunk;
        const uint32_t used_batches = (count + lanes - 1) / lanes;
        for (uint32_t b = 0; b < used_batches; ++b) { // lanes past the tile: never stored
            const vec px = x0 + local_x, py = y0 + local_y;
            pixel[b] = {absorb(absorb(seed, px), py), px, py};
            local_x += vec(step_x);
            local_y += vec(step_y);
            const mask wrap = local_x >= width_v;
            local_x = xsimd::select(wrap, local_x - width_v, local_x);
            local_y = xsimd::select(wrap, local_y + vec(1u), local_y);
        }
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            bool pair = false;
            if constexpr (has_pair<Body>) pair = pairs_with_next(plan, c);
            const kernel_column cx = plan.columns[c], cy = plan.columns[pair ? c + 1 : c];
            bool table_row = false, in_register = false;
            if constexpr (is_zero_two<Body>::value) {
                table_row = Body::tabulated(plan, cx);
                in_register = !Body::shuffles(plan, cx) && cx.array_size == 1 && spp <= 16;
            }
            for (uint32_t b = 0; b < used_batches; ++b) {
                column_keys kx, ky;
                for (int i = 0; i < column_keys::count; ++i)
                    kx.v[i] = ky.v[i] = vec(0u);
                if constexpr (has_pair<Body>) {
                    if (pair)
                        body.pair_keys(plan, cx, pixel[b], kx, ky);
                    else
                        body.keys(plan, cx, pixel[b], kx);
                } else {
                    body.keys(plan, cx, pixel[b], kx);
                }
                for (int i = 0; i < column_keys::count; ++i) {
                    const bool needed =
                        !(table_row || in_register) || i == 5 || (i == 0 && table_row);
                    if (!needed) continue;
                    kx.v[i].store_aligned(&keys_x[i][b * lanes]);
                    if (pair) ky.v[i].store_aligned(&keys_y[i][b * lanes]);
                }
            }
            const uint64_t plane_x = c * tile.plane_size;
            const uint64_t plane_y = (pair ? c + 1 : c) * tile.plane_size;
            uint64_t offset = uint64_t{chunk_first} * spp;
            if constexpr (is_zero_two<Body>::value) {
                if (table_row || in_register) {
                    // Four loops, each with its row source and pairing fixed at compile time.
                    const uint32_t* rows = keys_x[0];
                    const uint32_t* first_x =
                        cx.two_d && cx.component == 1 ? first_points.sobol : first_points.vdc;
                    auto loop = [&](auto tabled, auto paired) {
                        for (uint32_t q = 0; q < count; ++q) {
                            const vec scramble_x(keys_x[5][q]), scramble_y(keys_y[5][q]);
                            const uint32_t* points_x =
                                tabled ? cx.shuffled_points + rows[q] : first_x;
                            const uint32_t* points_y =
                                tabled ? cy.shuffled_points + rows[q] : first_points.sobol;
                            for (uint32_t j = 0; j < vectors_per_pixel; ++j, offset += lanes) {
                                const vec x = vec::load_unaligned(points_x + j * lanes);
                                store<to_float>(
                                    tile.out, plane_x + offset,
                                    Body::randomizes ? Body::scramble(x, scramble_x) : x, lanes);
                                if constexpr (!decltype(paired)::value) continue;
                                const vec y = vec::load_unaligned(points_y + j * lanes);
                                store<to_float>(
                                    tile.out, plane_y + offset,
                                    Body::randomizes ? Body::scramble(y, scramble_y) : y, lanes);
                            }
                        }
                    };
                    using yes = std::true_type;
                    using no = std::false_type;
                    if (table_row)
                        pair ? loop(yes{}, yes{}) : loop(yes{}, no{});
                    else
                        pair ? loop(no{}, yes{}) : loop(no{}, no{});
                    if (pair) ++c;
                    continue;
                }
            }
            for (uint32_t q = 0; q < count; ++q) {
                const broadcast_keys mx{&keys_x[0][0], q, chunk}, my{&keys_y[0][0], q, chunk};
                for (uint32_t j = 0; j < vectors_per_pixel; ++j, offset += lanes) {
                    const sample_run samples{j * lanes, iota};
                    if constexpr (has_pair<Body>) {
                        if (pair) {
                            vec x, y;
                            body.pair(plan, cx, cy, mx, my, samples, x, y);
                            store<to_float>(tile.out, plane_x + offset, x, lanes);
                            store<to_float>(tile.out, plane_y + offset, y, lanes);
                            continue;
                        }
                    }
                    store<to_float>(tile.out, plane_x + offset, body.value(plan, cx, mx, samples),
                                    lanes);
                }
            }
            if (pair) ++c;
        }
    }
}

template <bool to_float, class Body>
void walk(const kernel_plan& plan, const kernel_tile& tile, Body body) {
    if (tile.sample_count == plan.spp && plan.spp == static_cast<uint32_t>(lanes))
        walk_pixels<to_float, true>(plan, tile, body);
    else if (tile.sample_count == plan.spp && plan.spp % lanes == 0)
        walk_pixels<to_float, false>(plan, tile, body);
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
        if (plan.shuffled && plan.fast_owen)
            walk<to_float>(plan, tile, zero_two_body<true, true, true>{});
        else if (plan.shuffled)
            walk<to_float>(plan, tile, zero_two_body<true, true>{});
        else if (plan.randomized)
            walk<to_float>(plan, tile, zero_two_body<true, false>{});
        else
            walk<to_float>(plan, tile, zero_two_body<false, false>{});
        break;
    case kernel_sampler::radical_inverse:
        if (plan.digit_scramble)
            walk<to_float>(plan, tile, radical_inverse_body<true>{});
        else
            walk<to_float>(plan, tile, radical_inverse_body<false>{});
        break;
    case kernel_sampler::sobol:
        if (!plan.randomized)
            walk<to_float>(plan, tile, sobol_body<sobol_randomizer::none>{});
        else if (plan.fast_owen)
            walk<to_float>(plan, tile, sobol_body<sobol_randomizer::fast_owen>{});
        else
            walk<to_float>(plan, tile, sobol_body<sobol_randomizer::xor_shift>{});
        break;
    case kernel_sampler::zsobol:
        if (!plan.randomized)
            walk<to_float>(plan, tile, zsobol_body<false, sobol_randomizer::none>{});
        else if (plan.fast_owen)
            walk<to_float>(plan, tile, zsobol_body<true, sobol_randomizer::fast_owen>{});
        else
            walk<to_float>(plan, tile, zsobol_body<true, sobol_randomizer::xor_shift>{});
        break;
    }
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

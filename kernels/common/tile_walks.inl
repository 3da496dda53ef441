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

/// walk_pixels for a pair of columns: both components of each sample from one pair() call.
template <bool to_float, class Body>
STRATA_INLINE void walk_pair(const kernel_plan& plan, const kernel_tile& tile, const Body& body,
                             uint32_t c, const pixel_lanes& pixel, uint32_t first_pixel,
                             uint32_t batch) {
    const uint32_t spp = plan.spp, vectors_per_pixel = spp / lanes;
    // Local copies: the output stores cannot alias them, so per-column work leaves the loop.
    const kernel_column cx = plan.columns[c], cy = plan.columns[c + 1];
    column_keys kx, ky;
    for (int i = 0; i < column_keys::count; ++i)
        kx.v[i] = ky.v[i] = vec(0u);
    body.pair_keys(plan, cx, pixel, kx, ky);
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
            body.pair(plan, cx, cy, ax, ay, sample_run{0, iota}, x0, y0);
            body.pair(plan, cx, cy, bx, by, sample_run{0, iota}, x1, y1);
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
            body.pair(plan, cx, cy, mx, my, sample_run{j * lanes, iota}, x, y);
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
        for (int i = 0; i < lanes; ++i) { // lanes past the tile's end: never stored
            px_store[i] = tile.x0 + cursor_x;
            py_store[i] = tile.y0 + cursor_y;
            if (++cursor_x == tile.width) {
                cursor_x = 0;
                ++cursor_y;
            }
        }
        const vec px = vec::load_aligned(px_store), py = vec::load_aligned(py_store);
        const pixel_lanes pixel{absorb(absorb(seed, px), py), px, py};
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            if constexpr (has_pair<Body>) {
                if (pairs_with_next(plan, c)) {
                    walk_pair<to_float>(plan, tile, body, c, pixel, first_pixel, batch);
                    ++c;
                    continue;
                }
            }
            const kernel_column col = plan.columns[c];
            column_keys k;
            for (vec& v : k.v)
                v = vec(0u);
            body.keys(plan, col, pixel, k);
            for (int i = 0; i < column_keys::count; ++i)
                k.v[i].store_aligned(key_store + i * lanes);
            uint64_t offset = c * tile.plane_size + uint64_t{first_pixel} * spp;
            uint32_t q = 0;
            if (vectors_per_pixel == 1) // two pixels per step, as in walk_pair
                for (; q + 2 <= batch; q += 2, offset += 2 * lanes) {
                    const vec a =
                        body.value(plan, col, broadcast_keys{key_store, q}, sample_run{0, iota});
                    const vec b = body.value(plan, col, broadcast_keys{key_store, q + 1},
                                             sample_run{0, iota});
                    store<to_float>(tile.out, offset, a, lanes);
                    store<to_float>(tile.out, offset + lanes, b, lanes);
                }
            for (; q < batch; ++q) {
                const broadcast_keys mine{key_store, q};
                for (uint32_t j = 0; j < vectors_per_pixel; ++j, offset += lanes)
                    store<to_float>(tile.out, offset,
                                    body.value(plan, col, mine, sample_run{j * lanes, iota}),
                                    lanes);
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

/// zero-two with one vector per pixel (spp == lanes), the common 16-sample film on AVX-512: the
/// keys of `lanes` pixels at once as in walk_pixels, then one loop per column whose kind is
/// settled before it.  A camera dimension's sample vector is then one load or one in-register
/// table (its points shuffled by a table row, or unshuffled) and its scramble.
template <bool to_float, bool scrambled, bool shuffled, bool owen>
void walk_zero_two_vectors(const kernel_plan& shared_plan, const kernel_tile& shared_tile) {
    using body_type = zero_two_body<scrambled, shuffled, owen>;
    const body_type body{};
    const kernel_plan plan = shared_plan;
    const kernel_tile tile = shared_tile;
    const uint32_t pixels = tile.width * tile.height;
    const vec iota = lane_indices(), seed(plan.seed_key);
    const vec first_x = vec::load_unaligned(first_points.vdc);
    const vec first_y = vec::load_unaligned(first_points.sobol);
    // A chunk of pixels at a time: first every pixel's keys, one column after the other, then the
    // column's values.  A key is a chain of dependent multiplies; derived for `chunk` pixels in a
    // row, the chains of different lanes-wide batches overlap instead of stalling each column's
    // stores.  Pixel coordinates advance in registers (one conditional wrap per batch), and only
    // the key slots a loop reads are stored.
    constexpr uint32_t chunk = 256, batches = chunk / lanes;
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
            const bool pair = pairs_with_next(plan, c);
            const kernel_column cx = plan.columns[c], cy = plan.columns[pair ? c + 1 : c];
            const bool table_row = body_type::tabulated(plan, cx);
            const bool in_register = !body_type::shuffles(plan, cx) && cx.array_size == 1;
            for (uint32_t b = 0; b < used_batches; ++b) {
                column_keys kx, ky;
                for (int i = 0; i < column_keys::count; ++i)
                    kx.v[i] = ky.v[i] = vec(0u);
                if (pair)
                    body.pair_keys(plan, cx, pixel[b], kx, ky);
                else
                    body.keys(plan, cx, pixel[b], kx);
                for (int i = 0; i < column_keys::count; ++i) {
                    const bool needed =
                        i == 5 || (i == 0 && table_row) || !(table_row || in_register);
                    if (!needed) continue;
                    kx.v[i].store_aligned(&keys_x[i][b * lanes]);
                    ky.v[i].store_aligned(&keys_y[i][b * lanes]);
                }
            }
            const uint64_t plane_x = c * tile.plane_size;
            const uint64_t plane_y = (pair ? c + 1 : c) * tile.plane_size;
            uint64_t offset = uint64_t{chunk_first} * lanes;
            const uint32_t* scramble_x = keys_x[5];
            const uint32_t* scramble_y = keys_y[5];
            if (table_row) {
                const uint32_t* rows = keys_x[0];
                for (uint32_t q = 0; q < count; ++q, offset += lanes) {
                    const vec x = vec::load_unaligned(cx.shuffled_points + rows[q]);
                    store<to_float>(tile.out, plane_x + offset,
                                    scrambled ? body_type::scramble(x, vec(scramble_x[q])) : x,
                                    lanes);
                    if (!pair) continue;
                    const vec y = vec::load_unaligned(cy.shuffled_points + rows[q]);
                    store<to_float>(tile.out, plane_y + offset,
                                    scrambled ? body_type::scramble(y, vec(scramble_y[q])) : y,
                                    lanes);
                }
            } else if (in_register) {
                const vec x = cx.two_d && cx.component == 1 ? first_y : first_x;
                for (uint32_t q = 0; q < count; ++q, offset += lanes) {
                    store<to_float>(tile.out, plane_x + offset,
                                    scrambled ? body_type::scramble(x, vec(scramble_x[q])) : x,
                                    lanes);
                    if (!pair) continue;
                    store<to_float>(tile.out, plane_y + offset,
                                    scrambled ? body_type::scramble(first_y, vec(scramble_y[q]))
                                              : first_y,
                                    lanes);
                }
            } else {
                for (uint32_t q = 0; q < count; ++q, offset += lanes) {
                    const broadcast_keys mx{&keys_x[0][0], q, chunk}, my{&keys_y[0][0], q, chunk};
                    if (pair) {
                        vec x, y;
                        body.pair(plan, cx, cy, mx, my, sample_run{0, iota}, x, y);
                        store<to_float>(tile.out, plane_x + offset, x, lanes);
                        store<to_float>(tile.out, plane_y + offset, y, lanes);
                    } else {
                        store<to_float>(tile.out, plane_x + offset,
                                        body.value(plan, cx, mx, sample_run{0, iota}), lanes);
                    }
                }
            }
            if (pair) ++c;
        }
    }
}

template <bool to_float, bool scrambled, bool shuffled, bool owen = false>
void walk_zero_two(const kernel_plan& plan, const kernel_tile& tile) {
    // Every in-register point table holds 16 entries: spp == lanes <= 16.
    if (tile.sample_count == plan.spp && plan.spp == static_cast<uint32_t>(lanes))
        walk_zero_two_vectors<to_float, scrambled, shuffled, owen>(plan, tile);
    else
        walk<to_float>(plan, tile, zero_two_body<scrambled, shuffled, owen>{});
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
            walk_zero_two<to_float, true, true, true>(plan, tile);
        else if (plan.shuffled)
            walk_zero_two<to_float, true, true>(plan, tile);
        else if (plan.randomized)
            walk_zero_two<to_float, true, false>(plan, tile);
        else
            walk_zero_two<to_float, false, false>(plan, tile);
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

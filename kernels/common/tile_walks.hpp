// SPDX-License-Identifier: MIT
// The tile walks: which (pixel, sample) pairs each vector holds, the keys per pixel or per lane,
// and the stores (integers first, floats last, converted once).  They know bodies only through
// the members kernels/common/body_support.hpp lists, and families only through the generated
// list of kernel_families (src/samplers/families.txt).
#pragma once

#include "kernels/common/body_support.hpp"
#include "kernels/common/radix.hpp"
#include "kernels/common/stores.hpp"
#include "strata_kernel_families.hpp" // generated: every family's body, and kernel_families

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Whether a body reads the pixel key (pixel_lanes::key); the Sobol' samplers place samples by
/// coordinates only and say so (`static constexpr bool reads_pixel_key = false`), which spares
/// the walks two hashes per pixel (the ray walk: per ray).
template <class Body>
constexpr bool reads_pixel_key = [] {
    if constexpr (requires { Body::reads_pixel_key; }) return Body::reads_pixel_key;
    return true;
}();

/// Whether a body reads a table indexed by pixel (pixel_lanes::table_index): bodies say so
/// (`static constexpr bool reads_pixel_table`, for the policies that do) and give the index
/// (`pixel_table_index(film, x, y)`).
template <class Body>
constexpr bool reads_pixel_table = [] {
    if constexpr (requires { Body::reads_pixel_table; }) return Body::reads_pixel_table;
    return false;
}();

/// The pixels (x, y) of a vector's lanes, with what Body reads of them, set in place member by
/// member: a copy of the struct would also copy its padding, whose bytes share a load with the
/// small members just stored (a store-forwarding stall per vector), and a braced initializer
/// zeroes it whole first (a rep stos per vector).
template <class Body, class Film>
STRATA_INLINE void set_pixel_lanes(pixel_lanes& p, const Film& film, vec seed, vec x, vec y) {
    p.key = reads_pixel_key<Body> ? absorbing_absorb(absorb(seed, x), y) : absorbing(vec(0u));
    p.x = x;
    p.y = y;
    if constexpr (reads_pixel_table<Body>)
        pixel_table_window(p, Body::pixel_table_index(film, x, y));
}

/// Any spp or sample range: walk the tile's (pixel, sample) pairs `lanes` at a time in output
/// order, with keys per lane.  Pixel coordinates and sample positions advance by constant steps
/// with one conditional wrap each, so no lane needs a division.  A lane's sample index is its
/// position in the pixel's range plus the range's first sample.
template <bool to_float, class Body>
void walk_lanes(const kernel_plan& shared_plan, const kernel_tile& shared_tile, Body body) {
    using film_data = typename Body::film;
    using column_data = typename Body::column;
    const kernel_plan plan = shared_plan; // local copies, as in walk_pixels
    const kernel_tile tile = shared_tile;
    const film_data film = *static_cast<const film_data*>(plan.film);
    const auto* columns = static_cast<const column_data*>(plan.columns);
    const uint32_t spp = tile.sample_count; // positions per pixel; plan.spp stays the film's
    const uint64_t total = uint64_t{tile.width} * tile.height * tile.sample_count;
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
        pixel_lanes pixel;
        set_pixel_lanes<Body>(pixel, film, seed, x0 + px, y0 + py);
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            const column_data col = columns[c];
            typename Body::pixel_keys k;
            for (vec& v : k.v)
                v = vec(0u);
            body.keys(film, col, pixel, k);
            store<to_float>(tile.out, c * tile.plane_size + first,
                            body.value(film, col, k, s + first_sample), count);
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

/// Whether a body computes both components of a 2D dimension at once.
template <class Body>
constexpr bool has_pair = requires(const Body& b, const typename Body::film& f,
                                   const typename Body::column& c,
                                   const typename Body::pixel_keys& k, vec s, vec& out) {
    b.pair(f, c, c, k, k, s, out, out);
};

/// Whether a body has a row form for some columns (see body_support.hpp).
template <class Body>
constexpr bool has_rows = requires(const typename Body::film& f, const typename Body::column& c) {
    Body::rows(f, c);
};

/// Whether columns c and c + 1 are the two components of one 2D dimension (or array element).
template <class Column>
STRATA_INLINE bool pairs_with_next(const Column* columns, uint32_t count, uint32_t c) {
    if (c + 1 >= count) return false;
    const column_shape &x = columns[c], &y = columns[c + 1];
    return x.two_d && x.component == 0 && y.component == 1 && x.dimension_id == y.dimension_id &&
           x.element == y.element;
}

/// spp a multiple of the lane count: every sample vector lies inside one pixel.  A chunk of 256
/// pixels at a time: first the chunk's keys, lanes pixels per vector (one pixel per lane), one
/// column (or 2D pair) after the other; then that column's values, the keys broadcast to each
/// pixel's sample vectors.  A key is a chain of dependent multiplies: derived for 256 pixels in
/// a row, the chains of different vectors overlap instead of stalling the column's stores.
/// Pixel coordinates advance in registers, and only the keys a loop reads are stored.  Columns
/// in a body's row form take one load per sample vector (a table row, or a fixed run) and the
/// body's finish.
template <bool to_float, bool one_vector, class Body>
void walk_pixels(const kernel_plan& shared_plan, const kernel_tile& shared_tile, Body body) {
    using film_data = typename Body::film;
    using column_data = typename Body::column;
    using keys = typename Body::pixel_keys;
    // Local copies: intrinsic stores may alias anything, so fields read through references would
    // be reloaded after every store; locals whose address stays here cannot be hit by them.
    const kernel_plan plan = shared_plan;
    const kernel_tile tile = shared_tile;
    const film_data film = *static_cast<const film_data*>(plan.film);
    const auto* columns = static_cast<const column_data*>(plan.columns);
    // one_vector (spp == lanes, the common case) fixes the inner loops' trip count at 1.
    const uint32_t spp = film.spp, vectors_per_pixel = one_vector ? 1 : spp / lanes;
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
    alignas(64) uint32_t keys_x[keys::count][chunk], keys_y[keys::count][chunk];
    for (uint32_t chunk_first = 0; chunk_first < pixels; chunk_first += chunk) {
        const uint32_t count = pixels - chunk_first < chunk ? pixels - chunk_first : chunk;
        const uint32_t used_batches = (count + lanes - 1) / lanes;
        for (uint32_t b = 0; b < used_batches; ++b) { // lanes past the tile: never stored
            const vec px = x0 + local_x, py = y0 + local_y;
            set_pixel_lanes<Body>(pixel[b], film, seed, px, py);
            local_x += vec(step_x);
            local_y += vec(step_y);
            const mask wrap = local_x >= width_v;
            local_x = xsimd::select(wrap, local_x - width_v, local_x);
            local_y = xsimd::select(wrap, local_y + vec(1u), local_y);
        }
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            bool pair = false;
            if constexpr (has_pair<Body>) pair = pairs_with_next(columns, plan.column_count, c);
            const column_data cx = columns[c], cy = columns[pair ? c + 1 : c];
            const uint32_t *rows_x = nullptr, *rows_y = nullptr;
            bool per_pixel_rows = false;
            if constexpr (has_rows<Body>) {
                const auto rx = Body::rows(film, cx), ry = Body::rows(film, cy);
                rows_x = rx.points;
                rows_y = ry.points;
                per_pixel_rows = rx.per_pixel;
            }
            const bool row_form = rows_x != nullptr;
            // Not unrolled: a body with few keys would otherwise be peeled 16 times over, which
            // measured 25 % slower on sobol's full layout (a larger loop, same work).
#pragma GCC unroll 1
            for (uint32_t b = 0; b < used_batches; ++b) {
                keys kx, ky;
                for (int i = 0; i < keys::count; ++i)
                    kx.v[i] = ky.v[i] = vec(0u);
                if constexpr (has_pair<Body>) {
                    if (pair)
                        body.pair_keys(film, cx, pixel[b], kx, ky);
                    else
                        body.keys(film, cx, pixel[b], kx);
                } else {
                    body.keys(film, cx, pixel[b], kx);
                }
                for (int i = 0; i < keys::count; ++i) {
                    bool needed = true;
                    if constexpr (has_rows<Body>)
                        needed = !row_form || i == Body::finish_key ||
                                 (i == Body::row_key && per_pixel_rows);
                    if (!needed) continue;
                    kx.v[i].store_aligned(&keys_x[i][b * lanes]);
                    if (pair) ky.v[i].store_aligned(&keys_y[i][b * lanes]);
                }
            }
            const uint64_t plane_x = c * tile.plane_size;
            const uint64_t plane_y = (pair ? c + 1 : c) * tile.plane_size;
            uint64_t offset = uint64_t{chunk_first} * spp;
            if constexpr (has_rows<Body>) {
                if (row_form) {
                    // Four loops, each with its row offsets and pairing fixed at compile time.
                    const uint32_t* row_offsets = keys_x[Body::row_key];
                    auto loop = [&](auto offset_rows, auto paired) {
                        for (uint32_t q = 0; q < count; ++q) {
                            const vec finish_x(keys_x[Body::finish_key][q]);
                            const vec finish_y(keys_y[Body::finish_key][q]);
                            const uint32_t* points_x =
                                offset_rows ? rows_x + row_offsets[q] : rows_x;
                            const uint32_t* points_y =
                                offset_rows ? rows_y + row_offsets[q] : rows_y;
                            for (uint32_t j = 0; j < vectors_per_pixel; ++j, offset += lanes) {
                                const vec x = vec::load_unaligned(points_x + j * lanes);
                                store<to_float>(tile.out, plane_x + offset,
                                                Body::finish(x, finish_x), lanes);
                                if constexpr (!decltype(paired)::value) continue;
                                const vec y = vec::load_unaligned(points_y + j * lanes);
                                store<to_float>(tile.out, plane_y + offset,
                                                Body::finish(y, finish_y), lanes);
                            }
                        }
                    };
                    using yes = std::true_type;
                    using no = std::false_type;
                    if (per_pixel_rows)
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
                            body.pair(film, cx, cy, mx, my, samples, x, y);
                            store<to_float>(tile.out, plane_x + offset, x, lanes);
                            store<to_float>(tile.out, plane_y + offset, y, lanes);
                            continue;
                        }
                    }
                    store<to_float>(tile.out, plane_x + offset, body.value(film, cx, mx, samples),
                                    lanes);
                }
            }
            if (pair) ++c;
        }
    }
}

/// Whether a body has a path form: values of path draws (column_shape::path) straight from the
/// ray, for the ray walk, which then runs a loop of its own for those columns.  A path draw comes
/// in two steps, a key, path_key(film, column, ray), and the values from it,
/// path_value(film, column, ray, s, key) (with pair(), also path_pair(film, cx, cy, ray, s, key,
/// x, y)).  The walk derives a whole block's keys before their values: each vector is two short
/// chains of dependent steps instead of one long one, so the out-of-order window holds more
/// vectors at once (measured: coherent rays 5-12 % faster for the bodies that split their
/// draws; docs/design.md has the figures).
template <class Body>
constexpr bool has_path_form = requires(const Body& b, const typename Body::film& f,
                                        const typename Body::column& c, const ray_lanes& p, vec s) {
    b.path_value(f, c, p, s, b.path_key(f, c, p));
};

/// Whether a body pairs a 2D path draw's components (path_pair), which bodies without a film
/// pair form may too: their components share the draw's dimension key.
template <class Body>
constexpr bool has_path_pair = requires(const Body& b, const typename Body::film& f,
                                        const typename Body::column& c, const ray_lanes& p, vec s,
                                        vec& out) {
    b.path_pair(f, c, c, p, s, b.path_key(f, c, p), out, out);
};

/// Whether a body has a block path form: the values of a path draw (or 2D pair) for a whole
/// block of ray vectors, handed to emit(b, x, y) vector by vector, for bodies whose values are
/// chains of dependent steps, which they take over the block's vectors in turn, or whose column
/// choices they take once per block.  The walk pairs every 2D path draw for it, so an unpaired
/// path column is a 1D draw's.
template <class Body>
constexpr bool has_path_block = requires(const Body& b, const typename Body::film& f,
                                         const typename Body::column& c, const ray_lanes* p,
                                         const vec* s) {
    b.path_block(f, c, c, false, p, s, 0u, [](uint32_t, vec, vec) {});
};

/// A list of rays, in blocks of 256: first each vector's pixels (the flat indices split by one
/// exact division), pixel keys and samples, lanes rays per vector; then one column (or 2D pair)
/// after the other over the block's vectors, each lane deriving its keys and its value by the
/// same body calls as walk_lanes.  Column-invariant choices stay out of the inner loop, as in
/// walk_pixels.  Lanes past the list's end compute pixel 0, sample 0 and are never stored.
template <bool to_float, class Body>
void walk_rays(const kernel_plan& shared_plan, const kernel_rays& shared_rays, Body body) {
    using film_data = typename Body::film;
    using column_data = typename Body::column;
    using keys = typename Body::pixel_keys;
    static_assert(!(has_path_form<Body> && has_pair<Body>) || has_path_pair<Body>,
                  "a body that pairs film columns and has a path form pairs path draws too");
    const kernel_plan plan = shared_plan; // local copies, as in walk_pixels
    const kernel_rays rays = shared_rays;
    const film_data film = *static_cast<const film_data*>(plan.film);
    const auto* columns = static_cast<const column_data*>(plan.columns);
    const uint32_t w = rays.width.base;
    const int width_bits = (w & (w - 1)) == 0 ? __builtin_ctz(w) : -1; // 1 included: no divisor
    const radix_lanes width(rays.width);
    const vec width_v(rays.width.base), seed(plan.seed_key);
    constexpr uint32_t block = ray_block, batches = ray_block_vectors;
    ray_lanes pixel[batches];
    vec samples[batches];
    for (uint32_t block_first = 0; block_first < rays.count; block_first += block) {
        const uint32_t in_block =
            rays.count - block_first < block ? rays.count - block_first : block;
        const uint32_t used = (in_block + lanes - 1) / lanes;
        for (uint32_t b = 0; b < used; ++b) {
            const uint32_t first = block_first + b * lanes;
            const uint32_t count = rays.count - first < static_cast<uint32_t>(lanes)
                                       ? rays.count - first
                                       : static_cast<uint32_t>(lanes);
            vec flat;
            if (count == static_cast<uint32_t>(lanes)) {
                flat = vec::load_unaligned(rays.pixels + first);
                samples[b] = vec::load_unaligned(rays.samples + first);
            } else {
                alignas(64) uint32_t tail_pixels[lanes] = {}, tail_samples[lanes] = {};
                std::memcpy(tail_pixels, rays.pixels + first, count * sizeof(uint32_t));
                std::memcpy(tail_samples, rays.samples + first, count * sizeof(uint32_t));
                flat = vec::load_aligned(tail_pixels);
                samples[b] = vec::load_aligned(tail_samples);
            }
            vec px, py;
            if (width_bits >= 0) { // a power-of-two width: a shift and a mask
                py = flat >> width_bits;
                px = flat & vec(rays.width.base - 1);
            } else {
                py = divide(flat, width);
                px = flat - py * width_v;
            }
            set_pixel_lanes<Body>(pixel[b], film, seed, px, py);
            pixel[b].purpose_key = absorbing(vec(0u));
            if constexpr (requires { Body::ray_key_purpose; })
                pixel[b].purpose_key = absorbing_absorb(pixel[b].key, Body::ray_key_purpose);
            if constexpr (requires { Body::ray_sample_term(film, pixel[b], samples[b]); })
                pixel[b].sample_term = Body::ray_sample_term(film, pixel[b], samples[b]);
        }
        for (uint32_t c = 0; c < plan.column_count; ++c) {
            const column_data cx = columns[c];
            bool pair = false;
            if constexpr (has_pair<Body>)
                pair = pairs_with_next(columns, plan.column_count, c);
            else if constexpr (has_path_pair<Body> || has_path_block<Body>) // only path draws pair
                pair = cx.path && pairs_with_next(columns, plan.column_count, c);
            const column_data cy = columns[pair ? c + 1 : c];
            uint64_t out_x = c * rays.plane_size + block_first;
            uint64_t out_y = (pair ? c + 1 : c) * rays.plane_size + block_first;
            auto count_of = [&](uint32_t b) {
                return in_block - b * lanes < static_cast<uint32_t>(lanes)
                           ? in_block - b * lanes
                           : static_cast<uint32_t>(lanes);
            };
            if constexpr (has_path_block<Body>) {
                if (cx.path) {
                    body.path_block(
                        film, cx, cy, pair, pixel, samples, used, [&](uint32_t b, vec x, vec y) {
                            store<to_float>(rays.out, out_x + b * lanes, x, count_of(b));
                            if (pair) store<to_float>(rays.out, out_y + b * lanes, y, count_of(b));
                        });
                    if (pair) ++c;
                    continue;
                }
            }
            if constexpr (has_path_form<Body>) {
                if (cx.path) { // straight-line code: one loop per shape, no column choice inside
                    decltype(body.path_key(film, cx, pixel[0])) key[batches];
#pragma GCC unroll 1
                    for (uint32_t b = 0; b < used; ++b)
                        key[b] = body.path_key(film, cx, pixel[b]);
                    if (pair) {
                        if constexpr (has_path_pair<Body>) {
#pragma GCC unroll 1
                            for (uint32_t b = 0; b < used; ++b, out_x += lanes, out_y += lanes) {
                                vec x, y;
                                body.path_pair(film, cx, cy, pixel[b], samples[b], key[b], x, y);
                                store<to_float>(rays.out, out_x, x, count_of(b));
                                store<to_float>(rays.out, out_y, y, count_of(b));
                            }
                        }
                    } else {
                        // A 2D draw's components are adjacent columns (draw_columns in
                        // src/prepared_film.cpp), so a body with path pairs draws every 2D draw in
                        // pairs and an unpaired path column is a 1D draw's: said as constants, its
                        // tests fold away.
                        column_data col = cx;
                        if constexpr (has_path_pair<Body>) col.two_d = col.component = 0;
#pragma GCC unroll 1
                        for (uint32_t b = 0; b < used; ++b, out_x += lanes)
                            store<to_float>(
                                rays.out, out_x,
                                body.path_value(film, col, pixel[b], samples[b], key[b]),
                                count_of(b));
                    }
                    if (pair) ++c;
                    continue;
                }
            }
#pragma GCC unroll 1
            for (uint32_t b = 0; b < used; ++b, out_x += lanes, out_y += lanes) {
                const uint32_t count = count_of(b);
                keys kx, ky;
                for (int i = 0; i < keys::count; ++i)
                    kx.v[i] = ky.v[i] = vec(0u);
                if constexpr (has_pair<Body>) {
                    if (pair) { // a 2D draw: both components from one derivation of shared keys
                        vec x, y;
                        body.pair_keys(film, cx, pixel[b], kx, ky);
                        body.pair(film, cx, cy, kx, ky, samples[b], x, y);
                        store<to_float>(rays.out, out_x, x, count);
                        store<to_float>(rays.out, out_y, y, count);
                        continue;
                    }
                }
                body.keys(film, cx, pixel[b], kx);
                store<to_float>(rays.out, out_x, body.value(film, cx, kx, samples[b]), count);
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

/// The film's family and policy, from the plan's indices, instantiated as one body.
template <bool to_float>
void fill(const kernel_plan& plan, const kernel_tile& tile) {
    visit_type(kernel_families{}, plan.family, [&](auto family) {
        using family_kernel = decltype(family);
        visit_type(typename family_kernel::policies{}, plan.policy, [&](auto policy) {
            using body = typename family_kernel::template body<decltype(policy)>;
            walk<to_float>(plan, tile, body{});
        });
    });
}

/// The same for a list of rays.
template <bool to_float>
void fill_rays(const kernel_plan& plan, const kernel_rays& rays) {
    visit_type(kernel_families{}, plan.family, [&](auto family) {
        using family_kernel = decltype(family);
        visit_type(typename family_kernel::policies{}, plan.policy, [&](auto policy) {
            using body = typename family_kernel::template body<decltype(policy)>;
            walk_rays<to_float>(plan, rays, body{});
        });
    });
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

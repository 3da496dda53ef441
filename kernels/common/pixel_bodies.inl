// SPDX-License-Identifier: MIT
// The per-sampler bodies, lane by lane (reference: src/reference/pixel_samplers.cpp).
//
namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

// Each body splits its work in two: keys() derives everything that depends only on (pixel,
// column) from the pixel's key, and value() finishes with what depends on the sample.  The walk
// either evaluates keys() per lane (any spp) or once per pixel, 16 pixels per vector, and
// broadcasts them to the pixel's sample vectors (spp a multiple of the lane count).

/// The pixels of a vector's lanes: their key, absorb(absorb(seed key, x), y), and film
/// coordinates (the Sobol' samplers place samples by coordinates).
struct pixel_lanes {
    vec key, x, y;
};

/// Per-(pixel, column) keys; which slot means what is up to each body.
struct column_keys {
    static constexpr int count = 7;
    vec v[count];
    STRATA_INLINE vec operator[](int i) const { return v[i]; }
};

/// Keys of lane `lane` of a stored column_keys, broadcast on use (one load-broadcast each, which
/// AVX-512 folds into the instruction that uses it).
struct broadcast_keys {
    const uint32_t* table; ///< column_keys::count rows of `row` values
    uint32_t lane;
    uint32_t row = lanes;
    STRATA_INLINE vec operator[](int i) const { return vec(table[i * row + lane]); }
    /// The key itself, for addressing.
    STRATA_INLINE uint32_t scalar(int i) const { return table[i * row + lane]; }
};

/// The samples first, first + 1, ..., first + lanes - 1 of one pixel (walk_pixels): bodies that
/// can load a run of table entries take it as is, the others as the vector of sample indices.
struct sample_run {
    uint32_t first;
    vec iota;
    STRATA_INLINE operator vec() const { return vec(first) + iota; }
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
    return lookup(col.low, col.strata, stratum, tag{}) +
           mulhi32(jitter, lookup(col.span, col.strata, stratum, tag{}), tag{});
}

struct random_body {
    STRATA_INLINE void keys(const kernel_plan&, const kernel_column& col, const pixel_lanes& pixel,
                            column_keys& k) const {
        k.v[0] = absorb(absorb(pixel.key, col.dimension_id), purpose_random + col.component);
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
    return uint64_t{plan.spp} * col.array_size <= register_table_entries(tag{});
}

/// zero-two.  Keys: 0-4 the sample shuffle, 5 the XOR scramble, 6 the array-block shuffle base.
/// Randomization is a template parameter so that the hot loops carry no test for it.
template <bool scrambled, bool shuffled, bool owen = false>
struct zero_two_body {
    static_assert(scrambled || !shuffled, "the shuffle comes with the scrambles");
    static_assert(!owen || scrambled, "the Owen scramble replaces the XOR");
    static constexpr bool randomizes = scrambled;
    /// The scramble of one point by its key: an XOR, or the fast Owen scramble.
    STRATA_INLINE static vec scramble(vec point, vec key) {
        return owen ? fast_owen(point, key) : point ^ key;
    }
    /// Whether this column's samples are shuffled: the image's only with shuffle-all.
    STRATA_INLINE static bool shuffles(const kernel_plan& plan, const kernel_column& col) {
        return shuffled && (col.dimension_id != 0 /* dimension_id_image */ || plan.shuffle_image);
    }
    /// Whether the sample shuffle is a table row (reference: is_small_shuffle).  Slot 0 then holds
    /// the row's offset in the column's tables.
    STRATA_INLINE static bool small_blocks(const kernel_plan& plan) {
        return plan.spp <= small_shuffle_limit;
    }
    STRATA_INLINE static vec shared_keys(const kernel_plan& plan, const kernel_column& col,
                                         vec pixel_key, column_keys& k) {
        const vec dim_key = absorb(pixel_key, col.dimension_id);
        if (!shuffles(plan, col)) return dim_key;
        const vec shuffle_key = absorb(dim_key, purpose_shuffle);
        if (small_blocks(plan))
            k.v[0] = small_shuffle_offset(shuffle_key, plan.spp);
        else
            set_permutation_keys(k, 0, shuffle_key);
        if (col.array_size > 1) k.v[6] = absorb(dim_key, purpose_shuffle_block); // arrays only
        return dim_key;
    }
    STRATA_INLINE void keys(const kernel_plan& plan, const kernel_column& col,
                            const pixel_lanes& pixel, column_keys& k) const {
        if (!scrambled) return;
        const vec dim_key = shared_keys(plan, col, pixel.key, k);
        k.v[5] = absorb(dim_key, col.component == 0 ? purpose_scramble_x : purpose_scramble_y);
    }
    /// Keys of both components of a 2D dimension for pair(): the components share the dimension
    /// key and the shuffle, so only the scrambles are derived twice (pair() reads only slot 5 of
    /// ky; the reference derives the same values per component).
    STRATA_INLINE void pair_keys(const kernel_plan& plan, const kernel_column& cx,
                                 const pixel_lanes& pixel, column_keys& kx, column_keys& ky) const {
        if (!scrambled) return;
        const vec dim_key = shared_keys(plan, cx, pixel.key, kx);
        kx.v[5] = absorb(dim_key, purpose_scramble_x);
        ky.v[5] = absorb(dim_key, purpose_scramble_y);
    }
    /// The block (sample) a shuffled slot takes: a table row's entry, or the hash permutation.
    template <class K>
    STRATA_INLINE static vec block_of(const kernel_plan& plan, const kernel_column& col, const K& k,
                                      vec s) {
        return small_blocks(plan) ? small_shuffle_entry(col.sample_slots, plan.spp, k[0], s)
                                  : permute(s, plan.spp, keys_at(k, 0));
    }
    /// The same for a run of one pixel's samples: a table row's run is one load.
    STRATA_INLINE static vec block_of(const kernel_plan& plan, const kernel_column& col,
                                      const broadcast_keys& k, sample_run s) {
        if (small_blocks(plan))
            return vec::load_unaligned(col.sample_slots + k.scalar(0) + s.first);
        return block_of(plan, col, k, vec(s));
    }
    /// The sequence index a sample uses (the same for both components of a 2D dimension).
    template <class K, class S>
    STRATA_INLINE static vec index_of(const kernel_plan& plan, const kernel_column& col, const K& k,
                                      S samples) {
        const vec s(samples);
        if (!shuffles(plan, col))
            return col.array_size == 1 ? s : s * vec(col.array_size) + vec(col.element);
        const vec block = block_of(plan, col, k, samples);
        if (col.array_size == 1) return block; // camera dimensions: no array block
        const vec within_key = absorb(k[6], block);
        const vec within =
            col.array_size <= small_shuffle_limit
                ? small_shuffle_entry(col.element_slots, col.array_size,
                                      small_shuffle_offset(within_key, col.array_size),
                                      vec(col.element))
                : permute(vec(col.element), col.array_size, within_key);
        return block * vec(col.array_size) + within;
    }
    /// Camera dimensions shuffled by a table row read their points from the row's entries.
    STRATA_INLINE static bool tabulated(const kernel_plan& plan, const kernel_column& col) {
        return shuffles(plan, col) && small_blocks(plan) && col.array_size == 1;
    }
    STRATA_INLINE static vec first(const kernel_plan& plan, const kernel_column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.vdc, 16, index, tag{});
        return reverse_bits(index, tag{});
    }
    STRATA_INLINE static vec second(const kernel_plan& plan, const kernel_column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.sobol, 16, index, tag{});
        return sobol2(index);
    }
    /// The unscrambled point of a column's samples s.
    template <class K>
    STRATA_INLINE static vec point_of(const kernel_plan& plan, const kernel_column& col, const K& k,
                                      vec s) {
        if (tabulated(plan, col))
            return small_shuffle_entry(col.shuffled_points, plan.spp, k[0], s);
        const vec index = index_of(plan, col, k, s);
        return (col.two_d && col.component == 1) ? second(plan, col, index)
                                                 : first(plan, col, index);
    }
    /// The same for a run of one pixel's samples: a tabulated row, or the unshuffled points of a
    /// small index space, is one load.
    STRATA_INLINE static vec point_of(const kernel_plan& plan, const kernel_column& col,
                                      const broadcast_keys& k, sample_run s) {
        if (tabulated(plan, col))
            return vec::load_unaligned(col.shuffled_points + k.scalar(0) + s.first);
        if (!shuffles(plan, col) && col.array_size == 1 && plan.spp <= 16)
            return vec::load_unaligned(
                ((col.two_d && col.component == 1) ? first_points.sobol : first_points.vdc) +
                s.first);
        const vec index = index_of(plan, col, k, s);
        return (col.two_d && col.component == 1) ? second(plan, col, index)
                                                 : first(plan, col, index);
    }
    template <class K, class S>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            S s) const {
        const vec point = point_of(plan, col, k, s);
        return scrambled ? scramble(point, k[5]) : point;
    }
    /// Both components of a 2D dimension: one permuted index serves both (their keys differ only
    /// in the scramble).
    template <class K, class S>
    STRATA_INLINE void pair(const kernel_plan& plan, const kernel_column& cx,
                            const kernel_column& cy, const K& kx, const K& ky, S s, vec& x,
                            vec& y) const {
        if (tabulated(plan, cx) || (!shuffles(plan, cx) && cx.array_size == 1)) {
            // Tables or in-register points: each component reads its own, by the same row.
            x = point_of(plan, cx, kx, s);
            y = point_of(plan, cy, kx, s);
        } else {
            const vec index = index_of(plan, cx, kx, s);
            x = first(plan, cx, index);
            y = second(plan, cy, index);
        }
        if (scrambled) {
            x = scramble(x, kx[5]);
            y = scramble(y, ky[5]);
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
    STRATA_INLINE void keys(const kernel_plan&, const kernel_column& col, const pixel_lanes& pixel,
                            column_keys& k) const {
        const vec dim_key = absorb(pixel.key, col.dimension_id);
        if (col.is_array) {
            k.v[6] = absorb(dim_key, purpose_array_set);
            return;
        }
        const vec shuffle_key = absorb(dim_key, permutation_tag(col));
        if (col.sample_slots != nullptr) // a table row: slot 0 holds its offset
            k.v[0] = small_shuffle_offset(shuffle_key, col.set_size);
        else
            set_permutation_keys(k, 0, shuffle_key);
        k.v[5] = absorb(dim_key, purpose_jitter + col.component);
    }
    /// Keys for pair(): the components share the stratum permutation (and an array's set key),
    /// so only the camera jitter is derived for y.
    STRATA_INLINE void pair_keys(const kernel_plan& plan, const kernel_column& cx,
                                 const pixel_lanes& pixel, column_keys& kx, column_keys& ky) const
        requires(!latin) {
        keys(plan, cx, pixel, kx);
        if (!cx.is_array) ky.v[5] = absorb(absorb(pixel.key, cx.dimension_id), purpose_jitter + 1);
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
            st.slot = st.stratum = vec(col.element);
            if (!plan.randomized) return st;
            const vec key = absorb(st.set_key, permutation_tag(col));
            st.stratum = col.element_slots != nullptr
                             ? small_shuffle_entry(col.element_slots, col.set_size,
                                                   small_shuffle_offset(key, col.set_size), st.slot)
                             : permute(st.slot, col.set_size, key);
        } else if (plan.randomized) {
            st.stratum = col.sample_slots != nullptr
                             ? small_shuffle_entry(col.sample_slots, col.set_size, k[0], s)
                             : permute(s, col.set_size, keys_at(k, 0));
        }
        return st;
    }
    /// A run of one pixel's samples of a camera column shuffled by a table row: one load.
    STRATA_INLINE static slot_state stratum_of(const kernel_plan& plan, const kernel_column& col,
                                               const broadcast_keys& k, sample_run s) {
        if (col.is_array || !plan.randomized || col.sample_slots == nullptr)
            return stratum_of(plan, col, k, vec(s));
        const vec slot(s);
        return {vec::load_unaligned(col.sample_slots + k.scalar(0) + s.first), vec(0u), slot};
    }
    template <class K>
    STRATA_INLINE static vec jitter_of(const kernel_plan& plan, const kernel_column& col,
                                       const K& k, const slot_state& st) {
        if (!(plan.randomized && plan.jitter)) return vec(0x80000000u); // the stratum's centre
        return col.is_array ? absorb(absorb(st.set_key, purpose_jitter + col.component), st.slot)
                            : absorb(k[5], st.slot);
    }
    template <class K, class S>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            S s) const {
        const slot_state st = stratum_of(plan, col, k, s);
        const vec along = (!latin && col.index_along != nullptr)
                              ? lookup(col.index_along, col.set_size, st.stratum, tag{})
                              : st.stratum;
        return stratum_value(col, along, jitter_of(plan, col, k, st));
    }
    /// stratified 2D: both components share the stratum (lhs permutes them independently, so it
    /// has no pair form).
    template <class K, class S>
    STRATA_INLINE void pair(const kernel_plan& plan, const kernel_column& cx,
                            const kernel_column& cy, const K& kx, const K& ky, S s, vec& x,
                            vec& y) const requires(!latin) {
        const slot_state st = stratum_of(plan, cx, kx, s);
        x = stratum_value(cx, lookup(cx.index_along, cx.set_size, st.stratum, tag{}),
                          jitter_of(plan, cx, kx, st));
        y = stratum_value(cy, lookup(cy.index_along, cy.set_size, st.stratum, tag{}),
                          jitter_of(plan, cy, ky, st));
    }
};

/// The halton family's digit map at position k of a column's key (reference:
/// affine_digit_map_of), packed as multiplier | offset << 16 (b < 2^16).
STRATA_INLINE vec packed_digit_map(vec key, uint32_t k, const kernel_column& col) {
    const vec a = vec(1u) + mulhi32(absorb(key, 2 * k + 1), vec(col.radix.base - 1), tag{});
    const vec c = mulhi32(absorb(key, 2 * k), vec(col.radix.base), tag{});
    return a | (c << 16);
}

/// pi_k(e) = (a e + c) mod b for a packed map; a e + c < b^2 + b < 2^32.
STRATA_INLINE vec apply_digit_map(vec packed, vec e, const radix_lanes& r) {
    return modulo((packed & vec(0xffffu)) * e + (packed >> 16), r);
}

/// The radical-inverse family.  Without `scrambled`: the film's pattern plus one rotation per
/// (pixel, column).  With it (randomize scramble), the affine digit scramble
/// (reference::affine_scrambled_fixed32): the digits past the sample's, where the index digit is
/// 0, are the same for all of a pixel's samples, so keys() folds them into one exact partial
/// floor (slot 0) and value() finishes the sample's few digits.  Slot 1 keeps the column's key,
/// slots 2.. the maps of the first sample digits.  Hammersley's i / N column is rotated.
template <bool scrambled>
struct radical_inverse_body {
    static constexpr int stored_maps = column_keys::count - 2;

    STRATA_INLINE void keys(const kernel_plan& plan, const kernel_column& col,
                            const pixel_lanes& pixel, column_keys& k) const {
        if (!scrambled || col.radix.base == 0) {
            k.v[0] = plan.randomized ? absorb(absorb(pixel.key, purpose_rotation), col.column_index)
                                     : vec(0u);
            return;
        }
        const vec key = absorb(absorb(pixel.key, purpose_digits), col.column_index);
        const radix_lanes radix(col.radix);
        vec f(0u);
        for (uint32_t d = col.scramble_digits; d-- > col.sample_digits;) {
            // The index digit is 0 here; folded, it reads d mod b.
            const vec e(col.folded ? d % col.radix.base : 0u);
            f = digit_step(apply_digit_map(packed_digit_map(key, d, col), e, radix), f, radix);
        }
        k.v[0] = f;
        k.v[1] = key;
        for (uint32_t d = 0; d < col.sample_digits && d < stored_maps; ++d)
            k.v[2 + d] = packed_digit_map(key, d, col);
    }

    template <class K>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            vec s) const {
        if (!scrambled || col.radix.base == 0) return lookup(col.raw, plan.spp, s, tag{}) + k[0];
        // Base 2: every map is e -> e xor c, so the value is the XOR of the reversed index with
        // the permuted zeros' bits, all of which keys() folded into slot 0.
        if (col.radix.base == 2) return reverse_bits(s, tag{}) ^ k[0];
        const radix_lanes radix(col.radix);
        vec digit[32];
        for (uint32_t d = 0; d < col.sample_digits; ++d) {
            const vec q = divide(s, radix);
            digit[d] = s - q * radix.base;
            s = q;
        }
        vec f = k[0];
        for (uint32_t d = col.sample_digits; d-- > 0;) {
            vec e = digit[d];
            if (col.folded) {
                e += vec(d % col.radix.base);
                e = xsimd::select(e >= radix.base, e - radix.base, e);
            }
            const vec map =
                d < stored_maps ? k[2 + static_cast<int>(d)] : packed_digit_map(k[1], d, col);
            f = digit_step(apply_digit_map(map, e, radix), f, radix);
        }
        return f;
    }
};

/// How the Sobol' samplers randomize a dimension (reference: scrambled_value).
enum class sobol_randomizer { none, xor_shift, fast_owen };

template <sobol_randomizer R>
STRATA_INLINE vec sobol_randomize(vec v, const kernel_column& col) {
    if constexpr (R == sobol_randomizer::xor_shift) return v ^ vec(col.scramble_seed);
    if constexpr (R == sobol_randomizer::fast_owen) return fast_owen(v, vec(col.scramble_seed));
    return v;
}

/// Which of its dimension's samples a lane's value is: s, or s n + k for element k of an array
/// (reference: sobol_slot).
STRATA_INLINE vec sobol_sample_of(const kernel_column& col, vec s) {
    return col.array_size == 1 ? s : s * vec(col.array_size) + vec(col.element);
}

/// sobol.  The global index of a pixel's sample is linear over GF(2) in (px, py, f), and so is
/// the Sobol' value (reference::sobol_pixel_grid), so the value is the XOR of three per-film
/// table entries: the pixel's two (keys slot 0) and the sample's, then the scramble.
template <sobol_randomizer R>
struct sobol_body {
    STRATA_INLINE void keys(const kernel_plan& plan, const kernel_column& col,
                            const pixel_lanes& pixel, column_keys& k) const {
        // Lanes past a tile's last pixel may hold coordinates outside the film; their values are
        // never stored, but their table reads must stay inside the tables.
        const vec x = xsimd::min(pixel.x, vec(plan.width - 1));
        const vec y = xsimd::min(pixel.y, vec(plan.height - 1));
        k.v[0] =
            lookup(col.sobol_x, plan.width, x, tag{}) ^ lookup(col.sobol_y, plan.height, y, tag{});
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan&, const kernel_column& col, const K& k, vec s) const {
        const vec sample =
            lookup(col.sobol_f, 1u << col.sample_bits, sobol_sample_of(col, s), tag{});
        return sobol_randomize<R>(k[0] ^ sample, col);
    }
};

/// zsobol: the permutation of base-4 digits a key picks (reference: permute_digit), as the
/// choice and the matrix columns it selects.
struct digit_permutation {
    vec choice, columns;
};

STRATA_INLINE digit_permutation digit_permutation_of(vec key) {
    constexpr uint32_t matrix_columns = 0x1 | 0x2 << 2 | 0x2 << 4 | 0x1 << 6 | 0x1 << 8 |
                                        0x3 << 10 | 0x3 << 12 | 0x1 << 14 | 0x2 << 16 | 0x3 << 18 |
                                        0x3 << 20 | 0x2 << 22;
    const vec choice = ((key >> 8) * vec(24u)) >> 24;
    return {choice, vec(matrix_columns) >> ((choice >> 2) << 2)};
}

/// One digit through the permutation of `key`.
STRATA_INLINE vec permute_digit(vec key, vec digit) {
    const digit_permutation p = digit_permutation_of(key);
    const vec zero(0u), one(1u), three(3u);
    const vec image = ((zero - (digit & one)) & (p.columns & three)) ^
                      ((zero - ((digit >> 1) & one)) & ((p.columns >> 2) & three));
    return image ^ (p.choice & three);
}

/// The images of digits 0, 1, 2, 3 under the permutation of `key`, 2 bits each: the permuted
/// digit d is then (packed >> 2d) & 3.
STRATA_INLINE vec packed_digit_permutation(vec key) {
    const digit_permutation p = digit_permutation_of(key);
    const vec three(3u), c = p.choice & three;
    const vec a = p.columns & three, b = (p.columns >> 2) & three;
    return c | ((a ^ c) << 2) | ((b ^ c) << 4) | ((a ^ b ^ c) << 6);
}

/// zsobol.  Keys: 0 the digit key below the pixel's digits, 1 and 2 the pixel's part of the
/// dimension 0 and 1 values (linear, so the sample's part is XORed in later), 3 and 4 the sample
/// digits' permutations when there are at most 4 sample bits (16 samples): the top digit's
/// permutation, packed, and the four permutations (or flip bits) of the digit below it, one per
/// value of the top digit, so that a sample needs no hash at all.  The film's index fits 32 bits
/// here (the engine runs the reference otherwise).
template <bool permuted, sobol_randomizer R>
struct zsobol_body {
    STRATA_INLINE void keys(const kernel_plan& plan, const kernel_column& col,
                            const pixel_lanes& pixel, column_keys& k) const {
        vec key(col.digit_key), prefix(0u);
        for (int j = static_cast<int>(plan.extent_bits) - 1; j >= 0; --j) {
            const vec digit = (((pixel.y >> j) & vec(1u)) << 1) | ((pixel.x >> j) & vec(1u));
            if constexpr (permuted) {
                prefix = (prefix << 2) | permute_digit(key, digit);
                key = absorb(key, digit);
            } else {
                prefix = (prefix << 2) | digit;
            }
        }
        const vec high = prefix << col.sample_bits;
        k.v[0] = key;
        if constexpr (R == sobol_randomizer::fast_owen) { // the bit-reversed values (see value)
            k.v[1] = high;
            k.v[2] = superset_xor(high);
        } else {
            k.v[1] = reverse_bits(high, tag{});
            k.v[2] = sobol2(high);
        }
        if (!permuted || col.sample_bits > 4) return;
        switch (col.sample_bits) {
        case 1:
            k.v[3] = key & vec(1u);
            break;
        case 2:
            k.v[3] = packed_digit_permutation(key);
            break;
        case 3:
        case 4:
            k.v[3] = packed_digit_permutation(key);
            k.v[4] = vec(0u);
            for (uint32_t d = 0; d < 4; ++d) {
                const vec below = absorb(key, d);
                k.v[4] |= col.sample_bits == 4 ? packed_digit_permutation(below) << (8 * d)
                                               : (below & vec(1u)) << d;
            }
            break;
        }
    }
    STRATA_INLINE void pair_keys(const kernel_plan& plan, const kernel_column& cx,
                                 const pixel_lanes& pixel, column_keys& kx, column_keys& ky) const {
        keys(plan, cx, pixel, kx);
        ky = kx;
    }
    /// The sample's digits, permuted from the top by the chain of keys below the pixel's.
    template <class K>
    STRATA_INLINE static vec sample_index(const kernel_column& col, const K& k, vec s) {
        const vec f = sobol_sample_of(col, s);
        if constexpr (!permuted) return f;
        const vec one(1u), three(3u);
        switch (col.sample_bits) { // the tabulated permutations of keys() slots 3 and 4
        case 0:
            return f;
        case 1:
            return f ^ k[3];
        case 2:
            return (k[3] >> (f << 1)) & three;
        case 3: {
            const vec top = f >> 1;
            return (((k[3] >> (top << 1)) & three) << 1) | ((f ^ (k[4] >> top)) & one);
        }
        case 4: {
            const vec top = f >> 2;
            return (((k[3] >> (top << 1)) & three) << 2) |
                   ((k[4] >> ((top << 3) | ((f & three) << 1))) & three);
        }
        default:
            break;
        }
        const uint32_t bits = col.sample_bits, lowest = bits & 1u;
        vec key = k[0], out(0u);
        for (uint32_t shift = bits; shift >= lowest + 2; shift -= 2) {
            const vec digit = (f >> (shift - 2)) & vec(3u);
            out |= permute_digit(key, digit) << (shift - 2);
            if (shift > 2) key = absorb(key, digit); // the last digit's key is never used
        }
        if (lowest) out |= (f & vec(1u)) ^ (key & vec(1u));
        return out;
    }
    STRATA_INLINE static vec first(const kernel_column& col, vec index) {
        if ((1u << col.sample_bits) <= register_table_entries(tag{}))
            return lookup(first_points.vdc, 16, index, tag{});
        return reverse_bits(index, tag{});
    }
    STRATA_INLINE static vec second(const kernel_column& col, vec index) {
        if ((1u << col.sample_bits) <= register_table_entries(tag{}))
            return lookup(first_points.sobol, 16, index, tag{});
        return sobol2(index);
    }
    /// The fast Owen scramble hashes the bit-reversed value, and dimension 0 reversed is the
    /// index itself, dimension 1 reversed its superset XOR: both come reversed for free.
    template <class K>
    STRATA_INLINE static vec point_x(const kernel_column& col, const K& k, vec index) {
        if constexpr (R == sobol_randomizer::fast_owen)
            return reverse_bits(fast_owen_reversed(k[1] ^ index, vec(col.scramble_seed)), tag{});
        return sobol_randomize<R>(k[1] ^ first(col, index), col);
    }
    template <class K>
    STRATA_INLINE static vec point_y(const kernel_column& col, const K& k, vec index) {
        if constexpr (R == sobol_randomizer::fast_owen)
            return reverse_bits(
                fast_owen_reversed(k[2] ^ superset_xor(index), vec(col.scramble_seed)), tag{});
        return sobol_randomize<R>(k[2] ^ second(col, index), col);
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan&, const kernel_column& col, const K& k, vec s) const {
        const vec index = sample_index(col, k, s);
        return (col.two_d && col.component == 1) ? point_y(col, k, index) : point_x(col, k, index);
    }
    template <class K>
    STRATA_INLINE void pair(const kernel_plan&, const kernel_column& cx, const kernel_column& cy,
                            const K& kx, const K&, vec s, vec& x, vec& y) const {
        const vec index = sample_index(cx, kx, s);
        x = point_x(cx, kx, index);
        y = point_y(cy, kx, index);
    }
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

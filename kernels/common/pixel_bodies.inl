// SPDX-License-Identifier: MIT
// The per-sampler bodies, lane by lane (reference: src/reference/pixel_samplers.cpp).
//
namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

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
    return lookup(col.low, col.strata, stratum, tag{}) +
           mulhi32(jitter, lookup(col.span, col.strata, stratum, tag{}), tag{});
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
    return uint64_t{plan.spp} * col.array_size <= register_table_entries(tag{});
}

/// zero-two.  Keys: 0-4 the sample shuffle, 5 the XOR scramble, 6 the array-block shuffle base.
/// Randomization is a template parameter so that the hot loops carry no test for it.
template <bool scrambled, bool shuffled, bool owen = false>
struct zero_two_body {
    static_assert(scrambled || !shuffled, "the shuffle comes with the scrambles");
    static_assert(!owen || scrambled, "the Owen scramble replaces the XOR");
    /// The scramble of one point by its key: an XOR, or the fast Owen scramble.
    STRATA_INLINE static vec scramble(vec point, vec key) {
        return owen ? fast_owen(point, key) : point ^ key;
    }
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
        if (small_index_space(plan, col)) return lookup(first_points.vdc, 16, index, tag{});
        return reverse_bits(index, tag{});
    }
    STRATA_INLINE static vec second(const kernel_plan& plan, const kernel_column& col, vec index) {
        if (small_index_space(plan, col)) return lookup(first_points.sobol, 16, index, tag{});
        return sobol2(index);
    }
    template <class K>
    STRATA_INLINE vec value(const kernel_plan& plan, const kernel_column& col, const K& k,
                            vec s) const {
        const vec index = index_of(plan, col, k, s);
        const vec point =
            (col.two_d && col.component == 1) ? second(plan, col, index) : first(plan, col, index);
        return scrambled ? scramble(point, k[5]) : point;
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
                              ? lookup(col.index_along, col.set_size, st.stratum, tag{})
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
        x = stratum_value(cx, lookup(cx.index_along, cx.set_size, st.stratum, tag{}),
                          jitter_of(plan, cx, kx, st));
        y = stratum_value(cy, lookup(cy.index_along, cy.set_size, st.stratum, tag{}),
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
        return lookup(col.raw, plan.spp, s, tag{}) + k[0];
    }
};

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

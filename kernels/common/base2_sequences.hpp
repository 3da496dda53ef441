// SPDX-License-Identifier: MIT
// The base-2 sequences, lane by lane (reference: src/reference/sequences.cpp).
#pragma once

#include "kernels/common/hash.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {
namespace {

/// Sobol' second dimension.  Column k has bit 31 - j set iff binomial(k, j) is odd iff j is a
/// submask of k (Lucas), so the bit-reversed result is the superset-XOR (zeta) transform of the
/// index (superset_xor in kernels/*/primitives.hpp) and one bit reversal: a few stages instead of
/// the 32-step column loop.
STRATA_INLINE vec superset_xor(vec index) {
    return superset_xor(index, tag{});
}

STRATA_INLINE vec sobol2(vec index) {
    return reverse_bits(superset_xor(index), tag{});
}

/// Sobol' second dimension of the index whose van der Corput point is `point` (the bit-reversed
/// index): sobol2(reverse(point)), which is the subset-XOR transform of the point itself
/// (subset_xor in kernels/*/primitives.hpp), with no reversal at all.
STRATA_INLINE vec sobol2_of_reversed(vec point) {
    return subset_xor(point, tag{});
}

/// The hash of the fast Owen scramble on the bit-reversed value: callers that hold a value
/// reversed already (van der Corput is the reversed index) skip one reversal.  Its first step
/// depends on the value alone (fast_owen_start), so a ray's draws of one sample share it.
STRATA_INLINE vec fast_owen_start(vec v) {
    return v ^ v * vec(0x3d20adeau);
}
STRATA_INLINE vec fast_owen_finish(vec started, vec seed) {
    vec v = started + seed;
    v *= (seed >> 16) | vec(1u);
    v ^= v * vec(0x05526c56u);
    v ^= v * vec(0x53a22864u);
    return v;
}
STRATA_INLINE vec fast_owen_reversed(vec v, vec seed) {
    return fast_owen_finish(fast_owen_start(v), seed);
}

/// The nested shuffle of [0, n), n a power of two (reference: nested_shuffle), bit-reversed over
/// 32 bits: the Laine-Karras hash of the k-bit reversed index, its low k bits moved to the top.
/// Reversed, the shuffled index is its own van der Corput point, so a first component needs no
/// reversal back.  Up to 2^16 only the products' low 16 bits reach the result, so 16-bit
/// multiplies (one micro-op each, against two for 32-bit lanes) give the same bits.  The steps
/// before the seed depend on the index alone (nested_shuffle_start), so a ray's draws of one
/// sample share them.
STRATA_INLINE vec nested_shuffle_start(vec index, uint32_t n) {
    if (n == 1) return vec(0u);
    const int shift = 32 - __builtin_ctz(n);
    const vec v = reverse_bits(index, tag{}) >> shift;
    return v ^ (n <= 65536 ? mullo16(v, vec(0x3d20adeau), tag{}) : v * vec(0x3d20adeau));
}
STRATA_INLINE vec nested_shuffle_finish(vec started, uint32_t n, vec seed) {
    if (n == 1) return vec(0u);
    const int shift = 32 - __builtin_ctz(n);
    const vec odd = (seed >> 16) | vec(1u);
    vec v = started + seed;
    if (n <= 65536) {
        v = mullo16(v, odd, tag{});
        v ^= mullo16(v, vec(0x05526c56u), tag{});
        v ^= mullo16(v, vec(0x53a22864u), tag{});
    } else {
        v *= odd;
        v ^= v * vec(0x05526c56u);
        v ^= v * vec(0x53a22864u);
    }
    return v << shift;
}
STRATA_INLINE vec nested_shuffle_reversed(vec index, uint32_t n, vec seed) {
    return nested_shuffle_finish(nested_shuffle_start(index, n), n, seed);
}

/// The nested shuffle itself: the reversal of the above, back to k bits.
STRATA_INLINE vec nested_shuffle(vec index, uint32_t n, vec seed) {
    if (n == 1) return vec(0u);
    return reverse_bits(nested_shuffle_reversed(index, n, seed), tag{});
}

/// The fast Owen scramble of a Sobol' value (reference: fast_owen in src/reference/sobol.hpp):
/// 32-bit multiplies wrap the same way in every lane.
STRATA_INLINE vec fast_owen(vec v, vec seed) {
    return reverse_bits(fast_owen_reversed(reverse_bits(v, tag{}), seed), tag{});
}

} // namespace
} // namespace strata::kernels::STRATA_KERNEL_NS

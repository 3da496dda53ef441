// SPDX-License-Identifier: MIT
// Batches of the 1D sequences (reference: src/reference/sequences.cpp; planned by
// src/sequence_batch.cpp).
#pragma once

#include "kernels/common/base2_sequences.hpp"
#include "kernels/common/radix.hpp"
#include "kernels/common/stores.hpp"

namespace strata::kernels::STRATA_KERNEL_NS {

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
    auto point = [](vec index) { return sobol ? sobol2(index) : reverse_bits(index, tag{}); };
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

/// One dimension of the 1024-dimensional Sobol' sequence over consecutive (64-bit) indices, by the
/// same linearity: inside an aligned block of 256 indices the value is f(base) ^ f(k), with f(k)
/// from a 256-entry table of the dimension (built from its columns: t[k] = t[k & (k - 1)] ^
/// column[ctz k]) and f(base) one XOR of the columns of the index bits above 8.  A block the range
/// covers only partly reads the table from its offset, so every value is a vector XOR; the XOR
/// scramble folds into f(base) and the fast Owen scramble is applied per vector.
void fill_sobol_dimension(const sequence_plan& plan, uint64_t first, uint32_t* out,
                          uint64_t count) {
    constexpr uint32_t block = sobol_block_entries;
    static_assert(block == 256, "the index bits above 8 select the block's base");
    const uint32_t* table = plan.sobol_block; // padded: a partial block's last vector may overrun
    const bool owen = plan.sobol_fast_owen != 0;
    const uint32_t shift = owen ? 0u : plan.scramble; // the XOR shift, folded into the base
    uint64_t done = 0;
    while (done < count) {
        const uint64_t index = first + done;
        const uint64_t in_block = index % block;
        const uint64_t take = block - in_block < count - done ? block - in_block : count - done;
        uint32_t high = shift;
        for (uint64_t bits = index / block, c = 8; bits != 0; bits >>= 1, ++c)
            if (bits & 1u) high ^= plan.sobol_columns[c];
        const vec base(high);
        for (uint64_t k = 0; k < take; k += lanes) {
            vec v = base ^ vec::load_unaligned(table + in_block + k);
            if (owen) v = fast_owen(v, vec(plan.scramble));
            const uint64_t left = take - k;
            store<false>(out, done + k, v,
                         left < static_cast<uint64_t>(lanes) ? static_cast<uint32_t>(left) : lanes);
        }
        done += take;
    }
}

void fill_sequence(const sequence_plan& plan, uint64_t first, uint32_t* out, uint64_t count) {
    if (plan.kind == sequence_kind::sobol) return fill_sobol_dimension(plan, first, out, count);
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
    const radix_lanes radix(plan.radix);
    for (uint64_t done = 0; done < count;
         done += lanes, index += vec(static_cast<uint32_t>(lanes))) {
        vec v, low(0u);
        switch (plan.kind) {
        case sequence_kind::van_der_corput:
            v = reverse_bits(index, tag{}) ^ vec(plan.scramble);
            break;
        case sequence_kind::sobol2:
            v = sobol2(index) ^ vec(plan.scramble);
            break;
        case sequence_kind::hammersley_first:
        case sequence_kind::sobol: // handled by fill_sobol_dimension above
            v = ham_value;
            break;
        case sequence_kind::radical_inverse: {
            // Digits of the index, least significant first, then the exact floor from the
            // deepest digit up (digit_step).
            vec digit[32];
            vec n = index;
            for (uint32_t k = 0; k < plan.digits; ++k) {
                const vec q = divide(n, radix);
                digit[k] = n - q * radix.base;
                n = q;
            }
            vec f(plan.folded || plan.digit_tables ? plan.tail : 0u);
            low = vec(plan.tail_low);
            for (uint32_t k = plan.digits; k-- > 0;) {
                vec e = digit[k];
                if (plan.digit_tables) { // fold and randomization, tabulated per position
                    e = lookup(plan.digit_tables + uint64_t{k} * plan.radix.base, plan.radix.base,
                               e, tag{});
                } else if (plan.folded) {
                    e += vec(k % plan.radix.base);
                    e = xsimd::select(e >= radix.base, e - radix.base, e);
                }
                if (plan.low_words) {
                    // Long division of e 2^64 + f 2^32 + low by b: the high word's remainder
                    // (below b, so exact modulo 2^32) is the next step's digit.
                    const vec high = digit_step(e, f, radix);
                    low = digit_step(f - high * radix.base, low, radix);
                    f = high;
                } else {
                    f = digit_step(e, f, radix);
                }
            }
            v = f;
            break;
        }
        }
        const uint64_t left = count - done;
        const uint32_t stored =
            left < static_cast<uint64_t>(lanes) ? static_cast<uint32_t>(left) : lanes;
        store<false>(out, done, v, stored);
        if (plan.low_words) store<false>(plan.low_words, done, low, stored);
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

} // namespace strata::kernels::STRATA_KERNEL_NS

// SPDX-License-Identifier: MIT
// Batch evaluation of the 1D sequences through the dispatch registry.
#include "dispatch.hpp"
#include "divisor.hpp"
#include "reference/exact_fraction.hpp"
#include "reference/radical_inverse.hpp"
#include "reference/sobol.hpp"
#include "strata/convert.hpp"
#include "strata/sequences.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace strata {

namespace {

/// Whether indices first .. first + count - 1 are all below `limit`, without forming first + count
/// (which wraps for the last 64-bit index).
constexpr bool indices_below(uint64_t first, uint64_t count, uint64_t limit) {
    return count == 0 || (first < limit && count - 1 < limit - first);
}

/// Every dimension's values of indices 0 .. 255 (XORs of its first 8 columns), one row of
/// sobol_block_stride each: the last 64 entries are zeros that a partial block's last vector may
/// read.  1.25 MiB, built on first use (a function-local static: thread-safe), where building
/// the row per batch cost about a nanosecond per value of a 256-point batch.
constexpr uint64_t sobol_block_stride = kernels::sobol_block_entries + 64;
const uint32_t* sobol_blocks() {
    static const std::vector<uint32_t> blocks = [] {
        std::vector<uint32_t> t(sobol_dimensions * sobol_block_stride, 0u);
        for (uint32_t d = 0; d < sobol_dimensions; ++d) {
            uint32_t* row = t.data() + uint64_t{d} * sobol_block_stride;
            for (uint32_t k = 1; k < kernels::sobol_block_entries; ++k)
                row[k] = row[k & (k - 1)] ^ reference::sobol_matrices[d][__builtin_ctz(k)];
        }
        return t;
    }();
    return blocks.data();
}

/// Tables of a digit randomization this large or smaller are built for any batch; a larger one
/// only for a batch at least four times its size (each entry is one cycle-walking permutation).
constexpr uint64_t small_digit_tables = 4096;

/// The kernel plan, or false when the request needs the scalar reference.  `tables` holds the
/// plan's digit tables, if any.
bool make_plan(const sequence_spec& spec, uint64_t first, uint64_t count,
               kernels::sequence_plan& plan, std::vector<uint32_t>& tables, bool wide = false) {
    plan = {};
    plan.scramble = spec.scramble;
    switch (spec.kind) {
    case sequence_kind::van_der_corput:
        plan.kind = kernels::sequence_kind::van_der_corput;
        return true;
    case sequence_kind::sobol2:
        plan.kind = kernels::sequence_kind::sobol2;
        return true;
    case sequence_kind::hammersley_first:
        plan.kind = kernels::sequence_kind::hammersley_first;
        plan.total = spec.total;
        return spec.total < (uint64_t{1} << 32);
    case sequence_kind::sobol:
        // Full Owen scrambling (31 64-bit hashes per value) stays with the reference.
        if (spec.sobol_mode == sobol_scramble::owen) return false;
        plan.kind = kernels::sequence_kind::sobol;
        plan.sobol_columns = reference::sobol_matrices[spec.dimension];
        plan.sobol_block = sobol_blocks() + uint64_t{spec.dimension} * sobol_block_stride;
        plan.sobol_fast_owen = spec.sobol_mode == sobol_scramble::fast_owen ? 1 : 0;
        plan.scramble = spec.sobol_mode == sobol_scramble::none ? 0u : spec.sobol_seed;
        return true;
    case sequence_kind::radical_inverse:
        break;
    }
    const radical_inverse_spec& r = spec.radical;
    if (!indices_below(first, count, uint64_t{1} << 32)) return false;
    const bool randomized = r.scramble != digit_scramble::none;
    const uint32_t key = reference::digit_key(r);
    if (r.base == 2 && (r.fold == digit_fold::none || randomized) && !wide) {
        // Base 2 is van der Corput.  A fold or randomization maps each bit to itself or its
        // complement, so it is an XOR with the fraction of index 0; the bits past 32 (the same
        // for every index below 2^32) stay below the 32-bit floor unless all of them are ones,
        // which the check against the reference would catch.
        uint32_t mask = 0;
        for (uint32_t k = 0; k < 32; ++k)
            mask |= reference::fraction_digit(r, key, k, 0) << (31 - k);
        if (mask != reference::radical_inverse_fixed32(r, 0)) return false;
        plan.kind = kernels::sequence_kind::van_der_corput;
        plan.scramble = mask;
        return true;
    }
    // The kernel's digit steps need b^2 < 2^32; base 2 at 64 bits is fill_sequence_fixed64's.
    if (r.base >= 65536 || r.base == 2) return false;
    plan.kind = kernels::sequence_kind::radical_inverse;
    plan.radix = make_divisor(r.base);
    plan.folded = r.fold == digit_fold::zaremba ? 1 : 0;
    for (uint64_t n = 0xFFFFFFFFull; n != 0; n /= r.base)
        ++plan.digits;
    const uint32_t start = plan.digits, b = r.base;
    if (randomized) {
        // Digit k's fold and randomization as one table per position (Faure and Tezuka's
        // permutations are per position, so a batch shares them): lookups instead of a
        // cycle-walking permutation per digit of every value.
        const uint64_t entries = uint64_t{start} * b;
        if (entries > small_digit_tables && entries * 4 > count) return false;
        tables.assign(entries + 16, 0u); // 16 of padding: a vector lookup reads 16 entries
        for (uint32_t k = 0; k < start; ++k)
            for (uint32_t e = 0; e < b; ++e)
                tables[uint64_t{k} * b + e] = reference::fraction_digit(r, key, k, e);
        plan.digit_tables = tables.data();
    }
    if (plan.folded || randomized) {
        // The digits past the index (index digit 0 at every position k >= digits): an infinite
        // tail whose exact 32-bit floor the kernel starts from.
        auto tail_digit = [&r, key, start](uint32_t j) {
            return reference::fraction_digit(r, key, start + j, 0);
        };
        const auto tail = reference::fraction_floor(b, tail_digit, 0, true, wide ? 2 : 1);
        plan.tail = tail[0];
        plan.tail_low = wide ? tail[1] : 0u;
    }
    return true;
}

} // namespace

void fill_sequence_fixed32(const sequence_spec& spec, uint64_t first, std::span<uint32_t> out,
                           std::string_view isa) {
    const uint64_t count = out.size();
    // The last index is first + count - 1, which may be 2^64 - 1 itself.
    if (count > 0 && count - 1 > UINT64_MAX - first)
        throw std::invalid_argument("first + count - 1, the last index, must be at most 2^64 - 1");
    switch (spec.kind) {
    case sequence_kind::van_der_corput:
    case sequence_kind::sobol2:
        if (!indices_below(first, count, uint64_t{1} << 32))
            throw std::invalid_argument("32-bit van der Corput and Sobol' indices must be below "
                                        "2^32 (use the 64-bit scalar functions beyond)");
        break;
    case sequence_kind::hammersley_first:
        if (spec.total == 0 || !indices_below(first, count, spec.total))
            throw std::invalid_argument(
                "hammersley_first needs first + count <= total, total >= 1");
        break;
    case sequence_kind::radical_inverse:
        reference::check_spec(spec.radical);
        break;
    case sequence_kind::sobol:
        // The API boundary of sobol32 (dimension, index range, mode), checked once per batch.
        if (count > 0) (void)sobol32(first + count - 1, spec.dimension, spec.sobol_mode, 0);
        break;
    default:
        throw std::invalid_argument("sequence_spec.kind is not a sequence_kind");
    }
    const dispatch::implementation& impl = dispatch::select(isa);
    kernels::sequence_plan plan;
    std::vector<uint32_t> tables;
    if (impl.fill_sequence != nullptr && make_plan(spec, first, count, plan, tables)) {
        impl.fill_sequence(plan, first, out.data(), count);
        return;
    }
    for (uint64_t i = 0; i < count; ++i) {
        const uint64_t n = first + i;
        switch (spec.kind) {
        case sequence_kind::van_der_corput:
            out[i] = van_der_corput32(static_cast<uint32_t>(n), spec.scramble);
            break;
        case sequence_kind::sobol2:
            out[i] = sobol2_32(static_cast<uint32_t>(n), spec.scramble);
            break;
        case sequence_kind::radical_inverse:
            out[i] = reference::radical_inverse_fixed32(spec.radical, n);
            break;
        case sequence_kind::hammersley_first:
            out[i] = reference::hammersley_first_fixed32(n, spec.total);
            break;
        case sequence_kind::sobol: // checked once above
            out[i] =
                reference::sobol_scrambled(n, spec.dimension, spec.sobol_mode, spec.sobol_seed);
            break;
        }
    }
}

void fill_sequence_fixed64(const sequence_spec& spec, uint64_t first, std::span<uint64_t> out,
                           std::string_view isa) {
    const uint64_t count = out.size();
    if (count > 0 && count - 1 > UINT64_MAX - first)
        throw std::invalid_argument("first + count - 1, the last index, must be at most 2^64 - 1");
    if (spec.kind != sequence_kind::radical_inverse)
        throw std::invalid_argument("fill_sequence_fixed64 evaluates sequence_kind::"
                                    "radical_inverse only (the others have 32-bit batches)");
    const radical_inverse_spec& r = spec.radical;
    reference::check_spec(r);
    const dispatch::implementation& impl = dispatch::select(isa);
    if (impl.fill_sequence != nullptr && indices_below(first, count, uint64_t{1} << 32)) {
        if (r.base == 2) {
            // Below 2^32 the index has no digits past 32: the low word is index 0's, and the
            // high word the 32-bit batch (van der Corput and an XOR).
            const uint64_t zero = reference::radical_inverse_fixed64(r, 0);
            std::vector<uint32_t> high(count);
            fill_sequence_fixed32(spec, first, high, isa);
            for (uint64_t i = 0; i < count; ++i)
                out[i] = uint64_t{high[i]} << 32 | (zero & 0xFFFFFFFFu);
            return;
        }
        kernels::sequence_plan plan;
        std::vector<uint32_t> tables;
        if (make_plan(spec, first, count, plan, tables, true)) {
            // In pieces: the kernel writes high and low words apart, and they are joined here.
            constexpr uint64_t piece = 4096;
            std::vector<uint32_t> high(std::min(piece, count)), low(high.size());
            plan.low_words = low.data();
            for (uint64_t done = 0; done < count; done += piece) {
                const uint64_t n = std::min(piece, count - done);
                impl.fill_sequence(plan, first + done, high.data(), n);
                for (uint64_t i = 0; i < n; ++i)
                    out[done + i] = uint64_t{high[i]} << 32 | low[i];
            }
            return;
        }
    }
    for (uint64_t i = 0; i < count; ++i)
        out[i] = reference::radical_inverse_fixed64(r, first + i);
}

void to_unit_floats(std::span<const uint32_t> fractions, std::span<float> out,
                    std::string_view isa) {
    if (fractions.size() != out.size())
        throw std::invalid_argument("to_unit_floats: out holds " + std::to_string(out.size()) +
                                    " values for " + std::to_string(fractions.size()) +
                                    " fractions");
    const auto in = reinterpret_cast<uintptr_t>(fractions.data());
    const auto at = reinterpret_cast<uintptr_t>(out.data());
    const uintptr_t bytes = out.size_bytes();
    // Lane i of a vector is loaded before lane i is stored, so the same memory is safe; a shifted
    // overlap would read values already converted.
    if (in != at && bytes != 0 && in < at + bytes && at < in + bytes)
        throw std::invalid_argument("to_unit_floats: out overlaps the fractions other than in "
                                    "place");
    dispatch::select(isa).convert(fractions.data(), out.data(), out.size());
}

} // namespace strata

// SPDX-License-Identifier: MIT
#include "common/points.hpp"

#include "strata/strata.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>

namespace strata::apps {

namespace {

bool is_binary(std::string_view sequence) {
    return sequence == "vdc" || sequence == "sobol02";
}
bool is_hammersley(std::string_view sequence) {
    return sequence.rfind("hammersley", 0) == 0;
}

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : "|") + n;
    return out;
}

void require(bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument(message);
}

sobol_scramble sobol_scramble_of(std::string_view name) {
    return name == "xor"         ? sobol_scramble::xor_shift
           : name == "fast-owen" ? sobol_scramble::fast_owen
           : name == "owen"      ? sobol_scramble::owen
                                 : sobol_scramble::none;
}

/// What one coordinate needs: its batch spec and the exact scalar value of a row.
struct coordinate_plan {
    const points_request& request;
    radical_inverse_spec radical;
    bool binary, hammersley, scrambled;

    explicit coordinate_plan(const points_request& r)
        : request(r), binary(is_binary(r.sequence)), hammersley(is_hammersley(r.sequence)),
          scrambled(r.scramble == "xor") {
        radical.fold = r.sequence.find("zaremba") != std::string::npos ? digit_fold::zaremba
                                                                       : digit_fold::none;
        radical.scramble = r.scramble == "none"  ? digit_scramble::none
                           : r.scramble == "xor" ? digit_scramble::shift
                                                 : digit_scramble::permutation;
        radical.seed = r.seed;
    }

    /// The Hammersley set's N.
    uint64_t set_size() const {
        return request.total != 0 ? request.total : request.start + request.count;
    }

    sequence_spec batch(uint64_t j) const {
        sequence_spec spec;
        if (request.sequence == "sobol") {
            spec.kind = sequence_kind::sobol;
            spec.dimension = static_cast<uint32_t>(j);
            spec.sobol_mode = sobol_scramble_of(request.scramble);
            spec.sobol_seed = request.scramble_seed
                                  ? *request.scramble_seed
                                  : xor_scramble(request.seed, static_cast<uint32_t>(j));
        } else if (binary) {
            spec.kind = j == 0 ? sequence_kind::van_der_corput : sequence_kind::sobol2;
            spec.scramble = scrambled ? xor_scramble(request.seed, static_cast<uint32_t>(j)) : 0u;
        } else if (hammersley && j == 0) {
            spec.kind = sequence_kind::hammersley_first;
            spec.total = set_size();
        } else {
            spec.kind = sequence_kind::radical_inverse;
            spec.radical = radical;
            spec.radical.base = prime(static_cast<uint32_t>(hammersley ? j - 1 : j));
        }
        return spec;
    }

    /// Row `row`'s coordinate j by the exact scalar functions, as T (float or double).
    template <class T>
    T exact(uint64_t row, uint64_t j) const {
        constexpr bool single = std::is_same_v<T, float>;
        const uint64_t index = request.start + row;
        if (binary) {
            const uint32_t mask =
                scrambled ? xor_scramble(request.seed, static_cast<uint32_t>(j)) : 0u;
            const uint64_t v = j == 0 ? van_der_corput64(index, mask) : sobol2_64(index, mask);
            if constexpr (single)
                return to_unit_float(v);
            else
                return to_unit_double(v);
        }
        if (hammersley && j == 0) {
            if constexpr (single)
                return hammersley_first_float(index, set_size());
            else // i / N, correctly rounded: below 1 - 2^-40 < 1 for every N <= 2^40
                return static_cast<double>(index) / static_cast<double>(set_size());
        }
        radical_inverse_spec spec = radical;
        spec.base = prime(static_cast<uint32_t>(hammersley ? j - 1 : j));
        if constexpr (single)
            return radical_inverse_float(spec, index);
        else
            return radical_inverse_double(spec, index);
    }
};

/// Per-thread buffers of one chunk: a column's 32-bit fractions, and a block of columns of T.
struct chunk_scratch {
    std::vector<uint32_t> fractions;
    std::vector<uint64_t> wide; ///< A column's 64-bit fractions (radical inverses in double).
    /// Room for min(block_columns, dims) x rows values of T (float or double); grown, never
    /// cleared: every value is written before it is read, and zeroing megabytes a call cost
    /// more than the points themselves at small dims.
    std::unique_ptr<double[]> block;
    uint64_t block_size = 0;
};

/// The chunk scratch of the process, kept from call to call: fresh buffers (a few MiB for a
/// 16-column block) were faulted in and cleared by the kernel on every call, a cost of the order
/// of the points'.  A pool rather than thread_local storage, because callers come and go (the
/// Python binding runs each call on a thread of its own).  It holds at most as many scratches
/// as chunks ever ran at once.
class scratch_lease {
  public:
    scratch_lease() {
        const std::lock_guard lock(mutex());
        auto& free = pool();
        if (free.empty()) {
            scratch_ = std::make_unique<chunk_scratch>();
        } else {
            scratch_ = std::move(free.back());
            free.pop_back();
        }
    }
    ~scratch_lease() {
        const std::lock_guard lock(mutex());
        pool().push_back(std::move(scratch_));
    }
    scratch_lease(const scratch_lease&) = delete;
    scratch_lease& operator=(const scratch_lease&) = delete;
    chunk_scratch& operator*() const { return *scratch_; }

  private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static std::vector<std::unique_ptr<chunk_scratch>>& pool() {
        static std::vector<std::unique_ptr<chunk_scratch>> free;
        return free;
    }
    std::unique_ptr<chunk_scratch> scratch_;
};

/// Columns are computed contiguously, block_columns at a time, and each block is then written
/// row by row (block_columns consecutive values: one or two cache lines per row).  Writing each
/// column straight into the (rows, dims) array instead strides by dims values per store, which
/// past a few dimensions is a cache-line (and, at d = 1024, a page) per value.
constexpr uint64_t block_columns = 16;

/// Column j of rows [row0, row0 + n) into column[0, n): the batch path's fractions converted, or
/// the exact scalar functions where the batch path has no bits (past 32-bit indices, and below
/// 2^-8 in float32).
template <class T>
void fill_column(const coordinate_plan& plan, uint64_t j, uint64_t row0, uint64_t n, T* column,
                 std::vector<uint32_t>& fractions, std::vector<uint64_t>& wide) {
    constexpr bool single = std::is_same_v<T, float>;
    const points_request& request = plan.request;
    const sequence_spec spec = plan.batch(j);
    const bool hammersley_column = spec.kind == sequence_kind::hammersley_first;
    const uint64_t index = request.start + row0;
    constexpr uint64_t batch_end = uint64_t{1} << 32; // the batch path's 32-bit indices
    // sobol's batch takes indices up to 2^52 (checked), and its 32-bit value is its definition:
    // no small value needs the exact path.
    const bool sobol = spec.kind == sequence_kind::sobol;
    const bool batch = hammersley_column || sobol || (index < batch_end && n <= batch_end - index);
    if constexpr (!single) {
        if (spec.kind == sequence_kind::radical_inverse) {
            // A double needs 53 bits: the 64-bit batch, whose truncation to 53 significant
            // bits is the exact value's wherever it has them (F >= 2^53); below that, the
            // exact function.
            wide.resize(n);
            fill_sequence_fixed64(spec, index, wide);
            for (uint64_t r = 0; r < n; ++r)
                column[r] = wide[r] >> 53 != 0 ? to_unit_double(wide[r])
                                               : plan.template exact<T>(row0 + r, j);
            return;
        }
    }
    fractions.resize(n);
    if (batch) fill_sequence_fixed32(spec, index, fractions);
    // Where the 32-bit fractions are the value: one branch-free pass (vectorized by the compiler).
    if (batch && (sobol || (!single && plan.binary))) {
        if constexpr (single)
            to_unit_floats(fractions, std::span(column, n)); // the library's vector conversion
        else // u / 2^32 exactly; through a signed conversion, which SSE2 has for vectors
            for (uint64_t r = 0; r < n; ++r)
                column[r] = (static_cast<double>(static_cast<int32_t>(fractions[r] ^ 0x80000000u)) +
                             0x1p31) *
                            0x1p-32;
        return;
    }
    for (uint64_t r = 0; r < n; ++r) {
        if constexpr (single) {
            if (batch && fractions[r] >= (1u << 24)) {
                column[r] = to_unit_float(fractions[r]);
                continue;
            }
        }
        column[r] = plan.template exact<T>(row0 + r, j);
    }
}

/// One chunk of rows [row0, row0 + n) into out (its first row).
template <class T>
void fill_chunk(const coordinate_plan& plan, uint64_t row0, uint64_t n, T* out,
                chunk_scratch& scratch, const std::stop_token& stop) {
    const uint64_t dims = plan.request.dims;
    const uint64_t needed = std::min(block_columns, dims) * n;
    if (scratch.block_size < needed) {
        scratch.block.reset(new double[needed]);
        scratch.block_size = needed;
    }
    T* block = reinterpret_cast<T*>(scratch.block.get());
    for (uint64_t j0 = 0; j0 < dims; j0 += block_columns) {
        const uint64_t width = std::min(block_columns, dims - j0);
        for (uint64_t k = 0; k < width; ++k) {
            if (stop.stop_requested()) return; // a column is at most 2^15 values: milliseconds
            fill_column(plan, j0 + k, row0, n, block + k * n, scratch.fractions, scratch.wide);
        }
        for (uint64_t r = 0; r < n; ++r) {
            T* row = out + r * dims + j0;
            for (uint64_t k = 0; k < width; ++k)
                row[k] = block[k * n + r];
        }
    }
}

template <class T>
void fill(const points_request& request, uint64_t first, uint64_t rows, T* out,
          const std::stop_token& stop) {
    const coordinate_plan plan(request);
    const uint64_t dims = request.dims;
    // About 2^18 values a chunk (at most 2^15 rows): a chunk's rows stay in the core's cache
    // while its column blocks are written into them, and calls of the batch path stay long.
    const uint64_t chunk_rows =
        std::clamp<uint64_t>((uint64_t{1} << 18) / dims, 64, uint64_t{1} << 15);
    const uint64_t chunks = (rows + chunk_rows - 1) / chunk_rows;
    // Chunks in parallel (the output's pages are touched by the threads that fill them).
    tbb::parallel_for(uint64_t{0}, chunks, [&](uint64_t c) {
        const uint64_t done = c * chunk_rows, n = std::min(chunk_rows, rows - done);
        if (stop.stop_requested()) return;
        const scratch_lease scratch;
        fill_chunk(plan, first + done, n, out + done * dims, *scratch, stop);
    });
}

} // namespace

const std::vector<std::string>& point_sequences() {
    static const std::vector<std::string> names = {
        "vdc", "sobol02", "sobol", "halton", "hammersley", "halton-zaremba", "hammersley-zaremba"};
    return names;
}

std::vector<std::string> point_scrambles(std::string_view sequence) {
    if (sequence == "sobol") return {"none", "xor", "fast-owen", "owen"};
    if (is_binary(sequence)) return {"none", "xor"};
    return {"none", "xor", "digit-permutation"};
}

void check_points(const points_request& r, std::string_view prefix) {
    const std::string p(prefix);
    const auto& sequences = point_sequences();
    require(std::find(sequences.begin(), sequences.end(), r.sequence) != sequences.end(),
            p + "sequence must be one of " + join(sequences) + ", got '" +
                r.sequence.substr(0, 100) + "'");
    require(r.count >= 1 && r.count <= (uint64_t{1} << 40),
            p + "count must be in [1, 2^40], got " + std::to_string(r.count));
    require(r.start <= UINT64_MAX - (r.count - 1),
            p + "start + count must stay below 2^64, got start " + std::to_string(r.start));
    const auto scrambles = point_scrambles(r.sequence);
    require(std::find(scrambles.begin(), scrambles.end(), r.scramble) != scrambles.end(),
            p + "scramble must be one of " + join(scrambles) + " for sequence " + r.sequence +
                ", got '" + r.scramble.substr(0, 100) + "'");
    const bool sobol = r.sequence == "sobol";
    const uint64_t fixed = r.sequence == "vdc" ? 1 : 2;
    if (is_binary(r.sequence))
        require(r.dims == fixed, p + "dims must be " + std::to_string(fixed) + " for sequence " +
                                     r.sequence + ", got " + std::to_string(r.dims));
    else {
        const uint64_t most =
            sobol ? sobol_dimensions : prime_count() + (is_hammersley(r.sequence) ? 1 : 0);
        require(r.dims >= 1 && r.dims <= most, p + "dims must be in [1, " + std::to_string(most) +
                                                   "] for sequence " + r.sequence + ", got " +
                                                   std::to_string(r.dims));
    }
    require(!r.scramble_seed || sobol, p + "scramble-seed is for sequence sobol");
    if (r.total != 0) {
        require(is_hammersley(r.sequence),
                p + "total is for the hammersley sequences, got sequence " + r.sequence);
        require(
            r.total <= (uint64_t{1} << 40) && r.count <= r.total && r.start <= r.total - r.count,
            p + "total must be in [start + count, 2^40], got " + std::to_string(r.total) +
                " for start " + std::to_string(r.start) + " and count " + std::to_string(r.count));
    }
    if (is_hammersley(r.sequence))
        require(r.start <= (uint64_t{1} << 40) - r.count,
                p + "start + count must be at most 2^40 for sequence " + r.sequence);
    if (sobol)
        require(r.start < sobol_index_limit && r.count <= sobol_index_limit - r.start,
                p +
                    "start + count must be at most 2^52 for sequence sobol (its generator "
                    "matrices have 52 columns), got start " +
                    std::to_string(r.start));
}

void fill_points(const points_request& request, uint64_t first, uint64_t rows, float* out,
                 std::stop_token stop) {
    fill(request, first, rows, out, stop);
}

void fill_points(const points_request& request, uint64_t first, uint64_t rows, double* out,
                 std::stop_token stop) {
    fill(request, first, rows, out, stop);
}

} // namespace strata::apps

// SPDX-License-Identifier: MIT
// float32 .npy output: the header, and a .npy file under construction through the applications'
// one file-creation helper (apps/common/staged_file.hpp), so that it appears only complete.
#pragma once

#include "common/staged_file.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace strata::cli {

/// The NPY v1.0 header for a C-order little-endian float32 array of `shape`, padded so that the
/// data starts on a 64-byte boundary.
std::string npy_header(const std::vector<uint64_t>& shape);

/// What a sidecar certifies of its .npy: the data after the header, and the whole file.
struct file_checksum {
    uint64_t data_bytes = 0; ///< Bytes after the header.
    uint32_t data_crc = 0;   ///< Their zlib CRC-32 (the one of PNG and gzip).
    uint64_t file_bytes = 0; ///< Bytes of the whole file, header included.
    uint32_t file_crc = 0;   ///< The CRC-32 of the whole file.
};

/// A float32 .npy file being written: header first, then values at any element offset, from any
/// thread.  Published by apps::publish (with its sidecar) through file().
class npy_output {
  public:
    /// Stage `path` sized for `shape`.  @throws std::runtime_error with the OS reason.
    npy_output(const std::string& path, const std::vector<uint64_t>& shape);

    /// Write `count` floats at element offset `element` of the array (thread-safe: pwrite).
    void write(uint64_t element, const float* values, uint64_t count);

    /// The CRC-32s of the data and of the whole file, computed by reading the written file back:
    /// what reached the file, not what was meant to.  After the last write().
    /// @throws std::runtime_error if the header read back is not the one written (something
    ///         else wrote into the file).
    file_checksum checksum() const;

    /// The staged file, for publish().
    apps::staged_file& file() noexcept { return file_; }

  private:
    apps::staged_file file_;
    std::string header_;
    uint64_t data_bytes_ = 0;
};

/// The rays of a (n, 2) integer .npy: column 0 the flat pixel index, column 1 the sample index.
struct ray_columns {
    std::vector<uint32_t> pixels, samples;
};

/// Read a C-order little-endian (n, 2) array of int32, uint32, int64 or uint64 (NPY 1.0 to 3.0),
/// 1 <= n <= max_rows, every value in [0, 2^32).  The file is recorded as an input (so no output
/// of the run may replace it).  @throws std::runtime_error naming `option`, the file and what is
/// wrong (not an .npy, another dtype or shape, a value out of range and its row, a short file).
ray_columns read_rays_npy(const std::string& path, uint64_t max_rows, std::string_view option);

/// The CRC-32 as the sidecar writes it: eight lower-case hex digits.
std::string crc_hex(uint32_t crc);

/// The sidecar's description of its .npy: dtype float32, the shape, the sizes and CRC-32s.
template <class Json>
void describe_npy(Json& sidecar, const std::vector<uint64_t>& shape, const file_checksum& sum) {
    sidecar["dtype"] = "float32";
    sidecar["shape"] = shape;
    sidecar["data_bytes"] = sum.data_bytes;
    sidecar["data_crc32"] = crc_hex(sum.data_crc);
    sidecar["file_bytes"] = sum.file_bytes;
    sidecar["file_crc32"] = crc_hex(sum.file_crc);
}

/// CRC-32 (zlib) of `size` bytes continuing `crc` (start with 0).
uint32_t crc32_of(uint32_t crc, const void* data, uint64_t size);

/// The CRC-32 of A followed by B from their CRC-32s and B's length (zlib's crc32_combine).
uint32_t crc32_after(uint32_t crc_a, uint32_t crc_b, uint64_t bytes_b);

} // namespace strata::cli

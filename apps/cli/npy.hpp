// SPDX-License-Identifier: MIT
// float32 .npy output: the header, and a .npy file under construction through the applications'
// one file-creation helper (apps/common/staged_file.hpp), so that it appears only complete.
#pragma once

#include "common/staged_file.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace strata::cli {

/// The NPY v1.0 header for a C-order little-endian float32 array of `shape`, padded so that the
/// data starts on a 64-byte boundary.
std::string npy_header(const std::vector<uint64_t>& shape);

/// A float32 .npy file being written: header first, then values at any element offset, from any
/// thread.  Published by apps::publish (with its sidecar) through file().
class npy_output {
  public:
    /// Stage `path` sized for `shape`.  @throws std::runtime_error with the OS reason.
    npy_output(const std::string& path, const std::vector<uint64_t>& shape);

    /// Write `count` floats at element offset `element` of the array (thread-safe: pwrite).
    void write(uint64_t element, const float* values, uint64_t count);

    /// Data bytes and their zlib CRC-32 (the one of PNG and gzip), computed by reading the
    /// written file back: what reached the file, not what was meant to.  After the last write().
    std::pair<uint64_t, uint32_t> checksum() const;

    /// The staged file, for publish().
    apps::staged_file& file() noexcept { return file_; }

  private:
    apps::staged_file file_;
    uint64_t data_offset_ = 0, data_bytes_ = 0;
};

/// CRC-32 (zlib) of `size` bytes continuing `crc` (start with 0).
uint32_t crc32_of(uint32_t crc, const void* data, uint64_t size);

/// The CRC-32 as the sidecar writes it: eight lower-case hex digits.
std::string crc_hex(uint32_t crc);

} // namespace strata::cli

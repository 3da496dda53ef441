// SPDX-License-Identifier: MIT
// Writing float32 .npy files atomically: everything goes to temporary names that are renamed into
// place only when complete, so a failed or interrupted run leaves no output and no sidecar.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace strata::cli {

/// The NPY v1.0 header for a C-order little-endian float32 array of `shape`, padded so that the
/// data starts on a 64-byte boundary.
std::string npy_header(const std::vector<uint64_t>& shape);

/// A .npy file and its JSON sidecar under construction.
class atomic_output {
  public:
    /// Create `<npy_path>.tmp-<pid>` sized for `shape` and write its header.
    /// @throws std::runtime_error with the OS reason when the file cannot be created.
    atomic_output(std::string npy_path, std::string json_path, const std::vector<uint64_t>& shape);
    ~atomic_output(); ///< Removes the temporaries unless commit() succeeded.
    atomic_output(const atomic_output&) = delete;
    atomic_output& operator=(const atomic_output&) = delete;

    /// Write `count` floats at element offset `element` of the array (thread-safe: pwrite).
    void write(uint64_t element, const float* values, uint64_t count);

    /// The sidecar fields that let a reader tell a complete file: "data_bytes" and "data_crc32",
    /// the CRC-32 (zlib's, the one of PNG and gzip) of every byte after the .npy header, computed
    /// by reading the written file back.  Call after the last write().
    std::string checksum_fields() const;

    /// Flush, write the sidecar text, and rename both into place.
    void commit(const std::string& sidecar_json);

  private:
    std::string npy_path_, json_path_, npy_tmp_, json_tmp_;
    int fd_ = -1;
    uint64_t data_offset_ = 0;
    uint64_t data_bytes_ = 0;
    bool committed_ = false;
};

/// The sidecar's checksum fields for `bytes` data bytes with zlib CRC-32 `crc` (two JSON members,
/// indented, no trailing comma).
std::string checksum_json(uint64_t bytes, uint32_t crc);

/// Write `text` to `path` through a temporary name beside it, flushed to disk and renamed, so the
/// final name never holds a partial file.
/// @throws std::runtime_error with the OS reason.
void write_text_atomically(const std::string& path, const std::string& text);

/// Remove the temporaries of any live atomic_output on SIGINT/SIGTERM, then exit 128 + signal.
void install_interrupt_cleanup();

/// Bytes free for unprivileged writes on the filesystem holding `path`'s directory, if known.
bool free_bytes_near(const std::string& path, uint64_t& bytes);

} // namespace strata::cli

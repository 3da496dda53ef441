// SPDX-License-Identifier: MIT
#include "npy.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/statvfs.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <vector>

namespace strata::cli {

namespace {

// Paths the signal handler must remove; plain arrays because a handler may not allocate.
constexpr size_t max_path = 4096;
char pending_npy[max_path];
char pending_json[max_path];
volatile sig_atomic_t pending = 0;

void on_interrupt(int signal_number) {
    if (pending) {
        unlink(pending_npy);
        unlink(pending_json);
    }
    _exit(128 + signal_number);
}

std::string os_error(const std::string& what, const std::string& path) {
    return what + " '" + path + "': " + std::strerror(errno);
}

std::string directory_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

} // namespace

std::string npy_header(const std::vector<uint64_t>& shape) {
    std::string dims;
    for (size_t i = 0; i < shape.size(); ++i)
        dims += (i ? ", " : "") + std::to_string(shape[i]);
    if (shape.size() == 1) dims += ","; // a one-element tuple
    std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dims + "), }";
    const size_t preamble = 10; // magic (6) + version (2) + header length (2)
    size_t total = preamble + dict.size() + 1;
    dict.append((64 - total % 64) % 64, ' ');
    dict += '\n';
    std::string header("\x93NUMPY\x01\x00", 8);
    header += static_cast<char>(dict.size() & 0xff);
    header += static_cast<char>((dict.size() >> 8) & 0xff);
    return header + dict;
}

atomic_output::atomic_output(std::string npy_path, std::string json_path,
                             const std::vector<uint64_t>& shape)
    : npy_path_(std::move(npy_path)), json_path_(std::move(json_path)) {
    const std::string suffix = ".tmp-" + std::to_string(getpid());
    npy_tmp_ = npy_path_ + suffix;
    json_tmp_ = json_path_ + suffix;
    if (npy_tmp_.size() >= max_path || json_tmp_.size() >= max_path)
        throw std::runtime_error("output path is too long");
    std::memcpy(pending_npy, npy_tmp_.c_str(), npy_tmp_.size() + 1);
    std::memcpy(pending_json, json_tmp_.c_str(), json_tmp_.size() + 1);
    fd_ = open(npy_tmp_.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(os_error("cannot create", npy_tmp_));
    pending = 1;
    const std::string header = npy_header(shape);
    data_offset_ = header.size();
    uint64_t elements = 1;
    for (uint64_t d : shape)
        elements *= d;
    data_bytes_ = elements * sizeof(float);
    if (pwrite(fd_, header.data(), header.size(), 0) != static_cast<ssize_t>(header.size()) ||
        ftruncate(fd_, static_cast<off_t>(data_offset_ + elements * sizeof(float))) != 0)
        throw std::runtime_error(os_error("cannot write", npy_tmp_));
}

atomic_output::~atomic_output() {
    if (fd_ >= 0) close(fd_);
    if (!committed_) {
        pending = 0;
        unlink(npy_tmp_.c_str());
        unlink(json_tmp_.c_str());
    }
}

void atomic_output::write(uint64_t element, const float* values, uint64_t count) {
    const char* bytes = reinterpret_cast<const char*>(values);
    uint64_t left = count * sizeof(float);
    auto offset = static_cast<off_t>(data_offset_ + element * sizeof(float));
    while (left > 0) {
        const ssize_t n = pwrite(fd_, bytes, left, offset);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error(os_error("cannot write", npy_tmp_));
        bytes += n;
        left -= static_cast<uint64_t>(n);
        offset += n;
    }
}

std::string atomic_output::checksum_fields() const {
    uLong crc = crc32(0L, Z_NULL, 0);
    std::vector<unsigned char> chunk(std::size_t{1} << 20);
    for (uint64_t done = 0; done < data_bytes_;) {
        const auto want = static_cast<size_t>(std::min<uint64_t>(chunk.size(), data_bytes_ - done));
        const ssize_t n = pread(fd_, chunk.data(), want, static_cast<off_t>(data_offset_ + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error(os_error("cannot read back", npy_tmp_));
        crc = crc32(crc, chunk.data(), static_cast<uInt>(n));
        done += static_cast<uint64_t>(n);
    }
    return checksum_json(data_bytes_, static_cast<uint32_t>(crc));
}

std::string checksum_json(uint64_t bytes, uint32_t crc) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
    return "  \"data_bytes\": " + std::to_string(bytes) + ",\n  \"data_crc32\": \"" + hex + "\"";
}

void atomic_output::commit(const std::string& sidecar_json) {
    if (fsync(fd_) != 0 || close(fd_) != 0) {
        fd_ = -1;
        throw std::runtime_error(os_error("cannot flush", npy_tmp_));
    }
    fd_ = -1;
    FILE* json = std::fopen(json_tmp_.c_str(), "w");
    if (json == nullptr) throw std::runtime_error(os_error("cannot create", json_tmp_));
    const bool ok =
        std::fwrite(sidecar_json.data(), 1, sidecar_json.size(), json) == sidecar_json.size();
    if (std::fclose(json) != 0 || !ok)
        throw std::runtime_error(os_error("cannot write", json_tmp_));
    if (std::rename(npy_tmp_.c_str(), npy_path_.c_str()) != 0)
        throw std::runtime_error(os_error("cannot rename into", npy_path_));
    if (std::rename(json_tmp_.c_str(), json_path_.c_str()) != 0) {
        const std::string message = os_error("cannot rename into", json_path_);
        unlink(npy_path_.c_str()); // no output without its sidecar
        throw std::runtime_error(message);
    }
    committed_ = true;
    pending = 0;
}

void write_text_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp-" + std::to_string(getpid());
    const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(os_error("cannot create", tmp));
    size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n <= 0) {
            const std::string message = os_error("cannot write", tmp);
            close(fd);
            unlink(tmp.c_str());
            throw std::runtime_error(message);
        }
        written += static_cast<size_t>(n);
    }
    const bool synced = fsync(fd) == 0;
    const bool closed = close(fd) == 0;
    if (!synced || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string message = os_error("cannot write", path);
        unlink(tmp.c_str());
        throw std::runtime_error(message);
    }
}

void install_interrupt_cleanup() {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGHUP, &action, nullptr);
}

bool free_bytes_near(const std::string& path, uint64_t& bytes) {
    struct statvfs fs {};
    if (statvfs(directory_of(path).c_str(), &fs) != 0) return false;
    bytes = static_cast<uint64_t>(fs.f_bavail) * fs.f_frsize;
    return true;
}

} // namespace strata::cli

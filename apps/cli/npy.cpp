// SPDX-License-Identifier: MIT
#include "npy.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>

namespace strata::cli {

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

npy_output::npy_output(const std::string& path, const std::vector<uint64_t>& shape) : file_(path) {
    const std::string header = npy_header(shape);
    data_offset_ = header.size();
    uint64_t elements = 1;
    for (uint64_t d : shape)
        elements *= d;
    data_bytes_ = elements * sizeof(float);
    file_.write(header.data(), header.size());
    file_.resize(data_offset_ + data_bytes_);
}

void npy_output::write(uint64_t element, const float* values, uint64_t count) {
    file_.write_at(data_offset_ + element * sizeof(float), values, count * sizeof(float));
}

uint32_t crc32_of(uint32_t crc, const void* data, uint64_t size) {
    const auto* p = static_cast<const Bytef*>(data);
    uLong c = crc;
    while (size > 0) { // zlib takes 32-bit lengths
        const auto n = static_cast<uInt>(std::min<uint64_t>(size, uint64_t{1} << 30));
        c = crc32(c, p, n);
        p += n;
        size -= n;
    }
    return static_cast<uint32_t>(c);
}

std::pair<uint64_t, uint32_t> npy_output::checksum() const {
    uint32_t crc = 0;
    std::vector<unsigned char> chunk(std::size_t{1} << 20);
    for (uint64_t done = 0; done < data_bytes_;) {
        const uint64_t want = std::min<uint64_t>(chunk.size(), data_bytes_ - done);
        file_.read_at(data_offset_ + done, chunk.data(), want);
        crc = crc32_of(crc, chunk.data(), want);
        done += want;
    }
    return {data_bytes_, crc};
}

std::string crc_hex(uint32_t crc) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
    return hex;
}

} // namespace strata::cli

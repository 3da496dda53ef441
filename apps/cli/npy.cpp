// SPDX-License-Identifier: MIT
#include "npy.hpp"

#include "common/json_text.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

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

npy_output::npy_output(const std::string& path, const std::vector<uint64_t>& shape)
    : file_(path), header_(npy_header(shape)) {
    // The callers bound the shape (2^62 bytes); checked again here, where the product is formed.
    unsigned __int128 elements = 1;
    for (uint64_t d : shape)
        elements =
            std::min<unsigned __int128>(elements * d, static_cast<unsigned __int128>(1) << 64);
    if (elements * sizeof(float) + header_.size() > (static_cast<unsigned __int128>(1) << 62))
        throw std::invalid_argument("an .npy of more than 2^62 bytes is beyond 64-bit offsets");
    data_bytes_ = static_cast<uint64_t>(elements) * sizeof(float);
    file_.write(header_.data(), header_.size());
    file_.resize(header_.size() + data_bytes_);
}

void npy_output::write(uint64_t element, const float* values, uint64_t count) {
    file_.write_at(header_.size() + element * sizeof(float), values, count * sizeof(float));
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

uint32_t crc32_after(uint32_t crc_a, uint32_t crc_b, uint64_t bytes_b) {
    return static_cast<uint32_t>(crc32_combine64(crc_a, crc_b, static_cast<z_off64_t>(bytes_b)));
}

file_checksum npy_output::checksum() const {
    std::string header(header_.size(), '\0');
    file_.read_at(0, header.data(), header.size());
    if (header != header_)
        throw std::runtime_error("the header of '" +
                                 apps::clip_for_message(file_.final_path(), 300) +
                                 "' changed while it was written: something else wrote into it");
    file_checksum sum;
    std::vector<unsigned char> chunk(std::size_t{1} << 20);
    for (uint64_t done = 0; done < data_bytes_;) {
        const uint64_t want = std::min<uint64_t>(chunk.size(), data_bytes_ - done);
        file_.read_at(header_.size() + done, chunk.data(), want);
        sum.data_crc = crc32_of(sum.data_crc, chunk.data(), want);
        done += want;
    }
    sum.data_bytes = data_bytes_;
    sum.file_bytes = header_.size() + data_bytes_;
    sum.file_crc =
        crc32_after(crc32_of(0, header.data(), header.size()), sum.data_crc, data_bytes_);
    return sum;
}

std::string crc_hex(uint32_t crc) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
    return hex;
}

} // namespace strata::cli

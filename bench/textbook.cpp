// SPDX-License-Identifier: MIT
#include "textbook.hpp"

#include <algorithm>
#include <cmath>

namespace strata::textbook {

bool has_textbook_form(sampler_kind kind) noexcept {
    switch (kind) {
    case sampler_kind::random:
    case sampler_kind::stratified:
    case sampler_kind::lhs:
    case sampler_kind::zero_two:
    case sampler_kind::halton:
    case sampler_kind::hammersley:
    case sampler_kind::halton_zaremba:
    case sampler_kind::hammersley_zaremba:
        return true;
    default:
        return false;
    }
}

namespace {

uint32_t van_der_corput(uint32_t n, uint32_t scramble) {
    n = (n << 16) | (n >> 16);
    n = ((n & 0x00ff00ff) << 8) | ((n & 0xff00ff00) >> 8);
    n = ((n & 0x0f0f0f0f) << 4) | ((n & 0xf0f0f0f0) >> 4);
    n = ((n & 0x33333333) << 2) | ((n & 0xcccccccc) >> 2);
    n = ((n & 0x55555555) << 1) | ((n & 0xaaaaaaaa) >> 1);
    return n ^ scramble;
}

uint32_t sobol2(uint32_t n, uint32_t scramble) {
    for (uint32_t v = 1u << 31; n != 0; n >>= 1, v ^= v >> 1)
        if (n & 1) scramble ^= v;
    return scramble;
}

float to_float(uint32_t v) {
    return std::min(v * 0x1p-32f, 0x1.fffffep-1f);
}

double radical_inverse(uint64_t n, uint32_t base) {
    double value = 0, inv_base = 1.0 / base, inv_bi = inv_base;
    while (n > 0) {
        const uint64_t digit = n % base;
        value += digit * inv_bi;
        n /= base;
        inv_bi *= inv_base;
    }
    return value;
}

double folded_radical_inverse(uint64_t n, uint32_t base) {
    double value = 0, inv_base = 1.0 / base, inv_bi = inv_base;
    uint32_t mod_offset = 0;
    while (value + base * inv_bi != value) {
        const uint64_t digit = (n + mod_offset) % base;
        value += digit * inv_bi;
        n /= base;
        inv_bi *= inv_base;
        ++mod_offset;
    }
    return value;
}

uint32_t prime_at(uint32_t i) {
    static const std::vector<uint32_t> primes = [] {
        std::vector<uint32_t> p;
        for (uint32_t n = 2; p.size() < 4096; ++n) {
            bool is_prime = true;
            for (uint32_t q : p) {
                if (q * q > n) break;
                if (n % q == 0) is_prime = false;
            }
            if (is_prime) p.push_back(n);
        }
        return p;
    }();
    return primes[i];
}

} // namespace

pixel_sampler::pixel_sampler(sampler_kind kind, uint32_t spp, std::vector<uint32_t> arrays_1d,
                             std::vector<uint32_t> arrays_2d, uint32_t seed)
    : kind_(kind), spp_(spp), arrays_1d_(std::move(arrays_1d)), arrays_2d_(std::move(arrays_2d)),
      rng_(seed) {
    row_ = 5;
    for (uint32_t n : arrays_1d_)
        row_ += n;
    for (uint32_t n : arrays_2d_)
        row_ += 2 * n;
}

template <class T>
void pixel_sampler::shuffle(T* values, uint32_t count, uint32_t dims) {
    for (uint32_t i = 0; i < count; ++i) {
        const uint32_t other = i + rng_() % (count - i);
        for (uint32_t d = 0; d < dims; ++d)
            std::swap(values[dims * i + d], values[dims * other + d]);
    }
}

void pixel_sampler::stratified_1d(float* out, uint32_t n) {
    for (uint32_t i = 0; i < n; ++i)
        out[i] = std::min((i + uniform()) / n, 0x1.fffffep-1f);
}

void pixel_sampler::stratified_2d(float* out, uint32_t nx, uint32_t ny) {
    for (uint32_t y = 0; y < ny; ++y)
        for (uint32_t x = 0; x < nx; ++x) {
            *out++ = std::min((x + uniform()) / nx, 0x1.fffffep-1f);
            *out++ = std::min((y + uniform()) / ny, 0x1.fffffep-1f);
        }
}

void pixel_sampler::latin_hypercube(float* out, uint32_t n, uint32_t dims) {
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t d = 0; d < dims; ++d)
            out[dims * i + d] = std::min((i + uniform()) / n, 0x1.fffffep-1f);
    for (uint32_t d = 0; d < dims; ++d)
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t other = i + rng_() % (n - i);
            std::swap(out[dims * i + d], out[dims * other + d]);
        }
}

void pixel_sampler::zero_two_1d(float* out, uint32_t n_per, uint32_t spp) {
    const uint32_t scramble = rng_();
    for (uint32_t i = 0; i < n_per * spp; ++i)
        out[i] = to_float(van_der_corput(i, scramble));
    for (uint32_t i = 0; i < spp; ++i)
        shuffle(out + i * n_per, n_per, 1);
    shuffle(out, spp, n_per);
}

void pixel_sampler::zero_two_2d(float* out, uint32_t n_per, uint32_t spp) {
    const uint32_t sx = rng_(), sy = rng_();
    for (uint32_t i = 0; i < n_per * spp; ++i) {
        out[2 * i] = to_float(van_der_corput(i, sx));
        out[2 * i + 1] = to_float(sobol2(i, sy));
    }
    for (uint32_t i = 0; i < spp; ++i)
        shuffle(out + 2 * i * n_per, n_per, 2);
    shuffle(out, spp, 2 * n_per);
}

void pixel_sampler::pixel(uint32_t index_offset, float* out) {
    const uint32_t n = spp_;
    scratch_.resize(static_cast<size_t>(n) * 2 * 64 + 1); // up to arrays of 64 per sample
    float* s = scratch_.data();
    auto put = [&](uint32_t sample, uint32_t column, float v) { out[sample * row_ + column] = v; };
    switch (kind_) {
    case sampler_kind::random:
        for (uint32_t i = 0; i < n * row_; ++i)
            out[i] = uniform();
        return;
    case sampler_kind::zero_two:
        zero_two_2d(s, 1, n); // image
        for (uint32_t i = 0; i < n; ++i)
            put(i, 0, s[2 * i]), put(i, 1, s[2 * i + 1]);
        zero_two_2d(s, 1, n); // lens
        for (uint32_t i = 0; i < n; ++i)
            put(i, 2, s[2 * i]), put(i, 3, s[2 * i + 1]);
        zero_two_1d(s, 1, n); // time
        for (uint32_t i = 0; i < n; ++i)
            put(i, 4, s[i]);
        break;
    case sampler_kind::stratified:
    case sampler_kind::lhs: {
        if (kind_ == sampler_kind::lhs) {
            latin_hypercube(s, n, 5);
            for (uint32_t i = 0; i < n; ++i)
                for (uint32_t d = 0; d < 5; ++d)
                    put(i, d, s[5 * i + d]);
            break;
        }
        uint32_t ny = 1;
        for (uint32_t d = 1; d * d <= n; ++d)
            if (n % d == 0) ny = d;
        const uint32_t nx = n / ny;
        stratified_2d(s, nx, ny);
        for (uint32_t i = 0; i < n; ++i)
            put(i, 0, s[2 * i]), put(i, 1, s[2 * i + 1]);
        stratified_2d(s, nx, ny);
        shuffle(s, n, 2);
        for (uint32_t i = 0; i < n; ++i)
            put(i, 2, s[2 * i]), put(i, 3, s[2 * i + 1]);
        stratified_1d(s, n);
        shuffle(s, n, 1);
        for (uint32_t i = 0; i < n; ++i)
            put(i, 4, s[i]);
        break;
    }
    default: { // the Halton family, one radical inverse per value
        const bool hammersley =
            kind_ == sampler_kind::hammersley || kind_ == sampler_kind::hammersley_zaremba;
        const bool folded =
            kind_ == sampler_kind::halton_zaremba || kind_ == sampler_kind::hammersley_zaremba;
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t d = 0; d < row_; ++d) {
                double v;
                if (hammersley && d == 0)
                    v = static_cast<double>(i) / n;
                else {
                    const uint32_t base = prime_at(hammersley ? d - 1 : d);
                    v = folded ? folded_radical_inverse(index_offset + i, base)
                               : radical_inverse(index_offset + i, base);
                }
                put(i, d, std::min(static_cast<float>(v), 0x1.fffffep-1f));
            }
        return;
    }
    }
    // Integrator arrays, as pbrt-v2's samplers draw them.
    uint32_t column = 5;
    // zero-two: a * spp scrambled points per pixel, shuffled within and across blocks; the
    // others: an independent Latin hypercube per sample.
    scratch_.resize(static_cast<size_t>(n) * 2 * 64 + 1);
    s = scratch_.data();
    for (uint32_t a : arrays_1d_) {
        if (kind_ == sampler_kind::zero_two) zero_two_1d(s, a, n);
        for (uint32_t i = 0; i < n; ++i) {
            if (kind_ != sampler_kind::zero_two) latin_hypercube(s + i * a, a, 1);
            for (uint32_t k = 0; k < a; ++k)
                put(i, column + k, s[i * a + k]);
        }
        column += a;
    }
    for (uint32_t a : arrays_2d_) {
        if (kind_ == sampler_kind::zero_two) zero_two_2d(s, a, n);
        for (uint32_t i = 0; i < n; ++i) {
            if (kind_ != sampler_kind::zero_two) latin_hypercube(s + 2 * i * a, a, 2);
            for (uint32_t k = 0; k < 2 * a; ++k)
                put(i, column + k, s[2 * i * a + k]);
        }
        column += 2 * a;
    }
}

} // namespace strata::textbook

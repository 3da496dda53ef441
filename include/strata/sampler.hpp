// SPDX-License-Identifier: MIT
/// @file sampler.hpp
/// Pixel samplers, what a scene asks of them, and the column layout that results.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// The pixel samplers.  Each value they produce is a pure function of
/// (sampler, seed, pixel, sample index, dimension).
enum class sampler_kind {
    random,             ///< Independent uniform values (a counter-based hash).
    stratified,         ///< Jittered (or centred) strata; 2D strata nx x ny = N, near square.
    lhs,                ///< Latin hypercube: one sample per 1/N row in every component.
    zero_two,           ///< The LD sampler: scrambled, shuffled (0,2)-sequence and van der Corput.
    halton,             ///< Halton sequence, one prime per column, Cranley-Patterson rotated.
    hammersley,         ///< Hammersley: first column s/N, then Halton columns.
    halton_zaremba,     ///< Halton with the folded radical inverse.
    hammersley_zaremba, ///< Hammersley with the folded radical inverse.
};

/// The sampler's CLI name ("zero-two", "halton-zaremba", ...).
std::string_view sampler_name(sampler_kind kind) noexcept;

/// Parse a CLI sampler name; std::nullopt when unknown.
std::optional<sampler_kind> parse_sampler(std::string_view name) noexcept;

/// The CLI names of all samplers, in declaration order (for option lists and error messages).
std::vector<std::string> sampler_names_list();
/// All samplers in declaration order.
const std::vector<sampler_kind>& all_samplers();

/// How each pixel's pattern is randomized.
enum class randomize_mode {
    standard, ///< The sampler's documented randomization ("default" on the CLI).
    none,     ///< The raw pattern, the same in every pixel (not allowed for `random`).
    /// The digit-level alternative ("scramble" on the CLI), for zero-two and the halton family
    /// only.  zero-two: the per-pixel XOR scrambles without the sample shuffle, so samples keep
    /// their sequence order and dimensions stay correlated (pbrt-v2 before its shuffle).  Halton
    /// family: an independent random permutation of the digits at every digit position, per pixel
    /// and column (Faure and Tezuka 2002), instead of the rotation; Hammersley's s/N column keeps
    /// its rotation.  The halton-family form is computed by the scalar reference on every ISA.
    scramble,
};
/// The CLI name of a randomize_mode ("default", "none", "scramble").
std::string_view randomize_name(randomize_mode mode) noexcept;
/// Parse a CLI randomize name; std::nullopt when unknown.
std::optional<randomize_mode> parse_randomize(std::string_view name) noexcept;
/// The CLI names of all randomize modes, in declaration order.
std::vector<std::string> randomize_names_list();
/// The randomize modes `kind` accepts, standard first (random: standard only; stratified and
/// lhs: standard and none; zero-two and the halton family: standard, none and scramble).
std::vector<randomize_mode> randomize_modes(sampler_kind kind);

/// What a scene needs from the sampler per camera sample.  Image samples are always present.
struct scene_request {
    bool lens = false;               ///< Thin-lens camera with aperture > 0: lens (u, v).
    bool time = false;               ///< Shutter open < close: one time value.
    std::vector<uint32_t> arrays_1d; ///< Integrator arrays of n 1D values each, request order.
    std::vector<uint32_t> arrays_2d; ///< Integrator arrays of n 2D values each, request order.
};

/// The film and sampler.
struct film_config {
    sampler_kind sampler = sampler_kind::zero_two;       ///< Which pattern.
    uint64_t seed = 0;                                   ///< Randomization seed.
    uint32_t width = 1;                                  ///< Film width in pixels, >= 1.
    uint32_t height = 1;                                 ///< Film height in pixels, >= 1.
    uint32_t spp = 1;                                    ///< Requested samples per pixel, >= 1.
    randomize_mode randomize = randomize_mode::standard; ///< Raw or randomized pattern.
    bool jitter = true; ///< stratified/lhs: false puts each sample at its stratum's centre.
};

/// What one output column holds.
enum class dimension_kind { image, lens, time, array_1d, array_2d };

/// One float column of the output: a component of a dimension, possibly one array element.
struct column {
    dimension_kind kind;   ///< The effect this column belongs to.
    uint32_t dimension_id; ///< Stable identity of the dimension (independent of other effects).
    uint32_t component;    ///< 0 (x / u / the value) or 1 (y / v) for 2D dimensions.
    uint32_t array_index;  ///< Which array of its kind (request order); 0 otherwise.
    uint32_t element;      ///< Element k of an array; 0 otherwise.
    uint32_t array_size;   ///< Values per sample n of the array (effective); 1 otherwise.
    std::string name; ///< e.g. "image.x", "lens.v", "time", "array1d[0][3]", "array2d[1][2].y".
};

/// The resolved layout of a film: effective counts and the column list, in output order:
/// image.x, image.y, lens.u, lens.v, time, 1D arrays, then 2D arrays as (x, y) pairs.
struct sample_layout {
    uint32_t spp = 1;                  ///< Effective samples per pixel (zero-two rounds up to 2^k).
    uint32_t strata_x = 1;             ///< stratified: strata along x of 2D camera dimensions.
    uint32_t strata_y = 1;             ///< stratified: strata along y; strata_x * strata_y == spp.
    std::vector<column> columns;       ///< The output columns.
    std::vector<std::string> warnings; ///< Roundings applied (e.g. spp 100 -> 128 for zero-two).
};

/// Dimension identities: image 0, lens 1, time 2, 1D array i -> 1024 + i, 2D array i -> 2048 + i.
/// Identities depend only on the effect itself, so adding or removing one effect never changes the
/// values of another (halton-family samplers excepted: they pack primes onto present columns).
inline constexpr uint32_t dimension_id_image = 0;
inline constexpr uint32_t dimension_id_lens = 1;        ///< See dimension_id_image.
inline constexpr uint32_t dimension_id_time = 2;        ///< See dimension_id_image.
inline constexpr uint32_t dimension_id_array_1d = 1024; ///< Plus the array's request index.
inline constexpr uint32_t dimension_id_array_2d = 2048; ///< Plus the array's request index.

/// Limits enforced by resolve_layout (errors name the parameter and the range).
inline constexpr uint32_t max_spp = 1u << 24;        ///< Samples per pixel (stratum resolution).
inline constexpr uint32_t max_film_side = 1u << 20;  ///< Width and height.
inline constexpr uint32_t max_array_size = 1u << 16; ///< n of one integrator array.
inline constexpr uint32_t max_arrays = 1024;         ///< Arrays of each kind.
/// Output columns of a film (image, lens, time and every array element's components): bounds the
/// layout's memory (about 200 bytes a column) whatever the arrays ask for.
inline constexpr uint32_t max_columns = 1u << 18;

/// Validate a film and request and compute the layout.  Every field is checked, enums included
/// (a value outside sampler_kind or randomize_mode is refused).
/// @throws std::invalid_argument naming the parameter and its allowed range.
sample_layout resolve_layout(const film_config& film, const scene_request& request);

/// The near-square strata split of n: (nx, ny) with nx * ny == n, ny the largest divisor of n not
/// above sqrt(n) (so nx >= ny; a prime n gives n x 1).
std::pair<uint32_t, uint32_t> strata_split(uint32_t n) noexcept;

} // namespace strata

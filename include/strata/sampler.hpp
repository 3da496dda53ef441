// SPDX-License-Identifier: MIT
/// @file sampler.hpp
/// Pixel samplers, what a scene asks of them, and the column layout that results.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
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
    /// One global Sobol' sequence over the film (pbrt-v4's SobolSampler): a pixel's samples are
    /// the points whose first two dimensions fall in it, over the film's power-of-two extent.
    sobol,
    /// Sobol' (0,2) points in a hierarchically permuted Morton order of the pixels (Ahmed and
    /// Wonka 2020; pbrt-v4's ZSobolSampler), so that pixel errors are distributed as blue noise.
    zsobol,
    /// A rank-1 lattice (Hickernell et al.'s generator vector, as OpenQMC's), progressive by the
    /// bit-reversed index: every aligned block of 2^k samples of a pixel is the lattice of 2^k
    /// points, shifted.  Per pixel and dimension a toroidal shift and a nested index scramble.
    lattice,
    /// Progressive multi-jittered (0,2) sequences (Christensen et al. 2018), per pixel and
    /// dimension, point by point as Helmer et al. 2021 generate them: every aligned block of 2^k
    /// samples of a pixel is stratified in all elementary intervals of 2^k, in every 2D draw.
    pmj02,
};

/// How each pixel's pattern is randomized.
enum class randomize_mode {
    standard, ///< The sampler's documented randomization ("default" on the CLI).
    none,     ///< The raw pattern, the same in every pixel (not allowed for `random`).
    /// The digit-level alternative ("scramble" on the CLI), for zero-two and the halton family
    /// only.  zero-two: the per-pixel XOR scrambles without the sample shuffle, so samples keep
    /// their sequence order and dimensions stay correlated (pbrt-v2 before its shuffle).  Halton
    /// family: an independent random affine permutation e -> (a e + c) mod b of the digits at
    /// every digit position, per pixel and column, instead of the rotation; it gives the same
    /// variance as uniform random digit permutations (src/reference/affine_digit_scramble.hpp)
    /// and keeps the digits of weight down to 2^-32.  Hammersley's s/N column keeps its rotation.
    scramble,
    /// zero-two ("fast-owen"): nested uniform scrambling of every dimension's (0,2) points per
    /// pixel by the hash-based Owen scramble (Laine and Karras 2011; pbrt-v4's FastOwenScrambler)
    /// instead of the XOR, keeping the sample shuffle: pbrt-v4's PaddedSobolSampler idea.  sobol
    /// and zsobol: the same scramble of each dimension (their default, as in pbrt-v4).
    fast_owen,
    /// zero-two, sobol and zsobol ("owen"): the same with full Owen scrambling (31 hashes per
    /// value; pbrt-v4's OwenScrambler), computed by the scalar reference on every ISA.
    owen,
    /// sobol and zsobol only ("xor"): a random digital shift per dimension (pbrt-v4's
    /// BinaryPermuteScrambler), which keeps the nets but not Owen scrambling's variance.
    xor_shift,
    /// zero-two only ("shuffle-all"): pbrt-v2's order, the XOR scrambles with every dimension
    /// shuffled, the image too.  The default leaves the image in sequence order and shuffles the
    /// other dimensions against it: the joint distribution is the same (only the dimensions'
    /// relative order decorrelates them), every prefix of 2^j image samples is a (0,j,2)-net,
    /// and one permutation per pixel is saved.
    shuffle_all,
};
/// The CLI name of a randomize_mode ("default", "none", "scramble", "fast-owen", "owen", "xor").
std::string_view randomize_name(randomize_mode mode) noexcept;
/// Parse a CLI randomize name; std::nullopt when unknown.
std::optional<randomize_mode> parse_randomize(std::string_view name) noexcept;
/// The CLI names of all randomize modes, in declaration order.
std::vector<std::string> randomize_names_list();

/// Bit `1 << m` for randomize_mode m, in sampler_traits::randomize_modes.
constexpr uint32_t randomize_bit(randomize_mode m) noexcept {
    return 1u << static_cast<uint32_t>(m);
}

/// Bit `1 << k` for sampler_kind k.
constexpr uint32_t sampler_bit(sampler_kind k) noexcept {
    return 1u << static_cast<uint32_t>(k);
}

/// What a linking program may ask of a sampler: one row of the sampler table.  The rows are
/// defined by the sampler families that implement them (src/samplers/<family>/).
struct sampler_traits {
    sampler_kind kind;     ///< The enum value (the table is in enum order).
    std::string_view name; ///< CLI and file name ("zero-two").
    /// spp and array sizes are rounded up to powers of two (sample_layout::warnings says so).
    bool power_of_two = false;
    /// 2D camera dimensions split the pixel's spp strata into nx x ny
    /// (sample_layout::strata_x and strata_y; stratified).
    bool strata_2d = false;
    uint32_t randomize_modes = 0; ///< randomize_bit() of every mode it accepts.
    /// randomize_bit() of the modes the scalar reference computes on every ISA (full Owen
    /// scrambling: 31 hashes per value).  Every other mode runs on the vector kernels, except
    /// for the size limits engine::reference_reason() names.  A test holds the engine to it.
    uint32_t reference_modes = 0;
};

/// The sampler table: every sampler's row, in sampler_kind order.
std::span<const sampler_traits> sampler_table() noexcept;

/// Whether a sampler splits the strata of 2D dimensions into nx x ny (stratified; Latin
/// hypercubes permute each component over N one-dimensional strata instead).
constexpr bool splits_2d_strata(const sampler_traits& sampler) noexcept {
    return sampler.strata_2d;
}

/// What randomize mode `mode` does to sampler `kind`'s pattern, in a few words for reports
/// ("XOR scramble + shuffle against the image"); "" when the sampler does not accept the mode.
std::string_view randomize_description(sampler_kind kind, randomize_mode mode) noexcept;

/// The table row of `kind`.  @throws std::invalid_argument for a value outside sampler_kind.
const sampler_traits& traits(sampler_kind kind);

/// The sampler's CLI name ("zero-two", "halton-zaremba", ...); "unknown" outside the enum.
std::string_view sampler_name(sampler_kind kind) noexcept;

/// Parse a CLI sampler name; std::nullopt when unknown.
std::optional<sampler_kind> parse_sampler(std::string_view name) noexcept;

/// The CLI names of all samplers, in table order (for option lists and error messages).
std::vector<std::string> sampler_names_list();
/// All samplers in table order.
const std::vector<sampler_kind>& all_samplers();

/// The randomize modes `kind` accepts, standard first, in declaration order (random: standard
/// only; stratified and lhs: standard and none; the halton family: standard, none and scramble;
/// zero-two: those and fast-owen, owen; sobol and zsobol: standard, none, fast-owen, owen, xor).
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
    /// Animation frame: every frame randomizes every pixel (and sobol's and zsobol's dimensions)
    /// independently of the others, so that a sequence of frames shows no static noise; frame 0
    /// is the film as it was before frames existed (its seed's key unchanged).  Raw patterns
    /// (randomize none) are the same in every frame.
    uint32_t frame = 0;
};

/// What one output column holds.  path_1d and path_2d are the draws beyond the camera (see
/// draw_dimension_path); a film's layout never holds them.
enum class dimension_kind { image, lens, time, array_1d, array_2d, path_1d, path_2d };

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

    /// The index of the column named `name` ("lens.u", "array2d[1][0].x"; see column::name),
    /// or std::nullopt when the layout has no such column.  Linear in the column count: look
    /// columns up once per film, not per sample.
    std::optional<uint32_t> find(std::string_view name) const noexcept;
    /// find(), for a column that must exist.  @throws std::out_of_range naming the column.
    uint32_t index_of(std::string_view name) const;
};

/// Dimension identities: image 0, lens 1, time 2, 1D array i -> 1024 + i, 2D array i -> 2048 + i.
/// Identities depend only on the effect itself, so adding or removing one effect never changes the
/// values of another (halton-family samplers excepted: they pack primes onto present columns).
inline constexpr uint32_t dimension_id_image = 0;
inline constexpr uint32_t dimension_id_lens = 1;        ///< See dimension_id_image.
inline constexpr uint32_t dimension_id_time = 2;        ///< See dimension_id_image.
inline constexpr uint32_t dimension_id_array_1d = 1024; ///< Plus the array's request index.
inline constexpr uint32_t dimension_id_array_2d = 2048; ///< Plus the array's request index.
/// Plus the draw dimension d: the identity of a path draw at d (draws, below).
inline constexpr uint32_t dimension_id_path = 1u << 20;

/// Draws: every sampler defines a value for every dimension d < max_draw_dimension, a pure
/// function of (sampler, seed, pixel, sample, d).  A 1D draw at d reads dimension d, a 2D draw
/// at d dimensions d and d + 1, jointly stratified as the sampler stratifies its 2D patterns.
/// The film's camera columns are draws: the 2D draw at 0 is image (x, y), the 2D draw at 2 lens
/// (u, v), the 1D draw at 4 time; a path's own dimensions start at 5 (pbrt-v4's wavefront
/// integrator starts depth k at 6 + 7k).  Every other (dimension, size) is a path draw, keyed by
/// dimension_id_path + d.
inline constexpr uint32_t draw_dimension_image = 0;
inline constexpr uint32_t draw_dimension_lens = 2;       ///< See draw_dimension_image.
inline constexpr uint32_t draw_dimension_time = 4;       ///< See draw_dimension_image.
inline constexpr uint32_t draw_dimension_path = 5;       ///< The first dimension of a path's own.
inline constexpr uint32_t max_draw_dimension = 1u << 16; ///< d + size <= this bound.

/// One draw of a ray batch (engine::draw): the `size`-D values (1 or 2) starting at dimension
/// `dimension`, dimension + size <= max_draw_dimension.  pbrt-v4's wavefront integrator draws,
/// at depth k, {6 + 7k, 1}, {7 + 7k, 2}, {9 + 7k, 1}, {10 + 7k, 2}, {12 + 7k, 1}.
struct draw_request {
    uint32_t dimension; ///< The first dimension, < max_draw_dimension.
    uint32_t size;      ///< 1 or 2.
    friend bool operator==(const draw_request&, const draw_request&) = default;
};

/// Limits enforced by resolve_layout (errors name the parameter and the range).
inline constexpr uint32_t max_spp = 1u << 24;        ///< Samples per pixel (stratum resolution).
inline constexpr uint32_t max_film_side = 1u << 20;  ///< Width and height.
inline constexpr uint32_t max_array_size = 1u << 16; ///< n of one integrator array.
inline constexpr uint32_t max_arrays = 1024;         ///< Arrays of each kind.
/// Output columns of a film (image, lens, time and every array element's components): bounds the
/// layout's memory (about 200 bytes a column) whatever the arrays ask for.
inline constexpr uint32_t max_columns = 1u << 18;
/// sobol and zsobol: most bits of a Sobol' index (the generator matrices have 52 columns).  A film
/// needs 2m + log2(spp x n) of them, where 2^m = bit_ceil(max(width, height)) is the film's
/// power-of-two extent and n the largest effective array size (1 without arrays); resolve_layout
/// refuses a film that needs more (at width 2^20, spp x n <= 4096).
inline constexpr uint32_t max_sobol_index_bits = 52;

/// sobol: the Sobol' dimension a column reads.  Image x and y are dimensions 0 and 1 (they place
/// the film's samples in pixels), lens u and v 2 and 3, time 4, 1D array i 5 + 3i, 2D array i
/// 6 + 3i (x) and 7 + 3i (y), a path draw at d dimension d + component: a function of the
/// column's own identity, so an effect never moves another's dimension.  Past the table's 1024
/// dimensions d wraps to 5 + (d - 5) mod 1019; wrapped
/// columns keep their own scramble seeds (identical only with randomize none).
uint32_t sobol_dimension_of(const column& col) noexcept;

/// Validate a film and request and compute the layout.  Every field is checked, enums included
/// (a value outside sampler_kind or randomize_mode is refused).
/// @throws std::invalid_argument naming the parameter and its allowed range.
sample_layout resolve_layout(const film_config& film, const scene_request& request);

/// The near-square strata split of n: (nx, ny) with nx * ny == n, ny the largest divisor of n not
/// above sqrt(n) (so nx >= ny; a prime n gives n x 1).
std::pair<uint32_t, uint32_t> strata_split(uint32_t n) noexcept;

} // namespace strata

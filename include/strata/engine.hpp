// SPDX-License-Identifier: MIT
/// @file engine.hpp
/// The tile engine: fills rectangular tiles of a film into structure-of-arrays buffers and streams
/// a whole film, tile by tile, to a consumer, spread over cores with oneTBB.
#pragma once

#include "strata/isa.hpp"
#include "strata/sampler.hpp"
#include "strata/tile.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// Receives each finished tile.  Called from worker threads, possibly concurrently, in no
/// particular order (see generate_options::in_order for the other way); the buffer is reused
/// after the call returns.
using tile_consumer = std::function<void(const tile_buffer&)>;

/// How generate() walks the film.
struct generate_options {
    uint32_t tile_width = 16;  ///< Tile width in pixels, >= 1 (clipped to the film).
    uint32_t tile_height = 16; ///< Tile height in pixels, >= 1 (clipped to the film).
    uint32_t threads = 0;      ///< Worker threads; 0 = all cores.  More than the cores is allowed
                               ///< and runs on the cores there are.
    /// Most values one tile buffer may hold (>= 1; 2^24 values = 64 MiB of floats by default).
    /// A tile above it is halved along its longer side until it fits; a single pixel above it is
    /// delivered as sample ranges (tile_buffer::first_sample), each of at least one sample.  So
    /// generate() holds at most one buffer of this size per worker thread whatever the spp.
    uint64_t max_tile_values = uint64_t{1} << 24;
    /// Optional progress report (tiles done, tiles total), called from worker threads.
    std::function<void(uint64_t, uint64_t)> progress;
    /// Deliver the tiles in film order (row-major tiles, a pixel's sample ranges in order), one
    /// at a time on the calling thread, for consumers that stream: tiles are generated ahead in a
    /// window of two per worker (so up to 2 x workers buffers of max_tile_values are held).  With
    /// tile_height 1 and tile_width the film's width, film order is the order of the .npy file.
    bool in_order = false;
    /// Cancels the walk: once a stop is requested, no further tile is started or delivered and
    /// generate() throws strata::cancelled after the tiles in flight finish (within one tile
    /// per worker).  A default token never stops.
    std::stop_token stop;
};

/// Thrown by generate() and fill_interleaved() when their stop token was triggered: the work was
/// abandoned part way, so an output filled in place holds some values and not others.
struct cancelled : std::runtime_error {
    cancelled()
        : std::runtime_error("strata: the fill was cancelled (its output is partly written)") {}
};

/// A configured sampler for one film and scene request.  Immutable and thread-safe: any number of
/// threads may call fill_tile, fill_tile_fixed and generate on one engine at once, each with its
/// own output buffer.
///
/// Errors: std::invalid_argument for bad arguments (the message names the parameter and its
/// range), std::logic_error for any call but assignment and destruction on a moved-from engine,
/// and whatever a generate() consumer throws,
/// rethrown on the calling thread after the other tiles in flight finish.
class engine {
  public:
    /// Validate and prepare.  @param isa "auto" or an implementation name from list_isas().
    /// @throws std::invalid_argument naming the bad parameter and its allowed range, or an ISA
    ///         this CPU cannot run.
    engine(const film_config& film, const scene_request& request, std::string_view isa = "auto");
    /// The same with the ISA as an enum value.
    engine(const film_config& film, const scene_request& request, isa_kind isa);
    ~engine();
    engine(engine&&) noexcept;
    engine& operator=(engine&&) noexcept;

    /// The film configuration as given.  @throws std::logic_error on a moved-from engine.
    const film_config& film() const;
    /// The resolved layout: effective spp, columns, warnings.
    /// @throws std::logic_error on a moved-from engine.
    const sample_layout& layout() const;
    /// Name of the implementation in use ("scalar", ...).
    /// @throws std::logic_error on a moved-from engine.
    std::string_view isa() const;
    /// The implementation in use.  @throws std::logic_error on a moved-from engine.
    isa_kind isa_id() const;
    /// Whether this film runs on vector kernels.  False when isa() is "scalar", and when the film
    /// is one the kernels do not implement (then every ISA runs the scalar reference: the values
    /// are the same, the speed is not); reference_reason() says which.  Never a silent fallback:
    /// the CLI's sidecar, `strata verify` and strata.Film report it.
    /// @throws std::logic_error on a moved-from engine.
    bool vectorized() const;
    /// Why the film runs on the scalar reference; "" when vectorized().
    /// @throws std::logic_error on a moved-from engine.
    std::string_view reference_reason() const;

    /// Fill `out` with the samples of `rect` (resized as needed).
    /// @throws std::invalid_argument if the rectangle is empty or leaves the film.
    void fill_tile(const tile_rect& rect, tile_buffer& out) const;

    /// Fill `out` with samples [first_sample, first_sample + sample_count) of every pixel of
    /// `rect`: the same values fill_tile gives for those samples, in a buffer whose spp is
    /// sample_count.  For pixels whose samples do not fit one buffer.
    /// @throws std::invalid_argument if the rectangle is empty or leaves the film, or the range is
    ///         empty or passes the effective spp.
    void fill_samples(const tile_rect& rect, uint32_t first_sample, uint32_t sample_count,
                      tile_buffer& out) const;

    /// Integer form of fill_tile: the 32-bit fractions before conversion (see convert.hpp),
    /// same plane layout.  `out` must hold columns * width * height * spp values.
    void fill_tile_fixed(const tile_rect& rect, std::span<uint32_t> out) const;

    /// Fill rows [first_row, first_row + rows) of the film into `out`, interleaved as (row, x,
    /// sample, column): the memory of a C-ordered array of shape (rows, width, spp, columns), as
    /// NumPy and strata's .npy files hold it.  Spread over `threads` workers (0: all cores), each
    /// holding one buffer of at most 2^17 values; the values equal fill_tile's bit for bit.
    /// `stop` cancels it between segments of at most 2^17 values (within a millisecond of the
    /// request on the vector kernels, under 50 ms on full Owen scrambling's scalar reference):
    /// the call then throws strata::cancelled with `out` partly written.
    /// @throws std::invalid_argument if the rows leave the film, rows is 0, or out.size() is not
    ///         rows * width * spp * columns (a product that cannot be represented is refused too).
    void fill_interleaved(uint32_t first_row, uint32_t rows, std::span<float> out,
                          uint32_t threads = 0, std::stop_token stop = {}) const;
    /// fill_interleaved with the 32-bit fractions before conversion (see convert.hpp).
    void fill_interleaved_fixed(uint32_t first_row, uint32_t rows, std::span<uint32_t> out,
                                uint32_t threads = 0, std::stop_token stop = {}) const;

    /// Fill rows [first_row, first_row + rows) of the film into `out` as planes, (column, row,
    /// x, sample): the memory of a C-ordered array of shape (columns, rows, width, spp), column
    /// c's plane rows * width * spp values after column c - 1's.  The kernels store each
    /// segment of a row where it belongs, with no second pass, so this is the fastest way to
    /// put a whole film in one array.  Threads, cancellation, errors and values as
    /// fill_interleaved.
    void fill_planes(uint32_t first_row, uint32_t rows, std::span<float> out, uint32_t threads = 0,
                     std::stop_token stop = {}) const;
    /// fill_planes with the 32-bit fractions before conversion (see convert.hpp).
    void fill_planes_fixed(uint32_t first_row, uint32_t rows, std::span<uint32_t> out,
                           uint32_t threads = 0, std::stop_token stop = {}) const;

    /// Draw values for a batch of rays, as a path tracer consumes them (see draw_request and
    /// draw_dimension_image for the dimension map).  Ray i is sample samples[i] of the pixel
    /// with flat index pixels[i] = y * width + x; rays may come in any order, with duplicates.
    /// `out` holds one plane of n = pixels.size() values per draw component, in draw order (a 2D
    /// draw's x plane, then its y plane): component j of ray i is out[j * n + i].  Every value
    /// is a pure function of (sampler, seed, pixel, sample, dimension), so the result does not
    /// depend on the batch, its order, its split or `threads` (0: all cores; batches of 2^16
    /// values or more are split among them).  The film's layout (its effects) plays no part: a
    /// draw at any dimension is defined for every film.
    /// @throws std::invalid_argument, before anything is written: samples.size() !=
    ///         pixels.size(); a pixel >= width * height (a film of more than 2^32 pixels cannot
    ///         be addressed by flat index); a sample >= the effective spp; a draw whose size is
    ///         not 1 or 2 or whose dimension + size > max_draw_dimension; out.size() != n * the
    ///         draws' components.
    void draw(std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
              std::span<const draw_request> draws, std::span<float> out,
              uint32_t threads = 0) const;
    /// draw() with the 32-bit fractions before conversion (see convert.hpp).
    void draw_fixed(std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
                    std::span<const draw_request> draws, std::span<uint32_t> out,
                    uint32_t threads = 0) const;

    /// Stream the whole film tile by tile to `consumer`.  Memory is bounded by one tile buffer
    /// per worker thread.  Results never depend on tile size or thread count.
    /// @throws std::invalid_argument for a zero tile size, a zero max_tile_values, an empty
    ///         consumer or a film whose work list cannot be represented; strata::cancelled when
    ///         options.stop was triggered.
    void generate(const generate_options& options, const tile_consumer& consumer) const;

  private:
    /// draw() and draw_fixed(): the checks, then the fill of `out`'s type.
    template <class T>
    void draw_into(std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
                   std::span<const draw_request> draws, std::span<T> out, uint32_t threads) const;

    struct impl;
    std::unique_ptr<impl> impl_;
};

} // namespace strata

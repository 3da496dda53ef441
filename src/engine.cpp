// SPDX-License-Identifier: MIT
// The tile engine: validation, tile filling through the dispatch registry, and the oneTBB film
// walk.
#include "strata/engine.hpp"

#include "checked_size.hpp"
#include "dispatch.hpp"
#include "strata/convert.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace strata {

struct engine::impl {
    film_config film;
    sample_layout layout;
    prepared_film prepared;
    const dispatch::implementation* implementation;

    impl(const film_config& f, const scene_request& r, const dispatch::implementation& isa)
        : film(f), layout(resolve_layout(f, r)), prepared(f, layout), implementation(&isa) {}

    /// The kernel data of recent draw lists: a path tracer asks for the same few lists (one per
    /// depth) again and again, and building one costs far more than a short batch.  Entries are
    /// immutable and shared, so a batch keeps its own alive while the cache moves on.
    mutable std::mutex draws_mutex;
    mutable std::vector<std::pair<std::vector<draw_request>, std::shared_ptr<const prepared_draws>>>
        draws_cache;
    static constexpr size_t draws_cache_size = 64;

    std::shared_ptr<const prepared_draws> draws_for(std::span<const draw_request> draws) const {
        const std::lock_guard lock(draws_mutex);
        for (auto& [key, value] : draws_cache)
            if (std::equal(key.begin(), key.end(), draws.begin(), draws.end())) return value;
        if (draws_cache.size() == draws_cache_size) draws_cache.erase(draws_cache.begin());
        auto made = std::make_shared<const prepared_draws>(prepared, draws);
        draws_cache.emplace_back(std::vector<draw_request>(draws.begin(), draws.end()), made);
        return made;
    }

    void check(const tile_rect& rect) const {
        if (rect.width == 0 || rect.height == 0)
            throw std::invalid_argument("tile must be at least 1x1 pixels");
        if (uint64_t{rect.x0} + rect.width > film.width ||
            uint64_t{rect.y0} + rect.height > film.height)
            throw std::invalid_argument(
                "tile " + std::to_string(rect.width) + "x" + std::to_string(rect.height) + " at (" +
                std::to_string(rect.x0) + ", " + std::to_string(rect.y0) + ") leaves the " +
                std::to_string(film.width) + "x" + std::to_string(film.height) + " film");
    }

    /// The values of `samples` samples of every pixel of `rect`, overflow-checked.
    uint64_t values_in(const tile_rect& rect, uint64_t samples) const {
        return detail::checked_product({rect.width, rect.height, samples, layout.columns.size()},
                                       "the tile's values (width x height x samples x columns)");
    }
    uint64_t values_in(const tile_rect& rect) const { return values_in(rect, layout.spp); }

    void fill(const tile_rect& rect, dispatch::sample_range samples, tile_buffer& out) const {
        out.rect = rect;
        out.spp = samples.count;
        out.first_sample = samples.first;
        out.columns = static_cast<uint32_t>(layout.columns.size());
        const uint64_t count = values_in(rect, samples.count);
        if (count > out.values.max_size())
            throw std::invalid_argument("the tile's " + std::to_string(count) +
                                        " values exceed what one buffer can hold");
        // Integers first, floats last: kernels convert each fraction once, right before its store.
        out.values.resize(count);
        implementation->fill_float(prepared, rect, samples, out.values.data(), count / out.columns);
    }
};

engine::engine(const film_config& film, const scene_request& request, std::string_view isa)
    : impl_(std::make_unique<impl>(film, request, dispatch::select(isa))) {}
engine::engine(const film_config& film, const scene_request& request, isa_kind isa)
    : impl_(std::make_unique<impl>(film, request, dispatch::select(isa))) {}
engine::~engine() = default;
engine::engine(engine&&) noexcept = default;
engine& engine::operator=(engine&&) noexcept = default;

namespace {
[[noreturn]] void used_after_move() {
    throw std::logic_error("strata::engine used after it was moved from");
}
} // namespace

const film_config& engine::film() const {
    if (!impl_) used_after_move();
    return impl_->film;
}
const sample_layout& engine::layout() const {
    if (!impl_) used_after_move();
    return impl_->layout;
}
std::string_view engine::isa() const {
    if (!impl_) used_after_move();
    return impl_->implementation->name;
}
isa_kind engine::isa_id() const {
    if (!impl_) used_after_move();
    return impl_->implementation->id;
}
bool engine::vectorized() const {
    return reference_reason().empty();
}
std::string_view engine::reference_reason() const {
    if (!impl_) used_after_move();
    if (impl_->implementation->id == isa_kind::scalar) return "the scalar ISA was selected";
    return impl_->prepared.reference_reason();
}

void engine::fill_tile_fixed(const tile_rect& rect, std::span<uint32_t> out) const {
    if (!impl_) used_after_move();
    impl_->check(rect);
    if (out.size() < impl_->values_in(rect))
        throw std::invalid_argument("output span holds " + std::to_string(out.size()) +
                                    " values, the tile needs " +
                                    std::to_string(impl_->values_in(rect)));
    impl_->implementation->fill_fixed(impl_->prepared, rect, {0, impl_->layout.spp}, out.data(),
                                      impl_->values_in(rect) / impl_->layout.columns.size());
}

void engine::fill_tile(const tile_rect& rect, tile_buffer& out) const {
    if (!impl_) used_after_move();
    impl_->check(rect);
    impl_->fill(rect, {0, impl_->layout.spp}, out);
}

void engine::fill_samples(const tile_rect& rect, uint32_t first_sample, uint32_t sample_count,
                          tile_buffer& out) const {
    if (!impl_) used_after_move();
    impl_->check(rect);
    const uint32_t spp = impl_->layout.spp;
    if (sample_count == 0 || first_sample >= spp || sample_count > spp - first_sample)
        throw std::invalid_argument("sample range [" + std::to_string(first_sample) + ", " +
                                    std::to_string(uint64_t{first_sample} + sample_count) +
                                    ") must be non-empty and inside [0, " + std::to_string(spp) +
                                    ")");
    impl_->fill(rect, {first_sample, sample_count}, out);
}

namespace {

/// The workers a request for `threads` (0: all) really gets: never more than the cores, so
/// that buffers and windows sized by it stay bounded whatever is asked.
int workers_for(uint32_t threads) {
    const int cores = std::max(1, tbb::info::default_concurrency());
    return threads == 0 ? cores : static_cast<int>(std::min<uint64_t>(threads, cores));
}

/// A stop token as a walk checks it: stopped() before each work item (recording that work was
/// abandoned), finish() after the walk throws strata::cancelled if any was.
class stop_check {
  public:
    explicit stop_check(const std::stop_token& stop) : stop_(stop) {
        if (stop_.stop_requested()) throw cancelled();
    }
    bool stopped() {
        if (!stop_.stop_requested()) return false;
        abandoned_.store(true, std::memory_order_relaxed);
        return true;
    }
    void finish() const {
        if (abandoned_.load()) throw cancelled();
    }

  private:
    const std::stop_token& stop_;
    std::atomic<bool> abandoned_{false};
};

/// Run body over items [0, items) on `threads` workers (0: all cores).  Small work must not pay
/// for waking workers: one thread, one item, or fewer than `inline_values` values (about 50
/// microseconds of generation) runs on the calling thread.  The calling thread's arena already
/// has every core; a new arena (and its start-up) is only paid for when the caller caps the
/// thread count below that.
template <class Body>
void run_items(uint64_t items, uint32_t threads, uint64_t values, const Body& body) {
    constexpr uint64_t inline_values = uint64_t{1} << 16;
    const int workers = workers_for(threads);
    if (workers == 1 || items == 1 || values < inline_values) {
        body(tbb::blocked_range<uint64_t>(0, items, 1));
        return;
    }
    // Tasks of at least task_values values (tens of microseconds): one tile can take about a
    // microsecond, less than a task's scheduling and the cache-line traffic of its bookkeeping.
    constexpr uint64_t task_values = uint64_t{1} << 18;
    const uint64_t per_item = std::max<uint64_t>(1, values / items);
    const uint64_t grain = std::clamp<uint64_t>(task_values / per_item, 1,
                                                std::max<uint64_t>(1, items / (4 * workers)));
    auto run = [&] {
        tbb::parallel_for(tbb::blocked_range<uint64_t>(0, items, grain), body,
                          tbb::simple_partitioner{});
    };
    if (workers >= tbb::this_task_arena::max_concurrency()) {
        run();
        return;
    }
    tbb::task_arena arena(workers);
    arena.execute(run);
}

} // namespace

void engine::generate(const generate_options& options, const tile_consumer& consumer) const {
    if (!impl_) used_after_move();
    if (!consumer) throw std::invalid_argument("generate needs a tile consumer");
    if (options.tile_width == 0 || options.tile_height == 0)
        throw std::invalid_argument("tile size must be at least 1x1");
    if (options.max_tile_values == 0)
        throw std::invalid_argument("max_tile_values must be at least 1");
    const film_config& f = impl_->film;
    const uint64_t spp = impl_->layout.spp, columns = impl_->layout.columns.size();
    // Tiles clipped to the film (no overflow for huge tile sizes), then halved along the longer
    // side until one fits the buffer bound; a single pixel above it goes in sample chunks.
    uint64_t tile_w = std::min<uint64_t>(options.tile_width, f.width);
    uint64_t tile_h = std::min<uint64_t>(options.tile_height, f.height);
    auto tile_values = [&] { return detail::saturated_product({tile_w, tile_h, spp, columns}); };
    while (tile_w * tile_h > 1 && tile_values() > options.max_tile_values) {
        if (tile_w >= tile_h)
            tile_w = (tile_w + 1) / 2;
        else
            tile_h = (tile_h + 1) / 2;
    }
    uint64_t chunk_samples = spp;
    if (tile_values() > options.max_tile_values) {
        chunk_samples = std::max<uint64_t>(1, options.max_tile_values / columns);
        if (chunk_samples >= 64) chunk_samples &= ~uint64_t{63}; // whole vectors per chunk
    }
    const uint64_t chunks = (spp + chunk_samples - 1) / chunk_samples;
    const uint64_t tiles_x = (f.width + tile_w - 1) / tile_w;
    const uint64_t tiles_y = (f.height + tile_h - 1) / tile_h;
    const uint64_t items =
        detail::checked_product({tiles_x, tiles_y, chunks}, "the film's tiles x sample chunks");
    std::atomic<uint64_t> done{0};
    // Work item -> (tile, sample range): items in order are the film in order.
    auto fill_item = [&](uint64_t item, tile_buffer& buffer) {
        const uint64_t t = item / chunks, chunk = item % chunks;
        tile_rect rect;
        rect.x0 = static_cast<uint32_t>((t % tiles_x) * tile_w);
        rect.y0 = static_cast<uint32_t>((t / tiles_x) * tile_h);
        rect.width = static_cast<uint32_t>(std::min<uint64_t>(tile_w, f.width - rect.x0));
        rect.height = static_cast<uint32_t>(std::min<uint64_t>(tile_h, f.height - rect.y0));
        const uint64_t first = chunk * chunk_samples;
        impl_->fill(rect,
                    {static_cast<uint32_t>(first),
                     static_cast<uint32_t>(std::min(chunk_samples, spp - first))},
                    buffer);
    };
    const std::stop_token& stop = options.stop;
    auto deliver = [&](const tile_buffer& buffer) {
        consumer(buffer);
        // Counted only for a progress report: a shared counter costs a cache line's round trip
        // between cores per tile.
        if (options.progress) options.progress(done.fetch_add(1) + 1, items);
    };
    if (options.in_order) {
        // A window of 2 items per worker is generated in parallel, then handed over in order.
        const auto workers = static_cast<uint64_t>(workers_for(options.threads));
        const uint64_t window = std::min<uint64_t>(2 * workers, items);
        std::vector<tile_buffer> slots(window);
        tbb::task_arena arena(static_cast<int>(workers));
        for (uint64_t first = 0; first < items; first += window) {
            if (stop.stop_requested()) throw cancelled();
            const uint64_t count = std::min(window, items - first);
            if (workers == 1 || count == 1)
                for (uint64_t i = 0; i < count; ++i)
                    fill_item(first + i, slots[i]);
            else
                arena.execute([&] {
                    tbb::parallel_for(uint64_t{0}, count,
                                      [&](uint64_t i) { fill_item(first + i, slots[i]); });
                });
            for (uint64_t i = 0; i < count; ++i) {
                if (stop.stop_requested()) throw cancelled();
                deliver(slots[i]);
            }
        }
        return;
    }

    tbb::enumerable_thread_specific<tile_buffer> buffers;
    stop_check check(stop);
    auto body = [&](const tbb::blocked_range<uint64_t>& range) {
        tile_buffer& buffer = buffers.local();
        for (uint64_t item = range.begin(); item != range.end(); ++item) {
            if (check.stopped()) return;
            fill_item(item, buffer);
            deliver(buffer);
        }
    };
    run_items(items, options.threads, detail::saturated_product({f.width, f.height, spp, columns}),
              body);
    check.finish();
}

namespace {

/// The row segments of a film's rows [first_row, first_row + rows), for the whole-array layouts:
/// segments of at most `budget` values, a pixel above it in sample chunks.  Item i is one segment
/// of one row and one chunk of its pixels' samples.
struct row_segments {
    uint64_t width, spp, columns, segment, chunk, segments, chunks, items;

    row_segments(const film_config& film, const sample_layout& layout, uint32_t rows,
                 uint64_t budget)
        : width(film.width), spp(layout.spp), columns(layout.columns.size()) {
        const uint64_t per_pixel = spp * columns;
        segment = std::clamp<uint64_t>(budget / per_pixel, 1, width);
        chunk = spp;
        if (per_pixel > budget) {
            chunk = std::max<uint64_t>(1, budget / columns);
            if (chunk >= 64) chunk &= ~uint64_t{63};
        }
        segments = (width + segment - 1) / segment;
        chunks = (spp + chunk - 1) / chunk;
        items = uint64_t{rows} * segments * chunks;
    }

    /// Item `item`: its rectangle (one row), its samples, and the (row, x, first sample) offset
    /// of its first value in a (rows, width, spp) plane.
    void locate(uint64_t item, uint32_t first_row, tile_rect& rect, dispatch::sample_range& samples,
                uint64_t& offset) const {
        const uint64_t row = item / (segments * chunks), rest = item % (segments * chunks);
        const uint64_t x0 = (rest / chunks) * segment, first = (rest % chunks) * chunk;
        rect = tile_rect{static_cast<uint32_t>(x0), static_cast<uint32_t>(first_row + row),
                         static_cast<uint32_t>(std::min(segment, width - x0)), 1};
        samples = {static_cast<uint32_t>(first),
                   static_cast<uint32_t>(std::min(chunk, spp - first))};
        offset = (row * width + x0) * spp + first;
    }
};

/// The checks of the whole-array layouts; returns the values the rows hold.
uint64_t checked_rows(const film_config& film, const sample_layout& layout, uint32_t first_row,
                      uint32_t rows, uint64_t out_size) {
    if (rows == 0 || uint64_t{first_row} + rows > film.height)
        throw std::invalid_argument("rows [" + std::to_string(first_row) + ", " +
                                    std::to_string(uint64_t{first_row} + rows) +
                                    ") must be non-empty and inside the film's " +
                                    std::to_string(film.height) + " rows");
    const uint64_t needed =
        detail::checked_product({rows, film.width, layout.spp, layout.columns.size()},
                                "the rows' values (rows x width x spp x columns)");
    if (out_size != needed)
        throw std::invalid_argument("the output holds " + std::to_string(out_size) +
                                    " values, rows " + std::to_string(first_row) + "+" +
                                    std::to_string(rows) + " need " + std::to_string(needed));
    return needed;
}

// 2^17 values a segment: a stop is seen within one segment per worker (under 50 ms even for
// full Owen scrambling on the scalar reference; 2^20 took 0.4 s there), at no cost that the
// interleaved benchmark can tell from noise.
constexpr uint64_t planes_budget = uint64_t{1} << 17;
// The interleaved layout fills a segment into a worker's buffer, then interleaves it into the
// array: 2^14 values (64 KiB) keep that buffer in L1/L2 between the two passes.
constexpr uint64_t interleave_budget = uint64_t{1} << 14;

/// The whole-array walk both layouts share: the checks, then each row segment of rows
/// [first_row, first_row + rows) handed to `segment(rect, samples, offset, state)` on a worker,
/// with that worker's `State` (a buffer, or nothing) and the segment's (row, x, first sample)
/// offset in a (rows, width, spp) plane.
template <class State, class Segment>
void for_each_segment(const film_config& film, const sample_layout& layout, uint32_t first_row,
                      uint32_t rows, uint64_t out_size, uint64_t budget, uint32_t threads,
                      const std::stop_token& stop, Segment segment) {
    const uint64_t needed = checked_rows(film, layout, first_row, rows, out_size);
    const row_segments walk(film, layout, rows, budget);
    tbb::enumerable_thread_specific<State> states;
    stop_check check(stop);
    auto body = [&](const tbb::blocked_range<uint64_t>& range) {
        State& state = states.local();
        for (uint64_t item = range.begin(); item != range.end(); ++item) {
            if (check.stopped()) return;
            tile_rect rect;
            dispatch::sample_range samples;
            uint64_t offset;
            walk.locate(item, first_row, rect, samples, offset);
            segment(rect, samples, offset, state);
        }
    };
    run_items(walk.items, threads, needed, body);
    check.finish();
}

/// Rows of a film in (column, row, x, sample) order: every segment's planes are filled where
/// they belong in `out`, whose planes are rows * width * spp values apart.
template <class T, class Fill>
void fill_planes_of(const film_config& film, const sample_layout& layout, uint32_t first_row,
                    uint32_t rows, std::span<T> out, uint32_t threads, const std::stop_token& stop,
                    Fill fill) {
    const uint64_t plane_size = uint64_t{rows} * film.width * layout.spp;
    struct no_state {};
    for_each_segment<no_state>(
        film, layout, first_row, rows, out.size(), planes_budget, threads, stop,
        [&](const tile_rect& rect, dispatch::sample_range samples, uint64_t offset, no_state&) {
            // One row segment with all its samples, or one pixel's chunk of them: either way
            // the tile's (x, sample) order is the plane's, so it lands in place.
            fill(rect, samples, out.data() + offset, plane_size);
        });
}

/// Rows of a film in (row, x, sample, column) order: each segment is filled into one worker's
/// planes and interleaved into `out` by the ISA's interleave.
template <class T, class Fill>
void interleave(const film_config& film, const sample_layout& layout,
                const dispatch::implementation& isa, uint32_t first_row, uint32_t rows,
                std::span<T> out, uint32_t threads, const std::stop_token& stop, Fill fill) {
    static_assert(sizeof(T) == sizeof(uint32_t));
    const auto columns = static_cast<uint32_t>(layout.columns.size());
    for_each_segment<std::vector<T>>(
        film, layout, first_row, rows, out.size(), interleave_budget, threads, stop,
        [&](const tile_rect& rect, dispatch::sample_range samples, uint64_t offset,
            std::vector<T>& buffer) {
            const uint64_t plane = uint64_t{rect.width} * samples.count;
            buffer.resize(plane * columns);
            fill(rect, samples, buffer.data(), plane);
            // Whole pixels of one row segment, or one pixel's chunk of samples: either way the
            // segment's values are one contiguous run of the array.
            isa.interleave(reinterpret_cast<const uint32_t*>(buffer.data()), plane, columns, plane,
                           reinterpret_cast<uint32_t*>(out.data() + offset * columns));
        });
}

} // namespace

void engine::fill_interleaved(uint32_t first_row, uint32_t rows, std::span<float> out,
                              uint32_t threads, std::stop_token stop) const {
    if (!impl_) used_after_move();
    const impl& self = *impl_;
    interleave(self.film, self.layout, *self.implementation, first_row, rows, out, threads, stop,
               [&](const tile_rect& rect, dispatch::sample_range samples, float* planes,
                   uint64_t plane_size) {
                   self.implementation->fill_float(self.prepared, rect, samples, planes,
                                                   plane_size);
               });
}

void engine::fill_interleaved_fixed(uint32_t first_row, uint32_t rows, std::span<uint32_t> out,
                                    uint32_t threads, std::stop_token stop) const {
    if (!impl_) used_after_move();
    const impl& self = *impl_;
    interleave(self.film, self.layout, *self.implementation, first_row, rows, out, threads, stop,
               [&](const tile_rect& rect, dispatch::sample_range samples, uint32_t* planes,
                   uint64_t plane_size) {
                   self.implementation->fill_fixed(self.prepared, rect, samples, planes,
                                                   plane_size);
               });
}

void engine::fill_planes(uint32_t first_row, uint32_t rows, std::span<float> out, uint32_t threads,
                         std::stop_token stop) const {
    if (!impl_) used_after_move();
    const impl& self = *impl_;
    fill_planes_of(
        self.film, self.layout, first_row, rows, out, threads, stop,
        [&](const tile_rect& rect, dispatch::sample_range samples, float* at, uint64_t plane_size) {
            self.implementation->fill_float(self.prepared, rect, samples, at, plane_size);
        });
}

void engine::fill_planes_fixed(uint32_t first_row, uint32_t rows, std::span<uint32_t> out,
                               uint32_t threads, std::stop_token stop) const {
    if (!impl_) used_after_move();
    const impl& self = *impl_;
    fill_planes_of(self.film, self.layout, first_row, rows, out, threads, stop,
                   [&](const tile_rect& rect, dispatch::sample_range samples, uint32_t* at,
                       uint64_t plane_size) {
                       self.implementation->fill_fixed(self.prepared, rect, samples, at,
                                                       plane_size);
                   });
}

namespace {

/// The draws' components, after checking every draw.
uint64_t checked_components(std::span<const draw_request> draws) {
    uint64_t components = 0;
    for (size_t j = 0; j < draws.size(); ++j) {
        const draw_request& d = draws[j];
        const std::string which = "draws[" + std::to_string(j) + "]";
        if (d.size != 1 && d.size != 2)
            throw std::invalid_argument(which + ".size must be 1 or 2, got " +
                                        std::to_string(d.size));
        if (uint64_t{d.dimension} + d.size > max_draw_dimension)
            throw std::invalid_argument(
                which + ".dimension must be in [0, " + std::to_string(max_draw_dimension - d.size) +
                "] for a " + std::to_string(d.size) + "D draw, got " + std::to_string(d.dimension));
        components += d.size;
    }
    return components;
}

/// Check a batch and its output against the film: the number of values it draws.
uint64_t checked_batch(const film_config& film, const sample_layout& layout,
                       std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
                       std::span<const draw_request> draws, uint64_t out_size,
                       dispatch::largest_fn largest) {
    const uint64_t n = pixels.size();
    if (samples.size() != n)
        throw std::invalid_argument("samples must hold one sample index per pixel index: " +
                                    std::to_string(samples.size()) + " samples, " +
                                    std::to_string(n) + " pixels");
    const uint64_t film_pixels = uint64_t{film.width} * film.height;
    if (film_pixels > (uint64_t{1} << 32))
        throw std::invalid_argument(
            "pixels: draws address pixels by a 32-bit flat index y * width + x, and this film "
            "has " +
            std::to_string(film_pixels) + " pixels (more than 2^32)");
    // The largest index first (one vector pass each); the first offender only if needed.
    const uint32_t top_pixel = largest(pixels.data(), n), top_sample = largest(samples.data(), n);
    for (uint64_t i = 0; n != 0 && (top_pixel >= film_pixels || top_sample >= layout.spp); ++i) {
        if (pixels[i] >= film_pixels)
            throw std::invalid_argument("pixels[" + std::to_string(i) + "] must be in [0, " +
                                        std::to_string(film_pixels - 1) +
                                        "] (y * width + x), got " + std::to_string(pixels[i]));
        if (samples[i] >= layout.spp)
            throw std::invalid_argument("samples[" + std::to_string(i) + "] must be in [0, " +
                                        std::to_string(layout.spp - 1) +
                                        "] (the effective spp), got " + std::to_string(samples[i]));
    }
    const uint64_t needed = detail::checked_product({n, checked_components(draws)},
                                                    "the draws' values (rays x components)");
    if (out_size != needed)
        throw std::invalid_argument("out must hold " + std::to_string(needed) +
                                    " values (rays x draw components), it holds " +
                                    std::to_string(out_size));
    return needed;
}

/// Fill a checked batch through `draw_rays` in chunks the workers share.
template <class T, class Draw>
void run_batch(std::span<const uint32_t> pixels, std::span<const uint32_t> samples, T* out,
               uint64_t values, uint32_t threads, Draw draw_rays) {
    // Chunks of 4096 rays (a multiple of every vector width): each is one kernel call over its
    // rays' stretch of every plane, so a batch's split never shows in its values.
    constexpr uint64_t chunk = 4096;
    const uint64_t n = pixels.size(), items = (n + chunk - 1) / chunk;
    run_items(items, threads, values, [&](const tbb::blocked_range<uint64_t>& range) {
        for (uint64_t item = range.begin(); item != range.end(); ++item) {
            const uint64_t first = item * chunk;
            const dispatch::ray_list rays{pixels.data() + first, samples.data() + first,
                                          static_cast<uint32_t>(std::min(chunk, n - first))};
            draw_rays(rays, out + first, n);
        }
    });
}

} // namespace

void engine::draw(std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
                  std::span<const draw_request> draws, std::span<float> out,
                  uint32_t threads) const {
    draw_into(pixels, samples, draws, out, threads);
}

void engine::draw_fixed(std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
                        std::span<const draw_request> draws, std::span<uint32_t> out,
                        uint32_t threads) const {
    draw_into(pixels, samples, draws, out, threads);
}

template <class T>
void engine::draw_into(std::span<const uint32_t> pixels, std::span<const uint32_t> samples,
                       std::span<const draw_request> draws, std::span<T> out,
                       uint32_t threads) const {
    if (!impl_) used_after_move();
    const impl& self = *impl_;
    const uint64_t values = checked_batch(self.film, self.layout, pixels, samples, draws,
                                          out.size(), self.implementation->largest);
    if (values == 0) return;
    const auto plan = self.draws_for(draws);
    run_batch(pixels, samples, out.data(), values, threads,
              [&](dispatch::ray_list rays, T* dst, uint64_t plane) {
                  if constexpr (std::is_same_v<T, float>)
                      self.implementation->draw_float(*plan, rays, dst, plane);
                  else
                      self.implementation->draw_fixed(*plan, rays, dst, plane);
              });
}

std::string_view isa_name(isa_kind kind) noexcept {
    const auto all = dispatch::registry();
    return static_cast<size_t>(kind) < all.size() ? all[static_cast<size_t>(kind)].name : "unknown";
}

std::optional<isa_kind> parse_isa(std::string_view name) noexcept {
    for (const auto& impl : dispatch::registry())
        if (impl.name == name) return impl.id;
    return std::nullopt;
}

std::vector<isa_info> list_isas() {
    std::vector<isa_info> out;
    for (const auto& impl : dispatch::registry())
        out.push_back(
            {impl.id, std::string(impl.name), std::string(impl.description), impl.supported()});
    return out;
}

std::string default_isa() {
    return std::string(dispatch::select("auto").name);
}

} // namespace strata

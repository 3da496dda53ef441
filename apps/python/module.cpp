// SPDX-License-Identifier: MIT
// strata for Python (pybind11): films as NumPy arrays of shape (H, W, spp, D), filled in place
// by the engine with the GIL released, and the sequences of `strata points`.  Every error of the
// library is a ValueError (std::invalid_argument) naming the parameter and its range.
#include "common/points.hpp"
#include "render/scene.hpp"
#include "strata/strata.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;

namespace {

using strata::engine;
using strata::film_config;
using strata::scene_request;

std::string names_of(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : "|") + n;
    return out;
}

/// The element type an output asks for: numpy.float32 (floats) or numpy.uint32 (fractions).
bool wants_fixed(const py::object& dtype) {
    const py::dtype d = py::dtype::from_args(dtype);
    if (d.equal(py::dtype::of<float>())) return false;
    if (d.equal(py::dtype::of<uint32_t>())) return true;
    throw py::type_error("dtype must be numpy.float32 or numpy.uint32, got " +
                         std::string(py::str(py::handle(d))));
}

/// Any Python integer or integer-like (numpy.int64: __index__; not bool) in [low, high].
/// Compared as Python integers, so 2**70 is out of range, not an overflow.  The messages start
/// with `what`: "<what> <not_integer>, got <type>", "<what><range_suffix> must be in [low, high],
/// got <value>".
uint64_t bounded_integer(py::handle item, const std::string& what, const char* not_integer,
                         uint64_t low, uint64_t high, const char* range_suffix = "",
                         const char* range_text = nullptr) {
    if (!PyIndex_Check(item.ptr()) || PyBool_Check(item.ptr()))
        throw py::type_error(what + " " + not_integer + ", got " +
                             std::string(py::str(py::type::of(item))));
    const py::int_ n = py::reinterpret_steal<py::int_>(PyNumber_Index(item.ptr()));
    if (!n) throw py::error_already_set();
    if (n < py::int_(low) || n > py::int_(high))
        throw py::value_error(
            what + range_suffix + " must be in " +
            (range_text ? std::string(range_text)
                        : "[" + std::to_string(low) + ", " + std::to_string(high) + "]") +
            ", got " + std::string(py::str(py::handle(n))).substr(0, 100));
    return n.cast<uint64_t>();
}

/// One array size, in [1, max_array_size].
uint32_t array_size(py::handle item, const char* name) {
    return static_cast<uint32_t>(
        bounded_integer(item, name, "must hold integers", 1, strata::max_array_size, " sizes"));
}

std::vector<uint32_t> array_sizes(const py::object& sizes, const char* name) {
    if (!py::isinstance<py::iterable>(sizes) || py::isinstance<py::str>(sizes))
        throw py::type_error(std::string(name) + " must be a sequence of integers, got " +
                             std::string(py::str(py::type::of(sizes))));
    std::vector<uint32_t> out;
    for (const py::handle item : sizes) {
        out.push_back(array_size(item, name));
        if (out.size() > strata::max_arrays)
            throw py::value_error(std::string(name) + " may hold at most " +
                                  std::to_string(strata::max_arrays) + " sizes");
    }
    return out;
}

/// Inline bounds for run_interruptibly: about a millisecond on the vector kernels (2^20 values),
/// and on the scalar reference of full Owen scrambling (2^14 values: 2^20 take 0.41 s on one
/// thread here, 2.5 M values/s).
constexpr uint64_t fast_values = uint64_t{1} << 20, slow_values = uint64_t{1} << 14;

/// Run `work(stop_token)` with the GIL released so that Ctrl-C is honoured while it runs: the
/// work goes to a thread of its own, and this thread wakes every 10 ms to let Python run its
/// signal handlers (PyErr_CheckSignals).  When one raises (KeyboardInterrupt), the work is
/// stopped through its token, waited for, and the exception re-raised with a note when an
/// output given by the caller was left partly filled.  Work of at most `inline_values` values
/// runs inline: a thread costs tens of microseconds, and inline work cannot be interrupted, so
/// callers pass a bound of a few milliseconds of their work (see fast_values, slow_values).
template <class Work>
void run_interruptibly(uint64_t values, bool caller_output, uint64_t inline_values, Work work) {
    if (values <= inline_values) {
        py::gil_scoped_release unlocked;
        work(std::stop_token{});
        return;
    }
    std::stop_source stop;
    std::exception_ptr failure;
    std::mutex m;
    std::condition_variable done_signal;
    bool done = false, interrupted = false;
    {
        py::gil_scoped_release unlocked;
        std::thread worker([&] {
            try {
                work(stop.get_token());
            } catch (...) {
                failure = std::current_exception();
            }
            std::lock_guard lock(m);
            done = true;
            done_signal.notify_all();
        });
        for (;;) {
            {
                std::unique_lock lock(m);
                if (done_signal.wait_for(lock, std::chrono::milliseconds(10), [&] { return done; }))
                    break;
            }
            py::gil_scoped_acquire locked;
            if (PyErr_CheckSignals() != 0) { // a handler raised; the error stays set
                interrupted = true;
                stop.request_stop();
                break;
            }
        }
        worker.join();
    }
    if (interrupted) {
        if (caller_output) {
            PyObject *type = nullptr, *value = nullptr, *trace = nullptr;
            PyErr_Fetch(&type, &value, &trace);
            PyErr_NormalizeException(&type, &value, &trace);
            if (value != nullptr && PyObject_HasAttrString(value, "add_note")) {
                PyObject* note = PyObject_CallMethod(
                    value, "add_note", "s",
                    "strata: the call was interrupted; out= is partly filled and must not be used");
                Py_XDECREF(note);
                PyErr_Clear();
            }
            PyErr_Restore(type, value, trace);
        }
        throw py::error_already_set();
    }
    if (failure) std::rethrow_exception(failure);
}

/// The array a call fills: a new one of `shape`, or `out` once its type, dtype (float32, or
/// uint32 when `fixed`), shape (`axes` names its axes in the message), contiguity, alignment and
/// writeability are checked.
py::array output_array(const py::object& out, const py::dtype& expected,
                       const std::vector<py::ssize_t>& shape, const std::string& axes) {
    if (out.is_none()) return py::array(expected, shape);
    if (!py::isinstance<py::array>(out))
        throw py::type_error("out must be a numpy.ndarray or None");
    py::array target = out.cast<py::array>();
    if (!target.dtype().equal(expected))
        throw py::type_error("out must have dtype " + std::string(py::str(py::handle(expected))) +
                             ", got " + std::string(py::str(py::handle(target.dtype()))));
    bool same = target.ndim() == static_cast<py::ssize_t>(shape.size());
    for (size_t i = 0; same && i < shape.size(); ++i)
        same = target.shape(static_cast<py::ssize_t>(i)) == shape[i];
    if (!same) {
        std::string want = "(", got = "(";
        for (size_t i = 0; i < shape.size(); ++i)
            want += std::to_string(shape[i]) + (i + 1 < shape.size() ? ", " : ")");
        for (py::ssize_t i = 0; i < target.ndim(); ++i)
            got += std::to_string(target.shape(i)) + (i + 1 < target.ndim() ? ", " : "");
        throw py::value_error("out must have shape " + want + " " + axes + ", got " + got + ")");
    }
    if (!(target.flags() & py::array::c_style) || !target.writeable() ||
        (reinterpret_cast<uintptr_t>(target.data()) % 4) != 0)
        throw py::value_error("out must be C-contiguous, aligned and writeable");
    return target;
}

/// A film and its engine (a strata.Film).
class film {
  public:
    film(const film_config& config, const scene_request& request, const std::string& isa)
        : engine_(config, request, isa), request_(request), isa_(isa) {}

    /// What pickling keeps: the film's configuration and request as given, and the ISA asked
    /// for ("auto" unless one was forced), so that a worker on another CPU picks its own.  The
    /// values are a pure function of the rest, so they are the same wherever it is unpickled.
    py::tuple state() const {
        const film_config& f = engine_.film();
        return py::make_tuple(pickle_version, std::string(strata::sampler_name(f.sampler)), f.seed,
                              f.width, f.height, f.spp,
                              std::string(strata::randomize_name(f.randomize)), f.jitter, f.frame,
                              f.blue_noise, request_.lens, request_.time, request_.arrays_1d,
                              request_.arrays_2d, isa_);
    }

    /// The film a state() describes, with every check of a new Film.
    static film from_state(const py::tuple& t) {
        if (t.size() != 15 || !py::isinstance<py::int_>(t[0]) || t[0].cast<int>() != pickle_version)
            throw py::value_error("not a pickled strata.Film of this version (state " +
                                  std::to_string(pickle_version) + " with 15 fields)");
        const auto name = t[1].cast<std::string>(), mode = t[6].cast<std::string>();
        return make(name, t[3], t[4], t[5], t[2], t[10].cast<bool>(), t[11].cast<bool>(), t[12],
                    t[13], mode, t[7].cast<bool>(), t[8], t[9].cast<bool>(),
                    t[14].cast<std::string>());
    }

    static film make(const std::string& sampler, const py::object& width, const py::object& height,
                     const py::object& spp, const py::object& seed, bool lens, bool time,
                     const py::object& arrays_1d, const py::object& arrays_2d,
                     const std::string& randomize, bool jitter, const py::object& frame,
                     bool blue_noise, const std::string& isa) {
        film_config f;
        f.blue_noise = blue_noise;
        f.frame = static_cast<uint32_t>(
            bounded_integer(frame, "frame", "must be an integer", 0, UINT32_MAX));
        const auto kind = strata::parse_sampler(sampler);
        if (!kind)
            throw py::value_error("sampler must be one of " +
                                  names_of(strata::sampler_names_list()) + ", got '" +
                                  sampler.substr(0, 100) + "'");
        const auto mode = strata::parse_randomize(randomize);
        if (!mode)
            throw py::value_error("randomize must be one of " +
                                  names_of(strata::randomize_names_list()) + ", got '" +
                                  randomize.substr(0, 100) + "'");
        f.sampler = *kind;
        f.randomize = *mode;
        // Every integer is checked as a Python integer, so that 2**33 or -1 is a ValueError naming
        // the parameter and its range, not a conversion failure of the binding.
        f.width = static_cast<uint32_t>(
            bounded_integer(width, "width", "must be an integer", 1, strata::max_film_side));
        f.height = static_cast<uint32_t>(
            bounded_integer(height, "height", "must be an integer", 1, strata::max_film_side));
        f.spp = static_cast<uint32_t>(
            bounded_integer(spp, "spp", "must be an integer", 1, strata::max_spp));
        f.seed = bounded_integer(seed, "seed", "must be an integer", 0, UINT64_MAX);
        f.jitter = jitter;
        scene_request r;
        r.lens = lens;
        r.time = time;
        r.arrays_1d = array_sizes(arrays_1d, "arrays_1d");
        r.arrays_2d = array_sizes(arrays_2d, "arrays_2d");
        return film(f, r, isa);
    }

    static film from_scene(const std::string& path, const std::string& isa) {
        const strata::scene s = strata::load_scene(path);
        return film(s.film, strata::sampling_for(s).request, isa);
    }

    const engine& get() const { return engine_; }
    const scene_request& request() const { return request_; }

    std::vector<std::string> columns() const {
        std::vector<std::string> out;
        for (const strata::column& c : engine_.layout().columns)
            out.push_back(c.name);
        return out;
    }

    /// generate(): the rows asked for, into `out` or a new array.
    py::array generate(const py::object& threads_object, const py::object& dtype,
                       const py::object& rows, const py::object& out,
                       const std::string& layout_name) const {
        if (layout_name != "interleaved" && layout_name != "planes")
            throw py::value_error("layout must be 'interleaved' (rows, width, spp, columns) or "
                                  "'planes' (columns, rows, width, spp), got '" +
                                  layout_name.substr(0, 100) + "'");
        const bool planes = layout_name == "planes";
        const auto threads = static_cast<uint32_t>(
            bounded_integer(threads_object, "threads", "must be an integer", 0, 1024));
        const bool fixed = wants_fixed(dtype);
        const film_config& f = engine_.film();
        uint32_t first = 0, count = f.height;
        if (!rows.is_none()) {
            if (!py::isinstance<py::slice>(rows))
                throw py::type_error("rows must be a slice of the film's rows or None");
            size_t start = 0, stop = 0, step = 0, length = 0;
            if (!rows.cast<py::slice>().compute(f.height, &start, &stop, &step, &length))
                throw py::error_already_set();
            if (step != 1 || length == 0)
                throw py::value_error("rows must be a non-empty slice with step 1 inside [0, " +
                                      std::to_string(f.height) + ")");
            first = static_cast<uint32_t>(start);
            count = static_cast<uint32_t>(length);
        }
        const auto& layout = engine_.layout();
        const auto columns = static_cast<py::ssize_t>(layout.columns.size());
        const std::vector<py::ssize_t> shape =
            planes ? std::vector<py::ssize_t>{columns, count, f.width, layout.spp}
                   : std::vector<py::ssize_t>{count, f.width, layout.spp, columns};
        py::array target =
            output_array(out, fixed ? py::dtype::of<uint32_t>() : py::dtype::of<float>(), shape,
                         planes ? "(columns, rows, width, spp)" : "(rows, width, spp, columns)");
        const size_t values = static_cast<size_t>(target.size());
        void* data = target.mutable_data();
        run_interruptibly(values, !out.is_none(), engine_.vectorized() ? fast_values : slow_values,
                          [&](std::stop_token stop) {
                              const std::span floats(static_cast<float*>(data), values);
                              const std::span fractions(static_cast<uint32_t*>(data), values);
                              if (planes && fixed)
                                  engine_.fill_planes_fixed(first, count, fractions, threads, stop);
                              else if (planes)
                                  engine_.fill_planes(first, count, floats, threads, stop);
                              else if (fixed)
                                  engine_.fill_interleaved_fixed(first, count, fractions, threads,
                                                                 stop);
                              else
                                  engine_.fill_interleaved(first, count, floats, threads, stop);
                          });
        return target;
    }

    /// draw(): `size`-D values at `dimension` for the rays (pixels[i], samples[i]).
    py::array draw(const py::object& pixels, const py::object& samples,
                   const py::object& dimension_object, const py::object& size_object,
                   const py::object& dtype, const py::object& out,
                   const py::object& threads_object) const {
        constexpr const char* integer = "must be an integer";
        const auto threads =
            static_cast<uint32_t>(bounded_integer(threads_object, "threads", integer, 0, 1024));
        const uint64_t size = bounded_integer(size_object, "size", integer, 0, UINT64_MAX);
        if (size != 1 && size != 2)
            throw py::value_error("size must be 1 or 2, got " + std::to_string(size));
        const auto dimension = static_cast<uint32_t>(
            bounded_integer(dimension_object, "dimension", integer, 0, UINT32_MAX));
        if (uint64_t{dimension} + size > strata::max_draw_dimension)
            throw py::value_error(
                "dimension must be in [0, " + std::to_string(strata::max_draw_dimension - size) +
                "] for a " + std::to_string(size) + "D draw, got " + std::to_string(dimension));
        const bool fixed = wants_fixed(dtype);
        const std::vector<uint32_t> px = indices(pixels, "pixels"),
                                    sx = indices(samples, "samples");
        if (px.size() != sx.size())
            throw py::value_error("pixels and samples must have the same length, got " +
                                  std::to_string(px.size()) + " and " + std::to_string(sx.size()));
        const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(size),
                                             static_cast<py::ssize_t>(px.size())};
        py::array target = output_array(
            out, fixed ? py::dtype::of<uint32_t>() : py::dtype::of<float>(), shape, "(size, rays)");
        const std::vector<strata::draw_request> draws{{dimension, static_cast<uint32_t>(size)}};
        const size_t values = static_cast<size_t>(target.size());
        void* data = target.mutable_data();
        {
            const py::gil_scoped_release release;
            if (fixed)
                engine_.draw_fixed(px, sx, draws, std::span(static_cast<uint32_t*>(data), values),
                                   threads);
            else
                engine_.draw(px, sx, draws, std::span(static_cast<float*>(data), values), threads);
        }
        return target;
    }

  private:
    /// A 1-D array of integers that fit 32 bits unsigned, as a vector (ValueError / TypeError
    /// naming `name`).
    static std::vector<uint32_t> indices(const py::object& values, const std::string& name) {
        const py::array a = py::array::ensure(values);
        if (!a) throw py::type_error(name + " must be a 1-D array of integers");
        const char kind = a.dtype().kind();
        if (kind != 'i' && kind != 'u')
            throw py::type_error(name + " must hold integers, got dtype " +
                                 std::string(py::str(py::handle(a.dtype()))));
        if (a.ndim() != 1)
            throw py::value_error(name + " must be 1-D, got " + std::to_string(a.ndim()) +
                                  " dimensions");
        std::vector<uint32_t> out(static_cast<size_t>(a.shape(0)));
        auto check = [&](auto typed) {
            const auto view = typed.template unchecked<1>();
            for (py::ssize_t i = 0; i < view.shape(0); ++i) {
                const auto v = view(i);
                if (v < 0 || static_cast<uint64_t>(v) > UINT32_MAX)
                    throw py::value_error(name + "[" + std::to_string(i) +
                                          "] must be in [0, 2^32 - 1], got " + std::to_string(v));
                out[static_cast<size_t>(i)] = static_cast<uint32_t>(v);
            }
        };
        if (kind == 'u')
            check(py::array_t<uint64_t, py::array::forcecast>::ensure(a));
        else
            check(py::array_t<int64_t, py::array::forcecast>::ensure(a));
        return out;
    }

    static constexpr int pickle_version = 1;

    engine engine_;
    scene_request request_;
    std::string isa_; ///< As asked for: "auto" or a name.
};

py::array points(const std::string& sequence, const py::object& count_object,
                 const py::object& start, const py::object& dims, const std::string& scramble,
                 const py::object& seed, const py::object& scramble_seed, const py::object& dtype,
                 const py::object& total, const py::object& out_object,
                 const py::object& threads_object) {
    constexpr const char* integer = "must be an integer";
    const auto threads =
        static_cast<int>(bounded_integer(threads_object, "threads", integer, 0, 1024));
    strata::apps::points_request r;
    r.sequence = sequence;
    r.count = bounded_integer(count_object, "count", integer, 1, uint64_t{1} << 40, "",
                              "[1, 2^40]"); // check_points' words
    const uint64_t count = r.count;
    r.start = bounded_integer(start, "start", integer, 0, UINT64_MAX);
    r.dims = bounded_integer(dims, "dims", integer, 1, UINT32_MAX);
    r.scramble = scramble;
    r.seed = bounded_integer(seed, "seed", integer, 0, UINT64_MAX);
    if (!scramble_seed.is_none())
        r.scramble_seed = static_cast<uint32_t>(
            bounded_integer(scramble_seed, "scramble_seed", integer, 0, UINT32_MAX));
    r.total = bounded_integer(total, "total", integer, 0, uint64_t{1} << 40, "", "[0, 2^40]");
    strata::apps::check_points(r, "");
    const py::dtype d = py::dtype::from_args(dtype);
    const bool single = d.equal(py::dtype::of<float>());
    if (!single && !d.equal(py::dtype::of<double>()))
        throw py::type_error("dtype must be numpy.float32 or numpy.float64, got " +
                             std::string(py::str(py::handle(d))));
    if (count > (uint64_t{1} << 32) / std::max<uint64_t>(r.dims, 1))
        throw py::value_error("count * dims must be at most 2^32 values in one call, got " +
                              std::to_string(count) + " x " + std::to_string(r.dims));
    const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count),
                                         static_cast<py::ssize_t>(r.dims)};
    py::array out = output_array(out_object, d, shape, "(count, dims)");
    void* data = out.mutable_data();
    // Full Owen scrambling is the one scramble whose points the scalar reference computes.
    run_interruptibly(
        count * r.dims, !out_object.is_none(), scramble == "owen" ? slow_values : fast_values,
        [&](std::stop_token stop) {
            auto fill = [&] {
                if (single)
                    strata::apps::fill_points(r, 0, count, static_cast<float*>(data), stop);
                else
                    strata::apps::fill_points(r, 0, count, static_cast<double*>(data), stop);
            };
            if (threads == 0) return fill();
            tbb::task_arena arena(threads);
            arena.execute(fill);
        });
    return out;
}

/// The strata.Film behind `self`, or TypeError.  pybind11 gives an object made by Film.__new__
/// alone (no __init__) raw, unconstructed memory for its C++ value, so every method and property
/// of Film goes through here (on_film) instead of trusting its `self`.
bool initialised(py::handle self) {
    auto* instance = reinterpret_cast<py::detail::instance*>(self.ptr());
    const auto v_h = instance->get_value_and_holder(py::detail::get_type_info(typeid(film)), false);
    return v_h && v_h.holder_constructed();
}

const film& live(py::handle self) {
    if (!py::isinstance<film>(self))
        throw py::type_error("expected a strata.Film, got " +
                             std::string(py::str(py::type::of(self))));
    if (!initialised(self))
        throw py::type_error("this strata.Film is not initialised (made by Film.__new__ without "
                             "__init__): create it with strata.Film(...) or "
                             "strata.Film.from_scene(path)");
    return self.cast<const film&>();
}

/// A function of a film as a method that checks its `self` first (see live()).
template <class R, class... A>
auto on_film(R (*fn)(const film&, A...)) {
    return [fn](py::handle self, A... a) -> R { return fn(live(self), std::forward<A>(a)...); };
}
template <class R, class... A>
auto on_film(R (film::*fn)(A...) const) {
    return [fn](py::handle self, A... a) -> R { return (live(self).*fn)(std::forward<A>(a)...); };
}

} // namespace

PYBIND11_MODULE(_strata, m) {
    m.doc() = "strata: stratified and low-discrepancy sample patterns (native part)";
    m.attr("version") = strata::version_string;
    m.def("samplers", &strata::sampler_names_list, "The sampler names, in table order.");
    m.def("randomize_modes", &strata::randomize_names_list, "The randomize mode names.");
    m.def("sequences", &strata::apps::point_sequences, "The sequence names of points().");
    m.def(
        "max_dims",
        [](const std::string& sequence) -> uint64_t {
            if (sequence == "vdc") return 1;
            if (sequence == "sobol02") return 2;
            if (sequence == "sobol") return strata::sobol_dimensions;
            const auto& names = strata::apps::point_sequences();
            if (std::find(names.begin(), names.end(), sequence) == names.end())
                throw py::value_error("sequence must be one of " + names_of(names) + ", got '" +
                                      sequence.substr(0, 100) + "'");
            return strata::prime_count() + (sequence.rfind("hammersley", 0) == 0 ? 1 : 0);
        },
        py::arg("sequence"), "The most coordinates points() gives `sequence` (its dims bound).");
    m.def(
        "isas",
        [] {
            std::vector<std::string> out;
            for (const strata::isa_info& i : strata::list_isas())
                if (i.supported) out.push_back(i.name);
            return out;
        },
        "The implementations this CPU runs (\"scalar\" is the reference).");

    auto film_class =
        py::class_<film>(m, "Film", R"(A film and its sampler: pixels x samples x dimensions.

Only the dimensions the scene calls for become columns: image.x, image.y, then lens.u, lens.v
(lens=True), time (time=True), then the integrator arrays in request order.

Parameters
----------
sampler : str
    One of strata.samplers() (default "zero-two").
width, height : int
    Film size in pixels, each in [1, 2^20] (default 64).
spp : int
    Samples per pixel in [1, 2^24]; samplers that need a power of two round it up (spp and
    warnings say so).
seed : int
    Randomization seed in [0, 2^64 - 1].
lens, time : bool
    Whether the scene has a thin lens (lens.u, lens.v) and a shutter (time).
arrays_1d, arrays_2d : sequence of int
    Integrator arrays: one column per value, each size in [1, 2^16].
randomize : str
    One of strata.randomize_modes(); "default" is the sampler's own.
jitter : bool
    stratified and lhs: False puts each sample at its stratum's centre.
frame : int
    Animation frame in [0, 2^32 - 1]: an independent randomization per frame.
blue_noise : bool
    Pixel keys and ranks from the sampler's blue-noise table (lattice, pmj02, sobol).
isa : str
    "auto" or one of strata.isas(); the values are the same on every ISA.

Raises
------
ValueError
    A parameter out of its range, named with the range (also for integers past 64 bits).
TypeError
    A float or string where an integer belongs.

Films pickle (their configuration, not their values), so they can be shipped to workers:
see Film.to_dask and strata.dask.)")
            .def(py::init(&film::make), py::kw_only(), py::arg("sampler") = "zero-two",
                 py::arg("width") = py::int_(64), py::arg("height") = py::int_(64),
                 py::arg("spp") = py::int_(16), py::arg("seed") = py::int_(0),
                 py::arg("lens") = false, py::arg("time") = false,
                 py::arg("arrays_1d") = py::tuple(), py::arg("arrays_2d") = py::tuple(),
                 py::arg("randomize") = "default", py::arg("jitter") = true,
                 py::arg("frame") = py::int_(0), py::arg("blue_noise") = false,
                 py::arg("isa") = "auto")
            .def(py::pickle([](const film& f) { return f.state(); },
                            [](const py::tuple& t) { return film::from_state(t); }))
            .def_static("from_scene", &film::from_scene, py::arg("path"), py::arg("isa") = "auto",
                        R"(The film and the dimensions a scene file calls for.

Parameters
----------
path : str
    A scene file (docs/scenes.md).
isa : str
    As for Film().

Returns
-------
Film

Raises
------
ValueError
    A key or value the scene format refuses, named with its place in the file.
OSError
    The file cannot be read.)")
            .def_property_readonly("columns", on_film(&film::columns),
                                   "Column names, in output order.")
            .def("column", on_film(+[](const film& f, const std::string& name) {
                     try {
                         return f.get().layout().index_of(name);
                     } catch (const std::out_of_range& e) {
                         throw py::value_error(e.what());
                     }
                 }),
                 py::arg("name"), R"(The index of a column in the last axis of generate()'s array.

Parameters
----------
name : str
    A name from Film.columns, e.g. "lens.u".

Returns
-------
int

Raises
------
ValueError
    The film has no such column (the message lists the columns).)")
            .def_property_readonly(
                "spp", on_film(+[](const film& f) { return f.get().layout().spp; }),
                "Effective samples per pixel (rounded up where a sampler needs).")
            .def_property_readonly("strata", on_film(+[](const film& f) {
                                       return py::make_tuple(f.get().layout().strata_x,
                                                             f.get().layout().strata_y);
                                   }),
                                   "stratified: the (nx, ny) strata of 2D camera dimensions.")
            .def_property_readonly(
                "warnings", on_film(+[](const film& f) { return f.get().layout().warnings; }),
                "Roundings applied to the request.")
            .def_property_readonly(
                "isa", on_film(+[](const film& f) { return std::string(f.get().isa()); }),
                "The implementation in use.")
            .def_property_readonly(
                "vectorized", on_film(+[](const film& f) { return f.get().vectorized(); }),
                "Whether the film runs on vector kernels (else on the scalar reference: the same "
                "values).")
            .def_property_readonly(
                "reference_reason",
                on_film(+[](const film& f) { return std::string(f.get().reference_reason()); }),
                "Why the film runs on the scalar reference (\"\" when vectorized).")
            .def_property_readonly("width",
                                   on_film(+[](const film& f) { return f.get().film().width; }))
            .def_property_readonly("height",
                                   on_film(+[](const film& f) { return f.get().film().height; }))
            .def_property_readonly("sampler", on_film(+[](const film& f) {
                                       return std::string(
                                           strata::sampler_name(f.get().film().sampler));
                                   }))
            .def_property_readonly("randomize", on_film(+[](const film& f) {
                                       return std::string(
                                           strata::randomize_name(f.get().film().randomize));
                                   }))
            .def_property_readonly("seed",
                                   on_film(+[](const film& f) { return f.get().film().seed; }))
            .def_property_readonly(
                "frame", on_film(+[](const film& f) { return f.get().film().frame; }),
                "The animation frame: an independent randomization per frame; 0 the seed's own.")
            .def_property_readonly(
                "blue_noise", on_film(+[](const film& f) { return f.get().film().blue_noise; }),
                "Whether pixel keys and ranks come from the sampler's blue-noise table (lattice, "
                "pmj02, sobol): pixel errors are blue noise at low spp.")
            .def_property_readonly("shape", on_film(+[](const film& f) {
                                       const auto& l = f.get().layout();
                                       return py::make_tuple(f.get().film().height,
                                                             f.get().film().width, l.spp,
                                                             l.columns.size());
                                   }),
                                   "(height, width, spp, columns): the shape generate() returns.")
            .def(
                "generate", on_film(&film::generate), py::kw_only(),
                py::arg("threads") = py::int_(0),
                py::arg("dtype") = py::module_::import("numpy").attr("float32"),
                py::arg("rows") = py::none(), py::arg("out") = py::none(),
                py::arg("layout") = "interleaved",
                R"(Fill the film (or rows=slice(a, b) of it) into an array of shape (rows, W, spp, D).

Parameters
----------
threads : int
    Worker threads in [0, 1024]; 0 uses every core.  The values never depend on it.
dtype : numpy.float32 or numpy.uint32
    The library's floats (round toward zero, never 1.0) or the 32-bit fractions they come from.
rows : slice or None
    A slice of the film's rows with step 1; None for all of them.
out : numpy.ndarray or None
    An array of the result's shape and dtype, C-contiguous and writeable, filled in place.
layout : {"interleaved", "planes"}
    "interleaved": (rows, W, spp, D), a sample's columns side by side.  "planes": (D, rows, W,
    spp), each column one plane, which the kernels store in place with no second pass: the
    fastest way to a whole film in one array (docs/python.md has the figures).

Returns
-------
numpy.ndarray
    `out` when given, else a new array.

Raises
------
ValueError
    threads out of range, a bad slice, a bad layout, or an out of the wrong shape, layout or
    flags.
TypeError
    dtype is neither float32 nor uint32, out is not an ndarray of that dtype, or rows is not a
    slice.
KeyboardInterrupt
    Ctrl-C: the engine stops within milliseconds (the GIL is released while it runs).)");

    film_class.def(
        "draw", on_film(&film::draw), py::arg("pixels"), py::arg("samples"), py::arg("dimension"),
        py::arg("size") = py::int_(1), py::kw_only(),
        py::arg("dtype") = py::module_::import("numpy").attr("float32"),
        py::arg("out") = py::none(), py::arg("threads") = py::int_(0),
        R"(Draw the size-D values (1 or 2) at `dimension` for a batch of rays, shape (size, n).

The values are a pure function of (sampler, seed, pixel, sample, dimension): the film's image
is the 2D draw at 0, lens the 2D draw at 2, time the 1D draw at 4, and a path's own dimensions
start at 5 (pbrt-v4's wavefront integrator draws depth k from 6 + 7k).  Every dimension + size
<= 65536 is defined for every film, whatever its effects.

Parameters
----------
pixels : array_like of int
    Flat pixel indices y * width + x, 1-D, any integer dtype; any order, duplicates allowed.
samples : array_like of int
    Sample indices below Film.spp, the same length.
dimension : int
    The draw's first dimension, in [0, 65536 - size].
size : int
    1 or 2 (a 2D draw is one jointly stratified pattern).
dtype : numpy.float32 or numpy.uint32
    Floats or the 32-bit fractions.
out : numpy.ndarray or None
    An array of shape (size, n) and that dtype, C-contiguous and writeable.
threads : int
    Worker threads in [0, 1024]; 0 uses every core.  The GIL is released meanwhile.

Returns
-------
numpy.ndarray
    Shape (size, n): row j is component j of every ray's draw.

Raises
------
ValueError
    A pixel or sample out of range, a dimension past the bound, a size not 1 or 2, lengths
    that differ, or a bad out, named, before anything is written.
TypeError
    Non-integer indices or a wrong dtype.)");

    // pybind11 ignores a second __init__ on a live object without a word: say so instead.
    const py::object native_init = film_class.attr("__init__");
    const std::string init_doc = py::str(native_init.attr("__doc__"));
    film_class.attr("__init__") = py::cpp_function(
        [native_init](py::handle self, py::args args, py::kwargs kwargs) {
            if (py::isinstance<film>(self) && initialised(self))
                throw py::type_error("strata.Film.__init__ was called on a Film that is already "
                                     "initialised: make a new strata.Film instead");
            native_init(self, *args, **kwargs);
        },
        // Not named "__init__": pybind11 gives functions of that name its constructor dispatch,
        // which returns before the body on an object already initialised.
        py::is_method(film_class), py::name("init_once"), py::doc(init_doc.c_str()));

    m.def("points", &points, py::arg("sequence"), py::arg("count"), py::arg("start") = py::int_(0),
          py::arg("dims") = py::int_(1), py::arg("scramble") = "none",
          py::arg("seed") = py::int_(0), py::arg("scramble_seed") = py::none(),
          py::arg("dtype") = py::module_::import("numpy").attr("float64"),
          py::arg("total") = py::int_(0), py::kw_only(), py::arg("out") = py::none(),
          py::arg("threads") = py::int_(0),
          R"(Points start .. start + count - 1 of a sequence, shape (count, dims).

The values of `strata points` (float32 bit-identical to its .npy).

Parameters
----------
sequence : str
    One of strata.sequences(): vdc, sobol02, sobol, halton, hammersley, halton-zaremba,
    hammersley-zaremba.
count : int
    Points, in [1, 2^40].
start : int
    The first point's index; start + count - 1 stays below 2^64 (2^52 for sobol, 2^40 for the
    Hammersley sets).
dims : int
    Coordinates per point, in [1, strata._strata.max_dims(sequence)] (vdc 1, sobol02 2).
scramble : str
    "none", "xor", and per sequence "fast-owen" and "owen" (sobol) or "digit-permutation"
    (the Halton family).
seed : int
    The scramble's seed in [0, 2^64 - 1].
scramble_seed : int or None
    sobol only: the raw 32-bit seed of every dimension instead of one derived from `seed`.
dtype : numpy.float64 or numpy.float32
    float64 holds 53 bits of every radical inverse and the 32-bit Sobol' fractions exactly;
    float32 is the library's round-toward-zero float.
total : int
    The Hammersley sets' size N (first coordinate i / N; 0: start + count), so a set drawn in
    pieces equals the set drawn whole; 0 for the other sequences.
out : numpy.ndarray or None
    An array of shape (count, dims) and the dtype, C-contiguous and writeable, filled in place:
    reusing one spares a fresh array's page faults, which at 512 MB cost more than the points.
threads : int
    Worker threads in [0, 1024]; 0 uses every core.  The values never depend on it.

Returns
-------
numpy.ndarray
    Shape (count, dims): `out` when given.

Raises
------
ValueError
    A parameter out of its range or a scramble the sequence does not take, named with what is
    allowed.
TypeError
    A float or string where an integer belongs, or another dtype.
KeyboardInterrupt
    Ctrl-C stops a long call within milliseconds.)");
}

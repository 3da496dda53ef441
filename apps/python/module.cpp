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

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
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

std::vector<uint32_t> array_sizes(const py::object& sizes, const char* name) {
    std::vector<uint32_t> out;
    for (const py::handle item : sizes) {
        if (!py::isinstance<py::int_>(item))
            throw py::type_error(std::string(name) + " must hold integers, got " +
                                 std::string(py::str(py::type::of(item))));
        const long long n = item.cast<long long>();
        if (n < 1 || n > strata::max_array_size)
            throw py::value_error(std::string(name) + " sizes must be in [1, " +
                                  std::to_string(strata::max_array_size) + "], got " +
                                  std::to_string(n));
        out.push_back(static_cast<uint32_t>(n));
    }
    return out;
}

/// A film and its engine (a strata.Film).
class film {
  public:
    film(const film_config& config, const scene_request& request, const std::string& isa)
        : engine_(config, request, isa), request_(request) {}

    static film make(const std::string& sampler, uint32_t width, uint32_t height, uint32_t spp,
                     uint64_t seed, bool lens, bool time, const py::object& arrays_1d,
                     const py::object& arrays_2d, const std::string& randomize, bool jitter,
                     const std::string& isa) {
        film_config f;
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
        f.width = width;
        f.height = height;
        f.spp = spp;
        f.seed = seed;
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
    py::array generate(uint32_t threads, const py::object& dtype, const py::object& rows,
                       const py::object& out) const {
        if (threads > 1024)
            throw py::value_error("threads must be in [0, 1024], got " + std::to_string(threads));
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
        const std::vector<py::ssize_t> shape{count, f.width, layout.spp,
                                             static_cast<py::ssize_t>(layout.columns.size())};
        py::array target;
        if (out.is_none()) {
            target = fixed ? py::array(py::dtype::of<uint32_t>(), shape)
                           : py::array(py::dtype::of<float>(), shape);
        } else {
            if (!py::isinstance<py::array>(out))
                throw py::type_error("out must be a numpy.ndarray or None");
            target = out.cast<py::array>();
            const py::dtype expected = fixed ? py::dtype::of<uint32_t>() : py::dtype::of<float>();
            if (!target.dtype().equal(expected))
                throw py::type_error("out must have dtype " +
                                     std::string(py::str(py::handle(expected))) + ", got " +
                                     std::string(py::str(py::handle(target.dtype()))));
            bool same = target.ndim() == 4;
            for (int i = 0; same && i < 4; ++i)
                same = target.shape(i) == shape[i];
            if (!same) {
                std::string want = "(", got = "(";
                for (size_t i = 0; i < shape.size(); ++i)
                    want += std::to_string(shape[i]) + (i + 1 < shape.size() ? ", " : ")");
                for (py::ssize_t i = 0; i < target.ndim(); ++i)
                    got += std::to_string(target.shape(i)) + (i + 1 < target.ndim() ? ", " : "");
                throw py::value_error("out must have shape " + want +
                                      " (rows, width, spp, "
                                      "columns), got " +
                                      got + ")");
            }
            const int flags = py::array::c_style;
            if (!(target.flags() & flags) || !target.writeable() ||
                (reinterpret_cast<uintptr_t>(target.data()) % 4) != 0)
                throw py::value_error("out must be C-contiguous, aligned and writeable");
        }
        const size_t values = static_cast<size_t>(target.size());
        void* data = target.mutable_data();
        {
            py::gil_scoped_release unlocked;
            if (fixed)
                engine_.fill_interleaved_fixed(
                    first, count, std::span(static_cast<uint32_t*>(data), values), threads);
            else
                engine_.fill_interleaved(first, count, std::span(static_cast<float*>(data), values),
                                         threads);
        }
        return target;
    }

  private:
    engine engine_;
    scene_request request_;
};

py::array points(const std::string& sequence, uint64_t count, uint64_t start, uint64_t dims,
                 const std::string& scramble, uint64_t seed, std::optional<uint32_t> scramble_seed,
                 const py::object& dtype) {
    strata::apps::points_request r;
    r.sequence = sequence;
    r.count = count;
    r.start = start;
    r.dims = dims;
    r.scramble = scramble;
    r.seed = seed;
    r.scramble_seed = scramble_seed;
    strata::apps::check_points(r, "");
    const py::dtype d = py::dtype::from_args(dtype);
    const bool single = d.equal(py::dtype::of<float>());
    if (!single && !d.equal(py::dtype::of<double>()))
        throw py::type_error("dtype must be numpy.float32 or numpy.float64, got " +
                             std::string(py::str(py::handle(d))));
    if (count > (uint64_t{1} << 32) / std::max<uint64_t>(dims, 1))
        throw py::value_error("count * dims must be at most 2^32 values in one call, got " +
                              std::to_string(count) + " x " + std::to_string(dims));
    const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count),
                                         static_cast<py::ssize_t>(dims)};
    py::array out = single ? py::array(py::dtype::of<float>(), shape)
                           : py::array(py::dtype::of<double>(), shape);
    void* data = out.mutable_data();
    {
        py::gil_scoped_release unlocked;
        if (single)
            strata::apps::fill_points(r, 0, count, static_cast<float*>(data));
        else
            strata::apps::fill_points(r, 0, count, static_cast<double*>(data));
    }
    return out;
}

} // namespace

PYBIND11_MODULE(_strata, m) {
    m.doc() = "strata: stratified and low-discrepancy sample patterns (native part)";
    m.attr("version") = strata::version_string;
    m.def("samplers", &strata::sampler_names_list, "The sampler names, in table order.");
    m.def("randomize_modes", &strata::randomize_names_list, "The randomize mode names.");
    m.def("sequences", &strata::apps::point_sequences, "The sequence names of points().");
    m.def(
        "isas",
        [] {
            std::vector<std::string> out;
            for (const strata::isa_info& i : strata::list_isas())
                if (i.supported) out.push_back(i.name);
            return out;
        },
        "The implementations this CPU runs (\"scalar\" is the reference).");

    py::class_<film>(m, "Film", R"(A film and its sampler: pixels x samples x dimensions.

Only the dimensions the scene calls for become columns: image.x, image.y, then lens.u, lens.v
(lens=True), time (time=True), then the integrator arrays in request order.)")
        .def(py::init(&film::make), py::kw_only(), py::arg("sampler") = "zero-two",
             py::arg("width") = 64, py::arg("height") = 64, py::arg("spp") = 16,
             py::arg("seed") = 0, py::arg("lens") = false, py::arg("time") = false,
             py::arg("arrays_1d") = py::tuple(), py::arg("arrays_2d") = py::tuple(),
             py::arg("randomize") = "default", py::arg("jitter") = true, py::arg("isa") = "auto")
        .def_static("from_scene", &film::from_scene, py::arg("path"), py::arg("isa") = "auto",
                    "The film and the dimensions a scene file calls for.")
        .def_property_readonly("columns", &film::columns, "Column names, in output order.")
        .def(
            "column",
            [](const film& f, const std::string& name) { return f.get().layout().index_of(name); },
            py::arg("name"), "The index of a column (KeyError-free: ValueError when absent).")
        .def_property_readonly(
            "spp", [](const film& f) { return f.get().layout().spp; },
            "Effective samples per pixel (rounded up where a sampler needs).")
        .def_property_readonly(
            "strata",
            [](const film& f) {
                return py::make_tuple(f.get().layout().strata_x, f.get().layout().strata_y);
            },
            "stratified: the (nx, ny) strata of 2D camera dimensions.")
        .def_property_readonly(
            "warnings", [](const film& f) { return f.get().layout().warnings; },
            "Roundings applied to the request.")
        .def_property_readonly(
            "isa", [](const film& f) { return std::string(f.get().isa()); },
            "The implementation in use.")
        .def_property_readonly("width", [](const film& f) { return f.get().film().width; })
        .def_property_readonly("height", [](const film& f) { return f.get().film().height; })
        .def_property_readonly(
            "sampler",
            [](const film& f) { return std::string(strata::sampler_name(f.get().film().sampler)); })
        .def_property_readonly("randomize",
                               [](const film& f) {
                                   return std::string(
                                       strata::randomize_name(f.get().film().randomize));
                               })
        .def_property_readonly("seed", [](const film& f) { return f.get().film().seed; })
        .def_property_readonly(
            "shape",
            [](const film& f) {
                const auto& l = f.get().layout();
                return py::make_tuple(f.get().film().height, f.get().film().width, l.spp,
                                      l.columns.size());
            },
            "(height, width, spp, columns): the shape generate() returns.")
        .def("generate", &film::generate, py::kw_only(), py::arg("threads") = 0,
             py::arg("dtype") = py::module_::import("numpy").attr("float32"),
             py::arg("rows") = py::none(), py::arg("out") = py::none(),
             R"(Fill the film (or rows=slice(a, b) of it) into an array of shape (rows, W, spp, D).

dtype numpy.float32 (the library's floats, never 1.0) or numpy.uint32 (the 32-bit fractions).
out: an array of that shape and dtype, C-contiguous and writeable, filled in place.  The GIL is
released while the engine runs on `threads` workers (0: all cores).)");

    m.def("points", &points, py::arg("sequence"), py::arg("count"), py::arg("start") = 0,
          py::arg("dims") = 1, py::arg("scramble") = "none", py::arg("seed") = 0,
          py::arg("scramble_seed") = py::none(),
          py::arg("dtype") = py::module_::import("numpy").attr("float64"),
          R"(Points start .. start + count - 1 of a sequence, shape (count, dims).

The values of `strata points` (float32 bit-identical to its .npy); float64 keeps the 32-bit
fractions exactly.)");
}

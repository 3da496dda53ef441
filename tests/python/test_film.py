# SPDX-License-Identifier: MIT
"""strata.Film: bit-identical to the CLI's .npy, in place, by rows, from threads, and its errors."""
import os
import threading

import numpy as np
import pytest

import strata


def film_args(sampler, mode):
    return dict(sampler=sampler, width=7, height=5, spp=6, seed=11, lens=True, time=True,
                arrays_1d=(3,), arrays_2d=(2,), randomize=mode)


def cli_args(sampler, mode):
    return ["generate", "--sampler", sampler, "--width", "7", "--height", "5", "--spp", "6",
            "--seed", "11", "--lens", "--time", "--array1d", "3", "--array2d", "2",
            "--randomize", mode]


@pytest.mark.parametrize("sampler", strata.samplers())
def test_every_sampler_is_bit_identical_to_the_cli(sampler, cli, tmp_path):
    mode = "default"
    film = strata.Film(**film_args(sampler, mode))
    ours = film.generate()
    theirs = cli(cli_args(sampler, mode), tmp_path / f"{sampler}.npy")
    assert ours.shape == theirs.shape == film.shape
    assert ours.dtype == np.float32
    assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32))


def to_unit_float(u):
    """strata's documented conversion: the largest float <= u / 2^32 (keep 24 significant bits)."""
    u = u.astype(np.uint64)
    smear = u.copy()
    for shift in (1, 2, 4, 8, 16):
        smear |= smear >> np.uint64(shift)
    kept = u & ~(smear >> np.uint64(24))
    return (kept.astype(np.float64) * 2.0**-32).astype(np.float32)


def test_fixed_point_output_converts_to_the_floats():
    film = strata.Film(sampler="sobol", width=9, height=4, spp=16, lens=True)
    fixed = film.generate(dtype=np.uint32)
    floats = film.generate()
    assert fixed.dtype == np.uint32
    assert np.array_equal(to_unit_float(fixed).view(np.uint32), floats.view(np.uint32))
    assert floats.max() < 1.0


def test_rows_and_out_fill_in_place():
    film = strata.Film(sampler="zero-two", width=10, height=9, spp=4, time=True)
    whole = film.generate()
    part = film.generate(rows=slice(3, 7))
    assert np.array_equal(part, whole[3:7])
    out = np.full(film.shape, 7.0, dtype=np.float32)
    returned = film.generate(out=out, threads=1)
    assert returned is out or np.shares_memory(returned, out)
    assert np.array_equal(out, whole)
    rows_out = np.empty((2,) + film.shape[1:], dtype=np.uint32)
    film.generate(rows=slice(7, None), dtype=np.uint32, out=rows_out)
    assert np.array_equal(to_unit_float(rows_out), whole[7:])


def test_planes_layout_is_the_interleaved_array_with_the_column_axis_first():
    film = strata.Film(sampler="halton", width=11, height=6, spp=3, lens=True, time=True,
                       arrays_1d=(2,))
    whole = film.generate()
    planes = film.generate(layout="planes")
    assert planes.shape == (len(film.columns), 6, 11, film.spp)
    assert np.array_equal(planes.view(np.uint32), np.moveaxis(whole, 3, 0).view(np.uint32))
    part = film.generate(rows=slice(2, 5), layout="planes", dtype=np.uint32, threads=1)
    assert np.array_equal(to_unit_float(part), np.moveaxis(whole[2:5], 3, 0))
    out = np.empty((len(film.columns), 6, 11, film.spp), dtype=np.float32)
    film.generate(out=out, layout="planes")
    assert np.array_equal(out, planes)
    with pytest.raises(ValueError, match="out must have shape"):
        film.generate(out=np.empty(film.shape, dtype=np.float32), layout="planes")
    with pytest.raises(ValueError, match="layout must be"):
        film.generate(layout="tiles")


def test_four_python_threads_give_the_sequential_bits():
    film = strata.Film(sampler="zsobol", width=64, height=48, spp=16, lens=True, time=True)
    expected = film.generate(threads=1)
    results = [None] * 4

    def work(i):
        results[i] = film.generate(threads=2)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r.view(np.uint32), expected.view(np.uint32))


def test_layout_properties():
    film = strata.Film(sampler="stratified", width=2, height=3, spp=12, lens=True,
                       arrays_2d=[3])
    assert film.columns[:4] == ["image.x", "image.y", "lens.u", "lens.v"]
    assert film.column("lens.v") == 3
    assert film.strata == (4, 3)
    assert film.spp == 12 and film.width == 2 and film.height == 3
    rounded = strata.Film(sampler="zero-two", spp=100)
    assert rounded.spp == 128 and rounded.warnings and "128" in rounded.warnings[0]


def test_scene_films_match_the_cli(cli, tmp_path, source_dir):
    scene = os.path.join(source_dir, "examples", "scenes", "defocus.json")
    film = strata.Film.from_scene(scene)
    theirs = cli(["generate", "--scene", scene], tmp_path / "scene.npy")
    assert np.array_equal(film.generate().view(np.uint32), theirs.view(np.uint32))
    assert "lens.u" in film.columns


@pytest.mark.parametrize("kwargs, error, needle", [
    (dict(sampler="pmj03"), ValueError, "sampler must be one of"),
    (dict(width=0), ValueError, "width must be in [1, 1048576]"),
    (dict(spp=0), ValueError, "spp must be in [1, 16777216]"),
    (dict(randomize="sometimes"), ValueError, "randomize must be one of"),
    (dict(sampler="random", randomize="none"), ValueError, "not available for the random"),
    (dict(arrays_1d=[0]), ValueError, "arrays_1d sizes must be in [1, 65536]"),
    (dict(arrays_2d=["4"]), TypeError, "arrays_2d must hold integers"),
    (dict(isa="sse9"), ValueError, "isa"),
    (dict(width=-1), ValueError, "width must be in [1, 1048576], got -1"),
])
def test_bad_film_arguments_raise_naming_the_parameter(kwargs, error, needle):
    with pytest.raises(error) as info:
        strata.Film(**kwargs)
    assert needle in str(info.value)


def test_bad_outputs_are_refused():
    film = strata.Film(width=4, height=3, spp=2)
    with pytest.raises(ValueError, match="out must have shape"):
        film.generate(out=np.empty((3, 4, 2, 3), dtype=np.float32))
    with pytest.raises(TypeError, match="out must have dtype"):
        film.generate(out=np.empty(film.shape, dtype=np.float64))
    with pytest.raises(ValueError, match="C-contiguous"):
        film.generate(out=np.empty(film.shape[::-1], dtype=np.float32).T)
    frozen = np.empty(film.shape, dtype=np.float32)
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="writeable"):
        film.generate(out=frozen)
    with pytest.raises(TypeError, match="dtype must be numpy.float32 or numpy.uint32"):
        film.generate(dtype=np.float64)
    with pytest.raises(ValueError, match="step 1"):
        film.generate(rows=slice(0, 3, 2))
    with pytest.raises(ValueError, match="non-empty"):
        film.generate(rows=slice(2, 2))
    with pytest.raises(TypeError, match="rows must be a slice"):
        film.generate(rows=[0, 1])
    with pytest.raises(ValueError, match="threads must be in"):
        film.generate(threads=5000)


def test_one_version_everywhere():
    # The module's version is the library's (include/strata/version.hpp), which project() reads.
    expected = os.environ.get("STRATA_PROJECT_VERSION")
    if expected is None:
        pytest.skip("STRATA_PROJECT_VERSION is set by ctest")
    assert strata.__version__ == strata.version == expected


def test_vectorized_is_reported():
    # Full Owen scrambling runs on the scalar reference on every ISA, and the film says so.
    owen = strata.Film(sampler="zero-two", randomize="owen", width=4, height=4, spp=4)
    assert owen.vectorized is False and "randomize owen" in owen.reference_reason
    scalar = strata.Film(width=4, height=4, spp=4, isa="scalar")
    assert scalar.vectorized is False and scalar.reference_reason == "the scalar ISA was selected"
    best = strata.Film(width=4, height=4, spp=4)
    assert best.vectorized == (best.isa != "scalar")
    assert best.reference_reason == ("" if best.vectorized else best.reference_reason)

# SPDX-License-Identifier: MIT
"""strata.Film.draw: the film's own bits for its camera columns, the CLI's `strata draw` values for
path dimensions, any integer dtype, invariance under order and split, and its errors."""
import json

import numpy as np
import pytest

import strata


@pytest.mark.parametrize("sampler", strata.samplers())
def test_camera_draws_are_the_films_columns(sampler):
    film = strata.Film(sampler=sampler, width=6, height=4, spp=8, seed=3, lens=True, time=True)
    whole = film.generate(dtype=np.uint32)  # (H, W, spp, 5)
    h, w, spp, _ = whole.shape
    pixels = np.repeat(np.arange(h * w), spp)
    samples = np.tile(np.arange(spp), h * w)
    image = film.draw(pixels, samples, 0, 2, dtype=np.uint32)
    lens = film.draw(pixels, samples, 2, 2, dtype=np.uint32)
    time = film.draw(pixels, samples, 4, 1, dtype=np.uint32)
    flat = whole.reshape(-1, 5)
    assert np.array_equal(image, flat[:, 0:2].T)
    assert np.array_equal(lens, flat[:, 2:4].T)
    assert np.array_equal(time, flat[:, 4:5].T)


def test_path_draws_equal_the_cli(cli, tmp_path):
    rng = np.random.default_rng(5)
    rays = np.stack([rng.integers(0, 9 * 7, 50), rng.integers(0, 16, 50)], axis=1)
    np.save(tmp_path / "rays.npy", rays.astype(np.int64))
    theirs = cli(["draw", "--sampler", "sobol", "--width", "9", "--height", "7", "--spp", "16",
                  "--seed", "2", "--rays", str(tmp_path / "rays.npy"), "--draw", "9:2"],
                 tmp_path / "d.npy")
    film = strata.Film(sampler="sobol", width=9, height=7, spp=16, seed=2)
    ours = film.draw(rays[:, 0].astype(np.uint16), rays[:, 1].astype(np.int8), 9, 2)
    assert ours.shape == (2, 50) and ours.dtype == np.float32
    assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32))


def test_order_split_and_out_do_not_change_the_values():
    film = strata.Film(sampler="zero-two", width=32, height=32, spp=16, seed=9)
    rng = np.random.default_rng(1)
    pixels = rng.integers(0, 1024, 10000)
    samples = rng.integers(0, 16, 10000)
    whole = film.draw(pixels, samples, 6, 2)
    order = rng.permutation(10000)
    assert np.array_equal(film.draw(pixels[order], samples[order], 6, 2), whole[:, order])
    parts = [film.draw(pixels[a:b], samples[a:b], 6, 2, threads=1)
             for a, b in ((0, 1), (1, 4097), (4097, 10000))]
    assert np.array_equal(np.concatenate(parts, axis=1), whole)
    out = np.full((2, 10000), -1.0, dtype=np.float32)
    assert film.draw(pixels, samples, 6, 2, out=out) is not None
    assert np.array_equal(out, whole)


def test_errors_name_the_argument_and_write_nothing():
    film = strata.Film(width=8, height=4, spp=8)
    ok = np.array([0, 31]), np.array([0, 7])
    out = np.full((1, 2), 5.0, dtype=np.float32)
    cases = [
        (ValueError, "pixels[1] must be in [0, 31]", (np.array([0, 32]), ok[1], 5, 1)),
        (ValueError, "samples[1] must be in [0, 7]", (ok[0], np.array([0, 8]), 5, 1)),
        (ValueError, "pixels[0] must be in [0, 2^32 - 1]", (np.array([-1, 0]), ok[1], 5, 1)),
        (ValueError, "same length", (ok[0], np.array([0]), 5, 1)),
        (ValueError, "dimension must be in [0, 65534]", (*ok, 65535, 2)),
        (ValueError, "size must be 1 or 2", (*ok, 5, 3)),
        (TypeError, "pixels must hold integers", (np.array([0.5, 1.0]), ok[1], 5, 1)),
        (ValueError, "samples must be 1-D", (ok[0], np.zeros((2, 1), dtype=int), 5, 1)),
    ]
    for error, message, args in cases:
        with pytest.raises(error, match=message.replace("[", r"\[").replace("]", r"\]")
                           .replace("^", r"\^")):
            film.draw(*args, out=out if args[3] == 1 and len(args[0]) == 2 else None)
        assert np.all(out == 5.0), message
    with pytest.raises(TypeError, match="dtype"):
        film.draw(*ok, 5, 1, dtype=np.float64)
    with pytest.raises(ValueError, match="out must have shape"):
        film.draw(*ok, 5, 2, out=out)

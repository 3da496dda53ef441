# SPDX-License-Identifier: MIT
"""scipy's engine contract beyond the basics (issue 24): qmc_quad on every engine, d = 0, every
seed scipy takes, Sobol's bits and MAXDIM, workers=, and integers out of range as ValueErrors
naming the parameter.  Adapted from scipy 1.10's own test_qmc.py checks, run against strata."""
import numpy as np
import pytest

scipy_qmc = pytest.importorskip("scipy.stats.qmc")
from scipy.integrate._quadrature import _qmc_quad  # noqa: E402  (scipy 1.10's qmc_quad)

import strata  # noqa: E402
import strata.qmc  # noqa: E402

ENGINES = {
    "Sobol": lambda d, **kw: strata.qmc.Sobol(d, **kw),
    "Halton": lambda d, **kw: strata.qmc.Halton(d, **kw),
    "HaltonZaremba": lambda d, **kw: strata.qmc.HaltonZaremba(d, **kw),
    "Hammersley": lambda d, **kw: strata.qmc.Hammersley(d, 1024, **kw),
    "HammersleyZaremba": lambda d, **kw: strata.qmc.HammersleyZaremba(d, 1024, **kw),
}


@pytest.mark.parametrize("name", ENGINES)
def test_qmc_quad_integrates_with_every_engine(name):
    # scipy's test_qmc_quad idea: a product of cosines over [0, 1]^3, exact sin(1)^3.
    def f(x):
        return np.prod(np.cos(x), axis=-1)  # scipy 1.10 passes x of shape (n_points, d)

    engine = ENGINES[name](3, seed=11)
    result = _qmc_quad(f, [0, 0, 0], [1, 1, 1], n_points=1024, n_estimates=8, qrng=engine)
    exact = np.sin(1.0) ** 3
    # 8 x 1024 points: about 1e-5 for the sequences; Hammersley's first coordinate i / n is not
    # randomized, so its estimates share that coordinate's error (2e-4 here).
    assert abs(result.integral - exact) < 1e-3
    assert 0 < result.standard_error < 1e-3


@pytest.mark.parametrize("name", ENGINES)
def test_zero_dimensions_as_scipy(name):
    theirs = scipy_qmc.Halton(d=0, seed=1).random(5)
    ours = ENGINES[name](0, seed=1).random(5)
    assert ours.shape == theirs.shape == (5, 0)


@pytest.mark.parametrize("seed", [None, 7, np.random.default_rng(2), np.random.RandomState(3)])
@pytest.mark.parametrize("name", ENGINES)
def test_every_seed_scipy_takes(name, seed):
    sample = ENGINES[name](2, seed=seed).random(16)
    assert sample.shape == (16, 2) and 0 <= sample.min() and sample.max() < 1


def test_a_random_state_advances_as_scipy_s_engines_advance_it():
    rs = np.random.RandomState(5)
    a, b = strata.qmc.Sobol(2, seed=rs), strata.qmc.Sobol(2, seed=rs)
    assert not np.array_equal(a.random(8), b.random(8))
    again = strata.qmc.Sobol(2, seed=np.random.RandomState(5)).random(8)
    assert np.array_equal(again, strata.qmc.Sobol(2, seed=np.random.RandomState(5)).random(8))


def test_sobol_bits_and_maxdim():
    assert strata.qmc.Sobol.MAXDIM == 1024  # Joe and Kuo's directions strata holds
    full = strata.qmc.Sobol(2, seed=4).random(64)
    assert np.array_equal(strata.qmc.Sobol(2, seed=4, bits=32).random(64), full)
    coarse = strata.qmc.Sobol(2, seed=4, bits=10).random(64)
    # 10 bits: every value on the grid of 2^-10, the truncation of the 32-bit one.
    assert np.array_equal(coarse * 1024, np.floor(coarse * 1024))
    assert np.array_equal(coarse, np.floor(full * 1024) / 1024)
    with pytest.raises(ValueError, match=r"bits must be in \[1, 32\]"):
        strata.qmc.Sobol(2, bits=64)
    with pytest.raises(ValueError, match=r"d must be in \[0, 1024\]"):
        strata.qmc.Sobol(1025)


def test_workers_as_scipy_spells_it():
    a = strata.qmc.Halton(3, seed=1).random(100, workers=1)
    b = strata.qmc.Halton(3, seed=1).random(100, workers=-1)
    assert np.array_equal(a, b)


@pytest.mark.parametrize("call, message", [
    (lambda: strata.Film(width=2**33), r"width must be in \[1, 1048576\], got 8589934592"),
    (lambda: strata.Film(height=0), r"height must be in \[1, 1048576\], got 0"),
    (lambda: strata.Film(spp=-3), r"spp must be in \[1, 16777216\], got -3"),
    (lambda: strata.Film(seed=-1), r"seed must be in \[0, 18446744073709551615\], got -1"),
    (lambda: strata.points("sobol", -1), r"count must be in \[1, 2\^40\], got -1"),
    (lambda: strata.points("sobol", 4, start=-2), r"start must be in \[0, "),
    (lambda: strata.points("sobol", 4, scramble_seed=2**32), r"scramble_seed must be in \[0, "),
    (lambda: strata.qmc.Sobol(2).random(-1), "n must be a non-negative integer, got -1"),
    (lambda: strata.qmc.Hammersley(2, 0), r"n must be in \[1, 2\^40\], got 0"),
    (lambda: strata.Film().generate(threads=-1), r"threads must be in \[0, 1024\], got -1"),
    (lambda: strata.Film().draw([0], [0], -5), r"dimension must be in \[0, "),
])
def test_integers_out_of_range_are_value_errors_naming_the_parameter(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize("call, message", [
    (lambda: strata.Film(width=2.5), "width must be an integer, got <class 'float'>"),
    (lambda: strata.points("sobol", "4"), "count must be an integer, got <class 'str'>"),
    (lambda: strata.qmc.Sobol(2).random(1.5), "n must be an integer, got float"),
])
def test_integers_of_the_wrong_type_are_type_errors_naming_the_parameter(call, message):
    with pytest.raises(TypeError, match=message):
        call()


def test_column_raises_what_its_docstring_says():
    film = strata.Film()
    assert "ValueError" in strata.Film.column.__doc__
    with pytest.raises(ValueError, match="lens.u"):
        film.column("lens.u")

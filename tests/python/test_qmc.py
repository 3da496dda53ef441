# SPDX-License-Identifier: MIT
"""strata.qmc: scipy's QMCEngine contract (reset, fast_forward, random_base2, integers,
discrepancy), seeds as scipy takes them, and the values of strata.points."""
import numpy as np
import pytest

scipy_qmc = pytest.importorskip("scipy.stats.qmc")
import strata  # noqa: E402
import strata.qmc  # noqa: E402

ENGINES = [
    lambda **kw: strata.qmc.Sobol(d=3, **kw),
    lambda **kw: strata.qmc.Halton(d=3, **kw),
    lambda **kw: strata.qmc.HaltonZaremba(d=2, **kw),
    lambda **kw: strata.qmc.Hammersley(d=3, n=128, **kw),
    lambda **kw: strata.qmc.VanDerCorput(d=1, **kw),
]


@pytest.mark.parametrize("make", ENGINES)
def test_reset_and_fast_forward_give_a_fresh_engines_points(make):
    fresh = make(seed=5).random(64)
    engine = make(seed=5)
    first = engine.random(16)
    assert np.array_equal(first, fresh[:16])
    assert np.array_equal(engine.random(16), fresh[16:32])
    engine.reset()
    assert np.array_equal(engine.random(16), fresh[:16])
    engine.reset().fast_forward(40)
    assert np.array_equal(engine.random(24), fresh[40:])
    assert isinstance(engine, scipy_qmc.QMCEngine)


@pytest.mark.parametrize("make", ENGINES)
def test_scipy_functions_work_unchanged(make):
    engine = make(seed=np.random.default_rng(3))
    sample = engine.random(128)
    assert sample.shape == (128, engine.d) and 0 <= sample.min() and sample.max() < 1
    assert scipy_qmc.discrepancy(sample) < 0.05
    ints = make(seed=1).integers(l_bounds=[0] * engine.d, u_bounds=[10] * engine.d, n=32)
    assert ints.dtype.kind == "i" and ints.min() >= 0 and ints.max() < 10


def test_seeds_as_scipy_takes_them():
    a = strata.qmc.Sobol(d=2, seed=7).random(8)
    b = strata.qmc.Sobol(d=2, seed=7).random(8)
    c = strata.qmc.Sobol(d=2, seed=8).random(8)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    rng = np.random.default_rng(1)
    d, e = strata.qmc.Sobol(d=2, seed=rng), strata.qmc.Sobol(d=2, seed=rng)
    assert not np.array_equal(d.random(8), e.random(8))  # the generator advanced


def test_random_base2_keeps_balance():
    engine = strata.qmc.Sobol(d=2, seed=0)
    sample = engine.random_base2(6)
    # A (0,6,2)-net: every 8 x 8 cell of the unit square holds exactly one point.
    cells = np.floor(sample * 8).astype(int)
    assert len({(x, y) for x, y in cells}) == 64
    engine.random_base2(6)  # 128 in all: still a power of two
    with pytest.raises(ValueError, match="balance properties"):
        engine.random_base2(3)
    with pytest.warns(UserWarning, match="power of 2"):
        strata.qmc.Sobol(d=2, seed=0).random(10)


def test_values_are_strata_points():
    unscrambled = strata.qmc.Sobol(d=4, scramble=False).random(32)
    assert np.array_equal(unscrambled, strata.points("sobol", 32, dims=4))
    halton = strata.qmc.Halton(d=2, scramble=False)
    halton.fast_forward(3)
    assert np.array_equal(halton.random(5), strata.points("halton", 5, start=3, dims=2))


def test_bad_engine_arguments():
    with pytest.raises(ValueError, match=r"d must be in \[0, 1024\]"):
        strata.qmc.Sobol(d=2000)
    with pytest.raises(ValueError, match="n=16 points"):
        strata.qmc.Hammersley(d=2, n=16).random(17)

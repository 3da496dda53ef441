# SPDX-License-Identifier: MIT
"""strata.points: the CLI's values (float32 bit for bit), float64 exact fractions, errors."""
import math
from fractions import Fraction

import numpy as np
import pytest

import strata

CASES = [
    ("vdc", 1, "xor"), ("sobol02", 2, "none"), ("sobol", 5, "fast-owen"), ("sobol", 3, "owen"),
    ("halton", 4, "digit-permutation"), ("hammersley", 3, "xor"),
    ("halton-zaremba", 3, "none"), ("hammersley-zaremba", 2, "digit-permutation"),
]


@pytest.mark.parametrize("sequence, dims, scramble", CASES)
def test_points_equal_the_cli(sequence, dims, scramble, cli, tmp_path):
    for start in (0, 4294967000):
        if sequence.startswith("hammersley") and start:
            continue
        ours = strata.points(sequence, 600, start=start, dims=dims, scramble=scramble, seed=9,
                             dtype=np.float32)
        theirs = cli(["points", "--sequence", sequence, "--count", "600", "--start", str(start),
                      "--dims", str(dims), "--scramble", scramble, "--seed", "9"],
                     tmp_path / f"{sequence}-{start}.npy")
        assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32))


def test_float64_keeps_the_exact_fractions():
    # Sobol' dimension 0 is van der Corput: point i is the bit reversal of i, exactly.
    pts = strata.points("sobol", 1024, dims=1)
    expected = [int(format(i, "032b")[::-1], 2) / 2**32 for i in range(1024)]
    assert pts.dtype == np.float64
    assert pts[:, 0].tolist() == expected
    # Halton's base 3: the exact radical inverse rounded toward zero to double.
    halton = strata.points("halton", 9, dims=2)
    thirds = [Fraction(k) for k in (0, "1/3", "2/3", "1/9", "4/9", "7/9", "2/9", "5/9", "8/9")]
    for value, exact in zip(halton[:, 1].tolist(), thirds):
        assert Fraction(value) <= exact < Fraction(math.nextafter(value, 1.0))


@pytest.mark.parametrize("kwargs, error, needle", [
    (dict(sequence="sobol3", count=2), ValueError, "sequence must be one of"),
    (dict(sequence="sobol", count=0), ValueError, "count must be in [1, 2^40]"),
    (dict(sequence="sobol", count=2, dims=1025), ValueError, "dims must be in [1, 1024]"),
    (dict(sequence="vdc", count=2, dims=2), ValueError, "dims must be 1"),
    (dict(sequence="sobol02", count=2, dims=2, scramble="owen"), ValueError,
     "scramble must be one of none|xor"),
    (dict(sequence="halton", count=2, scramble_seed=3), ValueError, "scramble-seed is for"),
    (dict(sequence="sobol", count=2, start=2**52), ValueError, "at most 2^52"),
    (dict(sequence="sobol", count=2, dtype=np.int32), TypeError, "dtype must be"),
    (dict(sequence="sobol", count=2**31, dims=4), ValueError, "count * dims must be at most 2^32"),
    (dict(sequence="sobol", count=-2), ValueError, "count must be in [1, 2^40], got -2"),
])
def test_bad_points_arguments_raise(kwargs, error, needle):
    with pytest.raises(error) as info:
        strata.points(**kwargs)
    assert needle in str(info.value)


@pytest.mark.parametrize("sequence", ["hammersley", "hammersley-zaremba"])
def test_a_hammersley_set_drawn_in_pieces_is_the_set_drawn_whole(sequence):
    # Point i of a set of N has first coordinate i / N, whatever piece of the set a call draws.
    n = 1000
    whole = strata.points(sequence, n, dims=3, scramble="digit-permutation", seed=4)
    assert whole[:, 0].tolist() == [i / n for i in range(n)]
    pieces, first = [], 0
    for size in (1, 7, 250, 1, 333, 408):
        pieces.append(strata.points(sequence, size, start=first, dims=3,
                                    scramble="digit-permutation", seed=4, total=n))
        first += size
    assert first == n
    assert np.array_equal(np.concatenate(pieces), whole)


def test_hammersley_engines_draw_only_what_is_asked():
    # One point at a time, 4096 times: each call costs one point (the set was rebuilt per call
    # before, quadratic in n), and the points are the set's, in order.
    engine = strata.qmc.Hammersley(d=2, n=4096, seed=3)
    drawn = np.concatenate([engine.random(1) for _ in range(4096)])
    whole = strata.qmc.Hammersley(d=2, n=4096, seed=3).random(4096)
    assert np.array_equal(drawn, whole)
    assert drawn[:, 0].tolist() == [i / 4096 for i in range(4096)]


def test_total_is_checked():
    with pytest.raises(ValueError, match=r"total must be in \[start \+ count, 2\^40\]"):
        strata.points("hammersley", 10, start=5, total=12)
    with pytest.raises(ValueError, match="total is for the hammersley sequences"):
        strata.points("halton", 10, total=12)


@pytest.mark.parametrize("dims", [1, 15, 16, 17, 33, 1024])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_many_dimensions_are_each_dimensions_own_column(dims, dtype):
    # The rows are written by blocks of 16 columns: every column must still be its dimension,
    # whatever the block it falls in and however the rows split into chunks.
    n = 300
    pts = strata.points("sobol", n, start=11, dims=dims, scramble="fast-owen", seed=2,
                        dtype=dtype)
    for j in sorted({0, dims // 2, dims - 1}):
        alone = strata.points("sobol", n, start=11, dims=j + 1, scramble="fast-owen", seed=2,
                              dtype=dtype)
        assert np.array_equal(pts[:, j], alone[:, j])
    if dims > 16:
        big = strata.points("halton", 5000, dims=dims if dims < 1024 else 40, dtype=dtype)
        rows = strata.points("halton", 1, start=4321, dims=big.shape[1], dtype=dtype)
        assert np.array_equal(big[4321], rows[0])


def test_points_fill_out_in_place_on_any_thread_count():
    expected = strata.points("halton", 1000, dims=5, scramble="digit-permutation", seed=4)
    out = np.full((1000, 5), 7.0)
    for threads in (1, 2, 0):
        returned = strata.points("halton", 1000, dims=5, scramble="digit-permutation", seed=4,
                                 out=out, threads=threads)
        assert returned is out or np.shares_memory(returned, out)
        assert np.array_equal(out, expected)
    single = np.empty((1000, 5), dtype=np.float32)
    strata.points("sobol", 1000, dims=5, dtype=np.float32, out=single)
    assert np.array_equal(single, strata.points("sobol", 1000, dims=5, dtype=np.float32))
    with pytest.raises(ValueError, match="out must have shape"):
        strata.points("sobol", 1000, dims=4, out=out)
    with pytest.raises(TypeError, match="out must have dtype"):
        strata.points("sobol", 1000, dims=5, dtype=np.float32, out=out)
    with pytest.raises(ValueError, match="out must be C-contiguous"):
        strata.points("sobol", 1000, dims=5, out=np.empty((5, 1000)).T)
    with pytest.raises(ValueError, match="threads must be in"):
        strata.points("sobol", 10, threads=2000)

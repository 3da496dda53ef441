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
    (dict(sequence="sobol", count=-2), TypeError, ""),
])
def test_bad_points_arguments_raise(kwargs, error, needle):
    with pytest.raises(error) as info:
        strata.points(**kwargs)
    assert needle in str(info.value)

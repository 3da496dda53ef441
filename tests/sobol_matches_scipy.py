# SPDX-License-Identifier: MIT
"""ctest: strata points --sequence sobol against scipy.stats.qmc.Sobol (Debian python3-scipy, the
same Joe & Kuo direction numbers): scipy's unscrambled points, 32-bit, are in Gray-code order, so
its point i is strata's point i ^ (i >> 1).  Both are converted with strata's truncating rule."""
import json
import os
import subprocess
import sys
import tempfile

import numpy
from scipy.stats import qmc

strata = sys.argv[1]
n, dims = 1024, 1024
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "s.npy")
    subprocess.run([strata, "points", "--sequence", "sobol", "--count", str(n), "--dims",
                    str(dims), "--out", out], check=True)
    ours = numpy.load(out)
    assert json.load(open(os.path.join(tmp, "s.json")))["shape"] == [n, dims]
ref = numpy.round(qmc.Sobol(dims, scramble=False, bits=32).random(n) * 2.0**32).astype(numpy.uint64)
gray = numpy.arange(n) ^ (numpy.arange(n) >> 1)
expected = numpy.empty((n, dims), dtype=numpy.float32)
for i in range(n):
    u = ref[i]
    # strata's to_unit_float: the largest float <= u / 2^32 (24 significant bits, truncated)
    top = numpy.array([int(v).bit_length() for v in u], dtype=numpy.int64)  # 1 + log2 u
    drop = numpy.clip(top - 24, 0, None).astype(numpy.uint64)
    keep = (u >> drop) << drop
    expected[gray[i]] = (keep.astype(numpy.float64) / 2.0**32).astype(numpy.float32)
bad = int(numpy.count_nonzero(ours != expected))
print(f"sobol vs scipy: {n} points x {dims} dimensions, {bad} mismatches")
sys.exit(1 if bad else 0)

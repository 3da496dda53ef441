#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A QMC integration of 2^30 points on a Dask cluster, against the same estimate in one process.

The integrand is f(x) = prod_i (pi / 2) sin(pi x_i) over [0, 1)^4, whose integral is exactly 1;
the points are strata's scrambled Sobol' (fast Owen, seed 1) in float32, 2^22 points a chunk.
One process: a loop over the same chunks, strata.points (all cores) then numpy.  Cluster: a
distributed.LocalCluster of --workers worker processes of one thread each, computing
strata.dask.points(...) chunk by chunk; the points never exist in one piece anywhere.  Both
estimates are printed: they agree to float64 rounding of the per-chunk sums (the points are the
same bits).

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/dask_integration.py [--log2-points 30]
"""
import argparse
import os
import sys
import time

import numpy as np


def integrand_sum(x):
    """The sum of f over the rows of one chunk (float64 accumulation)."""
    return np.prod(np.sin(np.pi * x.astype(np.float64)) * (np.pi / 2), axis=1).sum()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log2-points", type=int, default=30)
    parser.add_argument("--log2-chunk", type=int, default=22)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    import dask.array as da
    from distributed import Client, LocalCluster

    import strata
    import strata.dask

    n, chunk, dims = 2**args.log2_points, 2**args.log2_chunk, 4
    arguments = dict(dims=dims, scramble="fast-owen", seed=1, dtype=np.float32)

    start = time.perf_counter()
    total = 0.0
    for first in range(0, n, chunk):
        total += integrand_sum(strata.points("sobol", min(chunk, n - first), start=first,
                                             **arguments))
    one_process = time.perf_counter() - start
    local_estimate = total / n

    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None, silence_logs=40) as cluster, Client(cluster) as c:
        x = strata.dask.points("sobol", n, chunks=chunk, **arguments)
        sums = x.map_blocks(lambda b: np.array([integrand_sum(b)]), chunks=(1,),
                            drop_axis=1, dtype=np.float64)
        c.compute(da.zeros(1).sum()).result()  # workers up before timing
        start = time.perf_counter()
        cluster_estimate = float(c.compute(sums.sum()).result()) / n
        on_cluster = time.perf_counter() - start

    print(f"strata {strata.version}: 2^{args.log2_points} points x {dims} dims, scrambled "
          f"Sobol' float32, 2^{args.log2_chunk} points a chunk, {os.cpu_count()} cores\n")
    print("| run | seconds | estimate of 1 | error |")
    print("|---|---:|---:|---:|")
    print(f"| one process (loop over chunks) | {one_process:.1f} | {local_estimate:.12f} | "
          f"{abs(local_estimate - 1):.2e} |")
    print(f"| LocalCluster, {args.workers} worker processes x 1 thread | {on_cluster:.1f} | "
          f"{cluster_estimate:.12f} | {abs(cluster_estimate - 1):.2e} |")
    print(f"\ncluster / one process: {one_process / on_cluster:.2f}x faster; estimates differ "
          f"by {abs(cluster_estimate - local_estimate):.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Python binding's speed, as ratios measured in one run.

1. A 1024x1024 film at 16 spp with lens and time (zero-two, 5 columns) through strata.Film
   .generate(out=...) against the C++ engine's engine::fill_interleaved on the same film
   (benchmark interleaved/zero-two/<isa>/camera/spp:16/1024x1024/threads:<T> of strata_bench),
   one thread and all cores: the target is >= 90 %.  For scale, the same film generated as the
   engine's structure-of-arrays tiles (film/zero-two/..., no interleaving into one array).
2. strata.qmc.Sobol(d=2).random(2**20) against scipy.stats.qmc.Sobol(d=2).random(2**20), both
   scrambled (their defaults): the target is >= 10x.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_speed.py [--bench build/bench/strata_bench]
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np


def best_of(runs, f):
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default=os.path.join(here, "..", "build", "bench",
                                                        "strata_bench"))
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    import strata
    import strata.qmc
    from scipy.stats import qmc

    cores = os.cpu_count() or 1
    film = strata.Film(sampler="zero-two", width=1024, height=1024, spp=16, lens=True, time=True)
    out = np.empty(film.shape, dtype=np.float32)
    values = out.size
    film.generate(out=out)  # pages touched, tables warm
    python = {t: values / best_of(args.runs, lambda: film.generate(out=out, threads=t))
              for t in (1, cores)}

    report = subprocess.run(
        [args.bench, "--benchmark_filter=^(interleaved/|film/zero-two/.*/1024x1024/)", "--benchmark_format=json",
         "--benchmark_min_time=0.2", f"--benchmark_repetitions={args.runs}"],
        check=True, stdout=subprocess.PIPE, text=True).stdout
    # The best repetition, as the Python side takes its best run: the machine is shared.
    cpp, tiles = {}, {}
    for b in json.loads(report)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        threads = int(b["name"].split("threads:")[1].split("/")[0])
        into = cpp if b["name"].startswith("interleaved/") else tiles
        into[threads] = max(into.get(threads, 0), b["items_per_second"])

    n = 2**20
    scipy_seconds = best_of(args.runs, lambda: qmc.Sobol(d=2, seed=1).random(n))
    strata_seconds = best_of(args.runs, lambda: strata.qmc.Sobol(d=2, seed=1).random(n))

    print(f"strata {strata.version}, isa {film.isa}, {cores} cores, best of {args.runs}\n")
    print("| what | Python | C++ / scipy | ratio | target |")
    print("|---|---:|---:|---:|---|")
    for t in sorted(python):
        if t not in cpp:
            continue
        ratio = python[t] / cpp[t]
        print(f"| Film 1024x1024, 16 spp, lens + time, {t} thread(s) | {python[t] / 1e9:.2f} G "
              f"values/s | {cpp[t] / 1e9:.2f} G values/s (C++ fill_interleaved) | "
              f"{100 * ratio:.1f} % | >= 90 %: {'yes' if ratio >= 0.9 else 'no'} |")
        if t in tiles:
            print(f"| (for scale: the same film as SoA tiles, engine::generate, {t} thread(s)) | "
                  f"| {tiles[t] / 1e9:.2f} G values/s | {100 * python[t] / tiles[t]:.1f} % | |")
    ratio = scipy_seconds / strata_seconds
    print(f"| Sobol(d=2).random(2**20), scrambled | {1e3 * strata_seconds:.2f} ms | "
          f"{1e3 * scipy_seconds:.2f} ms (scipy) | {ratio:.1f}x | >= 10x: "
          f"{'yes' if ratio >= 10 else 'no'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

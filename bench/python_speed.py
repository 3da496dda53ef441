#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Python binding's speed, as ratios measured in one run (issue 24's targets).

1. Films.  A 1024x1024 film at 16 spp with lens and time (zero-two, 5 columns, 335 MB of
   float32) through strata.Film.generate(out=...), interleaved (H, W, spp, D) and
   layout="planes" (D, H, W, spp), one thread and all cores, against three C++ figures of the
   same run (strata_bench): engine::generate's tiles (film/zero-two/..., the engine's own speed,
   values that stay in cache), engine::fill_interleaved / engine::fill_planes (the same array
   from C++), and the store ceiling into 1 GiB of DRAM (ceiling/store/<isa>/1073741824, one
   thread: what writing any array of that size can reach).  Targets: interleaved >= 60 % and
   planes >= 90 % of engine::generate.
2. Sobol'.  strata.qmc.Sobol(d).random(n) against scipy.stats.qmc.Sobol(d).random(n), both
   scrambled (their defaults), d in {2, 8, 64, 1024}, n = 2^20 (2^16 at d = 1024): the target is
   >= 3x.  For scale, numpy's own np.empty((n, d)).fill(0.5): every fresh array's floor (its
   pages are faulted in and cleared by the kernel), which both libraries pay.  float32 against
   float64 (strata.points, same points): the target is float32 no slower.  And
   strata.points(out=...) into one reused array: the same points without a fresh array's
   page faults.
3. Scrambled Halton.  strata.qmc.Halton(d).random(2^16) against scipy's, both scrambled, d = 2
   and 8: the target is >= 3x.

Every figure is the best of --runs (the machine is shared).
Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_speed.py [--bench build/bench/strata_bench]
"""
import argparse
import json
import os
import subprocess
import sys
import time
import warnings

import numpy as np


def best_of(runs, f):
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


def yes(ratio, target):
    return "yes" if ratio >= target else "no"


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
    interleaved = np.empty(film.shape, dtype=np.float32)
    planes = np.empty((film.shape[3],) + film.shape[:3], dtype=np.float32)
    values = interleaved.size
    film.generate(out=interleaved)  # pages touched, tables warm
    film.generate(out=planes, layout="planes")
    python = {}
    for t in (1, cores):
        python[("interleaved", t)] = values / best_of(
            args.runs, lambda: film.generate(out=interleaved, threads=t))
        python[("planes", t)] = values / best_of(
            args.runs, lambda: film.generate(out=planes, threads=t, layout="planes"))

    isa = film.isa
    report = subprocess.run(
        [args.bench, "--benchmark_filter=^(interleaved/|planes/|film/zero-two/.*/1024x1024/|"
         f"ceiling/store/{isa}/1073741824$)", "--benchmark_format=json",
         "--benchmark_min_time=0.2", f"--benchmark_repetitions={args.runs}"],
        check=True, stdout=subprocess.PIPE, text=True).stdout
    # The best repetition, as the Python side takes its best run.
    cpp, tiles, ceiling = {}, {}, 0.0
    for b in json.loads(report)["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        name, rate = b["name"], b["items_per_second"]
        if name.startswith("ceiling/"):
            ceiling = max(ceiling, rate)
            continue
        threads = int(name.split("threads:")[1].split("/")[0])
        if name.startswith("film/"):
            tiles[threads] = max(tiles.get(threads, 0), rate)
        else:
            key = (name.split("/")[0], threads)
            cpp[key] = max(cpp.get(key, 0), rate)

    print(f"strata {strata.version}, isa {isa}, {cores} cores, best of {args.runs}\n")
    print("Films: 1024x1024, 16 spp, lens + time (zero-two), G values/s.  Baselines of the same "
          "run: engine::generate (tiles in cache), the same C++ fill, and the one-thread store "
          f"ceiling into DRAM ({ceiling / 1e9:.2f} G floats/s).\n")
    print("| layout | threads | Python | engine::generate | Python / generate | target | "
          "C++ fill | Python / C++ fill | Python / DRAM store ceiling |")
    print("|---|---:|---:|---:|---:|---|---:|---:|---:|")
    for (layout, t), rate in sorted(python.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        if t not in tiles or (layout, t) not in cpp:
            continue
        target = 0.6 if layout == "interleaved" else 0.9
        ratio = rate / tiles[t]
        print(f"| {layout} | {t} | {rate / 1e9:.2f} | {tiles[t] / 1e9:.2f} | {100 * ratio:.0f} % "
              f"| >= {100 * target:.0f} %: {yes(ratio, target)} | {cpp[(layout, t)] / 1e9:.2f} | "
              f"{100 * rate / cpp[(layout, t)]:.0f} % | {100 * rate / ceiling:.0f} % |")

    print("\nSobol', scrambled, ms (best of runs):\n")
    print("| d | n | strata.qmc | scipy | scipy / strata | target | numpy fresh array | "
          "strata / fresh array | points float32 | float64 | float32 no slower | "
          "points(out=) reused, float64 | scipy / that |")
    print("|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|---:|")
    warnings.simplefilter("ignore")
    for d, n in [(2, 2**20), (8, 2**20), (64, 2**20), (1024, 2**16)]:
        ours = best_of(args.runs, lambda: strata.qmc.Sobol(d, seed=1).random(n))
        theirs = best_of(args.runs, lambda: qmc.Sobol(d, seed=1).random(n))
        fresh = best_of(args.runs, lambda: np.empty((n, d)).fill(0.5))
        f32 = best_of(args.runs, lambda: strata.points("sobol", n, dims=d, scramble="fast-owen",
                                                       seed=3, dtype=np.float32))
        f64 = best_of(args.runs, lambda: strata.points("sobol", n, dims=d, scramble="fast-owen",
                                                       seed=3, dtype=np.float64))
        reused = np.empty((n, d))
        into = best_of(args.runs, lambda: strata.points("sobol", n, dims=d, scramble="fast-owen",
                                                        seed=3, out=reused))
        ratio = theirs / ours
        print(f"| {d} | 2^{n.bit_length() - 1} | {1e3 * ours:.1f} | {1e3 * theirs:.1f} | "
              f"{ratio:.2f}x | >= 3x: {yes(ratio, 3)} | {1e3 * fresh:.1f} | "
              f"{ours / fresh:.2f} | {1e3 * f32:.1f} | {1e3 * f64:.1f} | "
              f"{'yes' if f32 <= f64 else 'no'} | {1e3 * into:.1f} | {theirs / into:.1f}x |")

    print("\nHalton, scrambled, n = 2^16, ms:\n")
    print("| d | strata.qmc | scipy | scipy / strata | target |")
    print("|---:|---:|---:|---:|---|")
    for d in (2, 8):
        n = 2**16
        ours = best_of(args.runs, lambda: strata.qmc.Halton(d, seed=1).random(n))
        theirs = best_of(args.runs, lambda: qmc.Halton(d, seed=1).random(n))
        ratio = theirs / ours
        print(f"| {d} | {1e3 * ours:.2f} | {1e3 * theirs:.2f} | {ratio:.2f}x | >= 3x: "
              f"{yes(ratio, 3)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Ray batches against the film walk and a scalar per-ray loop, one table per run.

  python3 bench/draws_summary.py [--bench build/bench/strata_bench] [--isa avx512icl]
                                 [--repetitions 5] [--statistic best|median]
                                 [--markdown docs/bench/draws.md]

Runs the draws/<sampler>/<isa>/{film,coherent,scattered} and draws/<sampler>/reference/...
benchmarks (bench/bench_draws.cpp) in one process, takes each one's best (or median) repetition,
and divides figures of the same run: coherent and scattered queues over the film walk of the
same sampler, and over the scalar loop that calls the reference once per ray and draw component.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safe_write import write_generated  # noqa: E402


def best_isa(bench):
    out = subprocess.run([bench, "--benchmark_list_tests=true",
                          "--benchmark_filter=^draws/zero-two/"], capture_output=True,
                         text=True, check=True).stdout.split()
    isas = [name.split("/")[2] for name in out if name.endswith("/film/threads:1")]
    return isas[0] if isas else "scalar"


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default=os.path.join(root, "build", "bench", "strata_bench"))
    parser.add_argument("--isa", default=None)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--min-time", default="0.2")
    parser.add_argument("--statistic", choices=["best", "median"], default="best",
                        help="of each benchmark's repetitions (default: best)")
    parser.add_argument("--markdown", default=None)
    args = parser.parse_args()
    isa = args.isa or best_isa(args.bench)
    pattern = f"^draws/[^/]+/({isa}|reference)/"
    run = subprocess.run([args.bench, f"--benchmark_filter={pattern}",
                          f"--benchmark_repetitions={args.repetitions}",
                          "--benchmark_enable_random_interleaving=true",
                          f"--benchmark_min_time={args.min_time}", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True)
    data = json.loads(run.stdout)
    # Every repetition of every benchmark, interleaved at random.  The machine is shared: a
    # neighbour's load slows some repetitions of some benchmarks (the film walk, which streams
    # 21 MB a fill, more than the ray batches), so a median of few repetitions moves a ratio by
    # tens of percent between runs.  The best repetition is what each loop can do on this machine.
    samples = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "iteration":
            samples.setdefault(b["run_name"], []).append(b["items_per_second"])
    pick = max if args.statistic == "best" else statistics.median
    figure = {name: pick(values) for name, values in samples.items()}
    # The sampler table's order, as the suite registers them.
    listed = subprocess.run([args.bench, "--benchmark_list_tests=true",
                             f"--benchmark_filter={pattern}"], capture_output=True, text=True,
                            check=True).stdout.split()
    samplers = []
    for name in listed:
        s = name.split("/")[1]
        if s not in samplers:
            samplers.append(s)
    what = "the best" if args.statistic == "best" else "the median"
    command = f"python3 bench/draws_summary.py --repetitions {args.repetitions}"
    if args.min_time != "0.2":
        command += f" --min-time {args.min_time}"
    if args.statistic != "best":
        command += f" --statistic {args.statistic}"
    lines = [f"`{command}` on {isa}, one "
             f"thread, {what} of {args.repetitions} repetitions interleaved at random with the "
             "other benchmarks; every ratio divides two figures of this run.  Film: fill_tile of a "
             "256x256 camera film at 16 spp.  Coherent: every pixel of that film at one sample "
             "index, the seven dimensions of one depth (pbrt-v4's 6 + 7k: 1D, 2D, 1D, 2D, 1D) in "
             "one engine::draw.  Scattered: the same rays in a random order with random sample "
             "indices.  Scalar loop: the reference called once per ray and draw component (the "
             "per-ray cost of a pbrt-v4-style scalar sampler).  G/s: 10^9 float values a "
             "second.\n",
             "| sampler | film G/s | coherent G/s | scattered G/s | scalar loop G/s | "
             "coherent / film | scattered / film | coherent / scalar | scattered / scalar |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    verdicts = {"coherent >= 50 % of film": [], "scattered >= 25 % of film": [],
                "both >= 10x the scalar loop": []}
    for s in samplers:
        def get(kind, where=isa):
            return figure.get(f"draws/{s}/{where}/{kind}/threads:1", float("nan"))
        film, coherent, scattered = get("film"), get("coherent"), get("scattered")
        scalar = get("coherent", "reference")
        scalar_scattered = get("scattered", "reference")
        lines.append(f"| {s} | {film / 1e9:.2f} | {coherent / 1e9:.2f} | {scattered / 1e9:.2f} | "
                     f"{scalar / 1e9:.3f} | {100 * coherent / film:.0f} % | "
                     f"{100 * scattered / film:.0f} % | {coherent / scalar:.0f}x | "
                     f"{scattered / scalar_scattered:.0f}x |")
        verdicts["coherent >= 50 % of film"].append((s, coherent / film >= 0.5))
        verdicts["scattered >= 25 % of film"].append((s, scattered / film >= 0.25))
        verdicts["both >= 10x the scalar loop"].append(
            (s, coherent / scalar >= 10 and scattered / scalar_scattered >= 10))
    lines.append("")
    for target, rows in verdicts.items():
        met = [s for s, ok in rows if ok]
        missed = [s for s, ok in rows if not ok]
        lines.append(f"- {target}: met by {len(met)} of {len(rows)}"
                     + (f"; not by {', '.join(missed)}" if missed else ""))
    text = "\n".join(lines) + "\n"
    print(text)
    if args.markdown:
        write_generated(args.markdown, "bench/draws_summary.py",
                        "ray batches against the film walk", text)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The samplers of issue 23 against zero-two fast-owen, one table per run.

  python3 bench/modern_summary.py [--bench build/bench/strata_bench] [--isa avx512icl]
                                  [--repetitions 5] [--markdown docs/bench/modern.md]

Runs generate/<sampler>/<isa>/camera/spp:16/threads:1 for lattice, pmj02 and pmj02bn,
blue-noise/<sampler>/<isa>/<on|off>/camera/spp:16/threads:1 for the samplers with blue-noise
tables and randomize/zero-two/<isa>/fast-owen/camera/spp:16/threads:1 (bench/bench_generate.cpp)
in one process, repetitions interleaved at random, and divides medians of the same run.  The
targets are issue 23's: pmj02 and lattice >= 2 G values/s, pmj02bn and the blue-noise tables
>= 1 G values/s.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from draws_summary import best_isa  # noqa: E402
from safe_write import write_generated  # noqa: E402

TARGETS = {"lattice": 2e9, "pmj02": 2e9, "pmj02bn": 1e9}
BLUE_NOISE_TARGETS = {"lattice": 1e9, "pmj02": 1e9, "sobol": 1e9}


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default=os.path.join(root, "build", "bench", "strata_bench"))
    parser.add_argument("--isa", default=None)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--min-time", default="0.2")
    parser.add_argument("--markdown", default=None)
    args = parser.parse_args()
    isa = args.isa or best_isa(args.bench)
    names = {s: f"generate/{s}/{isa}/camera/spp:16/threads:1/real_time" for s in TARGETS}
    tables = {(s, on): f"blue-noise/{s}/{isa}/{on}/camera/spp:16/threads:1/real_time"
              for s in BLUE_NOISE_TARGETS for on in ("on", "off")}
    baseline = f"randomize/zero-two/{isa}/fast-owen/camera/spp:16/threads:1/real_time"
    pattern = "^(" + "|".join(list(names.values()) + list(tables.values()) + [baseline]) + ")$"
    run = subprocess.run([args.bench, f"--benchmark_filter={pattern}",
                          f"--benchmark_repetitions={args.repetitions}",
                          "--benchmark_report_aggregates_only=true",
                          "--benchmark_enable_random_interleaving=true",
                          f"--benchmark_min_time={args.min_time}", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True)
    median = {b["run_name"]: b["items_per_second"] for b in json.loads(run.stdout)["benchmarks"]
              if b.get("aggregate_name") == "median"}
    base = median.get(baseline, float("nan"))
    lines = [f"`python3 bench/modern_summary.py --repetitions {args.repetitions}` on {isa}, one "
             "thread, the camera layout (image, lens, time) at 16 spp, medians of repetitions "
             "interleaved at random; the ratio divides two figures of this run.  G/s: 10^9 float "
             "values a second.\n",
             "| sampler | G/s | target | met | / zero-two fast-owen |",
             "|---|---:|---:|:---:|---:|",
             f"| zero-two fast-owen (baseline) | {base / 1e9:.2f} | | | 1.00 |"]
    for s, target in TARGETS.items():
        v = median.get(names[s], float("nan"))
        lines.append(f"| {s} | {v / 1e9:.2f} | {target / 1e9:.0f} | "
                     f"{'yes' if v >= target else 'no'} | {v / base:.2f} |")
    lines += ["", "Blue-noise tables (film_config::blue_noise), the same film with and without them:\n",
              "| sampler | with tables G/s | target | met | / zero-two fast-owen | without G/s | "
              "with / without |",
              "|---|---:|---:|:---:|---:|---:|---:|"]
    for s, target in BLUE_NOISE_TARGETS.items():
        on = median.get(tables[(s, "on")], float("nan"))
        off = median.get(tables[(s, "off")], float("nan"))
        lines.append(f"| {s} | {on / 1e9:.2f} | {target / 1e9:.0f} | "
                     f"{'yes' if on >= target else 'no'} | {on / base:.2f} | {off / 1e9:.2f} | "
                     f"{on / off:.2f} |")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.markdown:
        write_generated(args.markdown, "bench/modern_summary.py",
                        "pmj02, pmj02bn, lattice and the blue-noise tables against zero-two", text)


if __name__ == "__main__":
    main()

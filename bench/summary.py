#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""strata bench summary: run a short subset of strata_bench and print the README's table.

For every sampler and layout at 16 spp: M values/s single-thread on the best ISA, and ratios to
the scalar reference, the textbook baseline, the store ceiling of the same buffer size (measured
in the same run) and the 2-thread scaling; then the issue's speed targets with measured ratios.
Every figure is the median of --repetitions runs (default 3).

usage: python3 build/bench/summary.py [--bench build/bench/strata_bench] [--repetitions 3]
                                      [--min-time 0.1] [--json out.json] [--markdown out.md]

--markdown writes what it prints to a file, as docs/bench/summary.md is generated (the dated
figures live there, not in the manual's prose).
"""
import contextlib
import io
import argparse
import json
import os
import platform
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safe_write import write_generated, write_text  # noqa: E402
import datetime

LAYOUTS = {"pinhole": 2, "camera": 5, "full": 5 + 8 + 16}  # values per sample
TILE_PIXELS, SPP = 16 * 16, 16


def run(bench, pattern, repetitions, min_time):
    cmd = [bench, "--benchmark_filter=" + pattern, "--benchmark_format=json",
           "--benchmark_min_time=%g" % min_time, "--benchmark_repetitions=%d" % repetitions,
           "--benchmark_report_aggregates_only=true"]
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL).stdout
    data = json.loads(out)
    medians, singles = {}, {}
    for b in data["benchmarks"]:
        name = b["run_name"].replace("/real_time", "")
        if b.get("aggregate_name") == "median":
            medians[name] = b["items_per_second"]
        elif b.get("run_type") == "iteration":  # one repetition: no aggregates are reported
            singles[name] = b["items_per_second"]
    return data["context"], {**singles, **medians}


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def compiler_version():
    try:
        return subprocess.run(["c++", "--version"], stdout=subprocess.PIPE,
                              text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        return "unknown compiler"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default=os.path.join(here, "strata_bench"))
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--min-time", type=float, default=0.1)
    parser.add_argument("--json", help="also write every median to this file")
    parser.add_argument("--load", help="print the tables from a file written by --json")
    parser.add_argument("--markdown", help="also write the printed tables to this file")
    args = parser.parse_args()
    if args.markdown:
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            report(args)
        sys.stdout.write(printed.getvalue())
        write_generated(args.markdown, "bench/summary.py --markdown", "benchmark summary",
                        printed.getvalue())
    else:
        report(args)


def report(args):
    if args.load:
        with open(args.load) as f:
            saved = json.load(f)
        context, m = saved["context"], saved["medians"]
    else:
        if not os.path.exists(args.bench):
            sys.exit("summary.py: no benchmark binary at %s (build first, or pass --bench)"
                     % args.bench)
        context, m = run(args.bench, "^(generate/.*/spp:16/|baseline/textbook/|ceiling/store/|"
                         "sequence/(vdc|sobol02|halton|halton-zaremba)/|film/|"
                         "randomize/(zero-two|sobol|zsobol|halton)/)",
                         args.repetitions, args.min_time)
    best = context.get("strata_default_isa", "scalar")
    # The samplers, in the benchmark's registration order (the sampler table's).
    samplers = list(dict.fromkeys(k.split("/")[1] for k in m if k.startswith("generate/")))
    threads_all = max(int(k.rsplit(":", 1)[1]) for k in m if k.startswith("generate/"))

    def ceiling(nbytes):
        return m.get("ceiling/store/%s/%d" % (best, nbytes))

    print("strata %s, %s, %s, best ISA %s, %s, median of %d runs (min time %g s)\n" % (
        context.get("strata_version", "?"), datetime.date.today().isoformat(), cpu_name(),
        best, compiler_version(), args.repetitions, args.min_time))
    print("| sampler | layout | M values/s (1 thread, %s) | × scalar | × textbook | "
          "%% of store ceiling | 2-thread scaling |" % best)
    print("|---|---|---:|---:|---:|---:|---:|")
    rows = {}
    for s in samplers:
        for layout, per_sample in LAYOUTS.items():
            key = "generate/%s/%s/%s/spp:16/threads:" % (s, best, layout)
            v1 = m.get(key + "1")
            vn = m.get(key + str(threads_all))
            scalar = m.get("generate/%s/scalar/%s/spp:16/threads:1" % (s, layout))
            textbook = m.get("baseline/textbook/%s/%s" % (s, layout))
            roof = ceiling(TILE_PIXELS * SPP * per_sample * 4)
            if v1 is None:
                continue
            rows[(s, layout)] = dict(v1=v1, scalar=scalar, textbook=textbook, roof=roof, vn=vn)
            fmt = lambda x, f: (f % x) if x else "n/a"
            print("| %s | %s | %.0f | %s | %s | %s | %s |" % (
                s, layout, v1 / 1e6, fmt(scalar and v1 / scalar, "%.1f×"),
                fmt(textbook and v1 / textbook, "%.1f×"), fmt(roof and 100 * v1 / roof, "%.1f %%"),
                fmt(vn and vn / v1, "%.2f×")))

    print("\nTargets (issue 4):\n")
    print("| target | measured | met |\n|---|---:|:---:|")

    def target(name, value, bar, unit="×"):
        if value is None:
            print("| %s | n/a | ? |" % name)
            return
        shown = ("%.1f %%" % value) if unit == "%" else ("%.2f×" % value)
        print("| %s | %s | %s |" % (name, shown, "yes" if value >= bar else "**no**"))

    z = rows.get(("zero-two", "camera"), {})
    target("zero-two camera 16 spp ≥ 25 % of store ceiling", z.get("roof") and
           100 * z["v1"] / z["roof"], 25, "%")
    for name, nbytes, bar in (("sobol02", 8192 * 2 * 4, 50), ("vdc", 8192 * 4, 40)):
        v, roof = m.get("sequence/%s/%s" % (name, best)), ceiling(nbytes)
        target("sequence/%s ≥ %d %% of store ceiling" % (name, bar), v and roof and 100 * v / roof,
               bar, "%")
    target("zero-two ≥ 15× scalar", z.get("scalar") and z["v1"] / z["scalar"], 15)
    for name in ("halton", "halton-zaremba"):
        v, sc = m.get("sequence/%s/%s" % (name, best)), m.get("sequence/%s/scalar" % name)
        target("sequence/%s (general-base digits) ≥ 4× scalar" % name, v and sc and v / sc, 4)
    target("zero-two ≥ 50× textbook", z.get("textbook") and z["v1"] / z["textbook"], 50)
    for side in (512, 1024):
        a = m.get("film/zero-two/%s/camera/spp:16/%dx%d/threads:1" % (best, side, side))
        b = m.get("film/zero-two/%s/camera/spp:16/%dx%d/threads:2" % (best, side, side))
        target("2 threads ≥ 1.8× one thread, %dx%d" % (side, side), a and b and b / a, 1.8)
    for side in (1, 8):
        a = m.get("film/zero-two/%s/camera/spp:16/%dx%d/threads:1" % (best, side, side))
        b = m.get("film/zero-two/%s/camera/spp:16/%dx%d/threads:2" % (best, side, side))
        target("no slowdown with 2 threads, %dx%d film (≥ 0.9×)" % (side, side),
               a and b and b / a, 0.9)
    p, c = rows.get(("zero-two", "pinhole")), rows.get(("zero-two", "camera"))
    if p and c:
        # cost per film = values / speed; pinhole has 2 of camera's 5 values per sample
        cost = (2 / p["v1"]) / (5 / c["v1"])
        print("| zero-two pinhole costs ≤ 45 %% of camera | %.1f %% | %s |" % (
            100 * cost, "yes" if cost <= 0.45 else "**no**"))

    print("\nTargets (issue 13: Owen scrambling and the Sobol' samplers, camera 16 spp, 1 thread):\n")
    print("| target | measured | met |\n|---|---:|:---:|")

    def randomize(sampler, mode, isa=best):
        return m.get("randomize/%s/%s/%s/camera/spp:16/threads:1" % (sampler, isa, mode))

    fo, default = randomize("zero-two", "fast-owen"), randomize("zero-two", "default")
    target("zero-two --randomize fast-owen ≥ 50 % of zero-two default",
           fo and default and 100 * fo / default, 50, "%")
    for sampler in ("sobol", "zsobol"):
        v = randomize(sampler, "fast-owen")
        shown = "%.2f G values/s" % (v / 1e9) if v else "n/a"
        print("| %s fast-owen ≥ 2 G values/s | %s | %s |" % (
            sampler, shown, "?" if v is None else ("yes" if v >= 2e9 else "**no**")))
    paths = [("zero-two", "fast-owen")] + [(s, mode) for s in ("sobol", "zsobol")
                                           for mode in ("none", "xor", "fast-owen")]
    for sampler, mode in paths:
        v, sc = randomize(sampler, mode), randomize(sampler, mode, "scalar")
        target("%s %s ≥ 30× its scalar reference" % (sampler, mode), v and sc and v / sc, 30)

    # Issue 15's targets against the fastest store ceiling whose buffer fits in L2 (<= 1 MiB).
    small = [v for k, v in m.items() if k.startswith("ceiling/store/%s/" % best)
             and int(k.rsplit("/", 1)[1]) <= (1 << 20)]
    roof = max(small) if small else None
    print("\nTargets (issue 15, against the fastest store ceiling <= 1 MiB: %s):\n"
          % ("%.1f G values/s" % (roof / 1e9) if roof else "n/a"))
    print("| target | measured | met |\n|---|---:|:---:|")
    for layout, bar in (("camera", 25), ("pinhole", 50)):
        v = rows.get(("zero-two", layout), {}).get("v1")
        target("zero-two %s 16 spp ≥ %d %% of that ceiling" % (layout, bar),
               v and roof and 100 * v / roof, bar, "%")
    # "Today's" is the figure when the issue was filed (README summary of 2026-12-13).
    for sampler, before in (("stratified", 2959e6), ("lhs", 2674e6)):
        v = rows.get((sampler, "camera"), {}).get("v1")
        target("%s camera ≥ 1.5× %.0f M values/s" % (sampler, before / 1e6), v and v / before,
               1.5)
    a = m.get("film/zero-two/%s/camera/spp:16/1024x1024/threads:1" % best)
    b = m.get("film/zero-two/%s/camera/spp:16/1024x1024/threads:2" % best)
    target("2 threads ≥ 1.9× one thread, 1024x1024", a and b and b / a, 1.9)
    # The figure for halton's digit permutations: about 700 ns per value.
    v = m.get("randomize/halton/%s/scramble/camera/spp:16/threads:1" % best)
    target("halton --randomize scramble ≥ 100× 1.43 M values/s (700 ns/value)",
           v and v / 1.43e6, 100)
    if args.json:
        write_text(args.json, json.dumps({"context": context, "medians": m}, indent=1))


if __name__ == "__main__":
    main()

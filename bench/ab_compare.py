#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A/B: the same benchmarks from two strata_bench binaries, run alternately, one benchmark at a
time: old, new, old, new, ... for --rounds pairs (so that the shared machine's load drifts over
both alike), and per benchmark the median of the pairs' ratios new / old.  Prints them and flags
any loss beyond --tolerance.

usage: python3 bench/ab_compare.py OLD_BENCH NEW_BENCH [--filter REGEX] [--rounds 5]
                                   [--min-time 0.1] [--tolerance 0.03] [--markdown out.md]
The default filter is the summary's single-thread generation on the best ISA at 16 spp (every
sampler x layout) and every randomize mode at the camera layout.  Exit 1 when the median ratio
over all benchmarks, or any benchmark, loses more than the tolerance.
"""
import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from safe_write import write_generated  # noqa: E402

DEFAULT_FILTER = ("^(generate/[a-z-]+/{isa}/(pinhole|camera|full)/spp:16/threads:1/|"
                  "randomize/[a-z-]+/{isa}/[a-z-]+/camera/spp:16/threads:1/)")


def best_isa(bench):
    out = subprocess.run([bench, "--benchmark_list_tests"], check=True, text=True,
                         stdout=subprocess.PIPE).stdout
    for isa in ("avx512icl", "avx512", "avx2", "sse4_2"):
        if "/%s/" % isa in out:
            return isa
    return "scalar"


def run(bench, pattern, min_time):
    out = subprocess.run([bench, "--benchmark_filter=" + pattern, "--benchmark_format=json",
                          "--benchmark_min_time=%g" % min_time], check=True,
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL).stdout
    return {b["name"].replace("/real_time", ""): b["items_per_second"]
            for b in json.loads(out)["benchmarks"] if "items_per_second" in b}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--filter")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--min-time", type=float, default=0.1)
    parser.add_argument("--tolerance", type=float, default=0.03)
    parser.add_argument("--markdown", help="also write the table to this file")
    parser.add_argument("--title", default="A/B benchmark", help="the file's heading")
    args = parser.parse_args()
    pattern = args.filter or DEFAULT_FILTER.format(isa=best_isa(args.new))
    names = sorted(set(run(args.old, pattern, 0.01)) & set(run(args.new, pattern, 0.01)))
    if not names:
        sys.exit("ab_compare.py: no benchmark matched %s in both binaries" % pattern)
    lines = ["| benchmark | old M values/s | new M values/s | new / old (median of pairs) |",
             "|---|---:|---:|---:|"]
    ratios, losses = [], []
    for n, name in enumerate(names):
        exact = "^" + name + "(/real_time)?$"  # names hold no regex operators
        old, new, pairs = [], [], []
        for _ in range(args.rounds):
            o = run(args.old, exact, args.min_time).get(name)
            w = run(args.new, exact, args.min_time).get(name)
            if o and w:
                old.append(o)
                new.append(w)
                pairs.append(w / o)
        print("%d of %d: %s" % (n + 1, len(names), name), file=sys.stderr)
        ratio = statistics.median(pairs)
        ratios.append(ratio)
        flag = " **loss**" if ratio < 1 - args.tolerance else ""
        if flag:
            losses.append(name)
        lines.append("| %s | %.0f | %.0f | %.3f%s |" % (name, statistics.median(old) / 1e6,
                                                      statistics.median(new) / 1e6, ratio, flag))
    overall = statistics.median(ratios)
    lines.append("\n%d benchmarks, %d alternating pairs each; median new / old %.3f, "
          "geometric mean %.3f, %d beyond the %.0f %% tolerance"
          % (len(names), args.rounds, overall, statistics.geometric_mean(ratios), len(losses),
             100 * args.tolerance))
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.markdown:
        write_generated(args.markdown, "bench/ab_compare.py --markdown", args.title,
                        "%s, %s; old `%s`, new `%s`; filter `%s`, min time %g s.\n\n%s"
                        % (datetime.date.today().isoformat(),
                           platform.processor() or platform.machine(), args.old, args.new,
                           pattern, args.min_time, text))
    sys.exit(1 if losses or overall < 1 - args.tolerance else 0)


if __name__ == "__main__":
    main()

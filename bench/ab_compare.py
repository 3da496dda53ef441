#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A/B: the same benchmarks from two strata_bench binaries, run alternately, old then new, for
--rounds rounds (so that the shared machine's load drifts over both alike), and each benchmark's
median per binary.  Prints new / old per benchmark and flags any loss beyond --tolerance.

usage: python3 bench/ab_compare.py OLD_BENCH NEW_BENCH [--filter REGEX] [--rounds 5]
                                   [--min-time 0.1] [--tolerance 0.03]
The default filter is the summary's single-thread generation on the best ISA at 16 spp (every
sampler x layout) and every randomize mode at the camera layout.  Exit 1 when the median ratio
over all benchmarks, or any benchmark, loses more than the tolerance.
"""
import argparse
import json
import statistics
import subprocess
import sys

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
    args = parser.parse_args()
    pattern = args.filter or DEFAULT_FILTER.format(isa=best_isa(args.new))
    samples = {"old": {}, "new": {}}
    for r in range(args.rounds):
        for which in ("old", "new"):
            for name, rate in run(getattr(args, which), pattern, args.min_time).items():
                samples[which].setdefault(name, []).append(rate)
        print("round %d of %d done" % (r + 1, args.rounds), file=sys.stderr)
    names = sorted(set(samples["old"]) & set(samples["new"]))
    if not names:
        sys.exit("ab_compare.py: no benchmark matched %s in both binaries" % pattern)
    print("| benchmark | old M values/s | new M values/s | new / old |")
    print("|---|---:|---:|---:|")
    ratios, losses = [], []
    for name in names:
        old = statistics.median(samples["old"][name])
        new = statistics.median(samples["new"][name])
        ratio = new / old
        ratios.append(ratio)
        flag = " **loss**" if ratio < 1 - args.tolerance else ""
        if flag:
            losses.append(name)
        print("| %s | %.0f | %.0f | %.3f%s |" % (name, old / 1e6, new / 1e6, ratio, flag))
    overall = statistics.median(ratios)
    print("\n%d benchmarks, median of %d interleaved rounds each; median new / old %.3f, "
          "geometric mean %.3f, %d beyond the %.0f %% tolerance"
          % (len(names), args.rounds, overall, statistics.geometric_mean(ratios), len(losses),
             100 * args.tolerance))
    sys.exit(1 if losses or overall < 1 - args.tolerance else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A/B by instruction counts: the same film from two strata binaries under callgrind, which counts
instructions, not seconds, so the comparison does not depend on the shared machine's load.  For
every sampler x randomize mode it accepts (camera layout, 64x64, 16 spp, one thread, ISA avx2:
valgrind has no AVX-512), it prints the instructions of the whole run and of the kernel walks
(the functions whose names hold "walk_"), old and new, and new / old.

usage: python3 bench/ab_instructions.py OLD_STRATA NEW_STRATA [--markdown out.md]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from safe_write import write_generated  # noqa: E402

SAMPLERS = {"random": ["default"], "stratified": ["default", "none"], "lhs": ["default", "none"],
            "zero-two": ["default", "none", "scramble", "fast-owen", "shuffle-all"],
            "halton": ["default", "none", "scramble"], "hammersley": ["default", "scramble"],
            "halton-zaremba": ["default", "scramble"], "sobol": ["default", "none", "xor"],
            "zsobol": ["default", "none", "xor"]}


def count(binary, sampler, mode, folder):
    out = os.path.join(folder, "cg.out")
    npy = os.path.join(folder, "film.npy")
    for path in (out, npy):
        if os.path.exists(path):
            os.remove(path)
    subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, binary,
                    "generate", "--sampler", sampler, "--randomize", mode, "--width", "64",
                    "--height", "64", "--spp", "16", "--lens", "--time", "--isa", "avx2",
                    "--threads", "1", "--out", npy], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    text = subprocess.run(["callgrind_annotate", "--threshold=100", out], check=True,
                          stdout=subprocess.PIPE, text=True).stdout
    total = walks = 0
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+(.*)", line)
        if not m:
            continue
        n = int(m.group(1).replace(",", ""))
        if "PROGRAM TOTALS" in m.group(2):
            total = n
        elif "walk_" in m.group(2):
            walks += n
    return total, walks


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--markdown")
    args = parser.parse_args()
    lines = ["| sampler | randomize | instructions, old | new | new / old | in the walks, old "
             "| new | new / old |", "|---|---|---:|---:|---:|---:|---:|---:|"]
    with tempfile.TemporaryDirectory() as folder:
        for sampler, modes in SAMPLERS.items():
            for mode in modes:
                (to, wo), (tn, wn) = (count(args.old, sampler, mode, folder),
                                      count(args.new, sampler, mode, folder))
                lines.append("| %s | %s | %d | %d | %.4f | %d | %d | %s |" % (
                    sampler, mode, to, tn, tn / to, wo, wn, "%.4f" % (wn / wo) if wo else "n/a"))
                print(lines[-1], file=sys.stderr)
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.markdown:
        write_generated(args.markdown, "bench/ab_instructions.py --markdown",
                        "instruction counts, old `%s` against new `%s`" % (args.old, args.new),
                        "callgrind, camera layout, 64x64, 16 spp, one thread, avx2.\n\n" + text)


if __name__ == "__main__":
    main()

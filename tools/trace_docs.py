#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Regenerate docs/render/trace*: the wavefront path tracer (`strata trace`) on its built-in
scenes for every sampler at 1, 4, 16 and 64 spp, and its convergence (RMSE against a high-spp
reference, against spp and against seconds).

  python3 tools/trace_docs.py [--strata build/strata] [--out docs/render] [--side 96]
                              [--reference-spp 4096] [--seeds 3]

Every image and figure comes from the strata binary: this script runs it, composes the panels
with matplotlib (python3-matplotlib) and writes the tables.  The reference of each scene is
zero-two at --reference-spp with a seed no other run uses.
"""
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_docs import json_line, save as save_figure  # noqa: E402
from safe_write import write_generated, write_text  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

SCENES = ["cornell", "small-light"]
SAMPLERS = ["random", "stratified", "lhs", "zero-two", "halton", "hammersley", "halton-zaremba",
            "hammersley-zaremba", "sobol", "sobol+blue-noise", "zsobol", "lattice",
            "lattice+blue-noise", "pmj02", "pmj02+blue-noise", "pmj02bn"]
IMAGE_SPP = [1, 4, 16, 64]
CURVE_SPP = [1, 2, 4, 8, 16, 32, 64, 128]


def sampler_options(name):
    """The trace options of a SAMPLERS entry: "<sampler>" or "<sampler>+blue-noise"."""
    sampler, _, tables = name.partition("+")
    return ["--sampler", sampler] + (["--blue-noise"] if tables else [])


def trace(strata, options):
    return json_line([strata, "trace", "--threads", "2"] + options, "trace_docs.py")


def save(fig, path):
    save_figure(fig, path, dpi=72)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--strata", default=os.path.join(root, "build", "strata"))
    parser.add_argument("--out", default=os.path.join(root, "docs", "render"))
    parser.add_argument("--side", type=int, default=96)
    parser.add_argument("--reference-spp", type=int, default=4096)
    parser.add_argument("--seeds", type=int, default=3)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="strata-trace-docs-")
    size = ["--width", str(args.side), "--height", str(args.side)]
    rows, curves = [], {}
    for scene in SCENES:
        ref = os.path.join(work, f"{scene}-reference.raw")
        r = trace(args.strata, ["--scene", scene, "--sampler", "zero-two", "--seed", "999983",
                                "--spp", str(args.reference_spp), "--raw", ref] + size)
        print(f"trace_docs.py: {scene} reference, {args.reference_spp} spp, "
              f"{r['seconds']:.1f} s", file=sys.stderr, flush=True)
        fig, axes = plt.subplots(len(SAMPLERS), len(IMAGE_SPP),
                                 figsize=(2.2 * len(IMAGE_SPP), 2.35 * len(SAMPLERS)))
        for i, sampler in enumerate(SAMPLERS):
            for j, spp in enumerate(IMAGE_SPP):
                png = os.path.join(work, f"{scene}-{sampler}-{spp}.png")
                r = trace(args.strata, ["--scene", scene, *sampler_options(sampler), "--spp", str(spp),
                                        "--reference", ref, "--out", png] + size)
                rows.append((scene, sampler, spp, r))
                ax = axes[i][j]
                ax.imshow(mpimg.imread(png), cmap="gray", vmin=0, vmax=1,
                          interpolation="nearest")
                ax.set_title(f"{sampler}, {spp} spp\nRMSE {r['rmse']:.4f}", fontsize=8)
                ax.axis("off")
            for spp in CURVE_SPP:
                errors, seconds = [], []
                for seed in range(args.seeds):
                    r = trace(args.strata, ["--scene", scene, *sampler_options(sampler), "--spp",
                                            str(spp), "--seed", str(seed + 1), "--reference",
                                            ref, "--raw", os.path.join(work, "curve.raw")] + size)
                    errors.append(r["rmse"])
                    seconds.append(r["seconds"])
                curves.setdefault((scene, sampler), []).append(
                    (spp, sum(errors) / len(errors), sum(seconds) / len(seconds)))
            print(f"trace_docs.py: {scene} {sampler} done", file=sys.stderr, flush=True)
        fig.suptitle(f"strata trace --scene {scene}: every sampler at {IMAGE_SPP} spp "
                     f"({args.side}x{args.side})", fontsize=10)
        save(fig, os.path.join(args.out, f"trace-{scene}.png"))

    fig, axes = plt.subplots(len(SCENES), 2, figsize=(11, 4.2 * len(SCENES)))
    for i, scene in enumerate(SCENES):
        for sampler in SAMPLERS:
            points = curves[(scene, sampler)]
            style = "--" if sampler in ("random",) else ":" if "+" in sampler else "-"
            axes[i][0].loglog([p[0] for p in points], [p[1] for p in points], style, marker=".",
                              label=sampler)
            axes[i][1].loglog([p[2] for p in points], [p[1] for p in points], style, marker=".",
                              label=sampler)
        axes[i][0].set_xlabel("samples per pixel")
        axes[i][1].set_xlabel("seconds per frame (2 threads)")
        for ax in axes[i]:
            ax.set_ylabel(f"RMSE ({scene})")
            ax.grid(True, which="both", alpha=0.3)
        axes[i][0].legend(fontsize=7)
    fig.suptitle(f"Path-traced RMSE against a {args.reference_spp}-spp reference, mean of "
                 f"{args.seeds} seeds", fontsize=11)
    save(fig, os.path.join(args.out, "trace-convergence.png"))

    csv = "scene,sampler,spp,rmse,seconds,draw_seconds,values_drawn,values_fixed_layout\n"
    for scene, sampler, spp, r in rows:
        csv += (f"{scene},{sampler},{spp},{r['rmse']:.6g},{r['seconds']:.6g},"
                f"{r['draw_seconds']:.6g},{r['values_drawn']},{r['values_fixed_layout']}\n")
    write_text(os.path.join(args.out, "trace.csv"), csv)
    md = [f"Command: `python3 tools/trace_docs.py` ({args.side}x{args.side}, 2 threads; the "
          f"reference is zero-two at {args.reference_spp} spp).  Images: `trace-cornell.png`, "
          "`trace-small-light.png`; convergence: `trace-convergence.png`.\n"]
    for scene in SCENES:
        md.append(f"**{scene}**: RMSE / frame time / share of it spent in engine::draw / "
                  "values drawn as a share of a layout fixed to the maximum depth\n")
        md.append("| sampler | " + " | ".join(f"{s} spp" for s in IMAGE_SPP) + " |")
        md.append("|---|" + "---:|" * len(IMAGE_SPP))
        for sampler in SAMPLERS:
            cells = [f"{r['rmse']:.4f} / {1000 * r['seconds']:.0f} ms / "
                     f"{100 * r['draw_seconds'] / r['seconds']:.1f} % / "
                     f"{100 * r['values_drawn'] / r['values_fixed_layout']:.0f} %"
                     for sc, sa, sp, r in rows if sc == scene and sa == sampler]
            md.append(f"| {sampler} | " + " | ".join(cells) + " |")
        md.append("")
    write_generated(os.path.join(args.out, "trace.md"), "tools/trace_docs.py",
                    "the wavefront path tracer, every sampler", "\n".join(md))
    print(f"trace_docs.py: wrote {args.out}/trace*.png, trace.md, trace.csv", file=sys.stderr)


if __name__ == "__main__":
    main()

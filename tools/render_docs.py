#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Regenerate docs/render: the lecture's comparisons rendered by `strata render`, and a table per
example scene of RMSE and render time for every sampler and spp.

  python3 tools/render_docs.py [--strata build/strata] [--out docs/render]

Every image is rendered by the strata binary (its RMSE is against a converged reference at
1024 spp that strata caches); this script only runs it, composes the panels with matplotlib
(python3-matplotlib) and writes the tables.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safe_write import write_text  # noqa: E402
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

SCENES = ["checkerboard", "defocus", "motion-blur", "soft-shadows", "everything"]
SAMPLERS = ["random", "stratified", "lhs", "zero-two", "halton", "hammersley", "sobol", "zsobol",
            "lattice", "pmj02", "pmj02bn"]
TABLE_SPP = [1, 4, 16, 64]

# The lecture's comparisons: (file, title, scene, [(label, options)]).
COMPARISONS = [
    ("aliasing.png", "1 against 256 samples per pixel: aliasing of the receding checkerboard",
     "checkerboard", [("1 spp", ["--sampler", "stratified", "--spp", "1"]),
                      ("256 spp", ["--sampler", "stratified", "--spp", "256"])]),
    ("jitter.png", "no jitter against jitter (stratified, 16 spp)",
     "checkerboard", [("stratum centres (no jitter)", ["--sampler", "stratified", "--spp", "16",
                                                        "--no-jitter"]),
                      ("jittered", ["--sampler", "stratified", "--spp", "16"])]),
    ("stratified_vs_hammersley.png", "stratified against Hammersley (soft shadows, 16 spp)",
     "soft-shadows", [("stratified", ["--sampler", "stratified", "--spp", "16"]),
                      ("Hammersley", ["--sampler", "hammersley", "--spp", "16"])]),
    ("stratified_vs_zero_two.png",
     "stratified against the (0,2) LD sampler (all effects at once, 16 spp)",
     "everything", [("stratified", ["--sampler", "stratified", "--spp", "16"]),
                    ("(0,2) LD sampler", ["--sampler", "zero-two", "--spp", "16"])]),
    ("random_vs_zero_two_defocus.png", "random against (0,2) (defocus, 16 spp)",
     "defocus", [("random", ["--sampler", "random", "--spp", "16"]),
                 ("(0,2) LD sampler", ["--sampler", "zero-two", "--spp", "16"])]),
]


def json_line(command, script="render_docs.py"):
    """Run a strata command that prints one JSON line last; exit naming it if it fails."""
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{script}: {' '.join(command)} failed:\n{result.stderr}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def render(strata, scene_dir, scene, options, out_png, cache):
    return json_line([strata, "render", "--scene", os.path.join(scene_dir, scene + ".json"),
                      "--out", out_png, "--reference-spp", "1024", "--reference-cache", cache]
                     + options)


def save(fig, path, dpi=100):
    """Write a figure under a temporary name, then rename it into place."""
    tmp = f"{path}.tmp-{os.getpid()}.png"
    fig.savefig(tmp, dpi=dpi, bbox_inches="tight")
    os.replace(tmp, path)
    plt.close(fig)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--strata", default=os.path.join(root, "build", "strata"))
    parser.add_argument("--out", default=os.path.join(root, "docs", "render"))
    args = parser.parse_args()
    scene_dir = os.path.join(root, "examples", "scenes")
    os.makedirs(args.out, exist_ok=True)
    cache = os.path.join(os.path.dirname(os.path.abspath(args.strata)), "reference-cache")
    work = tempfile.mkdtemp(prefix="strata-render-docs-")

    total = len(COMPARISONS) * 2 + len(SCENES) * len(SAMPLERS) * len(TABLE_SPP)
    done = 0

    def progress():
        if sys.stderr.isatty():
            print(f"\rrender_docs.py: {done}/{total} renders", end="", file=sys.stderr, flush=True)
        elif done % 20 == 0 or done == total:
            print(f"render_docs.py: {done}/{total} renders", file=sys.stderr, flush=True)

    for name, title, scene, panels in COMPARISONS:
        fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.0))
        for ax, (label, options) in zip(axes, panels):
            png = os.path.join(work, f"{name}-{label}.png".replace(" ", "_"))
            r = render(args.strata, scene_dir, scene, options, png, cache)
            done += 1
            progress()
            ax.imshow(mpimg.imread(png), cmap="gray", vmin=0, vmax=1, interpolation="nearest")
            ax.set_title(f"{label}\nRMSE {r['rmse']:.4f}, {1000 * r['seconds']:.0f} ms", fontsize=10)
            ax.axis("off")
        fig.suptitle(title, fontsize=11)
        save(fig, os.path.join(args.out, name))

    rows = []
    for scene in SCENES:
        for sampler in SAMPLERS:
            for spp in TABLE_SPP:
                png = os.path.join(work, f"{scene}-{sampler}-{spp}.png")
                r = render(args.strata, scene_dir, scene, ["--sampler", sampler, "--spp", str(spp)],
                           png, cache)
                done += 1
                progress()
                rows.append((scene, sampler, spp, r["rmse"], r["seconds"]))
    if sys.stderr.isatty():
        print(file=sys.stderr)

    csv_text = "scene,sampler,spp,rmse,seconds\n" + "".join(
        f"{scene},{sampler},{spp},{rmse:.6g},{seconds:.6g}\n"
        for scene, sampler, spp, rmse, seconds in rows)
    write_text(os.path.join(args.out, "renders.csv"), csv_text)

    md = []
    for scene in SCENES:
        md.append(f"**{scene}** — RMSE against the 1024-spp reference / render time (2 threads)\n")
        md.append("| sampler | " + " | ".join(f"{s} spp" for s in TABLE_SPP) + " |")
        md.append("|---|" + "---:|" * len(TABLE_SPP))
        for sampler in SAMPLERS:
            cells = [f"{rm:.4f} / {1000 * sec:.0f} ms" for sc, sa, sp, rm, sec in rows
                     if sc == scene and sa == sampler]
            md.append(f"| {sampler} | " + " | ".join(cells) + " |")
        md.append("")
    write_text(os.path.join(args.out, "renders.md"), "\n".join(md))
    print(f"render_docs.py: wrote {args.out}/*.png, renders.md, renders.csv", file=sys.stderr)


if __name__ == "__main__":
    main()

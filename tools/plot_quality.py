#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Figures of `strata quality`: reads DIR/quality.csv and DIR/patterns.csv, writes DIR/*.png.

  convergence.png     RMSE against spp, log-log, one panel per integrand
  error_vs_time.png   RMSE against generation time per pixel (the Pareto view)
  discrepancy.png     L2-star and star discrepancy of one pixel's image pattern against spp
  patterns.png        one pixel's image pattern for every sampler and randomization level
  patterns_lecture.png  the lecture's comparison: random, stratified, jittered, LHS, Hammersley, (0,2)

Called by `strata quality`; needs python3-matplotlib (Debian).  Each figure is written under a
temporary name and renamed, so a failed run leaves no partial PNG.
"""
import collections
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safe_write import replace_file  # noqa: E402  (beside this script, build tree or share/)

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.exit(f"plot_quality.py: cannot import matplotlib ({error}); "
             "apt-get install python3-matplotlib")

INTEGRANDS = ["gaussian", "disk", "bilinear", "camera-5d"]
VALUES_PER_SAMPLE = {"gaussian": 2, "disk": 2, "bilinear": 2, "camera-5d": 5}
SAMPLER_COLORS = {
    "random": "#7f7f7f",
    "stratified": "#1f77b4",
    "lhs": "#17becf",
    "zero-two": "#d62728",
    "halton": "#2ca02c",
    "hammersley": "#9467bd",
    "halton-zaremba": "#bcbd22",
    "hammersley-zaremba": "#e377c2",
    "sobol": "#17becf",
    "zsobol": "#7f7f7f",
    "lattice": "#8c564b",
    "pmj02": "#ff7f0e",
    "pmj02bn": "#aec7e8",
}
LEVEL_STYLES = {"default": "-", "scramble": "--", "no-jitter": "-.", "none": ":",
                "fast-owen": (0, (5, 1)), "owen": (0, (1, 1)), "xor": (0, (3, 1, 1, 1)),
                "blue-noise": (0, (6, 2, 1, 2))}


def load(directory):
    cells = collections.defaultdict(dict)  # (config) -> {spp: {metric: value}}
    meta = {}
    with open(os.path.join(directory, "quality.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["config"] == "precision" or not row["spp"]:
                continue
            config = row["config"]
            meta[config] = (row["sampler"], config.split("/", 1)[1])
            cells[config].setdefault(int(row["spp"]), {})[row["metric"]] = float(row["value"])
    patterns = collections.OrderedDict()
    with open(os.path.join(directory, "patterns.csv"), newline="") as f:
        for row in csv.DictReader(f):
            entry = patterns.setdefault(row["config"], (row["description"], [], []))
            entry[1].append(float(row["x"]))
            entry[2].append(float(row["y"]))
    return cells, meta, patterns


def style(meta, config):
    sampler, level = meta[config]
    return dict(color=SAMPLER_COLORS.get(sampler, "black"), linestyle=LEVEL_STYLES.get(level, "-"))


def save(fig, directory, name):
    """Write a figure as strata writes every file (safe_write.replace_file)."""
    replace_file(os.path.join(directory, name),
                 lambda f: fig.savefig(f, format="png", dpi=110, bbox_inches="tight"),
                 binary=True)
    plt.close(fig)


def label(ax, title, xlabel, ylabel=None):
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    if ylabel:
        ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.2)


def series(cells, config, metric, x_of=lambda spp, m: spp):
    xs, ys = [], []
    for spp in sorted(cells[config]):
        m = cells[config][spp]
        if metric in m and m[metric] > 0:
            xs.append(x_of(spp, m))
            ys.append(m[metric])
    return xs, ys


def convergence(cells, meta, directory):
    fig, axes = plt.subplots(2, 2, figsize=(13, 10))
    for ax, name in zip(axes.flat, INTEGRANDS):
        for config in cells:
            xs, ys = series(cells, config, f"rmse_{name}")
            ax.loglog(xs, ys, label=config, linewidth=1.2, **style(meta, config))
        spp = sorted(next(iter(cells.values())))
        ref = [0.3 * s ** -0.5 for s in spp]
        ax.loglog(spp, ref, color="black", linewidth=0.6, alpha=0.5)
        ax.annotate("N^-1/2", (spp[-1], ref[-1]), fontsize=8, alpha=0.6)
        label(ax, f"{name}: RMSE against samples per pixel", "samples per pixel", "RMSE")
    axes[0, 0].legend(fontsize=6, ncol=2)
    save(fig, directory, "convergence.png")


def error_vs_time(cells, meta, directory):
    fig, axes = plt.subplots(2, 2, figsize=(13, 10))
    for ax, name in zip(axes.flat, INTEGRANDS):
        layout = "camera" if VALUES_PER_SAMPLE[name] == 5 else "pinhole"
        per_value = f"ns_per_value_{layout}"
        for config in cells:
            if meta[config][1] in ("none", "no-jitter"):
                continue  # the same image pattern in every pixel: its RMSE is a bias
            xs, ys = series(cells, config, f"rmse_{name}",
                            lambda spp, m: spp * VALUES_PER_SAMPLE[name] * m[per_value])
            ax.loglog(xs, ys, marker=".", label=config, linewidth=1.2, **style(meta, config))
        label(ax, f"{name}: error against generation time per pixel",
              f"ns per pixel ({layout} samples, one thread)", "RMSE")
    axes[0, 0].legend(fontsize=6, ncol=2)
    save(fig, directory, "error_vs_time.png")


def discrepancy(cells, meta, directory):
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    for ax, metric, title in zip(axes, ["l2_star", "star"],
                                 ["L2-star discrepancy (Warnock)", "star discrepancy D* (exact)"]):
        for config in cells:
            xs, ys = series(cells, config, metric)
            ax.loglog(xs, ys, label=config, linewidth=1.2, **style(meta, config))
        label(ax, title, "points (samples per pixel)")
    axes[0].legend(fontsize=6, ncol=2)
    save(fig, directory, "discrepancy.png")


def scatter(ax, title, xs, ys):
    n = len(xs)
    side = int(round(math.sqrt(n)))
    if side * side == n:  # the strata of a square pattern, as in the lecture's figures
        for k in range(1, side):
            ax.axhline(k / side, color="#dddddd", linewidth=0.5)
            ax.axvline(k / side, color="#dddddd", linewidth=0.5)
    ax.scatter(xs, ys, s=6, color="black")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=8)


def patterns(pats, directory):
    if not pats:
        return
    columns = 6
    rows = math.ceil(len(pats) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(2.3 * columns, 2.5 * rows))
    for ax in axes.flat:
        ax.axis("off")
    for ax, (config, (description, xs, ys)) in zip(axes.flat, pats.items()):
        ax.axis("on")
        scatter(ax, f"{config}\n{description}", xs, ys)
    save(fig, directory, "patterns.png")

    lecture = [("random/default", "random"), ("stratified/no-jitter", "stratified (centred)"),
               ("stratified/default", "jittered"), ("lhs/default", "Latin hypercube"),
               ("hammersley/none", "Hammersley"), ("zero-two/default", "(0,2) LD sampler")]
    chosen = [(label, pats[c]) for c, label in lecture if c in pats]
    if chosen:
        fig, axes = plt.subplots(1, len(chosen), figsize=(2.6 * len(chosen), 2.9))
        for ax, (label, (_, xs, ys)) in zip(axes if len(chosen) > 1 else [axes], chosen):
            scatter(ax, f"{label}, {len(xs)} samples", xs, ys)
        save(fig, directory, "patterns_lecture.png")


def error_images(directory):
    """The pixel errors of a smooth integrand: white noise (random, zero-two) against blue."""
    path = os.path.join(directory, "error_images.csv")
    if not os.path.exists(path):
        return
    images = collections.OrderedDict()
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            images.setdefault(row["config"], {})[(int(row["x"]), int(row["y"]))] = float(row["error"])
    if not images:
        return
    side = 1 + max(x for pixels in images.values() for x, _ in pixels)
    fig, axes = plt.subplots(1, len(images), figsize=(3.4 * len(images), 3.8))
    for ax, (config, pixels) in zip(axes if len(images) > 1 else [axes], images.items()):
        grid = [[pixels[(x, y)] for x in range(side)] for y in range(side)]
        # Each image on its own scale (3 RMS): the structure, not the size, is what differs.
        rms = math.sqrt(sum(v * v for v in pixels.values()) / len(pixels)) or 1.0
        ax.imshow(grid, cmap="RdBu", vmin=-3 * rms, vmax=3 * rms, interpolation="nearest")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"{config}\nRMS error {rms:.3g}", fontsize=9)
    fig.suptitle("pixel error of the gaussian, each on a scale of 3 RMS", fontsize=10)
    save(fig, directory, "error_images.png")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_quality.py DIR (the --out directory of strata quality)")
    directory = sys.argv[1]
    cells, meta, pats = load(directory)
    convergence(cells, meta, directory)
    error_vs_time(cells, meta, directory)
    discrepancy(cells, meta, directory)
    patterns(pats, directory)
    error_images(directory)
    print(f"plot_quality.py: wrote {directory}/convergence.png, error_vs_time.png, "
          "discrepancy.png, patterns.png, patterns_lecture.png, error_images.png\n", end="",
          file=sys.stderr)


if __name__ == "__main__":
    main()

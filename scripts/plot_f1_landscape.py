#!/usr/bin/python3
"""Heat map of f1 (eq 23) over (w1, w2), with marked points.

  scripts/plot_f1_landscape.py CONFIG OUT.png [--step S] [--csv GRID.csv]
                               [--mark LABEL=W1,W2 ...]

Evaluates `evocpg eval CONFIG --values w1,w2 --json` on a grid over the ranges of the
config's cpg.w1 and cpg.w2 parameters (networks that do not oscillate are left blank).
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EVOCPG = os.path.join(ROOT, "build", "experiments", "evocpg")


def f1_at(config, w1, w2):
    out = subprocess.run([EVOCPG, "eval", config, "--values", f"{w1!r},{w2!r}", "--json"],
                         check=True, capture_output=True, text=True).stdout
    result = json.loads(out)
    return result["fitness"] if result["status"] == "ok" else math.nan


def frange(lo, hi, step):
    n = int(round((hi - lo) / step))
    return [lo + i * step for i in range(n + 1)]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config")
    parser.add_argument("out")
    parser.add_argument("--step", type=float, default=0.25)
    parser.add_argument("--w1", type=float, nargs=2, default=[0.0, 8.0])
    parser.add_argument("--w2", type=float, nargs=2, default=[-8.0, 0.0])
    parser.add_argument("--csv", help="also write the grid as w1,w2,f1 rows")
    parser.add_argument("--mark", action="append", default=[], help="LABEL=W1,W2")
    args = parser.parse_args()
    if not os.path.exists(EVOCPG):
        sys.exit(f"{EVOCPG} not found: run scripts/setup first")

    w1s = frange(*args.w1, args.step)
    w2s = frange(*args.w2, args.step)
    points = [(a, b) for b in w2s for a in w1s]
    with concurrent.futures.ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        values = list(pool.map(lambda p: f1_at(args.config, *p), points))
    grid = [values[i * len(w1s):(i + 1) * len(w1s)] for i in range(len(w2s))]
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["w1", "w2", "f1"])
            writer.writerows((a, b, v) for (a, b), v in zip(points, values))

    finite = [v for v in values if not math.isnan(v)]
    fig, ax = plt.subplots(figsize=(7, 6))
    mesh = ax.pcolormesh(w1s, w2s, grid, shading="nearest", cmap="viridis",
                         norm=colors.LogNorm(vmin=max(min(finite), 1e-6), vmax=max(finite)))
    fig.colorbar(mesh, ax=ax, label="f1 (eq 23, log scale)")
    for mark in args.mark:
        label, coords = mark.rsplit("=", 1)
        a, b = (float(c) for c in coords.split(","))
        paper = "paper" in label
        ax.plot(a, b, marker="*" if paper else "o", markersize=18 if paper else 11,
                color="red" if paper else None, markeredgecolor="black", linestyle="none",
                label=label)
    ax.set_xlabel("w1")
    ax.set_ylabel("w2")
    ax.set_title("f1 over the free weights of Table I (blank: no oscillation)")
    if args.mark:
        ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()

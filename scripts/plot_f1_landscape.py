#!/usr/bin/python3
"""Heat map of f1 (eq 23) over (w1, w2), with marked points.

  scripts/plot_f1_landscape.py --grid GRID.csv OUT.png [--mark LABEL=W1,W2 ...]

GRID.csv holds w1,w2,f1 rows as `evocpg experiment table1` writes them (f1_landscape.csv);
an empty f1 is a network that does not oscillate and is left blank.
"""
import argparse
import csv
import math

from python_packages import pyplot, require

plt = pyplot()
colors = require("matplotlib.colors")


def read_grid(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    w1s = sorted({float(r["w1"]) for r in rows})
    w2s = sorted({float(r["w2"]) for r in rows})
    value = {(float(r["w1"]), float(r["w2"])): float(r["f1"]) if r["f1"] else math.nan
             for r in rows}
    grid = [[value.get((a, b), math.nan) for a in w1s] for b in w2s]
    return w1s, w2s, grid


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--grid", required=True)
    parser.add_argument("out")
    parser.add_argument("--mark", action="append", default=[], help="LABEL=W1,W2")
    args = parser.parse_args()

    w1s, w2s, grid = read_grid(args.grid)
    finite = [v for row in grid for v in row if not math.isnan(v)]
    fig, ax = plt.subplots(figsize=(7, 6))
    mesh = ax.pcolormesh(w1s, w2s, grid, shading="nearest", cmap="viridis",
                         norm=colors.LogNorm(vmin=max(min(finite), 1e-6), vmax=max(finite)))
    fig.colorbar(mesh, ax=ax, label="f1 (eq 23, dimensionless, log scale)")
    for mark in args.mark:
        label, coords = mark.rsplit("=", 1)
        a, b = (float(c) for c in coords.split(","))
        paper = "paper" in label
        ax.plot(a, b, marker="*" if paper else "o", markersize=18 if paper else 11,
                color="red" if paper else None, markeredgecolor="black", linestyle="none",
                label=label)
    ax.set_xlabel("w1 (dimensionless)")
    ax.set_ylabel("w2 (dimensionless)")
    ax.set_title("Table I: f1 over the free weights w1, w2 (blank: no oscillation)")
    if args.mark:
        ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()

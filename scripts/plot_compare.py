#!/usr/bin/python3
"""Anytime curves of `evocpg experiment compare --out DIR`: one PNG per problem, DIR/compare_<problem>.png.

Each optimiser's median best fitness against evaluations, with its interquartile band over the
seeds, and the target as a dashed line. Runs on the system python3 (/usr/bin/python3), where
Debian's python3-matplotlib installs matplotlib.

Usage: scripts/plot_compare.py DIR [--out PNG_DIR]
"""
import argparse
import csv
import json
import math
import pathlib

from python_packages import pyplot

plt = pyplot()


def read_curves(path):
    curves = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            curve = curves.setdefault(row["optimizer"], {"x": [], "q25": [], "median": [], "q75": []})
            curve["x"].append(int(row["evaluations"]))
            for key in ("q25", "median", "q75"):
                curve[key].append(float(row[key]))
    return curves


def plot_problem(problem, curves, out_path):
    fig, ax = plt.subplots(figsize=(8, 5))
    # Minimised benchmarks span many decades down to ~0; their log axis needs positive values.
    values = [v for c in curves.values() for v in c["q25"] + c["q75"] if math.isfinite(v)]
    log_y = problem["minimize"] and values and min(values) > 0
    # Up to 20 contestants: ten colours, solid for the first ten and dashed for the rest.
    colours = plt.get_cmap("tab10").colors
    for i, (name, curve) in enumerate(curves.items()):
        (line,) = ax.plot(curve["x"], curve["median"], label=name, linewidth=1.5,
                          color=colours[i % 10], linestyle="-" if i < 10 else "--")
        ax.fill_between(curve["x"], curve["q25"], curve["q75"], color=line.get_color(), alpha=0.15)
    ax.axhline(problem["target"], color="black", linestyle="--", linewidth=1,
               label="target: " + problem["target_text"])
    ax.set_xscale("log")
    if log_y:
        ax.set_yscale("log")
    ax.set_xlabel("evaluations (count)")
    ax.set_ylabel(problem["fitness_label"])
    seeds = "median and quartiles over seeds"
    ax.set_title(f"{problem['title']}\nbudget {problem['budget']} evaluations; {seeds}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, help="where the PNGs go (default: DIR)")
    args = parser.parse_args()
    out = args.out or args.directory
    out.mkdir(parents=True, exist_ok=True)
    problems = json.loads((args.directory / "problems.json").read_text())
    for problem in problems:
        curves = read_curves(args.directory / f"{problem['name']}_curves.csv")
        path = out / f"compare_{problem['name']}.png"
        plot_problem(problem, curves, path)
        print(path)


if __name__ == "__main__":
    main()

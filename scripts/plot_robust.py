#!/usr/bin/python3
"""The figures of `evocpg experiment robust`: the training curves, and survival against each
disturbance (with 95 % Wilson intervals) in the engine the controllers were trained in and in
the other one.

  scripts/plot_robust.py TRAINING.csv SURVIVAL.csv ENGINE TRAINING.png SURVIVAL.png

TRAINING.csv holds training,seed,generation,walks,best,mean rows and SURVIVAL.csv
controller,engine,disturbance,level,survived,trials,rate,ci_low,ci_high rows, as the
experiment writes them (robust_training.csv, robust_survival.csv).
"""
import argparse
import collections
import csv
import math
import statistics

from python_packages import pyplot

plt = pyplot()

DISTURBANCES = [
    ("push", "push on the pelvis (N s over 0.1 s, 8 directions, 2 phases)", 1.0),
    ("slope", "ground slope (degrees, rising towards 8 directions)", 180 / math.pi),
    ("friction", "ground friction coefficient", 1.0),
    ("mass", "every link's mass, times", 1.0),
]


def training_figure(path, out):
    runs = collections.defaultdict(lambda: collections.defaultdict(list))
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            runs[row["training"]][int(row["seed"])].append(
                (int(row["walks"]), float(row["best"]), float(row["mean"])))
    fig, (best_ax, mean_ax) = plt.subplots(1, 2, figsize=(11, 4.2))
    for training, seeds in runs.items():
        length = min(len(points) for points in seeds.values())
        walks = [seeds[min(seeds)][i][0] for i in range(length)]
        for ax, column in ((best_ax, 1), (mean_ax, 2)):
            median = [statistics.median(points[i][column] for points in seeds.values())
                      for i in range(length)]
            style = "--" if "redraw" in training or "one set" in training else "-"
            ax.plot(walks, median, style, label=f"{training} ({len(seeds)} seeds)")
    best_ax.set_title("best so far, on the scenarios it was scored on", fontsize=10)
    mean_ax.set_title("mean of the generation", fontsize=10)
    for ax in (best_ax, mean_ax):
        ax.set_xlabel("walks")
        ax.set_ylabel("mean eq 24 over a candidate's scenarios (median of seeds)")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    mean_ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def survival_figure(path, engine, out):
    curves = collections.defaultdict(list)  # (engine, disturbance, controller) -> points
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["disturbance"] == "heldout":
                continue
            curves[(row["engine"], row["disturbance"], row["controller"])].append(
                (float(row["level"]), float(row["rate"]), float(row["ci_low"]),
                 float(row["ci_high"])))
    engines = [engine, "bullet" if engine == "mujoco" else "mujoco"]
    fig, axes = plt.subplots(2, len(DISTURBANCES), figsize=(17, 7.5), squeeze=False)
    for row, walked_in in enumerate(engines):
        for column, (disturbance, label, scale) in enumerate(DISTURBANCES):
            ax = axes[row][column]
            for (e, d, controller), points in sorted(curves.items()):
                if e != walked_in or d != disturbance:
                    continue
                points.sort()
                x = [p[0] * scale for p in points]
                line, = ax.plot(x, [100 * p[1] for p in points], marker=".", label=controller)
                ax.fill_between(x, [100 * p[2] for p in points], [100 * p[3] for p in points],
                                color=line.get_color(), alpha=0.12)
            ax.set_ylim(-5, 105)
            ax.grid(alpha=0.3)
            ax.set_xlabel(label, fontsize=8)
            trained = "trained here" if walked_in == engine else f"trained in {engine}"
            ax.set_title(f"{walked_in} ({trained})", fontsize=9)
            if column == 0:
                ax.set_ylabel("walks standing after 8 s (%)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Survival of the evolved controllers and the paper's gaits, with 95 % intervals")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("training")
    parser.add_argument("survival")
    parser.add_argument("engine", choices=["bullet", "mujoco"])
    parser.add_argument("training_out")
    parser.add_argument("survival_out")
    args = parser.parse_args()
    training_figure(args.training, args.training_out)
    survival_figure(args.survival, args.engine, args.survival_out)


if __name__ == "__main__":
    main()

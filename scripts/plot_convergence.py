#!/usr/bin/python3
"""Convergence of optimisation runs: the best fitness so far and each generation's mean.

  scripts/plot_convergence.py CONVERGENCE.csv OUT.png [--reference F] [--title TITLE]

CONVERGENCE.csv is either
  - a generations.csv of `evocpg export DIR --csv OUT`: of a run (one line), or of a sweep (one
    line per point, labelled by its swept values: the columns between `run` and `generation`;
    without such columns by `run`). The figure shows the best fitness so far and the
    generation's mean against the generation and against the evaluations made;
  - Fig. 8's seed,generation,evaluations,best_f2,mean_f2 rows, as `evocpg experiment fig8`
    writes them (fig8_convergence.csv): the best f2 so far of each seed and their mean, and each
    generation's mean f2 (falls carry eq 24's penalty, hence the log scale).
--reference draws a fitness to compare with (Fig. 8: the walk without feedback).
"""
import argparse
import collections
import csv
import sys

from python_packages import pyplot, require

plt = pyplot()
ticker = require("matplotlib.ticker")

EXPORT_COLUMNS = ("generation", "best_fitness", "mean_fitness", "evaluations")
FIG8_COLUMNS = ("seed", "generation", "evaluations", "best_f2", "mean_f2")


class Curve:
    """One run's generations, in order: the evaluations made up to each, best so far, mean."""

    def __init__(self, label):
        self.label = label
        self.generation = []
        self.evaluations = []
        self.best = []
        self.mean = []

    def add(self, generation, evaluations, best, mean):
        self.generation.append(generation)
        self.evaluations.append(evaluations)
        self.best.append(best)
        self.mean.append(mean)

    def sorted(self):
        order = sorted(range(len(self.generation)), key=self.generation.__getitem__)
        for name in ("generation", "evaluations", "best", "mean"):
            values = getattr(self, name)
            setattr(self, name, [values[i] for i in order])
        return self


def read_fig8(rows):
    runs = collections.defaultdict(lambda: None)
    for row in rows:
        seed = int(row["seed"])
        if runs[seed] is None:
            runs[seed] = Curve(f"seed {seed}")
        runs[seed].add(int(row["generation"]), int(row["evaluations"]), float(row["best_f2"]),
                       float(row["mean_f2"]))
    return [runs[seed].sorted() for seed in sorted(runs)]


def read_export(header, rows):
    """export's evaluations column counts each generation's: the curves sum them."""
    if "run" in header:
        keys = header[header.index("run") + 1:header.index("generation")]
    else:
        keys = []
    curves = {}
    for row in rows:
        run = row.get("run", "")
        if run not in curves:
            label = " ".join(f"{key}={row[key]}" for key in keys) if keys else run
            curves[run] = Curve(label or None)
        curves[run].add(int(row["generation"]), int(row["evaluations"]),
                        float(row["best_fitness"]), float(row["mean_fitness"]))
    for curve in curves.values():
        curve.sorted()
        made = 0
        for i, count in enumerate(curve.evaluations):
            made += count
            curve.evaluations[i] = made
    return list(curves.values())


def read_convergence(path):
    """("export" or "fig8", the curves in the file's order (Fig. 8: by seed))."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        rows = list(reader)
    if all(column in header for column in EXPORT_COLUMNS):
        kind, curves = "export", read_export(header, rows)
    elif all(column in header for column in FIG8_COLUMNS):
        kind, curves = "fig8", read_fig8(rows)
    else:
        sys.exit(f"{path}: neither a generations.csv of `evocpg export` "
                 f"({','.join(EXPORT_COLUMNS)}) nor fig8_convergence.csv "
                 f"({','.join(FIG8_COLUMNS)}); its columns: {','.join(header)}")
    if not curves:
        sys.exit(f"{path}: no generations")
    return kind, curves


def spans_decades(values):
    """A log axis for positive values spread over more than two decades (penalties, a
    benchmark's approach to 0)."""
    values = [v for v in values if v == v]
    return bool(values) and min(values) > 0 and max(values) > 100 * min(values)


def export_figure(curves, reference=None, title=None):
    """Best so far (top) and the generation's mean (bottom), against the generation (left)
    and the evaluations made (right)."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharey="row")
    labelled = any(curve.label for curve in curves)
    for curve in curves:
        for column, x in enumerate((curve.generation, curve.evaluations)):
            style = dict(linewidth=1.2 if len(curves) > 1 else 1.6, alpha=0.85,
                         marker="." if len(x) < 30 else None)
            axes[0][column].plot(x, curve.best, label=curve.label, **style)
            axes[1][column].plot(x, curve.mean, label=curve.label, **style)
    for row, name in enumerate(("best fitness so far", "mean fitness of the generation")):
        values = [v for curve in curves for v in (curve.best if row == 0 else curve.mean)]
        for column in range(2):
            ax = axes[row][column]
            if spans_decades(values):
                ax.set_yscale("log")
            ax.grid(alpha=0.3)
            ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
            if reference is not None and row == 0:
                ax.axhline(reference, color="tab:red", linestyle="--",
                           label=f"reference ({reference:.4g})")
        axes[row][0].set_ylabel(name)
    axes[1][0].set_xlabel("generation")
    axes[1][1].set_xlabel("evaluations made")
    if labelled or reference is not None:
        axes[0][1].legend(fontsize=7 if len(curves) > 8 else 8, loc="best",
                          ncol=2 if len(curves) > 12 else 1)
    fig.suptitle(title or "convergence")
    fig.tight_layout()
    return fig


def fig8_figure(runs, reference=None):
    fig, (best_ax, mean_ax) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for curve in runs:
        best_ax.plot(curve.generation, curve.best, linewidth=0.9, alpha=0.6, label=curve.label)
        mean_ax.plot(curve.generation, curve.mean, linewidth=0.9, alpha=0.6, label=curve.label)
    generations = sorted({g for curve in runs for g in curve.generation})
    mean_best = []
    for g in generations:
        values = [b for curve in runs for gen, b in zip(curve.generation, curve.best) if gen == g]
        mean_best.append(sum(values) / len(values))
    best_ax.plot(generations, mean_best, color="black", linewidth=2.4, label="mean over seeds")
    if reference is not None:
        best_ax.axhline(reference, color="tab:red", linestyle="--",
                        label=f"no feedback ({reference:.2f})")
    best_ax.set_ylabel("best f2 so far (rad, eq 24)")
    best_ax.set_title("best solution b per generation", fontsize=10)
    best_ax.legend(fontsize=8, loc="upper right")
    mean_ax.set_yscale("log")
    mean_ax.set_ylabel("mean f2 of the generation (rad, log)")
    mean_ax.set_title("mean of the generation's walks (falls carry the penalty)", fontsize=10)
    mean_ax.set_xlabel("generation")
    for ax in (best_ax, mean_ax):
        ax.grid(alpha=0.3)
    fig.suptitle("Fig. 8: QEA tuning the FSR feedback gains k1..k5")
    fig.tight_layout()
    return fig


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("out")
    parser.add_argument("--reference", type=float, help="a fitness to draw across, e.g. f2 of "
                        "the walk without feedback")
    parser.add_argument("--title", help="the figure's title (export's CSV)")
    args = parser.parse_args()

    kind, curves = read_convergence(args.csv)
    if kind == "fig8":
        fig = fig8_figure(curves, args.reference)
    else:
        fig = export_figure(curves, args.reference, args.title)
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()

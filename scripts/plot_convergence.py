#!/usr/bin/python3
"""Convergence of QEA runs over several seeds (Fig. 8's second QEA process).

  scripts/plot_convergence.py CONVERGENCE.csv OUT.png [--reference F2]

CONVERGENCE.csv holds seed,generation,evaluations,best_f2,mean_f2 rows as
`evocpg experiment fig8` writes them (fig8_convergence.csv). The upper panel shows the best
f2 so far of each seed and their mean, the lower one each generation's mean f2 (falls carry
eq 24's penalty, hence the log scale). --reference draws the walk without feedback.
"""
import argparse
import collections
import csv

from python_packages import pyplot

plt = pyplot()


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("out")
    parser.add_argument("--reference", type=float, help="f2 of the walk without feedback")
    args = parser.parse_args()

    runs = collections.defaultdict(list)
    with open(args.csv, newline="") as f:
        for row in csv.DictReader(f):
            runs[int(row["seed"])].append(
                (int(row["generation"]), float(row["best_f2"]), float(row["mean_f2"])))
    if not runs:
        raise SystemExit(f"{args.csv}: no generations")

    fig, (best_ax, mean_ax) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for seed, rows in sorted(runs.items()):
        rows.sort()
        best_ax.plot([r[0] for r in rows], [r[1] for r in rows], linewidth=0.9, alpha=0.6,
                     label=f"seed {seed}")
        mean_ax.plot([r[0] for r in rows], [r[2] for r in rows], linewidth=0.9, alpha=0.6,
                     label=f"seed {seed}")
    generations = sorted({r[0] for rows in runs.values() for r in rows})
    mean_best = []
    for g in generations:
        values = [r[1] for rows in runs.values() for r in rows if r[0] == g]
        mean_best.append(sum(values) / len(values))
    best_ax.plot(generations, mean_best, color="black", linewidth=2.4, label="mean over seeds")
    if args.reference is not None:
        best_ax.axhline(args.reference, color="tab:red", linestyle="--",
                        label=f"no feedback ({args.reference:.2f})")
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
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()

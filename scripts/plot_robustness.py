#!/usr/bin/python3
"""Survival of the evolved gait under lateral pushes and on slopes, with and without feedback.

  scripts/plot_robustness.py SURVIVAL.csv OUT.png

SURVIVAL.csv holds controller,condition,impulse_Ns,survived,trials,survival_rate rows as
`evocpg experiment robustness` writes them (robustness_survival.csv).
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
    args = parser.parse_args()

    pushes = collections.defaultdict(list)
    slopes = {}
    trials = 0
    with open(args.csv, newline="") as f:
        for row in csv.DictReader(f):
            trials = int(row["trials"])
            rate = 100 * float(row["survival_rate"])
            if row["condition"] == "push":
                pushes[row["controller"]].append((float(row["impulse_Ns"]), rate))
            else:
                slopes[row["controller"]] = rate

    fig, (push_ax, slope_ax) = plt.subplots(
        1, 2, figsize=(10, 4.5), gridspec_kw={"width_ratios": [3, 1]})
    for controller, points in pushes.items():
        points.sort()
        push_ax.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                     label=controller)
    push_ax.set_xlabel("lateral push on the pelvis (N s, over 0.1 s, random phase and side)")
    push_ax.set_ylabel(f"walks still standing after 10 s (%, of {trials})")
    push_ax.set_ylim(-5, 105)
    push_ax.grid(alpha=0.3)
    push_ax.legend()
    push_ax.set_title("pushes", fontsize=10)
    names = list(slopes)
    slope_ax.bar(names, [slopes[n] for n in names], color=["tab:blue", "tab:orange"][:len(names)])
    slope_ax.set_ylim(0, 105)
    slope_ax.set_ylabel("walks still standing after 10 s (%)")
    slope_ax.set_title("2° slope, random direction", fontsize=10)
    slope_ax.tick_params(axis="x", labelsize=8)
    fig.suptitle("Robustness of the Fig. 8 gait, with and without QEA-tuned feedback")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Plots of walks traced with `evocpg trace CONFIG --csv FILE` (f2 configs).

  scripts/plot_walk.py fig6 TRACE.csv OUT.png
      Fig. 6: pelvis (COP) vertical, sagittal and lateral trajectories, thick in single
      support and thin in double support (the gait's band |y1 - y2| < u_z).
  scripts/plot_walk.py fig7 OUT.png [--title=TITLE] LABEL=TRACE.csv [LABEL=TRACE.csv ...]
      Fig. 7/8: pelvis pitch and roll over time for several walks.
"""
import csv
import math
import sys

from python_packages import pyplot

plt = pyplot()


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "pelvis_z" not in rows[0]:
        sys.exit(f"{path}: not a walk trace (run `evocpg trace` on an f2 config)")
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def walking(trace):
    """The samples after the settle (t > 0), when the CPG runs."""
    keep = [i for i, t in enumerate(trace["t"]) if t > 0]
    return {key: [values[i] for i in keep] for key, values in trace.items()}


def segments(t, y, flags):
    """Consecutive runs of samples with the same flag, overlapping by one sample so the
    plotted line stays continuous."""
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or flags[i] != flags[start]:
            end = min(i + 1, len(t))
            yield t[start:end], y[start:end], flags[start]
            start = i


def fig6_figure(trace_path):
    w = walking(read_trace(trace_path))
    t = w["t"]
    ds = [d > 0.5 for d in w["ds"]]
    x0, y0 = w["pelvis_x"][0], w["pelvis_y"][0]
    series = [
        ("vertical", [100 * z for z in w["pelvis_z"]], "height (cm)"),
        ("sagittal", [100 * (x - x0) for x in w["pelvis_x"]], "forward (cm)"),
        ("lateral", [100 * (y - y0) for y in w["pelvis_y"]], "left (cm)"),
    ]
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, (name, values, unit) in zip(axes, series):
        for ts, vs, double in segments(t, values, ds):
            ax.plot(ts, vs, color="tab:blue", linewidth=0.8 if double else 2.4)
        ax.set_ylabel(unit)
        ax.set_title(f"pelvis {name}", fontsize=10)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Fig. 6: pelvis trajectories of the simulated walk\n"
                 "(thick: single support, thin: double support)")
    fig.tight_layout()
    return fig


def fig6(trace_path, out):
    fig6_figure(trace_path).savefig(out, dpi=120)


def fig7_figure(labelled_traces, title="Pelvis (COP) pitch and roll while walking"):
    """labelled_traces: LABEL=TRACE.csv items."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for item in labelled_traces:
        label, path = item.rsplit("=", 1)
        w = walking(read_trace(path))
        axes[0].plot(w["t"], [math.degrees(p) for p in w["pitch"]], label=label, linewidth=1)
        axes[1].plot(w["t"], [math.degrees(r) for r in w["roll"]], label=label, linewidth=1)
    axes[0].set_ylabel("pitch (deg)")
    axes[1].set_ylabel("roll (deg)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def fig7(out, arguments):
    options = {}
    if arguments and arguments[0].startswith("--title="):
        options["title"] = arguments[0][len("--title="):]
        arguments = arguments[1:]
    fig7_figure(arguments, **options).savefig(out, dpi=120)


def main(argv):
    if len(argv) >= 4 and argv[1] == "fig6":
        fig6(argv[2], argv[3])
    elif len(argv) >= 4 and argv[1] == "fig7":
        fig7(argv[2], argv[3:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)

#!/usr/bin/python3
"""An animated GIF of a walk, side and front views, as a stick figure of the robot's links.

  scripts/animate_walk.py SKELETON.json OUT.gif [--fps N] [--title TITLE]

SKELETON.json is what `evocpg trace CONFIG --csv F --skeleton SKELETON.json` (or
`evocpg experiment animation`) writes: every link's parent and, per frame, the world position
of every link origin. Each view follows the pelvis.
"""
import argparse
import json

from python_packages import pyplot, require

plt = pyplot()
animation = require("matplotlib.animation")
require("PIL")  # matplotlib's GIF writer


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("skeleton")
    parser.add_argument("out")
    parser.add_argument("--fps", type=int, default=25)
    parser.add_argument("--title", default="HSR-IX walking")
    args = parser.parse_args()

    with open(args.skeleton) as f:
        data = json.load(f)
    parents = [link["parent"] for link in data["links"]]
    frames = [frame for frame in data["frames"] if frame["t"] >= 0]
    if not frames:
        raise SystemExit(f"{args.skeleton}: no frames")
    bones = [(child, parent) for child, parent in enumerate(parents) if parent >= 0]

    fig, (side, front) = plt.subplots(1, 2, figsize=(8, 4.2))
    views = [(side, 0, "side view (forward, cm)"), (front, 1, "front view (left, cm)")]
    lines = []
    for ax, axis, label in views:
        ax.set_aspect("equal")
        ax.set_xlabel(label)
        ax.set_ylabel("height (cm)")
        ax.set_ylim(-2, 56)
        ax.axhline(0, color="saddlebrown", linewidth=2)
        ax.grid(alpha=0.3)
        lines.append([ax.plot([], [], color="tab:blue", linewidth=2, marker="o",
                              markersize=2)[0] for _ in bones])
    title = fig.suptitle("")

    def draw(index):
        frame = frames[index]
        points = frame["points"]
        for (ax, axis, _), bone_lines in zip(views, lines):
            centre = 100 * points[0][axis]
            ax.set_xlim(centre - 28, centre + 28)
            for line, (child, parent) in zip(bone_lines, bones):
                line.set_data([100 * points[child][axis], 100 * points[parent][axis]],
                              [100 * points[child][2], 100 * points[parent][2]])
                line.set_color("tab:orange" if frame.get("pelvis_double_support") else "tab:blue")
        title.set_text(f"{args.title}   t = {frame['t']:.2f} s\n"
                       "(orange: double-support band of the gait)")
        return [line for bone_lines in lines for line in bone_lines]

    movie = animation.FuncAnimation(fig, draw, frames=len(frames), blit=False)
    movie.save(args.out, writer=animation.PillowWriter(fps=args.fps), dpi=60)


if __name__ == "__main__":
    main()

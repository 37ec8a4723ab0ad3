#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The write-up's C-obstacle questions, checked exactly: two posts 0.8 apart and a 1 x 0.5 box.
# Do their C-obstacles overlap (is the passage between them closed), and at which headings?
# And two crossing walls: their C-obstacles overlap at every heading (A and B meet => Q_A and
# Q_B meet). Writes a picture of the C-obstacles at 0 and 90 degrees.
#   python3 examples/overlap_headings.py [OUT_DIR]
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no window
matplotlib.rcParams["svg.hashsalt"] = "cspace"  # the same SVG every run
import matplotlib.pyplot as plt  # noqa: E402

import cspace  # noqa: E402

# Coordinates as strings are read exactly: the gap is 0.8, not the double nearest it.
scene = cspace.Scene(
    bounds=((0, 0), (8, 5)),
    obstacles=[
        cspace.Obstacle("post-a", cspace.make_rectangle(1, 1, 1, 3)),
        cspace.Obstacle("post-b", cspace.make_rectangle("2.8", 1, 1, 3)),
        cspace.Obstacle("wall-a", cspace.make_rectangle("5.5", 2, "1.5", "0.5")),
        cspace.Obstacle("wall-b", cspace.make_rectangle(6, "1.5", "0.5", "1.5")),
    ],
)
box = [(-0.5, -0.25), (0.5, -0.25), (0.5, 0.25), (-0.5, 0.25)]  # the robot, reference point at its centre
headings = list(range(0, 180, 15))
analysis = cspace.analyse_overlaps(scene, box, cspace.OverlapOptions(headings))

names = [o.name for o in scene.obstacles]
for pair in analysis.pairs:
    a, b = names[pair.a], names[pair.b]
    print(f"{a} and {b}: workspace {pair.workspace.contact}")
    for theta, relation in zip(analysis.thetas_degrees, pair.cspace):
        state = "closed" if pair.closed_passage(headings.index(int(theta))) else "-"
        print(f"  {theta:5.1f} deg: C-obstacles {relation.contact} (area {relation.overlap_area:.4f}) passage {state}")
    if pair.workspace.contact != cspace.Contact.disjoint:
        # Question 1: obstacles that meet have C-obstacles that meet, at every heading.
        assert all(r.contact != cspace.Contact.disjoint for r in pair.cspace)
    else:
        open_at = [t for k, t in enumerate(analysis.thetas_degrees) if not pair.closed_passage(k)]
        print(f"  passage open at {open_at} degrees" if open_at else "  passage closed at every heading")

# The picture: obstacles, and their C-obstacles for the box at 0 and 90 degrees.
figure, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
for ax, theta in zip(axes, (0, 90)):
    k = headings.index(theta)
    for i, obstacle in enumerate(scene.obstacles):
        for polygon in analysis.cobstacles[k][i].polygons():
            ax.fill(polygon.outer[:, 0], polygon.outer[:, 1], color="tab:orange", alpha=0.35, lw=0)
        outline = cspace.Region(obstacle.shape).polygons()[0].outer
        ax.fill(outline[:, 0], outline[:, 1], color="0.3")
    ax.set_title(f"box at {theta} degrees")
    ax.set_aspect("equal")
    ax.set_xlim(0, 8)
    ax.set_ylim(-0.5, 4.5)
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
out.mkdir(parents=True, exist_ok=True)
figure.tight_layout()
figure.savefig(out / "overlap_headings.svg", metadata={"Date": None})
print(f"picture: {out / 'overlap_headings.svg'}")

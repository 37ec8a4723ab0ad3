#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The write-up's coding part: plan the 1 x 0.5 box robot through environment 2 with three OMPL
# planners (collision checks by FCL, every motion certified), and plot the paths.
#   python3 examples/plan_env2.py [OUT_DIR] [DATA_DIR]
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no window
matplotlib.rcParams["svg.hashsalt"] = "cspace"  # the same SVG every run
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cspace  # noqa: E402

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
data = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else pathlib.Path(__file__).resolve().parents[1] / "data")
scene = cspace.read_scene_file(str(data / "env2.scene"))  # start (1, 1, 0), goal (9, 9, 0)
box = cspace.CollisionRobot.box(1, 0.5)
world = cspace.CollisionWorld(scene)

figure, ax = plt.subplots(figsize=(5.5, 5.5))
for obstacle in scene.obstacles:
    outline = cspace.Region(obstacle.shape).polygons()[0].outer
    ax.fill(outline[:, 0], outline[:, 1], color="0.35")
for planner, colour in (("RRTConnect", "tab:blue"), ("RRTstar", "tab:green"), ("PRM", "tab:red")):
    result = cspace.plan(scene, box, planner=planner, time=0.5, seed=7, simplify=True)
    print(f"{planner}: {result.status}, length {result.length:.3f}, {len(result.path)} states, "
          f"{result.seconds:.3f} s, certified {result.certified}")
    if result.status != cspace.PlanStatus.exact:
        continue
    path = result.path  # N x 3: x, y, yaw (radians)
    assert not world.collides(box, path).any()  # every state is free (FCL, checked again)
    ax.plot(path[:, 0], path[:, 1], "-", color=colour, label=f"{planner} ({result.length:.2f})")
    # The box at every state of the path.
    corners = np.array([[-0.5, -0.25], [0.5, -0.25], [0.5, 0.25], [-0.5, 0.25], [-0.5, -0.25]])
    for x, y, yaw in path:
        c, s = np.cos(yaw), np.sin(yaw)
        body = corners @ np.array([[c, s], [-s, c]]) + (x, y)
        ax.plot(body[:, 0], body[:, 1], color=colour, lw=0.6, alpha=0.6)
ax.plot([1, 9], [1, 9], "ko", ms=4)
ax.set_xlim(0, 10)
ax.set_ylim(0, 10)
ax.set_aspect("equal")
ax.legend(loc="upper left", fontsize=8)
ax.set_title("box robot in environment 2")
out.mkdir(parents=True, exist_ok=True)
figure.tight_layout()
figure.savefig(out / "plan_env2.svg", metadata={"Date": None})
print(f"picture: {out / 'plan_env2.svg'}")

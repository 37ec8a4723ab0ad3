# SPDX-License-Identifier: MIT
# The examples in examples/ run as a student would run them, and say what they should.
import os
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

from conftest import DATA, SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples"


def run(script: str, *args: str) -> str:
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(EXAMPLES / script), *args], env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_overlap_headings(tmp_path: pathlib.Path):
    out = run("overlap_headings.py", str(tmp_path))
    # The 0.8 gap: a 1 x 0.5 box passes only near upright (exact C-obstacles, every 15 degrees).
    assert "post-a and post-b: workspace disjoint" in out
    assert "passage open at [75.0, 90.0, 105.0] degrees" in out
    assert "0.0 deg: C-obstacles overlapping (area 0.7000) passage closed" in out
    assert "90.0 deg: C-obstacles disjoint (area 0.0000) passage -" in out
    # Crossing walls: C-obstacles overlap at every heading (the script asserts it too).
    assert "wall-a and wall-b: workspace overlapping" in out
    ElementTree.parse(tmp_path / "overlap_headings.svg")


def test_plan_env2(tmp_path: pathlib.Path):
    out = run("plan_env2.py", str(tmp_path), str(DATA))
    for planner in ("RRTConnect", "RRTstar", "PRM"):
        line = next(line for line in out.splitlines() if line.startswith(planner + ":"))
        assert line.startswith(f"{planner}: exact") and "certified True" in line, line
        length = float(line.split("length ")[1].split(",")[0])
        assert length > 8 * 2 ** 0.5 - 1e-9  # no shorter than the straight line from (1, 1) to (9, 9)
    ElementTree.parse(tmp_path / "plan_env2.svg")

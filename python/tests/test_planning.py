# SPDX-License-Identifier: MIT
# OMPL planning through the bindings: seeded plans reproduce, paths are free, benchmarks.
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import cspace

BOX = cspace.Robot("box", cspace.make_rectangle("-0.5", "-0.25", 1, "0.5"))

# Plans env2 in a fresh process and prints the path.
FRESH = """
import sys, cspace
scene = cspace.read_scene_file(sys.argv[1])
robot = cspace.Robot("box", cspace.make_rectangle("-0.5", "-0.25", 1, "0.5"))
print(cspace.plan(scene, robot, "RRTConnect", 1.0, seed=7).path.tolist())
"""


@pytest.fixture(scope="module")
def env2(data: pathlib.Path) -> cspace.Scene:
    return cspace.read_scene_file(str(data / "env2.scene"))  # start 1 1 0, goal 9 9 0


def test_a_seeded_plan_reproduces(env2, data: pathlib.Path):
    first = cspace.plan(env2, BOX, "RRTConnect", 1.0, seed=7)
    again = cspace.plan(env2, BOX, "RRTConnect", 1.0, seed=7)
    assert first.status == again.status == cspace.PlanStatus.exact and str(first.status) == "exact"
    assert first.certified and first.path.shape[1] == 3
    np.testing.assert_array_equal(first.path, again.path)
    np.testing.assert_array_equal(first.path[0], [1, 1, 0])
    np.testing.assert_allclose(first.path[-1], [9, 9, 0], atol=1e-9)
    other = cspace.plan(env2, BOX, "RRTConnect", 1.0, seed=8)
    assert not np.array_equal(first.path, other.path)
    # The first plan of a fresh process with the same seed makes the same path.
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    out = subprocess.run([sys.executable, "-c", FRESH, str(data / "env2.scene")], env=env, check=True,
                         capture_output=True, text=True, timeout=120).stdout
    np.testing.assert_array_equal(np.array(eval(out)), first.path)


def test_planned_motions_are_free(env2):
    world = cspace.CollisionWorld(env2)
    robot = cspace.CollisionRobot.rigid(BOX)
    r = cspace.plan(cspace.Problem.rigid(env2, robot, (1, 1, 0), (9, 9, 0)), cspace.PlanRequest(seed=3, simplify=True))
    assert r.status == cspace.PlanStatus.exact and r.length <= r.unsimplified_length + 1e-9
    for a, b in zip(r.path[:-1], r.path[1:]):
        assert world.motion_valid(robot, a, b, cspace.MotionCheck.certified).valid
    assert not world.collides(robot, r.path).any()


def test_a_point_plan_and_errors(data: pathlib.Path):
    env1 = cspace.read_scene_file(str(data / "env1.scene"))  # no robot: a point
    r = cspace.plan(env1, time=1.0, seed=1)
    assert r.status == cspace.PlanStatus.exact and r.path.shape[1] == 2
    assert {"RRTConnect", "RRT", "RTP"} <= set(cspace.planner_names())
    with pytest.raises(cspace.InvalidArgument, match="RRTConnect"):
        cspace.plan(env1, planner="NoSuchPlanner")
    with pytest.raises(cspace.InvalidArgument):
        cspace.plan(env1, start=(3.5, 5))  # inside obstacle A


def test_benchmark_runs_are_seeded_and_reproduce(env2):
    problem = cspace.Problem.rigid(env2, cspace.CollisionRobot.box(1, 0.5), (1, 1, 0), (9, 9, 0))
    request = cspace.BenchmarkRequest(planners=["RRTConnect", "RTP"], runs=2, time=1.0, seed=5)
    seen = []
    first = cspace.run_benchmark(problem, request, lambda p: seen.append((p.planner, p.run, p.done)))
    again = cspace.run_benchmark(problem, request)
    assert [(r.planner, r.run, r.seed) for r in first.runs] == [
        ("RRTConnect", 0, 5), ("RRTConnect", 1, 6), ("RTP", 0, 5), ("RTP", 1, 6)]
    assert len(seen) == 8 and seen[-1] == ("RTP", 1, True)
    for a, b in zip(first.runs, again.runs):
        np.testing.assert_array_equal(a.path, b.path)
        assert cspace.status_name(int(a.properties["status ENUM"])) in ("exact", "approximate")
    assert "Experiment cspace" in cspace.ompl_log(first)
    with pytest.raises(ZeroDivisionError):  # an exception in the callback comes back out
        cspace.run_benchmark(problem, request, lambda p: 1 / 0)


def test_wrong_length_states_and_shards_are_refused(data):
    env1 = cspace.read_scene_file(str(data / "env1.scene"))
    problem = cspace.Problem.rigid(env1, cspace.CollisionRobot.box(1, 0.5), (1, 1, 0), (9, 9, 0))
    for call in (lambda: problem.motion_valid([1.0], []), lambda: problem.distance([], [1, 1, 0]),
                 lambda: problem.distance([1.0], [2, 3, 4, 5]), lambda: problem.collides([1.0])):
        with pytest.raises(cspace.InvalidArgument):
            call()
    assert problem.distance([1, 1, 0], [4, 5, 0]) == pytest.approx(5.0)
    with pytest.raises(cspace.InvalidArgument):
        cspace.in_shard(0, 0, cspace.BenchmarkRequest(shards=0))


def test_bad_plan_arguments_are_invalid_arguments(data):
    env1 = cspace.read_scene_file(data / "env1.scene")  # a pathlib.Path
    box = cspace.CollisionRobot.box(1, 0.5)
    for kwargs in ({"robot": 5}, {"robot": "box"}, {"robot": box, "start": (1, 1)}, {"start": (1, 1, 0)}, {"start": "abc"}):
        with pytest.raises(cspace.InvalidArgument):
            cspace.plan(env1, time=0.05, **kwargs)

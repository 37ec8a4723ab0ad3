# SPDX-License-Identifier: MIT
# Shortest paths on the visibility graph and the navigation mesh, for a point and a robot.
import math
import pathlib

import numpy as np
import pytest

import cspace


@pytest.fixture(scope="module")
def env1(data: pathlib.Path) -> cspace.Scene:
    return cspace.read_scene_file(str(data / "env1.scene"))


# tests/visibility/test_visibility_graph.cpp: env1's shortest length is 2 sqrt 13 + sqrt 20.
ENV1 = 2 * math.sqrt(13) + math.sqrt(20)


def test_env1_shortest_length_on_both_engines(env1):
    graph = cspace.VisibilityGraph(env1)
    path = graph.shortest_path(env1.start.position, env1.goal.position)
    assert path.status == cspace.PathStatus.found
    assert path.length == pytest.approx(ENV1, abs=1e-12)
    np.testing.assert_array_equal(path.points, [[1, 1], [4, 3], [6, 7], [9, 9]])
    assert graph.vertices().shape == (graph.vertex_count(), 2)
    assert graph.edges().shape == (graph.edge_count(), 2)
    dijkstra = graph.shortest_path((1, 1), (9, 9), cspace.SearchAlgorithm.dijkstra)
    assert dijkstra.length == pytest.approx(ENV1, abs=1e-12)
    mesh = cspace.NavigationMesh(env1)
    assert mesh.shortest_path((1, 1), (9, 9)).length == pytest.approx(ENV1, abs=1e-12)
    assert mesh.triangles().shape == (mesh.triangle_count(), 3, 2)


def test_a_robot_plans_among_its_cobstacles():
    # The same test file: Q_A = [3.5, 6.5] x [3.75, 6.25], over its top 3 + 2 sqrt(1.5² + 1.25²).
    scene = cspace.parse_scene("bounds 0 0 10 10\nrect A 4 4 2 2\nstart 2 5\ngoal 8 5\n")
    box = cspace.Robot("box", cspace.make_rectangle("-0.5", "-0.25", 1, "0.5"))
    want = 3 + 2 * math.hypot(1.5, 1.25)
    graph = cspace.VisibilityGraph(scene, robot=box)
    assert graph.shortest_path((2, 5), (8, 5)).length == pytest.approx(want, abs=1e-12)
    mesh = cspace.NavigationMesh(scene, cspace.NavigationMeshOptions(robot=box))
    assert mesh.shortest_path((2, 5), (8, 5)).length == pytest.approx(want, abs=1e-12)
    blocked = graph.shortest_path(("3.6", 5), (8, 5))
    assert blocked.status == cspace.PathStatus.start_blocked and blocked.obstacle == 0
    assert str(blocked.status) == "start_blocked"


def test_line_of_sight_walk_and_the_search_alone(env1):
    # (1, 1) sees (9, 1) along the bottom: the walk answers (no node expanded, triangles crossed);
    # with line_of_sight off the interval search finds the same segment.
    walk = cspace.NavigationMesh(env1).shortest_path((1, 1), (9, 1))
    assert walk.length == 8 and walk.settled == 0 and walk.query_edges > 0
    for alone in (cspace.NavigationMesh(env1, line_of_sight=False),
                  cspace.NavigationMesh(env1, cspace.NavigationMeshOptions(line_of_sight=False))):
        path = alone.shortest_path((1, 1), (9, 1))
        assert path.length == 8 and path.settled > 0
    assert not cspace.NavigationMeshOptions(line_of_sight=False).line_of_sight
    # A path that bends is searched either way.
    bent = cspace.NavigationMesh(env1).shortest_path((1, 1), (9, 9))
    assert bent.settled > 0 and bent.length == pytest.approx(ENV1, abs=1e-12)


def test_pinches_open_and_closed(data: pathlib.Path):
    scene = cspace.read_scene_file(str(data / "pinch.scene"))  # its comment: sqrt 2 open, 2 + sqrt 2 closed
    a, b = scene.start.position, scene.goal.position
    assert cspace.NavigationMesh(scene).shortest_path(a, b).length == pytest.approx(math.sqrt(2), abs=1e-12)
    closed = cspace.NavigationMesh(scene, pinches="closed").shortest_path(a, b)
    assert closed.length == pytest.approx(2 + math.sqrt(2), abs=1e-12)
    graph = cspace.VisibilityGraph(scene, cspace.VisibilityOptions(pinches=cspace.Pinches.closed))
    assert graph.shortest_path(a, b).length == pytest.approx(2 + math.sqrt(2), abs=1e-12)


def test_a_batch_of_queries_equals_one_at_a_time(env1, test_data: pathlib.Path):
    rng = np.random.default_rng(3)
    queries = rng.uniform(0, 10, (40, 4))
    mesh = cspace.NavigationMesh(env1)
    graph = cspace.VisibilityGraph(env1)
    for engine in (mesh, graph):
        batch = engine.shortest_paths(queries)
        one = [engine.shortest_path(q[:2], q[2:]) for q in queries]
        assert [p.status for p in batch] == [p.status for p in one]
        assert [p.length for p in batch] == [p.length for p in one]
    assert {p.status for p in mesh.shortest_paths(queries)} >= {cspace.PathStatus.found, cspace.PathStatus.start_blocked}
    from_file = cspace.read_point_queries(str(test_data / "env1.queries"))
    lengths = [p.length for p in mesh.shortest_paths(from_file)]
    assert lengths == [p.length for p in graph.shortest_paths([(q.start, q.goal) for q in from_file])]


def test_bug_runs_and_their_bounds(data: pathlib.Path):
    # docs/cspace-bug.md, cspace-bug compare data/bug-u.scene: Bug 1 54 (bound 56), Bug 2 22 (bound 40).
    scene = cspace.read_scene_file(str(data / "bug-u.scene"))
    for algorithm, length, bound in (("bug1", 54, 56), ("bug2", 22, 40)):
        r = cspace.run_bug(scene, scene.start.position, scene.goal.position, cspace.BugOptions(algorithm))
        assert r.status == cspace.PathStatus.found
        assert r.length == pytest.approx(length, abs=1e-9) and r.bound == pytest.approx(bound, abs=1e-9)
        assert r.distance == 8 and r.bound_holds
        assert r.trace.shape[1] == 2 and len(r.hits) == 1
        np.testing.assert_array_equal(r.trace[0], [5, 9])


def test_decimal_strings_in_a_numpy_batch_are_exact():
    # A 0.3-wide gap start: on the obstacle's edge exactly as text, inside it as the double 0.3.
    scene = cspace.Scene(bounds=(0, 0, 10, 10), obstacles=[cspace.Obstacle("A", cspace.make_rectangle(0, 0, "0.3", 1))])
    mesh = cspace.NavigationMesh(scene)
    one = mesh.shortest_path(("0.3", "0.5"), (5, 5))
    assert one.status == cspace.PathStatus.found
    for batch in (np.array([["0.3", "0.5", "5", "5"]]), np.array([["0.3", "0.5", "5", "5"]], dtype=object)):
        (answer,) = mesh.shortest_paths(batch)
        assert answer.status == one.status and answer.length == one.length

# SPDX-License-Identifier: MIT
# Grid maps from MovingAI files and NumPy arrays, A*/Dijkstra/weighted A*, heuristic audits, scenarios.
import math
import pathlib

import numpy as np
import pytest

import cspace

UNIFORM8 = cspace.GridMoves(8, octile=False)
OCTILE8 = cspace.GridMoves(8, octile=True)


@pytest.fixture(scope="module")
def arena(test_data: pathlib.Path) -> cspace.GridMap:
    return cspace.GridMap.read(str(test_data / "movingai" / "arena.map"))


def test_euclidean_is_admissible_for_octile_costs_not_uniform_ones(arena):
    # tests/grid/test_grid.cpp, the write-up's audit facts on the arena with the goal at (24, 24).
    assert cspace.audit(arena, OCTILE8, (24, 24), "euclidean").admissible
    assert cspace.audit(arena, OCTILE8, (24, 24), "euclidean").consistent
    uniform = cspace.audit(arena, UNIFORM8, (24, 24), "euclidean")
    assert not uniform.admissible and uniform.inadmissible > 0 and uniform.worst_h > uniform.worst_hstar
    cheb = cspace.audit(arena, UNIFORM8, (24, 24), cspace.Heuristic.parse("chebyshev"))
    assert cheb.admissible and cheb.consistent and cheb.reachable > 100


def test_cost_to_go_of_the_write_up_example():
    # From (2, 3) to (5, 7) with uniform 8-connected moves h* = 4, the Euclidean distance 5.
    hstar = cspace.cost_to_go(cspace.GridMap(12, 12), UNIFORM8, (5, 7))
    assert hstar.shape == (12, 12) and hstar[3, 2] == 4.0  # [row y, column x]
    assert cspace.Heuristic("euclidean")(2 - 5, 3 - 7) == 5.0


def test_a_numpy_grid_and_the_three_searches():
    blocked = np.zeros((20, 30), dtype=bool)
    blocked[2:18, 15] = True  # a wall with gaps at the top and bottom
    grid = cspace.GridMap.from_array(blocked)
    np.testing.assert_array_equal(grid.to_array(), blocked)
    assert (grid.width(), grid.height()) == (30, 20) and not grid.free(15, 5)
    engine = cspace.GridSearch(grid, OCTILE8)
    astar = engine.search((2, 10), (28, 10), "octile")
    dijkstra = engine.search((2, 10), (28, 10), "zero")
    weighted = engine.search((2, 10), (28, 10), "octile", weight=2.0)
    assert astar.status == dijkstra.status == weighted.status == cspace.PathStatus.found
    assert astar.cost == pytest.approx(dijkstra.cost, abs=1e-9)
    assert astar.cost <= weighted.cost <= 2 * astar.cost + 1e-9
    assert astar.expansions < dijkstra.expansions
    cells = astar.cells
    assert cells.shape[1] == 2 and tuple(cells[0]) == (2, 10) and tuple(cells[-1]) == (28, 10)
    assert not blocked[cells[:, 1], cells[:, 0]].any()
    assert engine.search((15, 5), (28, 10)).status == cspace.PathStatus.start_blocked
    assert engine.search((2, 10), (30, 10)).status == cspace.PathStatus.goal_outside
    with pytest.raises(cspace.InvalidArgument):
        engine.search((2, 10), (28, 10), "octile", weight=0.5)


def test_every_arena_scenario_matches_its_optimal_length(arena, test_data: pathlib.Path):
    path = str(test_data / "movingai" / "arena.map.scen")
    scenarios = cspace.parse_scenarios(cspace.read_text_file(path), path)
    cspace.check_scenarios(scenarios, arena, path, "arena.map")
    results = cspace.run_scenarios(arena, scenarios)
    assert len(results) == len(scenarios) > 100
    for s, r in zip(scenarios, results):
        assert r.status == cspace.PathStatus.found and abs(r.cost - s.optimal) <= 1e-4, s.line


def test_a_bad_map_is_a_parse_error(test_data: pathlib.Path):
    path = str(test_data / "bad" / "unknown-cell.map")
    with pytest.raises(cspace.ParseError) as caught:
        cspace.GridMap.read(path)
    assert caught.value.path == path and caught.value.line > 1

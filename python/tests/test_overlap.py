# SPDX-License-Identifier: MIT
# The overlap analysis and C-obstacles on data/passages.scene (the table of docs/cspace-overlap.md).
import pathlib

import numpy as np
import pytest

import cspace

C = cspace.Contact


@pytest.fixture(scope="module")
def passages(data: pathlib.Path) -> cspace.Scene:
    return cspace.read_scene_file(str(data / "passages.scene"))


def _by_names(scene, analysis):
    names = [o.name for o in scene.obstacles]
    return {(names[p.a], names[p.b]): p for p in analysis.pairs}


def test_pairs_contacts_and_closed_passages_at_heading_0(passages):
    a = cspace.analyse_overlaps(passages, passages.robot)
    pairs = _by_names(passages, a)
    assert a.obstacle_count == 10 and a.thetas_degrees == [0.0]
    expected = {  # workspace, C-space, C-space overlap area, closed passage
        ("cross-a", "cross-b"): (C.overlapping, C.overlapping, 4.5, False),
        ("corner-a", "corner-b"): (C.touching, C.overlapping, 0.5, False),
        ("wall-1", "wall-2"): (C.disjoint, C.overlapping, 1.4, True),
        ("wall-3", "wall-4"): (C.disjoint, C.touching, 0.0, True),
        ("post-a", "post-b"): (C.disjoint, C.overlapping, 0.7, True),
    }
    assert set(pairs) == set(expected)
    for key, (workspace, cspace_contact, area, closed) in expected.items():
        p = pairs[key]
        assert p.workspace.contact == workspace, key
        assert p.cspace[0].contact == cspace_contact, key
        assert p.cspace[0].overlap_area == pytest.approx(area, abs=1e-12), key
        assert p.closed_passage(0) == closed, key
    assert pairs[("cross-a", "cross-b")].workspace.overlap_area == pytest.approx(2.0)
    assert str(pairs[("wall-3", "wall-4")].cspace[0].contact) == "touching"


def test_headings_open_the_posts_and_close_a_gap_with_zero_clearance(passages):
    a = cspace.analyse_overlaps(passages, passages.robot, cspace.OverlapOptions([0, 90, 180, 270]))
    pairs = _by_names(passages, a)
    posts = pairs[("post-a", "post-b")]
    assert [r.contact for r in posts.cspace] == [C.overlapping, C.disjoint, C.overlapping, C.disjoint]
    assert posts.opens_at_some_heading()
    gap = pairs[("cross-b", "post-a")]
    assert [r.contact for r in gap.cspace] == [C.disjoint, C.touching, C.disjoint, C.touching]
    assert [r.quarter_turns for r in a.rotations] == [0, 1, 2, 3]
    assert len(a.cobstacles) == 4 and len(a.cobstacles[0]) == 10


def test_cobstacles_and_minkowski_sums_as_coordinates(passages):
    # wall-1 is [12, 18] x [1, 2]; the 1 x 0.5 box grows it by 0.5 and 0.25.
    q = cspace.cobstacle(passages.obstacles[4].shape, passages.robot, 0)
    (piece,) = q.polygons()
    assert piece.holes == []
    lo, hi = piece.outer.min(axis=0), piece.outer.max(axis=0)
    np.testing.assert_array_equal(lo, [11.5, 0.75])
    np.testing.assert_array_equal(hi, [18.5, 2.25])
    # A point robot's C-obstacle is the obstacle itself.
    assert cspace.cobstacle(passages.obstacles[4].shape, cspace.Polygon(), 0).area() == 6
    square = cspace.make_rectangle(0, 0, 1, 1)
    s = cspace.minkowski_sum(square, [(0, 0), (2, 0), (0, 2)])
    assert s.is_convex() and s.area() == pytest.approx(1 + 2 + 2 + 2)  # triangle 2, two 2 x 1 strips, a unit square
    assert cspace.to_wkt(s).startswith("MULTIPOLYGON")

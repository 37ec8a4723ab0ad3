# SPDX-License-Identifier: MIT
# Scenes from files and from coordinates, the three formats, exact numbers, ParseError's attributes.
import pathlib

import numpy as np
import pytest

import cspace


def test_version_comes_from_the_library():
    assert cspace.__version__ == cspace.version()
    assert len(cspace.__version__.split(".")) == 3


def test_decimals_are_exact_and_text_is_read_exactly():
    assert cspace.Decimal("0.1") + "0.2" == cspace.Decimal("0.3")
    assert 0.1 + 0.2 != 0.3  # the reason for the above
    assert cspace.Decimal(0.1) != cspace.Decimal("0.1")  # a float is its binary value
    assert cspace.Decimal(2**70) == cspace.Decimal(str(2**70)) != cspace.Decimal(2**70 + 1)  # ints stay exact
    assert hash(cspace.Decimal("2.5")) == hash(2.5)
    square = cspace.Polygon([("0.1", "0"), ("1.1", "0"), ("1.1", "1"), ("0.1", "1")])
    assert square.vertices[0][0] == cspace.Decimal("0.1")
    assert cspace.twice_signed_area(square) == 2
    with pytest.raises(cspace.InvalidArgument, match="abc"):
        cspace.make_rectangle("abc", 0, 1, 1)
    with pytest.raises(cspace.InvalidArgument):
        cspace.Decimal(float("nan"))


def test_a_scene_built_from_coordinates_equals_the_file(data: pathlib.Path):
    built = cspace.Scene(
        bounds=(0, 0, 10, 10),
        obstacles=[
            cspace.Obstacle("A", cspace.make_rectangle(3, 3, 1, 4)),
            cspace.Obstacle("B", np.array([[6, 5], [9, 5], [9, 7], [6, 7]])),
        ],
        start=(1, 1),
        goal=(9, 9),
    )
    cspace.validate(built)
    read = cspace.read_scene_file(str(data / "env1.scene"))
    assert built == read  # source locations are not compared
    assert cspace.as_rectangle(read.obstacles[1].shape.outer) == (6, 5, 3, 2)
    assert read.start.source.line == 6 and read.start.source.known()


@pytest.mark.parametrize("name", ["env1.scene", "env2.scene", "passages.scene", "l-room.poly", "obstacles.wkt"])
def test_every_format_reads_back_what_it_writes(data: pathlib.Path, name: str):
    scene = cspace.read_scene_file(str(data / name))
    assert cspace.parse_scene(cspace.format_scene(scene)) == scene
    wkt = cspace.parse_wkt(cspace.format_wkt(scene))
    assert [o.shape for o in wkt.obstacles] == [o.shape for o in scene.obstacles]
    if not scene.bounds and not scene.enclosures:
        with pytest.raises(cspace.InvalidArgument):
            cspace.format_poly(scene)
        return
    poly = cspace.parse(cspace.format(scene, "poly"), cspace.SceneFormat.poly)
    # .poly writes obstacles clockwise and the bounds as an enclosure: the same regions.
    for got, want in zip(poly.obstacles, scene.obstacles):
        assert cspace.relate(cspace.Region(got.shape), cspace.Region(want.shape)).overlap_area == pytest.approx(
            cspace.area(want.shape.outer))


def _expected(test_data: pathlib.Path, name: str):
    # tests/data/bad/NAME.expected reads 'NAME:LINE:COLUMN: error: MESSAGE'.
    text = (test_data / "bad" / (name + ".expected")).read_text().splitlines()[0]
    _, line, column, rest = text.split(":", 3)
    return int(line), int(column), rest


@pytest.mark.parametrize(
    "name", ["duplicate-name.scene", "bad-header.poly", "non-numeric.scene", "huge-coordinate.wkt", "goal-outside.scene"])
def test_parse_errors_carry_path_line_and_column(test_data: pathlib.Path, name: str):
    path = str(test_data / "bad" / name)
    line, column, rest = _expected(test_data, name)
    with pytest.raises(cspace.ParseError) as caught:
        cspace.read_scene_file(path)
    e = caught.value
    assert isinstance(e, cspace.Error)
    assert (e.path, e.line, e.column) == (path, line, column)
    assert str(e).startswith(f"{path}:{line}:{column}:{rest}")
    assert rest.startswith(" error: " + e.message[:10])


def test_a_missing_file_is_a_parse_error_at_1_1(tmp_path: pathlib.Path):
    with pytest.raises(cspace.ParseError) as caught:
        cspace.read_scene_file(str(tmp_path / "none.scene"))
    assert (caught.value.line, caught.value.column) == (1, 1)
    assert issubclass(cspace.InvalidArgument, cspace.Error) and issubclass(cspace.InvalidArgument, ValueError)


def test_svg_is_a_string_with_the_obstacles(data: pathlib.Path):
    scene = cspace.read_scene_file(str(data / "env1.scene"))
    canvas = cspace.draw_scene(scene)
    canvas.polyline(cspace.SvgLayer.paths, [(1, 1), (4, 3), (6, 7), (9, 9)], cspace.SvgPalette().path)
    canvas.title("python")
    svg = canvas.str()
    assert svg.startswith("<?xml") and svg.rstrip().endswith("</svg>")
    assert '<g id="paths">' in svg and ">A<" in svg and ">python<" in svg


def test_scenes_made_in_code_have_valid_shapes():
    # A bad shape is refused when the scene is made or a field is assigned (the engines would
    # otherwise meet it), and the scene keeps its old value.
    box = cspace.make_rectangle(1, 1, 2, 2)
    bad = [cspace.Polygon(), cspace.Polygon([(1, 1), (1, 1), (2, 1), (2, 2)]), cspace.Polygon([(1, 1), (2, 2), (2, 1), (1, 2)])]
    for polygon in bad:
        with pytest.raises(cspace.InvalidArgument):
            cspace.Scene(bounds=(0, 0, 10, 10), obstacles=[cspace.Obstacle("X", polygon)])
    with pytest.raises(cspace.InvalidArgument):
        cspace.Scene(bounds=(0, 0, 10, 10), obstacles=[cspace.Obstacle("X", cspace.PolygonWithHoles(box, [cspace.Polygon()]))])
    scene = cspace.Scene(bounds=(0, 0, 10, 10), obstacles=[cspace.Obstacle("A", box)])
    with pytest.raises(cspace.InvalidArgument):
        scene.obstacles = [cspace.Obstacle("A", box), cspace.Obstacle("A", box)]  # names are unique
    assert len(scene.obstacles) == 1
    chain = cspace.SceneChain()
    chain.name = "arm"
    chain.base = (5, 5)
    chain.lengths = [1, 1, 1]
    chain.widths = []
    with pytest.raises(cspace.InvalidArgument, match="one width per link"):
        cspace.Scene(bounds=(0, 0, 10, 10), chain=chain)
    # A start in an obstacle is a query's status, not a bad scene.
    blocked = cspace.Scene(bounds=(0, 0, 10, 10), obstacles=[cspace.Obstacle("A", box)], start=(2, 2), goal=(9, 9))
    assert cspace.VisibilityGraph(blocked).shortest_path(blocked.start, blocked.goal).status == cspace.PathStatus.start_blocked


def test_decimal_equality_with_anything():
    assert not (cspace.Decimal(1) == "abc") and cspace.Decimal(1) != "abc"
    assert not (cspace.Decimal(1) == float("nan")) and cspace.Decimal(1) != None  # noqa: E711
    assert cspace.Decimal(1) in ["x", cspace.Decimal(1)]
    assert cspace.Decimal("0.1") == "0.1" and cspace.Decimal("0.1") != 0.1
    huge = cspace.Decimal("1e100") * "1e100" * "1e100" * "1e100"
    assert hash(huge) == hash(huge * 1) and hash(cspace.Decimal(3)) == hash(3)
    with pytest.raises(cspace.InvalidArgument):
        cspace.Decimal(1) < "abc"

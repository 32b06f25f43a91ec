"""Point configurations, lower hulls, triangulations and their cones."""

from __future__ import annotations

import json
import random
import pytest

from hyperfan.errors import FormatError, InputError, NumberError, PointConfigurationError
from hyperfan.planar.formats import points_from_data, points_from_text, read_points
from hyperfan.planar.lower_hull import (
    PerturbedHeights,
    lower_hull_triangulation,
    regular_subdivision,
    regular_triangulation,
)
from hyperfan.planar.points import PointConfiguration
from hyperfan.planar.triangulation import Triangulation


def test_bad_configurations_are_named():
    with pytest.raises(PointConfigurationError, match="points 0 and 2 are the same point"):
        PointConfiguration([(0, 0), (1, 0), (0, 0), (0, 1)])
    with pytest.raises(PointConfigurationError, match="all 4 points lie on one line"):
        PointConfiguration([(0, 0), (1, 1), (2, 2), (5, 5)])
    with pytest.raises(PointConfigurationError, match="at least 3 points"):
        PointConfiguration([(0, 0), (1, 1)])
    with pytest.raises(PointConfigurationError, match="point 1"):
        PointConfiguration([(0, 0), (1, 1, 1), (2, 0)])
    with pytest.raises(NumberError, match="float"):
        PointConfiguration([(0, 0), (1.5, 0), (0, 1)])
    assert issubclass(PointConfigurationError, InputError) and issubclass(PointConfigurationError, ValueError)


def test_points_files(tmp_path):
    text = tmp_path / "p.txt"
    text.write_text("# triangle with a point on an edge\n0 0\n2 0   # corner\n1/2 1/2\n\n0 2\n1,0\n")
    config = read_points(text)
    assert config.num_points == 5 and config.scale == 2
    assert config.to_data()[2] == ['1/2', '1/2'] and config.coordinates[2] == (1, 1)
    data = tmp_path / "p.json"
    data.write_text(json.dumps({"points": [["0", "0"], ["2", "0"], ["1/2", "1/2"], [0, 2], ["1", "0"]]}))
    assert read_points(data) == config
    with pytest.raises(FormatError, match="line 2"):
        points_from_text("0 0\n1 0 0\n0 1\n", "x.txt")
    with pytest.raises(FormatError, match="'1e3' is not an exact number"):
        points_from_text("0 0\n1e3 0\n0 1\n")
    with pytest.raises(NumberError, match="float"):
        points_from_data({"points": [[0, 0], [1.0, 0], [0, 1]]})
    with pytest.raises(FormatError, match='"points"'):
        points_from_data([[0, 0]])
    with pytest.raises(FormatError, match="cannot read"):
        read_points(tmp_path / "missing.txt")


def test_collinear_boundary_chain_and_lower_hull():
    # a triangle with two points on its bottom edge and one inside
    config = PointConfiguration([(0, 0), (3, 0), (0, 3), (1, 0), (2, 0), (1, 1)])
    assert config.hull_chains[0] == (0, 3, 4, 1)
    # lifting the edge points up removes them; lifting the inner point down uses it
    t = regular_triangulation(config, [0, 0, 0, 5, 5, -1])
    assert t.triangles == ((0, 1, 5), (0, 2, 5), (1, 2, 5))
    assert t.unused_points == (3, 4) and not t.is_fine
    t = regular_triangulation(config, [0, 9, 18, 1, 4, 3])  # x^2 + 2 y^2
    assert t.is_fine
    # the edge points at the interpolated height: one cell with them, the inner point above
    assert regular_subdivision(config, [0, 0, 0, 0, 0, 1]) == ((0, 1, 2, 3, 4),)
    cells = regular_subdivision(config, [0, 0, 0, 0, 0, 0])
    assert cells == ((0, 1, 2, 3, 4, 5),)


def test_perturbed_heights_take_the_side_of_the_direction():
    square = PointConfiguration([(0, 0), (1, 0), (0, 1), (1, 1)])
    wall = (0, 0, 0, 0)
    one = lower_hull_triangulation(square, PerturbedHeights(wall, (0, 1, 1, 0)))
    other = lower_hull_triangulation(square, PerturbedHeights(wall, (0, -1, -1, 0)))
    assert one.triangles == ((0, 1, 3), (0, 2, 3)) and other.triangles == ((0, 1, 2), (1, 2, 3))


def test_random_heights_lie_in_the_cone_of_their_triangulation():
    rng = random.Random(5)
    for _ in range(30):
        points = set()
        while len(points) < 7:
            points.add((rng.randint(0, 4), rng.randint(0, 4)))
        config = PointConfiguration(sorted(points))
        heights = [rng.randint(-20, 20) for _ in range(7)]
        t = lower_hull_triangulation(config, PerturbedHeights(tuple(heights)))
        Triangulation(config, t.triangles)  # a valid triangulation
        for wall in t.walls():
            assert sum(c * heights[i] for i, c in wall.form) >= 0


def test_triangulation_validation():
    square = PointConfiguration([(0, 0), (1, 0), (0, 1), (1, 1)])
    with pytest.raises(InputError, match="cover"):
        Triangulation(square, [(0, 1, 3)])
    with pytest.raises(InputError, match="overlap|cover"):
        Triangulation(square, [(0, 1, 3), (0, 1, 2)])
    with pytest.raises(InputError, match="degenerate"):
        Triangulation(PointConfiguration([(0, 0), (2, 0), (1, 0), (0, 1)]), [(0, 1, 2)])
    with pytest.raises(InputError, match="not generic"):
        regular_triangulation(square, [0, 0, 0, 0])

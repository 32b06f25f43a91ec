"""Pictures of planar fans: the gallery of regular triangulations and the secondary polytope."""

from __future__ import annotations

import pytest

from hyperfan.planar.fan import secondary_fan
from hyperfan.planar.points import PointConfiguration
from hyperfan.plot.planar_pictures import polytope_coordinates, secondary_polytope_picture, triangulation_gallery

pytestmark = pytest.mark.usefixtures("matplotlib_available")

HEXAGON = [(2, 0), (1, 2), (-1, 2), (-2, 0), (-1, -2), (1, -2)]


@pytest.fixture(scope="module")
def hexagon():
    return secondary_fan(PointConfiguration(HEXAGON))


def test_gallery_draws_every_regular_triangulation(hexagon):
    figure, record = triangulation_gallery(hexagon)
    assert record == dict(panels=14, fine=14)  # the Catalan number C4
    collection = figure.axes[0].collections[0]
    assert len(collection.get_paths()) == 14 * 4  # four triangles each
    with_point = secondary_fan(PointConfiguration([(0, 0), (4, 0), (0, 4), (1, 1)]))
    figure, record = triangulation_gallery(with_point)
    assert record == dict(panels=2, fine=1)  # with the inner point, or without it (hollow)
    assert len(figure.axes[0].collections) == 3


def test_secondary_polytope_of_the_hexagon_is_the_associahedron(hexagon):
    figure, record = secondary_polytope_picture(hexagon)
    assert record == dict(dim=3, vertices=14, edges=21, faces=9)  # f-vector of the 3-associahedron
    assert record["vertices"] - record["edges"] + record["faces"] == 2  # Euler: the faces drawn are all of them
    coordinates = polytope_coordinates(hexagon)
    assert len(set(coordinates)) == 14 and all(len(v) == 3 for v in coordinates)  # exact, distinct


def test_secondary_polygon_of_the_pentagon():
    pentagon = secondary_fan(PointConfiguration([(0, 0), (2, 0), (3, 2), (1, 3), (-1, 2)]))
    _, record = secondary_polytope_picture(pentagon)
    assert record == dict(dim=2, vertices=5, edges=5, faces=0)


def test_too_many_points_for_a_polytope():
    grid = secondary_fan(PointConfiguration([(x, y) for x in range(3) for y in range(3)]))
    with pytest.raises(ValueError, match="dimension 6"):
        secondary_polytope_picture(grid)

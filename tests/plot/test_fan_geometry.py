"""The geometry of the fan pictures, exact, without any plotting library."""

from __future__ import annotations

import json
from fractions import Fraction

import pytest

import hyperfan
from hyperfan.errors import FormatError
from hyperfan.plot.fan_geometry import FanSection, cone_letters, face_projection, greedy_colouring, simplex_point
from hyperfan.polyhedra.fan import Fan
from hyperfan.surface import library


@pytest.mark.parametrize("name", ["sphere", "torus", "perturbed"])
def test_section_polygons_tile_the_simplex(fans, name):
    data = fans[name]
    polygons = data.section_polygons()
    assert len(polygons) == len(data.cones)
    assert sum(p.area for p in polygons) == 1  # exact: the polygons' areas add up to the simplex's
    assert all(p.area > 0 for p in polygons)
    assert len(data.section_edges()) == data.f_vector[1]  # one segment per 2-dimensional cone


@pytest.mark.parametrize("name", ["tetrahedron", "square_torus"])
def test_section_polytopes_fill_the_3_simplex(fans, name):
    data = fans[name]
    polytopes = data.section_polytopes()
    assert len(polytopes) == len(data.cones)
    assert sum(p.volume for p in polytopes) == 1
    assert len(data.section_edges()) == data.f_vector[1]
    for p in polytopes:
        assert len(p.faces) == len(data.cones[p.cone].facets)


def test_flip_counts(fans):
    assert sorted(fans["sphere"].facet_flip_counts().values()) == [(1, 1)] * 3
    assert sorted(fans["torus"].facet_flip_counts().values()) == [(3, 3)] * 3  # thesis 5.2
    perturbed = fans["perturbed"].facet_flip_counts()
    assert len(perturbed) == 16 and max(max(c) for c in perturbed.values()) == 2
    assert any(len(set(c)) == 2 for c in perturbed.values())  # a facet whose sides need different numbers
    assert all(max(c) == 1 for c in fans["tetrahedron"].facet_flip_counts().values())  # thesis 5.4


def test_dual_graph(fans):
    for data in fans.values():
        edges = data.dual_graph()
        assert len(edges) == len(data.interior_facets())
        colours = greedy_colouring(len(data.cones), edges)
        assert all(colours[a] != colours[b] for a, b, _ in edges)


def test_projection_onto_a_face():
    assert face_projection((Fraction(0), Fraction(0), Fraction(0), Fraction(1)), 3) == (Fraction(1, 3),) * 3
    assert face_projection((Fraction(1, 2), Fraction(1, 2), Fraction(0), Fraction(0)), 3) == (Fraction(1, 2), Fraction(1, 2), 0)
    assert face_projection((Fraction(1, 4),) * 4, 0) == (Fraction(1, 3),) * 3


def test_names_and_points():
    assert cone_letters(28)[:3] == ["A", "B", "C"] and cone_letters(28)[25:] == ["Z", "AA", "AB"]
    assert simplex_point((1, 1, 2)) == (Fraction(1, 4), Fraction(1, 4), Fraction(1, 2))
    with pytest.raises(FormatError):
        simplex_point((0, 0, 0))


def test_reads_the_fan_file(tmp_path):
    fan = hyperfan.secondary_fan(library.thrice_punctured_sphere())
    fan.write(tmp_path / "fan.json")
    data = FanSection.coerce(tmp_path / "fan.json")
    assert data.ambient_dim == 3 and len(data.cones) == 4 and data.f_vector == (6, 9, 4)
    assert data.triangulation_text(0).startswith("(")
    (tmp_path / "not.json").write_text(json.dumps({"triangulation": "(0,1,2)(~0,~2,~1)"}))
    with pytest.raises(FormatError):
        FanSection.coerce(tmp_path / "not.json")
    only_cones = FanSection(Fan([[0, 1, 1], [1, 0, 1], [1, 1, 0]], [[0, 1, 2]]))  # a plain fan: polygons all the same
    assert only_cones.section_polygons()[0].area == Fraction(1, 4)

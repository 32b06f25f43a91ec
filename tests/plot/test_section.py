"""Exact sections of a fan by fixed coordinates (:mod:`hyperfan.polyhedra.section`)."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import hyperfan
from hyperfan.errors import InputError
from hyperfan.plot.fan_geometry import FanSection
from hyperfan.polyhedra.section import barycentre_values, fan_section
from hyperfan.surface import library


@pytest.fixture(scope="module")
def sphere5():
    return hyperfan.secondary_fan(library.sphere(5))


def _inside(cone, point) -> bool:
    return all(sum(a * x for a, x in zip(normal, point)) >= 0 for normal in cone.facets)


def test_section_tiles_the_smaller_simplex(sphere5):
    cut = fan_section(sphere5, barycentre_values(5, [4]))
    assert cut.free == (0, 1, 2, 3) and cut.fixed == {4: Fraction(1, 5)}
    volumes = [p.volume for p in FanSection(cut).section_polytopes()]
    assert sum(volumes) == 1 and all(v > 0 for v in volumes)  # exactly, the cones' sections tile it
    assert cut.fan.verify().is_valid
    for k, cone in enumerate(cut.fan.fan_cones):  # every ray of a section cone lies in its original cone
        original = sphere5.fan_cones[cut.cones[k]].cone
        for i in cone.ray_indices:
            point = cut.lift(cut.fan.rays[i])
            assert sum(point) == 1 and point[4] == Fraction(1, 5) and _inside(original, point)


def test_section_keeps_the_flips(sphere5):
    cut = fan_section(sphere5, barycentre_values(5, [4]))
    data = FanSection(cut)
    assert data.labels[0] == FanSection(sphere5).labels[cut.cones[0]]
    several = [c for c in data.facet_flip_counts().values() if max(c) > 1]
    assert several  # the sphere's facets needing two flips cross the section
    for k, cone in enumerate(cut.fan.fan_cones):
        for facet, whole in zip(cone.facets, cut.facets[k]):
            if facet.neighbour is not None:  # an interior facet of the section lies in one of the fan
                assert whole is not None
                assert cut.cones[facet.neighbour] in {j for j, _ in FanSection(sphere5).interior_facets()[whole]}


@settings(max_examples=15, deadline=None)
@given(st.fractions(min_value=Fraction(1, 50), max_value=Fraction(9, 10), max_denominator=60))
def test_section_at_any_height_covers_it(sphere5, value):
    """At any value of w4 in (0, 1), the cones met tile the section, and the section cones
    holding a point are sections of fan cones holding its lift (the flip algorithm finds one)."""
    cut = fan_section(sphere5, {4: value})
    assert sum(p.volume for p in FanSection(cut).section_polytopes()) == 1
    point = (Fraction(1), Fraction(2), Fraction(3), Fraction(5))
    lifted = cut.lift(point)
    host = sphere5.cone_containing(lifted)
    assert _inside(sphere5.fan_cones[host].cone, lifted)
    holding = [k for k, c in enumerate(cut.fan.fan_cones) if _inside(c.cone, point)]
    assert holding and all(_inside(sphere5.fan_cones[cut.cones[k]].cone, lifted) for k in holding)


@pytest.mark.parametrize("fixed,message", [
    ({4: 1}, "sum to less than 1"),
    ({9: Fraction(1, 5)}, "coordinates are 0..4"),
    ({4: -1}, "values >= 0"),
    ({1: Fraction(1, 9), 2: Fraction(1, 9), 3: Fraction(1, 9), 4: Fraction(1, 9)}, "no section of positive dimension"),
    ({4: "x"}, "exact number"),
])
def test_bad_sections(sphere5, fixed, message):
    with pytest.raises(InputError, match=message):
        fan_section(sphere5, fixed)


# -- planar fans: a lineality space (the affine heights), cut in the orthant ----------------

HEXAGON = [(2, 0), (1, 2), (-1, 2), (-2, 0), (-1, -2), (1, -2)]
PENTAGON_AND_CENTRE = [(0, 0), (4, 0), (5, 3), (2, 5), (-1, 3), (2, 2)]  # tests/data/planar/pent1.points


@pytest.fixture(scope="module")
def planar_fans():
    from hyperfan.planar.fan import secondary_fan
    from hyperfan.planar.points import PointConfiguration

    return {name: secondary_fan(PointConfiguration(points))
            for name, points in (("hexagon", HEXAGON), ("pentagon", PENTAGON_AND_CENTRE))}


def _check_planar_section(fan, cut) -> None:
    """The section is a fan of the four free heights (verified), tiling their simplex exactly,
    and each section cone is the regular triangulation of its interior points' heights, found
    independently by one exact lower hull."""
    from hyperfan.planar.lower_hull import regular_triangulation

    assert cut.fan.ambient_dim == 4 and cut.fan.lineality == () and len(cut.free) == 4
    assert cut.fan.verify().is_valid
    volumes = [p.volume for p in FanSection(cut).section_polytopes()]
    assert sum(volumes) == 1 and all(v > 0 for v in volumes)
    assert len(set(cut.cones)) == len(cut.cones)  # one section cone per cone met
    for k, cone in enumerate(cut.fan.fan_cones):
        inner = [sum(cut.fan.rays[i][c] for i in cone.ray_indices) for c in range(4)]  # interior point
        heights = cut.lift(inner)
        assert sum(heights) == 1 and all(heights[j] == c for j, c in cut.fixed.items())
        assert regular_triangulation(fan.config, heights).triangles == fan.fan_cones[cut.cones[k]].triangulation.triangles


def test_planar_section_at_the_barycentre_meets_every_cone(planar_fans):
    """Issue 17: the planar fan's section.  At the barycentre the slice goes through the constant
    heights, in every cone; for six points in general position it maps onto R^6 / L, so all 14
    triangulations of the hexagon (the associahedron's vertices) meet it, around its centre."""
    hexagon = planar_fans["hexagon"]
    assert hexagon.lineality_dim == 3 and len(hexagon.fan_cones) == 14
    cut = fan_section(hexagon, barycentre_values(6, [4, 5]))
    assert cut.cones == tuple(range(14))
    assert all(cone.cone.contains((1, 1, 1, 1)) for cone in cut.fan.fan_cones)
    _check_planar_section(hexagon, cut)
    pentagon = planar_fans["pentagon"]  # with an inner point: triangulations that leave it out, too
    cut = fan_section(pentagon, barycentre_values(6, [4, 5]))
    assert len(cut.cones) == len(pentagon.fan_cones)
    assert any(not pentagon.fan_cones[i].triangulation.is_fine for i in cut.cones)
    _check_planar_section(pentagon, cut)


@settings(max_examples=12, deadline=None)
@given(st.sampled_from(["hexagon", "pentagon"]), st.sampled_from([(4, 5), (0, 3), (1, 5)]),
       st.fractions(min_value=Fraction(1, 40), max_value=Fraction(7, 10), max_denominator=40),
       st.fractions(min_value=0, max_value=Fraction(1, 4), max_denominator=40))
def test_planar_section_at_any_heights(planar_fans, name, fixed, first, second):
    """Fixing two heights anywhere (sum below 1): a valid fan tiling the simplex, each cone the
    regular triangulation of its points' heights; away from the barycentre fewer cones may meet."""
    fan = planar_fans[name]
    cut = fan_section(fan, {fixed[0]: first, fixed[1]: second})
    assert cut.free == tuple(i for i in range(6) if i not in fixed)
    _check_planar_section(fan, cut)

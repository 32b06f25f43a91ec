"""Every ``repr`` that looks like a constructor call evaluates back to an equal object.

Over random surfaces (and their fans, maximal cones, facets, cones), random planar point
sets (their fans' cones and triangulations), and the edge cases: the cone and fan ``{0}``,
lineality, a carried puncture numbering, integers longer than Python's digit limit.
"""

from __future__ import annotations

from fractions import Fraction

from hypothesis import given
from hypothesis import strategies as st

import sys

import hyperfan
from hyperfan.planar import Triangulation
from strategies import FEW, flipped_surfaces, surfaces

# What a user has after ``from hyperfan import *`` (and the planar triangulation).
NAMESPACE = {name: getattr(hyperfan, name) for name in hyperfan.__all__} | {"Triangulation": Triangulation}


def evaluates_back(x) -> bool:
    text = repr(x)
    assert not text.startswith("<"), text  # only reprs that look like a constructor call
    y = eval(text, dict(NAMESPACE))
    return type(y) is type(x) and y == x  # (a frozenset may list its elements in another order)


@given(surfaces(max_punctures=4, max_edges=9))
@FEW
def test_a_surface_its_fan_cones_and_facets_evaluate_back(surface):
    assert evaluates_back(surface)
    fan = hyperfan.secondary_fan(surface)
    assert evaluates_back(hyperfan.Fan(fan.rays, fan.cone_rays))
    for fan_cone in fan.fan_cones[:3]:
        assert evaluates_back(fan_cone)  # its Cone, FanFacets and DecoratedTriangulation inside
        assert evaluates_back(fan_cone.cone)
        assert all(evaluates_back(f) for f in fan_cone.facets)
        for i in range(len(fan_cone.cone.facets)):
            assert evaluates_back(fan_cone.cone.facet_cone(i))  # lower-dimensional cones


@given(flipped_surfaces(max_punctures=4, max_edges=9))
@FEW
def test_a_carried_puncture_numbering_evaluates_back(surface):
    assert evaluates_back(surface)


points = st.lists(
    st.tuples(st.fractions(-3, 3, max_denominator=3), st.fractions(-3, 3, max_denominator=3)), min_size=4, max_size=6, unique=True
)


@given(points)
@FEW
def test_a_point_configuration_its_fan_cones_and_triangulations_evaluate_back(coordinates):
    try:
        config = hyperfan.PointConfiguration(coordinates)
    except hyperfan.InputError:  # all on one line
        return
    assert evaluates_back(config)
    fan = hyperfan.planar_fan(config)
    assert evaluates_back(hyperfan.Fan(fan.rays, fan.cone_rays, lineality=fan.lineality))
    for fan_cone in fan.fan_cones[:3]:
        assert evaluates_back(fan_cone)
        assert evaluates_back(fan_cone.triangulation)


def test_the_edge_cases_evaluate_back():
    long = 10**4200 + 1  # near Python's digit limit (the repr itself works past it, eval does not)
    for x in (
        hyperfan.Cone.from_rays([], ambient_dim=2),
        hyperfan.Cone.from_rays([(1, 0)], lineality=[(0, 1)]),
        hyperfan.Cone.from_rays([(1, long), (long, 1)]),
        hyperfan.Fan([], [], ambient_dim=3),
        hyperfan.Fan([(1, 0), (0, 1)], [[0], [1]]),
        hyperfan.Fan([(1, 0, 0)], [[0]], lineality=[(0, 1, 0)]),
        hyperfan.Fan([(1, long), (long, 1)], [[0, 1]]),
        hyperfan.PointConfiguration([(0, 0), (1, 0), (0, 1), (Fraction(1, 3), Fraction(5, 2))]),
        hyperfan.library.hexagonal_torus([1, 1, 1, 2, 1, 1, 1, 1, Fraction(3, 2)]),
    ):
        assert evaluates_back(x), repr(x)[:200]


def test_reprs_past_the_digit_limit_evaluate_back_with_the_limit_lifted():
    long = 10**5000 + 1  # str() refuses it under the default limit; the reprs write it all
    cone, fan = hyperfan.Cone.from_rays([(1, long), (long, 1)]), hyperfan.Fan([(1, long), (long, 1)], [[0, 1]])
    texts = repr(cone), repr(fan)
    assert all("1" + "0" * 4999 + "1" in t for t in texts)
    limit = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        assert evaluates_back(cone) and evaluates_back(fan)
    finally:
        sys.set_int_max_str_digits(limit)


def test_a_different_object_does_not_compare_equal():
    # the check above could fail: a repr losing a length, a ray or the numbering changes the object
    surface = hyperfan.library.hexagonal_torus()
    text = repr(surface).replace("'1'", "'2'", 1)
    assert eval(text, dict(NAMESPACE)) != surface
    flipped = surface.flip(0).flip(3)
    assert "punctures=" in repr(flipped) or flipped.has_scan_numbering()

"""The planar secondary fan: named facts, degenerate configurations, exactness."""

from __future__ import annotations

import math
import random

import pytest

from hyperfan.polyhedra.cone import Cone
from hyperfan.planar.fan import quotient_cone, secondary_fan
from hyperfan.planar.points import PointConfiguration
from hyperfan.planar.secondary_polytope import SecondaryPolytope, check_normal_fan

# the "mother of all examples" (De Loera, Rambau, Santos, Example 2.2.5, the barycentric
# (4,0,0), (0,4,0), (0,0,4), (2,1,1), (1,2,1), (1,1,2) projected to the plane):
# 18 triangulations, 16 of them regular
MOTHER = [(0, 0), (4, 0), (0, 4), (1, 1), (2, 1), (1, 2)]


def catalan(n: int) -> int:
    return math.comb(2 * n, n) // (n + 1)


@pytest.mark.parametrize("n", range(3, 10))
def test_convex_ngons_have_catalan_many_triangulations_all_regular(n):
    fan = secondary_fan(PointConfiguration([(x, x * x) for x in range(n)]))
    assert fan.num_regular == fan.num_fine_regular == catalan(n - 2)
    # the associahedron: simple, so the fan is simplicial; n(n-3)/2 diagonals = rays
    assert len(fan.rays) == n * (n - 3) // 2
    assert all(len(c.ray_indices) == n - 3 for c in fan.fan_cones)


def test_convex_heptagon_with_rational_coordinates_on_a_circle():
    # rational points on the unit circle ((1 - t^2) / (1 + t^2), 2t / (1 + t^2))
    points = [(f"{1 - t * t}/{1 + t * t}", f"{2 * t}/{1 + t * t}") for t in (0, 1, 2, 3, -1, -2, -3)]
    fan = secondary_fan(PointConfiguration(points))
    assert fan.num_regular == catalan(5)
    assert check_normal_fan(fan).ok


def test_mother_of_all_examples_has_16_regular_triangulations():
    fan = secondary_fan(PointConfiguration(MOTHER))
    # TOPCOM: 18 triangulations, 16 regular; 8 fine, 6 fine and regular
    assert fan.num_regular == 16 and fan.num_fine_regular == 6
    assert check_normal_fan(fan).ok


def test_a_triangle_has_only_the_lineality_space():
    fan = secondary_fan(PointConfiguration([(0, 0), (1, 0), (0, 1)]))
    assert fan.num_regular == 1 and fan.rays == () and fan.f_vector == ()
    assert check_normal_fan(fan).ok


def test_collinear_points_leave_and_enter():
    # a triangle with three points on one edge and a point inside: every regular
    # subdivision, including those dropping edge points and the inner point
    config = PointConfiguration([(0, 0), (4, 0), (0, 4), (1, 0), (2, 0), (3, 0), (1, 1)])
    fan = secondary_fan(config)
    used = {c.triangulation.used_points for c in fan.fan_cones}
    assert frozenset({0, 1, 2}) in used and frozenset(range(7)) in used
    # every subset of the edge points and the inner point is used by some triangulation
    assert len(used) == 16
    assert fan.num_regular == 32 and fan.num_fine_regular == 6  # TOPCOM: 32 regular
    assert check_normal_fan(fan).ok
    assert fan.ambient_dim - 3 == len(fan.f_vector)


def test_interior_collinear_points():
    # a 3x3 grid has interior collinear triples in every direction
    fan = secondary_fan(PointConfiguration([(x, y) for x in range(3) for y in range(3)]))
    assert fan.num_regular == 387 and fan.num_fine_regular == 64


def test_huge_coordinates():
    """gfan aborts on coordinates of 10 or more digits (it cannot even parse them); hyperfan
    computes the same triangulations as for the small configuration the huge one is an
    affine image of."""
    rng = random.Random(3)
    points = set()
    while len(points) < 7:
        points.add((rng.randint(0, 6), rng.randint(0, 6)))
    small = sorted(points)
    big = 10**40
    huge = [(x * big + 3 * y * big + 17, 2 * x * big - y * big + 11) for x, y in small]
    fan_small, fan_huge = secondary_fan(PointConfiguration(small)), secondary_fan(PointConfiguration(huge))
    assert {c.triangulation.triangles for c in fan_small.fan_cones} == {c.triangulation.triangles for c in fan_huge.fan_cones}
    assert len(fan_small.rays) == len(fan_huge.rays)
    assert check_normal_fan(fan_huge).ok


def random_configuration(rng, n, size):
    points = set()
    while len(points) < n:
        points.add((rng.randint(0, size), rng.randint(0, size)))
    return PointConfiguration(sorted(points))


def test_python_double_description_agrees_with_cdd():
    rng = random.Random(11)
    for _ in range(4):
        config = random_configuration(rng, 7, 5)
        fan = secondary_fan(config)
        for c in fan.fan_cones:
            ours = quotient_cone(config, c.triangulation, "python")
            theirs = quotient_cone(config, c.triangulation, "cdd")
            assert sorted(ours.rays) == sorted(theirs.rays)
            assert sorted(f[1] for f in ours.facets) == sorted(f[1] for f in theirs.facets)
        assert [c.triangulation for c in secondary_fan(config, method="cdd").fan_cones] == [
            c.triangulation for c in fan.fan_cones
        ]


def test_cones_of_the_fan_are_the_exact_cones_of_their_triangulations():
    config = PointConfiguration(MOTHER)
    fan = secondary_fan(config)
    polytope = SecondaryPolytope(fan)
    assert polytope.dim == config.num_points - 3
    for index, c in enumerate(fan.fan_cones[:5]):
        cone = fan.maximal_cones[index]
        assert cone == Cone.from_rays([fan.rays[i] for i in c.ray_indices], fan.lineality) == c.cone
        assert cone.is_full_dimensional and len(cone.lineality) == 3
        assert polytope.normal_cone(index) == cone
        for wall in c.triangulation.walls():
            dense = [0] * config.num_points
            for i, x in wall.form:
                dense[i] = x
            assert all(sum(a * b for a, b in zip(dense, r)) >= 0 for r in cone.rays)
    # GKZ vectors: normalised volume, summing to 3 * (twice the hull area) for every one
    assert {sum(v) for v in polytope.vertices} == {3 * 16}
    assert len(polytope.edges()) == sum(len(c.facets) for c in fan.fan_cones) // 2


def test_gkz_vectors_of_rational_points_are_exact():
    fan = secondary_fan(PointConfiguration([("0", "0"), ("1/2", "0"), ("0", "1/3"), ("1/2", "1/3")]))
    gkz = sorted(tuple(str(x) for x in c.triangulation.gkz_vector()) for c in fan.fan_cones)
    assert gkz == [("1/3", "1/6", "1/6", "1/3"), ("1/6", "1/3", "1/3", "1/6")]


def test_random_configurations_are_normal_fans():
    rng = random.Random(2)
    for n in (5, 6, 7, 8):
        fan = secondary_fan(random_configuration(rng, n, 4))
        assert check_normal_fan(fan).ok

"""The fan verifier: hand-made failures, each caught and named with a witness; real fans."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from hyperfan.polyhedra.cone import Cone
from hyperfan.polyhedra.fan import Fan
from hyperfan.io import read_fan
from hyperfan.polyhedra.verify import DUPLICATE, GAP, IMPROPER, LINEALITY, NOT_MAXIMAL, OUTSIDE, OVERLAP, verify

SQUARE_RAYS = [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1)]
SQUARE = [[0, 1], [1, 2], [2, 3], [3, 0]]
PEERS = Path(__file__).resolve().parents[1] / "data" / "planar"
E1, E2, E3, S = (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)


def kinds(report):
    return sorted({v.kind for v in report.violations})


def covered(fan: Fan, point) -> list[int]:
    return [k for k, c in enumerate(fan.maximal_cones) if c.contains(point)]


def test_valid_complete_fan_in_the_plane():
    report = verify(Fan(SQUARE_RAYS, SQUARE), "complete")
    assert report.is_valid and report.method == "facet matching"
    assert "a valid fan" in str(report)


def test_overlapping_cones_are_named_with_a_common_interior_point():
    fan = Fan(SQUARE_RAYS, [*SQUARE, [4, 2]])
    for support in ("complete", None):
        report = verify(fan, support)
        assert kinds(report) == [OVERLAP]
        v = report.violations[0]
        assert 4 in v.cones
        a, b = (fan.maximal_cones[k] for k in v.cones)
        assert a.relative_interior_contains(v.point) and b.relative_interior_contains(v.point)


def test_a_missing_cone_is_a_gap_with_an_uncovered_point():
    fan = Fan(SQUARE_RAYS, SQUARE[:3])
    report = verify(fan, "complete")
    assert kinds(report) == [GAP]
    for v in report.violations:
        assert covered(fan, v.point) == []
    assert verify(fan, None).is_valid  # still a fan, only the support is wrong


def test_cones_meeting_in_a_face_of_neither():
    # the facet z = 0 of the octant and a face of the second cone overlap in part only
    fan = Fan([E1, E2, E3, (2, -1, 0), (1, 1, 0), (0, 0, -1)], [[0, 1, 2], [3, 4, 5]])
    report = verify(fan, None)
    assert kinds(report) == [IMPROPER]
    v = report.violations[0]
    assert sorted(v.cones) == [0, 1] and "not a face of either" in v.message
    meet = fan.maximal_cones[0].intersection(fan.maximal_cones[1])
    assert meet.contains(v.point) and meet.dim == 2
    assert not meet.is_face_of(fan.maximal_cones[0]) and not meet.is_face_of(fan.maximal_cones[1])


def test_a_duplicated_cone():
    fan = Fan(SQUARE_RAYS, [*SQUARE, [1, 0]])
    report = verify(fan, "complete")
    assert kinds(report) == [DUPLICATE]
    assert report.violations[0].cones == (0, 4)


def test_a_gap_near_the_orthants_boundary_in_the_plane():
    fan = Fan([(1, 0), (1, 1), (1, 10)], [[0, 1], [1, 2]])
    report = verify(fan, "orthant")
    assert kinds(report) == [GAP]
    (v,) = report.violations
    assert covered(fan, v.point) == [] and Cone.orthant(2).contains(v.point)
    assert verify(Fan([(1, 0), (1, 1), (0, 1)], [[0, 1], [1, 2]]), "orthant").is_valid


def test_a_gap_near_the_orthants_boundary_in_space():
    good = Fan([E1, E2, E3, S], [[0, 1, 3], [1, 2, 3], [2, 0, 3]])
    assert verify(good, "orthant").is_valid
    near = (1, 1, 40)  # instead of e3: a thin sliver along the boundary stays uncovered
    bad = Fan([E1, E2, near, S], [[0, 1, 3], [1, 2, 3], [2, 0, 3]])
    report = verify(bad, "orthant")
    assert kinds(report) == [GAP]
    for v in report.violations:
        assert covered(bad, v.point) == [] and Cone.orthant(3).contains(v.point)


def test_non_convex_support_is_a_fan_but_not_of_its_hull():
    fan = Fan(SQUARE_RAYS, SQUARE[:3])
    assert verify(fan, None).is_valid
    assert not verify(fan, fan.convex_hull()).is_valid


def test_cones_outside_the_support():
    report = verify(Fan(SQUARE_RAYS, SQUARE), "orthant")
    assert OUTSIDE in report.kinds


def test_a_face_listed_as_a_maximal_cone():
    fan = Fan(SQUARE_RAYS, [*SQUARE, [0]])
    report = verify(fan, "complete")
    assert kinds(report) == [NOT_MAXIMAL]
    assert report.violations[0].cones == (4, 0)
    assert IMPROPER in verify(Fan(SQUARE_RAYS, [*SQUARE, [4]]), "complete").kinds


def test_a_cone_with_a_bigger_lineality_space():
    fan = Fan([(1, 0), (-1, 0), (0, 1), (0, -1)], [[0, 1, 2], [2, 3, 0]])
    assert LINEALITY in verify(fan, "complete").kinds


def test_non_pure_fans_without_support_go_pairwise():
    fan = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [2]])
    report = verify(fan, None)
    assert report.is_valid and report.method == "pairwise comparison"
    crossing = Fan([(1, 0), (0, 1), (1, 1)], [[0, 1], [2]])
    assert IMPROPER in verify(crossing, None).kinds


def test_a_fan_with_lineality_space_and_a_given_cone_as_support():
    # the fan of P^1 times a line
    fan = Fan([(1, 0, 0), (-1, 0, 0)], [[0], [1]], lineality=[(0, 1, 1), (0, 0, 1)])
    assert verify(fan, "complete").is_valid
    half = Fan([(1, 0, 0)], [[0]], lineality=[(0, 1, 0), (0, 0, 1)])
    assert verify(half, Cone.from_inequalities([(1, 0, 0)])).is_valid
    assert GAP in verify(half, "complete").kinds


@pytest.mark.parametrize("name", ["ngon6", "pent1", "rand7_s7", "grid3x3"])
def test_planar_secondary_fans_of_the_peers_are_complete(name):
    for suffix in ("gfan.txt", "polymake.poly"):
        fan = read_fan(PEERS / f"{name}.{suffix}")
        assert verify(fan, "complete").is_valid
        assert fan.lineality_dim == 3 and fan.is_complete


def test_random_surface_fans_verify(surface_fans):
    for fan in surface_fans:
        assert verify(fan, "orthant").is_valid
        assert verify(fan, None).is_valid
        assert not verify(fan, "complete").is_valid


def test_dropping_any_one_cone_of_a_surface_fan_is_caught(surface_fans):
    fan = surface_fans[0]
    for drop in range(0, len(fan), max(1, len(fan) // 5)):
        kept = [sorted(c) for k, c in enumerate(fan.cone_rays) if k != drop]
        smaller = Fan(fan.rays, kept)
        report = verify(smaller, "orthant")
        assert report.kinds == {GAP}
        assert all(covered(smaller, v.point) == [] for v in report.violations)


@pytest.mark.slow
def test_the_1494_cone_fan_verifies_in_seconds(sphere6_fan_file):
    data = json.loads(sphere6_fan_file.read_text())
    started = time.process_time()
    fan = read_fan(sphere6_fan_file)
    report = verify(fan, "orthant")
    seconds = time.process_time() - started
    assert report.is_valid and len(fan) == 1494 == len(data["maximal_cones"])
    assert seconds < 15, seconds

"""Every configuration of tests/data/planar against the peers' stored answers.

Counts (the README table), and where a reference exists the fan itself modulo the
lineality space: gfan's and polymake's rays are projected orthogonally onto the complement
of the lineality space and made primitive, exactly as hyperfan's own rays are, and the
maximal cones compared as sets of rays; TOPCOM's regular triangulations are compared as
sets of triangles.  Sign conventions: the peers' cones are *not* negated, and heights
inside each peer cone give, by hyperfan's exact lower hull, the triangulation of that cone.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperfan.planar.fan import secondary_fan
from hyperfan.io import parse_fan, read_fan, to_text
from hyperfan.planar.formats import read_points, read_topcom_triangulations
from hyperfan.polyhedra.fan import Fan
from hyperfan.planar.lower_hull import regular_triangulation
from hyperfan.planar.secondary_polytope import check_normal_fan

PEERS = Path(__file__).resolve().parents[1] / "data" / "planar"

# config: (points, regular, fine regular, maximal cones, rays), from tests/data/README.md
TABLE = {
    "ngon5": (5, 5, 5, 5, 5),
    "ngon6": (6, 14, 14, 14, 9),
    "ngon7": (7, 42, 42, 42, 14),
    "ngon8": (8, 132, 132, 132, 20),
    "ngon9": (9, 429, 429, 429, 27),
    "pent1": (6, 16, 11, 16, 11),
    "grid2x3": (6, 14, 6, 14, 9),
    "grid2x4": (8, 106, 20, 106, 18),
    "grid3x3": (9, 387, 64, 387, 29),
    "rand7_s7": (7, 51, 26, 51, 19),
}

_FANS: dict = {}


def fan_of(name):
    if name not in _FANS:
        _FANS[name] = secondary_fan(read_points(PEERS / f"{name}.points"))
    return _FANS[name]


def with_reference(suffix):
    return [name for name in TABLE if (PEERS / f"{name}.{suffix}").exists()]


def test_every_configuration_is_in_the_table():
    assert sorted(p.stem for p in PEERS.glob("*.points")) == sorted(TABLE)


@pytest.mark.parametrize("name", sorted(TABLE))
def test_counts_and_normal_fan(name):
    fan = fan_of(name)
    points, regular, fine, cones, rays = TABLE[name]
    assert (fan.config.num_points, fan.num_regular, fan.num_fine_regular, len(fan.maximal_cones), len(fan.rays)) == (
        points, regular, fine, cones, rays
    )
    assert check_normal_fan(fan).ok


@pytest.mark.parametrize("name", with_reference("gfan.txt"))
def test_gfan_fan(name):
    fan = fan_of(name)
    text = (PEERS / f"{name}.gfan.txt").read_text()
    theirs = parse_fan(text)
    # read as a fan, the rays are projected onto the complement of the lineality space
    assert theirs == fan and theirs.cone_sets() == fan.cone_sets() and theirs.lineality == fan.lineality
    # gfan prints the same representatives (orthogonal to the lineality space), sorted
    assert theirs.rays == fan.rays
    f_vector = next(line for line in text.split("F_VECTOR\n")[1].splitlines() if line.strip())
    assert f_vector.split() == [str(x) for x in (1, *fan.f_vector)]
    ours = to_text(fan, "gfan")
    again = parse_fan(ours)
    assert again == theirs and again.rays == theirs.rays and again.cone_rays == fan.cone_rays and again.support == "complete"
    support_line, rest = ours.split("\n", 1)
    assert support_line == '# support: "complete"'
    if name == "ngon5":
        assert rest == text  # even the cone order agrees here


@pytest.mark.parametrize("name", with_reference("polymake.poly"))
def test_polymake_fan(name):
    fan = fan_of(name)
    theirs = read_fan(PEERS / f"{name}.polymake.poly")
    assert theirs == fan and theirs.source_format == "polymake"
    negated = Fan([tuple(-x for x in r) for r in theirs.rays], theirs.cone_rays, theirs.lineality)
    assert negated.cone_sets() != fan.cone_sets()


@pytest.mark.parametrize("name", with_reference("topcom_regular_triangs.txt"))
def test_topcom_triangulations(name):
    fan = fan_of(name)
    topcom = read_topcom_triangulations((PEERS / f"{name}.topcom_regular_triangs.txt").read_text())
    assert len(topcom) == len(set(topcom)) == fan.num_regular
    assert set(topcom) == {c.triangulation.triangles for c in fan.fan_cones}


@pytest.mark.parametrize("name", with_reference("gfan.txt"))
def test_heights_inside_peer_cones_give_their_lower_hull_triangulation(name):
    """The sign convention, proved by heights: the sum of a peer cone's rays (an interior
    point) lifts to the triangulation hyperfan assigns to that cone, for gfan and polymake."""
    fan = fan_of(name)
    triangulation_of = {frozenset(fan.rays[i] for i in c.ray_indices): c.triangulation for c in fan.fan_cones}
    for path in (PEERS / f"{name}.gfan.txt", PEERS / f"{name}.polymake.poly"):
        theirs = read_fan(path)
        for cone in theirs.cone_rays:
            interior = [sum(col) for col in zip(*(theirs.rays[i] for i in cone))]
            assert regular_triangulation(fan.config, interior) == triangulation_of[frozenset(theirs.rays[i] for i in cone)]

"""Every configuration of tests/data/planar against the peers' stored answers.

Counts (the README table), and where a reference exists the fan itself modulo the
lineality space: gfan's and polymake's rays are projected orthogonally onto the complement
of the lineality space and made primitive, exactly as hyperfan's own rays are, and the
maximal cones compared as sets of rays; TOPCOM's regular triangulations are compared as
sets of triangles.  Sign conventions: the peers' cones are *not* negated, and heights
inside each peer cone give, by hyperfan's exact lower hull, the triangulation of that cone.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hyperfan.numbers import primitive_integer_vector
from hyperfan.numbers.linalg import project_orthogonally
from hyperfan.planar.fan import secondary_fan
from hyperfan.planar.formats import (
    cone_sets_modulo,
    fan_to_gfan,
    read_gfan_fan,
    read_points,
    read_polymake_fan,
    read_topcom_triangulations,
)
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
    rays, lineality, cones = read_gfan_fan(text)
    assert cone_sets_modulo(rays, cones, fan.lineality) == fan.cone_sets()
    # gfan prints the same representatives (orthogonal to the lineality space), sorted
    assert rays == fan.rays
    assert cone_sets_modulo(rays, cones, lineality) == fan.cone_sets()
    f_vector = next(line for line in text.split("F_VECTOR\n")[1].splitlines() if line.strip())
    assert f_vector.split() == [str(x) for x in (1, *fan.f_vector)]
    ours = fan_to_gfan(fan)
    assert read_gfan_fan(ours) == (rays, lineality, sorted(cones))
    if name == "ngon5":
        assert ours == text  # even the cone order agrees here


@pytest.mark.parametrize("name", with_reference("polymake.poly"))
def test_polymake_fan(name):
    fan = fan_of(name)
    rays, lineality, cones = read_polymake_fan(json.loads((PEERS / f"{name}.polymake.poly").read_text()))
    assert cone_sets_modulo(rays, cones, fan.lineality) == fan.cone_sets()
    negated = [tuple(-x for x in r) for r in rays]
    assert cone_sets_modulo(negated, cones, fan.lineality) != fan.cone_sets()


@pytest.mark.parametrize("name", with_reference("topcom_regular_triangs.txt"))
def test_topcom_triangulations(name):
    fan = fan_of(name)
    topcom = read_topcom_triangulations((PEERS / f"{name}.topcom_regular_triangs.txt").read_text())
    assert len(topcom) == len(set(topcom)) == fan.num_regular
    assert set(topcom) == {c.triangulation.triangles for c in fan.maximal_cones}


@pytest.mark.parametrize("name", with_reference("gfan.txt"))
def test_heights_inside_peer_cones_give_their_lower_hull_triangulation(name):
    """The sign convention, proved by heights: the sum of a peer cone's rays (an interior
    point) lifts to the triangulation hyperfan assigns to that cone, for gfan and polymake."""
    fan = fan_of(name)
    triangulation_of = {frozenset(fan.rays[i] for i in c.ray_indices): c.triangulation for c in fan.maximal_cones}
    for rays, cones in (
        read_gfan_fan((PEERS / f"{name}.gfan.txt").read_text())[::2],
        read_polymake_fan(json.loads((PEERS / f"{name}.polymake.poly").read_text()))[::2],
    ):
        projected = project_orthogonally([primitive_integer_vector(r) for r in rays], fan.lineality)
        for cone in cones:
            interior = [sum(col) for col in zip(*(rays[i] for i in cone))]
            assert regular_triangulation(fan.config, interior) == triangulation_of[frozenset(projected[i] for i in cone)]

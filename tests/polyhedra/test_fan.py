"""Fans: invariants, face lattice, refinement, common refinement."""

from __future__ import annotations

import pytest

from hyperfan.errors import InputError
from hyperfan.polyhedra.cone import Cone
from hyperfan.polyhedra.fan import Fan

P2 = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])


def test_invariants_of_the_thrice_punctured_sphere_fan():
    rays = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1)]
    fan = Fan(rays, [[3, 4, 5], [0, 3, 4], [1, 3, 5], [2, 4, 5]])
    assert fan.f_vector == (6, 9, 4)  # mathematics.md
    assert fan.is_pure and fan.is_simplicial and not fan.is_complete
    assert fan.verify("orthant").is_valid
    assert len(fan.boundary_facets()) == 6 and fan.convex_hull() == Cone.orthant(3)
    assert [len(fan.cones(d)) for d in range(4)] == [1, 6, 9, 4]
    lattice = fan.face_lattice
    assert all(len(lattice.covers[i]) == 3 for i, d in enumerate(lattice.dims) if d == 3)


def test_fans_from_cones_and_equality():
    same = Fan.from_cones(P2.maximal_cones)
    assert same == P2 and hash(same) == hash(P2)
    reordered = Fan([(-1, -1), (1, 0), (0, 2)], [[2, 0], [0, 1], [1, 2]])
    assert reordered == P2 and eval(repr(P2)) == P2
    assert P2.ray_index((0, 5)) == 1
    with pytest.raises(InputError):
        P2.ray_index((1, 1))


def test_non_pure_non_simplicial_and_lineality():
    fan = Fan([(1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)], [[0, 1], [1, 2], [2, 3], [3, 0]], lineality=[(0, 0, 1)])
    assert fan.f_vector == (4, 4) and fan.is_complete and fan.lineality_dim == 1
    square = Fan([(1, 0, 1), (0, 1, 1), (-1, 0, 1), (0, -1, 1)], [[0, 1, 2, 3]])
    assert not square.is_simplicial and square.f_vector == (4, 4, 1)
    mixed = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [2]])
    assert not mixed.is_pure and mixed.dim == 2


def test_bad_input():
    with pytest.raises(InputError, match="refers to ray 7"):
        Fan([(1, 0)], [[7]])
    with pytest.raises(InputError, match="zero modulo the lineality"):
        Fan([(1, 0), (0, 1)], [[0, 1]], lineality=[(0, 1)])
    with pytest.raises(InputError):
        Fan([(1, 0), (0, 1, 0)], [[0]])


def test_refinement():
    finer = Fan([(1, 0), (0, 1), (-1, -1), (1, 1), (-1, 0)], [[0, 3], [3, 1], [1, 4], [4, 2], [2, 0]])
    assert finer.refines(P2) and not P2.refines(finer) and P2.refines(P2)
    other = Fan([(1, 0), (0, 1), (-1, 0), (0, -1)], [[0, 1], [1, 2], [2, 3], [3, 0]])
    assert not other.refines(P2) and not P2.refines(other)
    common = P2.common_refinement(other)
    assert common.refines(P2) and common.refines(other) and common.verify("complete").is_valid
    assert len(common) == 5
    partial = Fan([(1, 0), (0, 1), (1, 1)], [[0, 2], [2, 1]])
    assert not partial.refines(P2)  # same cones inside, smaller support


def test_common_refinement_of_surface_fans_with_their_own_coarsening(surface_fans):
    fan = surface_fans[1]
    coarse = Fan([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)], [[0, 1, 2, 3]])
    assert fan.refines(coarse) and not coarse.refines(fan)
    assert fan.common_refinement(coarse) == fan

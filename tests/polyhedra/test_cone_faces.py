"""Cone extensions: intersection, is_face_of, face lattices (with lineality), containment."""

from __future__ import annotations

from itertools import product

import pytest

from hyperfan.errors import InputError
from hyperfan.polyhedra.cone import Cone

CUBE = Cone.from_rays([(x, y, z, 1) for x, y, z in product((-1, 1), repeat=3)])


def test_face_lattice_of_the_cone_over_a_cube():
    lattice = CUBE.face_lattice
    assert lattice.f_vector == (1, 8, 12, 6, 1)
    top = len(lattice) - 1
    assert len(lattice.covers[top]) == 6 and all(len(lattice.covers[i]) == 4 for i in lattice.covers[top])
    for i, below in enumerate(lattice.covers):
        for j in below:
            assert lattice.faces[j] < lattice.faces[i] and lattice.dims[j] == lattice.dims[i] - 1
    assert lattice.faces[0] == frozenset() and lattice.covered_by(0) == tuple(range(1, 9))
    for face in lattice.faces:
        assert CUBE.face_cone(face).is_face_of(CUBE)


def test_face_lattice_with_a_lineality_space():
    wedge = Cone.from_rays([(1, 0, 0), (0, 1, 0)], lineality=[(0, 0, 1)])
    lattice = wedge.face_lattice
    assert lattice.dims == (1, 2, 2, 3) and lattice.f_vector == (1, 2, 1)
    line = Cone.from_rays([], lineality=[(1, 1)])
    assert line.face_lattice.faces == (frozenset(),) and line.face_lattice.dims == (1,)


def test_intersection_and_faces():
    octant = Cone.orthant(3)
    other = Cone.from_rays([(2, -1, 0), (1, 1, 0), (0, 0, -1)])
    meet = octant.intersection(other)
    assert meet == Cone.from_rays([(1, 0, 0), (1, 1, 0)])
    assert not meet.is_face_of(octant) and not meet.is_face_of(other)
    assert Cone.from_rays([(1, 0, 0), (0, 1, 0)]).is_face_of(octant)
    assert Cone.from_rays([], ambient_dim=3).is_face_of(octant)
    assert octant.is_face_of(octant) and not octant.is_face_of(Cone.from_rays([(1, 0, 0)]))
    with pytest.raises(InputError):
        octant.intersection(Cone.orthant(2))


def test_containment_of_points_and_cones():
    assert CUBE.contains((0, 0, 0, 1)) and CUBE.relative_interior_contains((0, 0, 0, 1))
    assert CUBE.contains((1, 1, 1, 1)) and not CUBE.relative_interior_contains((1, 1, 1, 1))
    assert CUBE.contains(CUBE.face_cone(CUBE.face_lattice.faces[-2]))
    assert sorted(CUBE.rays[i] for i in CUBE.face_containing((1, 1, 1, 1))) == [(1, 1, 1, 1)]
    with pytest.raises(InputError):
        CUBE.face_containing((2, 0, 0, 1))


def brute_force_faces(cones):
    """Faces of a fan the slow way: every intersection of a set of facets of a maximal cone
    (the cone itself for the empty set), its dimension by an exact rank of its rays."""
    from itertools import combinations

    from hyperfan.numbers.linalg import rank

    found = {}
    for rays, ray_vectors, facets in cones:
        for k in range(len(facets) + 1):
            for chosen in combinations(facets, k):
                face = frozenset(rays).intersection(*chosen)
                if face and face not in found:
                    found[face] = rank([ray_vectors[i] for i in face])
    return found


@pytest.mark.parametrize("punctures", [4, 5])
def test_fan_faces_of_a_surface_fan_against_brute_force(punctures):
    # Top down with each face once (and simplicial faces by dropping rays) must find exactly
    # the intersections of facets, with the dimensions exact ranks give.
    from hyperfan.secondary.traversal import secondary_fan
    from hyperfan.surface.library import sphere

    fan = secondary_fan(sphere(punctures))
    cones = [(c.ray_indices, fan.rays, [f.rays for f in c.facets]) for c in fan.fan_cones]
    expected = brute_force_faces(cones)
    counted = fan.f_vector  # first, so counted level by level without the dictionary of faces
    assert "faces" not in fan.__dict__
    assert counted == tuple(sum(1 for d in expected.values() if d == k) for k in range(1, punctures + 1))
    assert fan.faces == expected


def test_fan_faces_of_a_non_simplicial_non_pure_fan():
    from hyperfan.polyhedra.fan import Fan

    cube = [(1, 1, 1), (1, -1, 1), (-1, -1, 1), (-1, 1, 1)]  # a square pyramid: not simplicial
    fan = Fan.from_cones([Cone.from_rays(cube), Cone.from_rays([(1, 1, 1), (1, 1, -1)])])  # and a 2-dimensional maximal cone beside it
    lattice = fan.face_lattice
    cones = [([fan.rays.index(r) for r in c.rays], fan.rays, [[fan.rays.index(c.rays[i]) for i in f] for f in c.facet_incidences]) for c in fan.maximal_cones]
    expected = brute_force_faces(cones)
    assert {f: d for f, d in zip(lattice.faces, lattice.dims) if f} == expected
    assert lattice.f_vector == (1, 5, 5, 1)  # rays; 4 triangles of the pyramid and the 2-cone; the pyramid
    for face, below in zip(lattice.faces, lattice.covers):
        assert all(lattice.faces[j] < face and lattice.dims[j] == lattice.dims[lattice.faces.index(face)] - 1 for j in below)

"""The fast double description of cones in the orthant, and of other pointed cones through
it, against pycddlib's."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import PROPERTY

from hyperfan.errors import InternalError
from hyperfan.numbers.linalg import rank
from hyperfan.numbers.signs import tight_masks
from hyperfan.polyhedra import cdd_adapter
from hyperfan.polyhedra.cone import Cone
from hyperfan.polyhedra.double_description import pointed_cone_incidences
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface.library import random_surface, sphere, tetrahedron


def both(forms, n):
    unit = [tuple(int(i == j) for j in range(n)) for i in range(n)]
    return Cone.in_orthant(forms, n), Cone.from_inequalities(list(forms) + unit, ambient_dim=n)


@pytest.mark.parametrize("seed", range(40))
def test_random_surface_cones_agree_with_cdd(seed):
    genus, punctures = [(0, 4), (0, 5), (1, 2), (1, 3), (2, 1), (0, 3)][seed % 6]
    t = random_surface(genus, punctures, seed=seed)
    for step in range(4):  # the triangulation and a few flips of it: full, lower-dim and {0} cones
        forms = triangulation_cone(t).integer_forms
        fast, reference = both(forms, t.num_punctures)
        assert fast == reference
        assert fast.facets == reference.facets
        assert fast.facet_incidences == reference.facet_incidences
        # the incidences of each inequality, from the zero sets, against scalar products
        cone, masks = Cone.in_orthant_with_incidences(forms, t.num_punctures)
        assert masks == tuple(sum(1 << i for i, r in enumerate(cone.rays) if not sum(a * x for a, x in zip(f, r))) for f in forms)
        # a compacted cone (what long traversals keep) is the same cone with the same faces
        facets, lattice = cone.facets, cone.face_lattice
        cone.compact()
        assert cone == reference and cone.facets == facets
        assert [cone.facet_cone(i) for i in range(len(facets))] == [reference.facet_cone(i) for i in range(len(facets))]
        assert [cone.face_cone(f) for f in lattice.faces] == [reference.face_cone(f) for f in lattice.faces]
        flippable = [e for e in range(t.num_edges) if t.is_flippable(e)]
        t = t.flip(flippable[(seed + step) % len(flippable)])


def test_degenerate_inputs():
    fast, reference = both([(-1, -1, -1)], 3)
    assert fast == reference and fast.dim == 0
    fast, reference = both([(1, -1, 0), (-1, 1, 0)], 3)  # an implicit equation
    assert fast == reference and fast.dim == 2
    fast, reference = both([], 4)
    assert fast == Cone.orthant(4) == reference


def test_standard_cones():
    for t in (tetrahedron(), sphere(6), tetrahedron([1, 2, 3, 4, 5, 6])):
        fast, reference = both(triangulation_cone(t).integer_forms, t.num_punctures)
        assert fast == reference and fast.facets == reference.facets


def test_a_released_triangulation_cone_answers_as_before():
    # The traversal frees a finished cone's crossing data; asking again recomputes it from
    # the triangulation instead of answering from emptied caches.
    tc = triangulation_cone(tetrahedron())
    before = [tc.weakly_delaunay_on_facet(i) for i in range(len(tc.cone.facets))]
    forms, cone = tc.forms, tc.cone
    tc.release_crossing_data()
    assert "forms" not in tc.__dict__ and tc.cone is cone
    assert [tc.weakly_delaunay_on_facet(i) for i in range(len(tc.cone.facets))] == before
    assert tc.forms == forms and tc.trivial_edges == ()


@st.composite
def pointed_cones(draw):
    """Rows of a pointed cone that is not an orthant: the rows of an orthant and some random
    ones (which cut it further: it stays pointed, and may lose dimensions), all moved by a
    random invertible integer matrix, in random order."""
    dim = draw(st.integers(1, 5))
    change = draw(st.lists(st.lists(st.integers(-3, 3), min_size=dim, max_size=dim), min_size=dim, max_size=dim).filter(lambda m: rank(m) == dim))
    extra = draw(st.lists(st.lists(st.integers(-2, 3), min_size=dim, max_size=dim), max_size=8))
    rows = [tuple(int(i == j) for j in range(dim)) for i in range(dim)] + [tuple(r) for r in extra]
    moved = [tuple(sum(r[k] * change[k][j] for k in range(dim)) for j in range(dim)) for r in rows]  # row . M: the cone M^-1 C
    return draw(st.permutations(moved)), dim


@PROPERTY
@given(pointed_cones())
def test_pointed_cone_incidences_agree_with_cdd(case):
    rows, dim = case
    rays, masks = pointed_cone_incidences(rows, dim)
    reference, lineality = cdd_adapter.generators_of([r for r in rows if any(r)], [], dim)
    assert not lineality
    assert sorted(rays) == sorted(reference) and len(set(rays)) == len(rays)
    assert masks == tight_masks(rows, rays)


def test_pointed_cone_incidences_refuse_cones_that_are_not_pointed():
    with pytest.raises(InternalError):
        pointed_cone_incidences([(1, 0, 0), (0, 1, 0)], 3)

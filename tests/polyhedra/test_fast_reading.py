"""The fast paths of reading a fan agree with the slow, general ones.

* :meth:`Cone.from_rays` of a full-dimensional pointed cone takes its facets from the
  compiled double description of the dual cone; pycddlib's GMP round trip
  (``Cone._from_rays_cdd``) is the reference for every cone, pointed or not.
* :func:`parse_cycles` reads well-formed cycle notation without a regular expression per
  label; it must give the faces the triangulation was written from, and still reject what
  is not cycle notation.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hyperfan.polyhedra.cone import Cone
from hyperfan.errors import TriangulationError
from hyperfan.surface.triangulation import parse_cycles

from strategies import surfaces


def _same_cone(a: Cone, b: Cone) -> None:
    assert a.rays == b.rays
    assert a.lineality == b.lineality
    assert a.dim == b.dim
    assert a.facets == b.facets
    assert a.facet_incidences == b.facet_incidences
    assert a == b


@st.composite
def ray_sets(draw: st.DrawFn) -> tuple[list[tuple[int, ...]], int]:
    n = draw(st.integers(min_value=1, max_value=4))
    # a bias towards the positive orthant makes most cones pointed, some not
    low = draw(st.sampled_from([-3, -1, 0]))
    vector = st.tuples(*[st.integers(min_value=low, max_value=4)] * n)
    rays = draw(st.lists(vector, min_size=1, max_size=9))
    return rays, n


@settings(max_examples=300, deadline=None)
@given(ray_sets())
def test_from_rays_matches_cdd(data):
    rays, n = data
    _same_cone(Cone.from_rays(rays, ambient_dim=n), Cone._from_rays_cdd([r for r in rays], [], n))


def test_fast_path_is_taken_and_agrees():
    # a square pyramid with a redundant ray inside: full-dimensional and pointed
    rays = [(1, 0, 1), (0, 1, 1), (-1, 0, 1), (0, -1, 1), (0, 0, 1), (1, 1, 3)]
    fast = Cone._full_dimensional_pointed(rays, 3)
    assert fast is not None
    assert len(fast.rays) == 4 and len(fast.facets) == 4
    _same_cone(fast, Cone._from_rays_cdd(rays, [], 3))
    # not pointed (a line), not full-dimensional: the general path
    assert Cone._full_dimensional_pointed([(1, 0), (-1, 0), (0, 1)], 2) is None
    assert Cone._full_dimensional_pointed([(1, 0, 0), (0, 1, 0), (1, 1, 0)], 3) is None


@settings(max_examples=40, deadline=None)
@given(surfaces(max_punctures=4))
def test_parse_cycles_reads_what_was_written(t):
    text = t.cycle_string()
    faces = [list(f) for f in t.faces]
    assert parse_cycles(text) == faces
    assert parse_cycles(f"  {text}\n") == faces
    assert parse_cycles(text.replace(",", ", ")) == faces  # the general path


@pytest.mark.parametrize("text", ["", "(0,1,2)x", "(0,1,+2)", "(0,1_0,2)", "(0,,2)", "0,1,2"])
def test_parse_cycles_rejects(text):
    with pytest.raises(TriangulationError):
        parse_cycles(text)

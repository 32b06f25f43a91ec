"""Property tests of flips over random decorated surfaces (mathematics.md, "Flips").

Invariants are recomputed from scratch: a triangulation is rebuilt with ``check=True`` from
its faces, lengths and carried punctures, so that nothing cached by ``flip`` is trusted.
"""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import FEW, PROPERTY, flip_sequences, flipped_surfaces, positive_rationals, surfaces

from hyperfan.errors import FlipError
from hyperfan.surface.delaunay import edge_form, edge_forms
from hyperfan.surface.library import thrice_punctured_sphere
from hyperfan.surface.triangulation import DecoratedTriangulation


def rebuilt(t: DecoratedTriangulation) -> DecoratedTriangulation:
    """``t`` validated again from scratch, with its carried puncture numbering."""
    return DecoratedTriangulation(t.faces, t.lengths, [list(p) for p in t.punctures()], backend=t.backend)


def vertex_orbits(t: DecoratedTriangulation) -> list[frozenset[int]]:
    """The punctures as orbits of ``h -> next(twin(h))``, computed here from the faces alone."""
    nxt = {}
    for a, b, c in t.faces:
        nxt[a], nxt[b], nxt[c] = b, c, a
    orbits, seen = [], set()
    for h in nxt:
        if h in seen:
            continue
        orbit, g = set(), h
        while g not in orbit:
            orbit.add(g)
            g = nxt[~g]
        seen |= orbit
        orbits.append(frozenset(orbit))
    return orbits


def angle_sums_from_scratch(t: DecoratedTriangulation) -> dict[frozenset[int], object]:
    """Angle sum per puncture (keyed by the puncture's set of outgoing half-edges), from
    formula (1) of the thesis: the corner opposite ``h`` in face ``(h, b, c)`` is
    ``l(h) / (l(b) l(c))`` and sits where ``b`` ends, i.e. where ``c`` starts."""
    at = {h: orbit for orbit in vertex_orbits(t) for h in orbit}
    sums: dict[frozenset[int], object] = {}
    for face in t.faces:
        for i in range(3):
            h, b, c = face[i], face[(i + 1) % 3], face[(i + 2) % 3]
            corner = t.length(h) / (t.length(b) * t.length(c))
            sums[at[c]] = sums.get(at[c], 0) + corner
    return sums


@PROPERTY
@given(st.data())
def test_flips_keep_the_structure_valid_and_the_punctures(data):
    t = data.draw(surfaces())
    flips = data.draw(flip_sequences(t))
    current = t
    for e in flips:
        current = current.flip(e)
        again = rebuilt(current)  # check=True validates faces, gluing, lengths, punctures
        assert again == current
        assert (again.genus, again.num_punctures, again.num_edges) == (t.genus, t.num_punctures, t.num_edges)
        # the carried numbering is a bijection onto the real punctures (orbits of next . twin)
        for orbit in vertex_orbits(current):
            assert len({current.tail(h) for h in orbit}) == 1
        assert len({current.tail(next(iter(o))) for o in vertex_orbits(current)}) == t.num_punctures
        # tail/head/next/prev/face agree with the faces
        for index, face in enumerate(current.faces):
            for i, h in enumerate(face):
                assert current.next(h) == face[(i + 1) % 3] and current.prev(h) == face[(i + 2) % 3]
                assert current.face(h) == index
                assert current.head(h) == current.tail(current.next(h)) == current.tail(~h)


@PROPERTY
@given(st.data())
def test_flips_keep_every_punctures_angle_sum(data):
    t = data.draw(surfaces())
    flips = data.draw(flip_sequences(t))
    before = angle_sums_from_scratch(t)
    label_before = {orbit: t.tail(next(iter(orbit))) for orbit in before}
    flipped = t.flip_all(flips)
    fresh = rebuilt(flipped)
    assert "_angle_sums" not in fresh.__dict__  # nothing carried over
    # per puncture number: the carried numbering names the same puncture before and after
    by_number_before = {label_before[o]: s for o, s in before.items()}
    assert fresh.angle_sums() == tuple(by_number_before[v] for v in range(t.num_punctures))
    after = angle_sums_from_scratch(flipped)
    assert sorted(after.values()) == sorted(before.values())
    # and the object's own (possibly carried) cache agrees with the fresh computation
    assert flipped.angle_sums() == fresh.angle_sums()


@PROPERTY
@given(st.data())
def test_flipping_twice_reverses_the_edge(data):
    t = data.draw(flipped_surfaces(max_flips=4))
    e = data.draw(st.sampled_from([e for e in range(t.num_edges) if t.is_flippable(e)]))
    twice = t.flip(e).flip(e)
    assert twice == t.relabel({e: ~e})
    assert twice != t  # the edge really is reversed (its ends or its faces change)
    assert twice.flip(~e).flip(e) == t.relabel({e: ~e}).relabel({e: ~e}) == t


@PROPERTY
@given(st.data())
def test_flip_combinatorics_and_ptolemy(data):
    """faces (e,a,b), (~e,c,d) become (e,d,a), (~e,b,c); l(e) l(e') = l(a) l(c) + l(b) l(d)."""
    t = data.draw(flipped_surfaces(max_flips=3))
    e = data.draw(st.sampled_from([e for e in range(t.num_edges) if t.is_flippable(e)]))
    (f1,) = [f for f in t.faces if e in f]
    (f2,) = [f for f in t.faces if ~e in f]
    i, j = f1.index(e), f2.index(~e)
    a, b = f1[(i + 1) % 3], f1[(i + 2) % 3]
    c, d = f2[(j + 1) % 3], f2[(j + 2) % 3]
    s = t.flip(e)
    faces = Counter(tuple(sorted(f)) for f in s.faces)
    expected = Counter(tuple(sorted(f)) for f in t.faces if f not in (f1, f2))
    expected.update([tuple(sorted((e, d, a))), tuple(sorted((~e, b, c)))])
    assert faces == expected
    assert s.lengths[e] * t.lengths[e] == t.length(a) * t.length(c) + t.length(b) * t.length(d)
    assert [s.lengths[x] for x in range(t.num_edges) if x != e] == [t.lengths[x] for x in range(t.num_edges) if x != e]
    # the new e runs from the corner opposite e to the corner opposite ~e
    assert s.tail(e) == t.corner_vertex(e) and s.head(e) == t.corner_vertex(~e)


@PROPERTY
@given(st.data())
def test_ptolemy_is_additivity_of_corners(data):
    """Thesis (3): the corner at each vertex of the square is split by the diagonal into the
    two corners on either side, before and after the flip (this is equivalent to (5))."""
    t = data.draw(flipped_surfaces(max_flips=3))
    e = data.draw(st.sampled_from([e for e in range(t.num_edges) if t.is_flippable(e)]))
    a, c = t.next(e), t.next(~e)
    b, d = t.next(a), t.next(c)
    s = t.flip(e)
    # vertices X = tail e, Y = head e (split by e before), Z, W (split by the new e after)
    assert s.corner(~e) == t.corner(a) + t.corner(d)  # at X
    assert s.corner(e) == t.corner(b) + t.corner(c)  # at Y
    assert t.corner(e) == s.corner(d) + s.corner(c)  # at Z
    assert t.corner(~e) == s.corner(a) + s.corner(b)  # at W


@PROPERTY
@given(st.data())
def test_rescaling_multiplies_corners_at_v_by_one_over_x_v_squared(data):
    t = data.draw(flipped_surfaces(max_flips=3))
    drawn = data.draw(st.lists(positive_rationals(), min_size=t.num_punctures, max_size=t.num_punctures))
    r = t.rescale(drawn)
    xs = [t.backend.convert(x) for x in drawn]
    for e in range(t.num_edges):
        assert r.lengths[e] == t.lengths[e] * xs[t.tail(e)] * xs[t.head(e)]
    for g in t.half_edges:
        v = t.corner_vertex(g)
        assert r.corner(g) == t.corner(g) / xs[v] ** 2
    assert rebuilt(r).angle_sums() == tuple(s / x**2 for s, x in zip(t.angle_sums(), xs))
    # in horocycle-length coordinates the Delaunay inequalities do not see the decoration
    assert edge_forms(r) == edge_forms(t)


@FEW
@given(surfaces())
def test_self_folded_edges_are_never_flipped_and_their_form_is_2_e_v(t):
    """Thesis 5.1: an edge whose two sides are one triangle ``(x, e, ~e)`` is strictly
    Delaunay: its form is ``2 c(x)/S_v e_v`` with ``v`` the enclosed puncture, whose only corner
    is ``c(x)``, so the form is exactly ``2 e_v``."""
    current = t
    for step in range(12):  # walk until a self-folded edge shows up
        folded = [e for e in range(current.num_edges) if current.is_self_folded(e)]
        for e in folded:
            with pytest.raises(FlipError, match="cannot be flipped"):
                current.flip(e)
            assert not current.is_flippable(e)
            h = e if current.next(e) == ~e else ~e  # face (x, h, ~h): the enclosed puncture is head(h)
            assert current.next(h) == ~h
            v = current.head(h)
            assert [g for g in current.half_edges if current.tail(g) == v] == [~h]
            form = edge_form(current, e)
            assert form == tuple(2 if u == v else 0 for u in range(current.num_punctures))
        flippable = [e for e in range(current.num_edges) if current.is_flippable(e)]
        current = current.flip(flippable[(7 * step) % len(flippable)])


def test_pin_cushion_flip_makes_two_self_folded_triangles():
    """Thesis, figures 7 and 8: flipping an edge of the pin-cushion gives the two-cone
    sphere, whose other two edges are self-folded."""
    t = thrice_punctured_sphere(["2", "3", "5"])
    for e in range(3):
        s = t.flip(e)
        assert sorted(x for x in range(3) if s.is_self_folded(x)) == sorted({0, 1, 2} - {e})
        assert s.is_flippable(e) and s.tail(e) == s.head(e)  # the central edge is a loop

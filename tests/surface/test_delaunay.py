"""Edge forms, the flip algorithm and the cone of one triangulation, over random surfaces."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import FEW, PROPERTY, flipped_surfaces, positive_weights, rationals, surface_types, surfaces
from surface_slices import cone_of_three_punctures, forms_from_thesis

from hyperfan.errors import InputError
from hyperfan.numbers import dot, primitive_integer_vector, to_fraction
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface.delaunay import (
    PerturbedWeight,
    delaunay_with_integer_forms,
    edge_forms,
    flip_to_delaunay,
    is_delaunay,
    non_delaunay_edges,
)
from hyperfan.surface.library import thrice_punctured_sphere


@PROPERTY
@given(flipped_surfaces(max_flips=4))
def test_edge_forms_are_inequality_6_of_the_thesis(t):
    assert [tuple(map(to_fraction, f)) for f in edge_forms(t)] == forms_from_thesis(t)


@PROPERTY
@given(st.data())
def test_flip_algorithm_ends_in_a_triangulation_whose_cone_contains_the_weight(data):
    t = data.draw(surfaces(max_edges=15))
    w = data.draw(positive_weights(t.num_punctures))
    result, flips = flip_to_delaunay(t, w)
    assert result == t.flip_all(flips)
    assert all(dot(f, w) >= 0 for f in forms_from_thesis(result))  # Delaunay at w, recomputed
    assert is_delaunay(result, w) and not non_delaunay_edges(result, w)
    assert triangulation_cone(result).cone.contains(w)
    assert flip_to_delaunay(result, w) == (result, [])  # nothing left to flip
    assert result.angle_sums() == t.angle_sums()


@PROPERTY
@given(st.data())
def test_forms_updated_through_flips_are_the_forms_of_the_result(data):
    # delaunay_with_integer_forms recomputes only the five forms of each flipped square, with
    # corner values remembered while their triangle stays: the result must be every form from
    # scratch, scaled to a primitive integer vector by a positive factor.
    t = data.draw(surfaces(max_edges=15))
    w = data.draw(positive_weights(t.num_punctures))
    result, flips, forms = delaunay_with_integer_forms(t, w)
    assert result == t.flip_all(flips)
    assert forms == tuple(primitive_integer_vector(f) for f in edge_forms(result))
    for form, exact in zip(forms, forms_from_thesis(result)):
        assert all(type(x) is int for x in form)
        nonzero = [(x, y) for x, y in zip(form, exact) if y]
        assert all(x == 0 for x, y in zip(form, exact) if not y)
        assert len({Fraction(x) / y for x, y in nonzero}) <= 1 and all(Fraction(x) / y > 0 for x, y in nonzero)


def _honest_parameter(polynomials: list[list[Fraction]]) -> Fraction:
    """A ``t0 > 0`` with every polynomial (coefficients by degree) of lexicographically
    non-negative coefficient list ``>= 0`` on ``(0, t0]``: ``t < |a_k| / sum_{i>k} |a_i|`` with
    ``a_k`` the lowest non-zero coefficient (and ``t <= 1/2``)."""
    t0 = Fraction(1, 2)
    for coefficients in polynomials:
        nonzero = [i for i, a in enumerate(coefficients) if a]
        if not nonzero:
            continue
        k = nonzero[0]
        assert coefficients[k] > 0
        rest = sum(abs(a) for a in coefficients[k + 1 :])
        if rest:
            t0 = min(t0, abs(coefficients[k]) / (2 * rest))
    return t0


@FEW
@given(st.data())
def test_flip_algorithm_at_a_perturbed_weight_runs_at_an_honest_positive_weight(data):
    """At ``w(t) = p + t d + t^2 e_1 + ... + t^(n+1) e_n`` the result is Delaunay for all small
    ``t``: checked at an explicit rational ``t0`` computed from the forms.  Its cone is
    full-dimensional (it contains the curve w(t), which spans R^n) and contains p."""
    t = data.draw(surfaces(max_edges=15))
    n = t.num_punctures
    p = data.draw(positive_weights(n))
    d = data.draw(st.one_of(st.none(), st.tuples(*[rationals() for _ in range(n)])))
    result, flips = flip_to_delaunay(t, PerturbedWeight(p, d))
    assert result == t.flip_all(flips)
    dd = d if d is not None else (Fraction(0),) * n

    def polynomial(form):
        return [dot(form, p), dot(form, dd)] + list(form)

    forms = forms_from_thesis(result)
    units = [tuple(Fraction(int(u == v)) for u in range(n)) for v in range(n)]
    t0 = _honest_parameter([polynomial(f) for f in forms + units])
    w = tuple(p[v] + t0 * dd[v] + t0 ** (v + 2) for v in range(n))
    assert all(x > 0 for x in w)
    assert all(dot(f, w) >= 0 for f in forms)
    cone = triangulation_cone(result).cone
    assert cone.is_full_dimensional and cone.contains(w) and cone.contains(p)


def test_perturbed_weight_refuses_floats_and_weights_that_are_not_positive():
    t = thrice_punctured_sphere()
    with pytest.raises(InputError, match="float"):
        flip_to_delaunay(t, PerturbedWeight((1.5, 1, 1)))
    with pytest.raises(InputError, match="negative at puncture 1"):
        flip_to_delaunay(t, PerturbedWeight((1, 0, 1), (0, -1, 0)))
    with pytest.raises(InputError, match="non-negative and non-zero"):
        flip_to_delaunay(t, PerturbedWeight((0, 0, 0)))
    with pytest.raises(InputError, match="3 punctures"):
        flip_to_delaunay(t, PerturbedWeight((1, 1)))
    with pytest.raises(InputError, match="positive weight"):
        flip_to_delaunay(t, (1, 0, 1))
    with pytest.raises(InputError, match="float"):
        flip_to_delaunay(t, (1, 0.5, 1))
    # a zero base coordinate with a non-negative direction is still a positive weight
    assert flip_to_delaunay(t, PerturbedWeight((1, 0, 1), (0, 1, 0)))[0].num_edges == 3


@FEW
@given(st.data())
def test_cone_of_three_punctures_agrees_with_polygon_clipping(data):
    """The cdd-based cone against an exact clipping of the simplex, for surfaces with three
    punctures: as drawn (mostly {0}) and after the flip algorithm (full-dimensional)."""
    t = data.draw(surfaces(types=st.sampled_from([(0, 3), (1, 3), (2, 3)])))
    w = data.draw(positive_weights(3))
    for s in (t, flip_to_delaunay(t, w)[0]):
        cone = triangulation_cone(s).cone
        assert (cone.dim, cone.rays) == cone_of_three_punctures(forms_from_thesis(s))


@FEW
@given(surfaces(max_edges=15))
def test_cone_is_the_set_of_weights_where_the_triangulation_is_delaunay(t):
    tc = triangulation_cone(t)
    cone = tc.cone
    for ray in cone.rays:
        assert all(x >= 0 for x in ray) and all(dot(f, ray) >= 0 for f in tc.forms)
    inside = cone.relative_interior_point()
    assert cone.contains(inside) and is_delaunay(t, inside)  # is_delaunay takes weights >= 0
    assert cone.contains((0,) * t.num_punctures)
    assert set(tc.trivial_edges) == {e for e, f in enumerate(tc.forms) if not any(f)}

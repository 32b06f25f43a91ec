"""The one exact-sign layer (issue 14): perturbed signs against an honest evaluation at a
small enough t, tight masks and facets against their definitions, and every user of the
layer agreeing with it."""

from __future__ import annotations

from fractions import Fraction

import flint
from hypothesis import given
from hypothesis import strategies as st
from strategies import PROPERTY

from hyperfan.numbers.signs import facet_candidates, lex_sign, maximal_masks, perturbed_sign, sign, sparse_perturbed_sign, tight_masks
from hyperfan.planar.lower_hull import PerturbedHeights
from hyperfan.secondary.reverse_search import faces_root
from hyperfan.surface.delaunay import PerturbedWeight, sign_at

small = st.integers(-3, 3)


def naive_perturbed_sign(form, base, direction=None):
    """The sign of ``form . w(t)`` at one honest rational ``t``: for integer coefficients
    ``c_0, c_1, ...`` of the polynomial ``form . w(t)``, any ``0 < t < 1 / (1 + sum |c_i|)``
    has the sign of the lowest non-zero one.  Nothing lexicographic is used."""
    n = len(form)
    coefficients = [sum(f * b for f, b in zip(form, base)), sum(f * d for f, d in zip(form, direction or [0] * n)), *form]
    t = Fraction(1, 2 + sum(abs(c) for c in coefficients))
    point = [b + t * (direction[i] if direction else 0) + t ** (i + 2) for i, b in enumerate(base)]
    value = sum(f * x for f, x in zip(form, point))
    return (value > 0) - (value < 0)


@st.composite
def perturbed_cases(draw):
    n = draw(st.integers(1, 6))
    form = draw(st.lists(small, min_size=n, max_size=n))
    base = draw(st.lists(small, min_size=n, max_size=n))
    direction = draw(st.none() | st.lists(small, min_size=n, max_size=n))
    return form, base, direction


@PROPERTY
@given(perturbed_cases())
def test_the_perturbed_sign_is_the_sign_at_a_small_honest_t(case):
    form, base, direction = case
    expected = naive_perturbed_sign(form, base, direction)
    assert perturbed_sign(form, base, direction) == expected
    assert (expected == 0) == (not any(form))
    # the same in every storage format and number type
    sparse = tuple((i, c) for i, c in enumerate(form) if c)
    assert sparse_perturbed_sign(sparse, base, direction) == expected
    as_flint = [flint.fmpq(c, 3) for c in form]  # a positive multiple: the same sign
    assert perturbed_sign(as_flint, [flint.fmpq(b) for b in base], direction) == expected
    assert perturbed_sign([Fraction(c, 3) for c in form], [Fraction(b) for b in base], direction) == expected
    # the users of the layer: the flip algorithm's weights, the lower hull's heights, reverse search
    assert PerturbedWeight(tuple(base), None if direction is None else tuple(direction)).sign(tuple(form)) == expected
    assert sign_at(tuple(form), PerturbedWeight(tuple(base), None if direction is None else tuple(direction))) == expected
    if any(form):
        assert PerturbedHeights(tuple(base), None if direction is None else tuple(direction)).sign(sparse) == expected
    if direction is None:
        assert faces_root(form, base) == (expected < 0)


@given(st.lists(st.integers(-5, 5) | st.fractions(max_denominator=5), max_size=6))
def test_sign_and_lex_sign(values):
    assert [sign(v) for v in values] == [(v > 0) - (v < 0) for v in values]
    nonzero = [v for v in values if v]
    assert lex_sign(values) == (sign(nonzero[0]) if nonzero else 0)
    assert sign_at(tuple(values), tuple([1] * len(values))) == sign(sum(values))


@PROPERTY
@given(st.lists(st.lists(small, min_size=3, max_size=3), max_size=6), st.lists(st.lists(small, min_size=3, max_size=3), max_size=6))
def test_tight_masks_are_the_zero_sets(forms, points):
    masks = tight_masks(forms, points)
    assert len(masks) == len(forms)
    for f, mask in zip(forms, masks):
        for i, p in enumerate(points):
            assert bool(mask >> i & 1) == (sum(a * b for a, b in zip(f, p)) == 0)


@given(st.lists(st.integers(0, 63), max_size=12))
def test_maximal_masks_are_the_inclusion_maximal_ones(masks):
    maximal = maximal_masks(masks)
    assert set(maximal) <= set(masks) and len(set(maximal)) == len(maximal)
    assert all(any(m & k == m for k in maximal) for m in masks)  # every mask below one of them
    assert all(not (a & b == a) for a in maximal for b in maximal if a != b)  # an antichain
    counts = [m.bit_count() for m in maximal]
    assert counts == sorted(counts, reverse=True)


@given(st.lists(st.integers(0, 15), max_size=10))
def test_facet_candidates_name_the_first_inequality_of_each_maximal_proper_mask(masks):
    found = facet_candidates(masks, 4)
    assert [mask for _, mask in found] == maximal_masks([m for m in masks if m != 15])
    assert all(masks[index] == mask and masks.index(mask) == index for index, mask in found)

"""The number layer: exact input, floats refused, backends interchangeable."""

from __future__ import annotations

import math
from fractions import Fraction

import flint
import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import FEW, surfaces

from hyperfan.errors import NumberError
from hyperfan.numbers import available_backends, format_rational, get_backend, parse_rational, primitive_integer_vector, to_fraction
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface.delaunay import edge_forms, flip_to_delaunay
from hyperfan.surface.library import random_surface, thrice_punctured_sphere

BACKENDS = {"flint": flint.fmpq, "fraction": Fraction}


@pytest.mark.parametrize("backend", sorted(BACKENDS))
@pytest.mark.parametrize(
    "text, value",
    [("7/5", Fraction(7, 5)), ("1.25", Fraction(5, 4)), (" -3/6 ", Fraction(-1, 2)), ("0.1", Fraction(1, 10)), (7, Fraction(7)), ("12", Fraction(12))],
)
def test_strings_and_integers_are_read_exactly(backend, text, value):
    x = parse_rational(text, backend)
    assert isinstance(x, BACKENDS[backend])
    assert to_fraction(x) == value
    assert format_rational(x) == (str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}")


@pytest.mark.parametrize("backend", sorted(BACKENDS))
@pytest.mark.parametrize("value, suggestion", [(1.2, "6/5"), (0.1, "1/10"), (2.0, "2"), (-0.75, "-3/4")])
def test_floats_are_refused_with_a_fraction_suggested(backend, value, suggestion):
    with pytest.raises(NumberError) as caught:
        parse_rational(value, backend, "length of edge 4")
    message = str(caught.value)
    assert message.startswith(f"length of edge 4: {value!r} is a float")
    assert f'write it as a fraction string such as "{suggestion}"' in message
    assert to_fraction(parse_rational(suggestion, backend)) == Fraction(repr(value))  # the suggestion is exact


@pytest.mark.parametrize("bad", ["", "1/0", "abc", "1e5", "inf", "nan", "1_000", "2/3/4", "0x10"])
def test_malformed_strings_are_refused(bad):
    with pytest.raises(NumberError, match="cannot read .* as an exact rational"):
        parse_rational(bad)


@pytest.mark.parametrize("bad, word", [(True, "boolean"), (None, "not a rational"), (1 + 2j, "not a rational"), (float("inf"), "float")])
def test_other_types_are_refused(bad, word):
    with pytest.raises(NumberError, match=word):
        parse_rational(bad)


def test_unknown_backend():
    with pytest.raises(NumberError, match="unknown arithmetic backend 'gmpy9'; choose one of .*flint, fraction"):
        get_backend("gmpy9")
    assert {"flint", "fraction"} <= set(available_backends())
    assert get_backend().name == "flint"  # the default


def test_backends_convert_each_others_numbers():
    for name, kind in BACKENDS.items():
        backend = get_backend(name)
        for other in (flint.fmpq(7, 5), Fraction(7, 5)):
            assert isinstance(backend.convert(other), kind) and to_fraction(backend.convert(other)) == Fraction(7, 5)


@FEW
@given(surfaces(max_edges=15), st.integers(0, 10**6))
def test_both_backends_compute_the_same_cone(t, seed):
    """A random surface, flipped to Delaunay at a weight so that its cone is not always {0}."""
    w = tuple(1 + (seed >> v) % 5 for v in range(t.num_punctures))
    t, _ = flip_to_delaunay(t, w)
    other = t.with_backend("fraction")
    assert other.backend.name == "fraction" and all(isinstance(x, Fraction) for x in other.lengths)
    assert all(isinstance(x, flint.fmpq) for x in t.lengths)
    assert all(isinstance(x, Fraction) for x in other.angle_sums())
    assert all(isinstance(x, Fraction) for f in edge_forms(other) for x in f)
    flipped = other.flip(next(e for e in range(other.num_edges) if other.is_flippable(e)))
    assert all(isinstance(x, Fraction) for x in flipped.lengths)  # flips stay in the backend
    assert [tuple(map(to_fraction, f)) for f in edge_forms(t)] == [tuple(map(to_fraction, f)) for f in edge_forms(other)]
    assert triangulation_cone(t).cone == triangulation_cone(other).cone
    assert other == t  # the same mathematical object


def test_surfaces_can_be_built_in_either_backend():
    for name, kind in BACKENDS.items():
        t = thrice_punctured_sphere(["7/5", "1.25", 3], backend=name)
        assert all(isinstance(x, kind) for x in t.lengths)
        assert [to_fraction(x) for x in t.lengths] == [Fraction(7, 5), Fraction(5, 4), Fraction(3)]
        assert all(isinstance(x, kind) for x in random_surface(1, 2, 5, backend=name).lengths)


@given(st.lists(st.fractions(max_denominator=10**30), max_size=8), st.integers(1, 10**40))
def test_primitive_integer_vectors_are_the_same_from_every_backend(vector, scale):
    # FLINT vectors take a path of their own (through fmpq_poly); all must give the positive
    # primitive multiple, whatever the numbers' size
    vector = [x * scale for x in vector]
    expected = primitive_integer_vector(vector)
    assert all(type(x) is int for x in expected)
    nonzero = [(e, x) for e, x in zip(expected, vector) if x]
    assert len(expected) == len(vector) and all(e == 0 for e, x in zip(expected, vector) if not x)
    assert len({Fraction(e) / x for e, x in nonzero}) <= 1 and all(Fraction(e) / x > 0 for e, x in nonzero)
    assert math.gcd(*expected) in ((1,) if nonzero else (0,))
    as_flint = primitive_integer_vector([flint.fmpq(x.numerator, x.denominator) for x in vector])
    assert as_flint == expected and all(type(x) is int for x in as_flint)

"""Hypothesis strategies: random decorated surfaces, flip sequences, weights.

Surfaces come from :func:`hyperfan.surface.library.random_surface` (random gluings, random
lengths ``p/q``), drawn over every hyperbolic type with genus 0..2 and 1..5 punctures; a
drawn seed makes them reproducible and lets Hypothesis shrink towards seed 0 and the small
types first.  Import with ``from strategies import ...`` (``tests/`` is on the path through
``tests/conftest.py``).
"""

from __future__ import annotations

from fractions import Fraction

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from hyperfan.surface.library import random_surface
from hyperfan.surface.triangulation import DecoratedTriangulation

#: Every (genus, punctures) with genus 0..2, punctures 1..5 and 2 - 2g - n < 0, smallest first.
SURFACE_TYPES = sorted(
    ((g, n) for g in range(3) for n in range(1, 6) if 2 - 2 * g - n < 0),
    key=lambda gn: (-2 + 2 * gn[0] + gn[1], gn),
)

#: Settings for property tests: modest example counts, no deadline (cdd calls vary in time).
PROPERTY = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
FEW = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def surface_types(max_punctures: int = 5, max_edges: int | None = None) -> st.SearchStrategy[tuple[int, int]]:
    """(genus, punctures) pairs, optionally limited by the number of edges ``3 |chi|``."""
    types = [
        (g, n)
        for g, n in SURFACE_TYPES
        if n <= max_punctures and (max_edges is None or 3 * (2 * g + n - 2) <= max_edges)
    ]
    return st.sampled_from(types)


@st.composite
def surfaces(
    draw: st.DrawFn,
    max_punctures: int = 5,
    max_edges: int | None = None,
    types: st.SearchStrategy[tuple[int, int]] | None = None,
) -> DecoratedTriangulation:
    """A random connected decorated surface (genus 0..2, 1..5 punctures, chi < 0)."""
    genus, punctures = draw(types if types is not None else surface_types(max_punctures, max_edges))
    seed = draw(st.integers(min_value=0, max_value=2**32 - 1))
    return random_surface(genus, punctures, seed)


@st.composite
def flip_sequences(draw: st.DrawFn, t: DecoratedTriangulation, max_flips: int = 8) -> list[int]:
    """A sequence of edges that can be flipped one after the other starting from ``t``.

    Each step picks one of the currently flippable edges, sometimes named by its reversed
    half-edge ``~e`` (``flip`` accepts both).
    """
    choices = draw(st.lists(st.tuples(st.integers(0, 10**6), st.booleans()), max_size=max_flips))
    edges: list[int] = []
    current = t
    for index, reverse in choices:
        flippable = [e for e in range(current.num_edges) if current.is_flippable(e)]
        e = flippable[index % len(flippable)]  # never empty: a face holds at most one self-folded edge
        current = current.flip(e)
        edges.append(~e if reverse else e)
    return edges


@st.composite
def flipped_surfaces(draw: st.DrawFn, max_flips: int = 8, **kwargs) -> DecoratedTriangulation:
    """A random surface after a random flip sequence (so its puncture numbering is carried,
    in general not the scanning rule's)."""
    t = draw(surfaces(**kwargs))
    return t.flip_all(draw(flip_sequences(t, max_flips)))


def positive_rationals(max_numerator: int = 30, max_denominator: int = 12) -> st.SearchStrategy[Fraction]:
    return st.builds(Fraction, st.integers(1, max_numerator), st.integers(1, max_denominator))


def rationals(bound: int = 10, max_denominator: int = 6) -> st.SearchStrategy[Fraction]:
    """Rationals in [-bound, bound], zero included (often, so that ties get tested)."""
    return st.one_of(
        st.just(Fraction(0)),
        st.builds(Fraction, st.integers(-bound * max_denominator, bound * max_denominator), st.integers(1, max_denominator)),
    )


def positive_weights(num_punctures: int) -> st.SearchStrategy[tuple[Fraction, ...]]:
    """A positive weight (one horocycle length per puncture)."""
    return st.tuples(*[positive_rationals() for _ in range(num_punctures)])


def lengths(num_edges: int) -> st.SearchStrategy[list[Fraction]]:
    """Positive rational Penner lengths, one per edge."""
    return st.lists(positive_rationals(), min_size=num_edges, max_size=num_edges)

"""The Delaunay condition in horocycle-length coordinates, and the flip algorithm.

Coordinates are the horocycle lengths ``w_v`` (mathematics.md).  With ``S_v`` the angle sum of
the triangulation's own decoration at ``v`` and ``k(g) = corner(g) / S_{v(g)}``, edge ``e``
(half-edges ``h = e``, ``h' = ~e``) is Delaunay at ``w`` iff its *edge form*

    sum_{g in next h, prev h, next h', prev h'} k(g) e_{v(g)}  -  sum_{g in h, h'} k(g) e_{v(g)}

is ``>= 0`` at ``w`` (inequality (6) of the thesis).  A form can vanish identically (a
"trivial inequality"); such an edge is weakly Delaunay everywhere.

Weights are either an honest positive vector (a tuple of exact rationals) or a
:class:`PerturbedWeight` ``w(t) = p + t d + t^2 e_1 + ... + t^(n+1) e_n`` for ``t -> 0+``, whose
signs are decided lexicographically and exactly: only an identically zero form is zero there.

>>> from hyperfan.surface.library import thrice_punctured_sphere
>>> T = thrice_punctured_sphere()
>>> [list(map(str, f)) for f in edge_forms(T)]
[['1', '1', '-1'], ['-1', '1', '1'], ['1', '-1', '1']]
>>> is_delaunay(T, (1, 1, 1)), is_delaunay(T, (5, 1, 1))
(True, False)
>>> flip_to_delaunay(T, (5, 1, 1))[1]
[1]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence, Union

from ..errors import InputError, InternalError
from ..numbers import dot
from .triangulation import DecoratedTriangulation

__all__ = [
    "edge_form",
    "edge_forms",
    "PerturbedWeight",
    "sign_at",
    "is_delaunay",
    "non_delaunay_edges",
    "flip_to_delaunay",
]

Form = tuple[Any, ...]


def normalised_corners(t: DecoratedTriangulation) -> tuple[Any, ...]:
    """``k(g) = corner(g) / S_{v(g)}`` for every half-edge ``g``, indexed by half-edge."""
    sums = t.angle_sums()
    ks = [None] * (2 * t.num_edges)
    for g in t.half_edges:
        ks[g] = t.corner(g) / sums[t.corner_vertex(g)]
    return tuple(ks)


def edge_form(t: DecoratedTriangulation, e: int, corners: Sequence[Any] | None = None) -> Form:
    """The coefficient vector (one entry per puncture) of the Delaunay inequality of edge ``e``."""
    k = normalised_corners(t) if corners is None else corners
    coefficients = [t.backend.zero] * t.num_punctures
    for h in (e, ~e):
        for g in (t.next(h), t.prev(h)):
            v = t.corner_vertex(g)
            coefficients[v] = coefficients[v] + k[g]
        v = t.corner_vertex(h)
        coefficients[v] = coefficients[v] - k[h]
    return tuple(coefficients)


def edge_forms(t: DecoratedTriangulation) -> tuple[Form, ...]:
    """The edge forms of all edges, in edge order."""
    k = normalised_corners(t)
    return tuple(edge_form(t, e, k) for e in range(t.num_edges))


@dataclass(frozen=True)
class PerturbedWeight:
    """The symbolic weight ``p + t d + t^2 e_1 + ... + t^(n+1) e_n`` for ``t -> 0+``.

    ``p`` must be positive (then ``w(t)`` is a positive weight for small ``t``); ``d`` may be
    omitted.  The sign of a form is that of the first non-zero entry of
    ``(form . p, form . d, form_1, ..., form_n)``.
    """

    base: tuple[Any, ...]
    direction: tuple[Any, ...] | None = None

    def sign(self, form: Form) -> int:
        value = dot(form, self.base)
        if value:
            return 1 if value > 0 else -1
        if self.direction is not None:
            value = dot(form, self.direction)
            if value:
                return 1 if value > 0 else -1
        for x in form:
            if x:
                return 1 if x > 0 else -1
        return 0


Weight = Union[Sequence[Any], PerturbedWeight]


def sign_at(form: Form, weight: Weight) -> int:
    """Sign (-1, 0, 1) of the form at the weight (exact)."""
    if isinstance(weight, PerturbedWeight):
        return weight.sign(form)
    value = dot(form, weight)
    return (value > 0) - (value < 0)


def _check_weight(t: DecoratedTriangulation, weight: Weight) -> Weight:
    base = weight.base if isinstance(weight, PerturbedWeight) else weight
    if len(base) != t.num_punctures:
        raise InputError(f"the weight has {len(base)} entries but the surface has {t.num_punctures} punctures")
    if isinstance(weight, PerturbedWeight):
        if any(x < 0 for x in base) or not any(base):
            raise InputError("the base point of a perturbed weight must be non-negative and non-zero")
        return weight
    values = tuple(t.backend.parse(x, f"weight of puncture {v}") for v, x in enumerate(base))
    if any(x <= 0 for x in values):
        raise InputError("the flip algorithm needs a positive weight (every horocycle length > 0)")
    return values


def non_delaunay_edges(t: DecoratedTriangulation, weight: Weight) -> list[int]:
    """Edges whose inequality fails at ``weight``."""
    return [e for e, form in enumerate(edge_forms(t)) if sign_at(form, weight) < 0]


def is_delaunay(t: DecoratedTriangulation, weight: Weight) -> bool:
    """Whether every edge is (weakly) Delaunay at ``weight``."""
    return not non_delaunay_edges(t, weight)


def flip_to_delaunay(
    t: DecoratedTriangulation, weight: Weight, max_flips: int = 100_000
) -> tuple[DecoratedTriangulation, list[int]]:
    """Flip non-Delaunay edges (the smallest label first) until the triangulation is Delaunay.

    Returns the Delaunay triangulation and the edges flipped, in order.  The algorithm
    terminates at every positive weight (Penner); at a :class:`PerturbedWeight` it runs at an
    honest positive weight ``w(t)`` for small ``t``.  ``max_flips`` only guards against bugs.
    """
    weight = _check_weight(t, weight)
    flips: list[int] = []
    current = t
    while True:
        bad = non_delaunay_edges(current, weight)
        if not bad:
            return current, flips
        if len(flips) >= max_flips:
            raise InternalError(f"the flip algorithm did not terminate within {max_flips} flips")
        e = bad[0]
        if current.is_self_folded(e):
            raise InternalError(f"self-folded edge {e} is not Delaunay, which the theory rules out")
        current = current.flip(e)
        flips.append(e)

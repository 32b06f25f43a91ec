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
from ..numbers import dot, primitive_integer_vector
from ..numbers.signs import perturbed_sign, sign
from .triangulation import DecoratedTriangulation

__all__ = [
    "edge_form",
    "edge_forms",
    "PerturbedWeight",
    "sign_at",
    "is_delaunay",
    "non_delaunay_edges",
    "flip_to_delaunay",
    "integer_edge_forms",
    "delaunay_with_integer_forms",
]

Form = tuple[Any, ...]
IntForm = tuple[int, ...]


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
    nxt, tail = t._next, t._tail
    coefficients = [t.backend.zero] * t.num_punctures
    for h in (e, ~e):
        # In the triangle (h, nh, ph) the corner opposite nh is at tail(h), the one opposite
        # ph at tail(nh), the one opposite h at tail(ph).
        nh = nxt[h]
        ph = nxt[nh]
        coefficients[tail[h]] += k[nh]
        coefficients[tail[nh]] += k[ph]
        coefficients[tail[ph]] -= k[h]
    return tuple(coefficients)


def edge_forms(t: DecoratedTriangulation) -> tuple[Form, ...]:
    """The edge forms of all edges, in edge order."""
    k = normalised_corners(t)
    return tuple(edge_form(t, e, k) for e in range(t.num_edges))


def integer_edge_forms(t: DecoratedTriangulation) -> tuple[IntForm, ...]:
    """:func:`edge_forms` scaled to primitive integer vectors: positive multiples, so the same
    signs at every weight and the same cone (what the traversals compute with)."""
    return tuple(primitive_integer_vector(f) for f in edge_forms(t))


@dataclass(frozen=True)
class PerturbedWeight:
    """The symbolic weight ``p + t d + t^2 e_1 + ... + t^(n+1) e_n`` for ``t -> 0+``.

    ``p`` must be positive (then ``w(t)`` is a positive weight for small ``t``); ``d`` may be
    omitted.  The sign of a form is that of the first non-zero entry of
    ``(form . p, form . d, form_1, ..., form_n)``
    (:func:`hyperfan.numbers.signs.perturbed_sign`).
    """

    base: tuple[Any, ...]
    direction: tuple[Any, ...] | None = None

    def sign(self, form: Form) -> int:
        return perturbed_sign(form, self.base, self.direction)


Weight = Union[Sequence[Any], PerturbedWeight]


def sign_at(form: Form, weight: Weight) -> int:
    """Sign (-1, 0, 1) of the form at the weight (exact)."""
    if isinstance(weight, PerturbedWeight):
        return perturbed_sign(form, weight.base, weight.direction)
    return sign(dot(form, weight))


def _exact_weight(t: DecoratedTriangulation, weight: Weight) -> Weight:
    """``weight`` in exact numbers (integers stay integers, other entries become ``t``'s own
    numbers; floats are refused), with its length checked."""
    base = weight.base if isinstance(weight, PerturbedWeight) else weight
    if len(base) != t.num_punctures:
        raise InputError(f"the weight has {len(base)} entries but the surface has {t.num_punctures} punctures")
    if not isinstance(weight, PerturbedWeight):
        return _exact_vector(t, base, "weight of puncture")
    p = _exact_vector(t, base, "perturbed weight: base at puncture")
    d = weight.direction
    if d is not None:
        if len(d) != len(p):
            raise InputError(f"the direction of a perturbed weight has {len(d)} entries but the surface has {len(p)} punctures")
        d = _exact_vector(t, d, "perturbed weight: direction at puncture")
    return PerturbedWeight(p, d)


def _exact_vector(t: DecoratedTriangulation, vector: Sequence[Any], what: str) -> tuple[Any, ...]:
    parse = t.backend.parse
    return tuple(x if type(x) is int else parse(x, f"{what} {v}") for v, x in enumerate(vector))


def _check_weight(t: DecoratedTriangulation, weight: Weight) -> Weight:
    """``weight`` made exact (:func:`_exact_weight`), checked to be a positive weight (for
    small t if perturbed)."""
    weight = _exact_weight(t, weight)
    if isinstance(weight, PerturbedWeight):
        p, d = weight.base, weight.direction
        if any(x < 0 for x in p) or not any(p):
            raise InputError("the base point of a perturbed weight must be non-negative and non-zero")
        for v, x in enumerate(p):
            if x == 0 and d is not None and d[v] < 0:
                raise InputError(
                    f"the perturbed weight is negative at puncture {v} for small t (base 0, direction {d[v]}): "
                    "the flip algorithm needs a positive weight"
                )
        return weight
    if any(x <= 0 for x in weight):
        raise InputError("the flip algorithm needs a positive weight (every horocycle length > 0)")
    return weight


def _failing_edges(t: DecoratedTriangulation, weight: Weight) -> list[int]:
    return [e for e, form in enumerate(edge_forms(t)) if sign_at(form, weight) < 0]


def non_delaunay_edges(t: DecoratedTriangulation, weight: Weight) -> list[int]:
    """Edges whose inequality fails at ``weight`` (exact numbers of any backend; no floats)."""
    return _failing_edges(t, _exact_weight(t, weight))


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
    current, flips, _forms = delaunay_with_integer_forms(t, weight, max_flips)
    return current, flips


class _CornersOnDemand(dict):
    """``k(g)`` computed when first asked and remembered while ``g``'s triangle stays: a flip
    of ``e`` changes only the two triangles on ``e`` (angle sums are flip-invariant)."""

    __slots__ = ("t", "sums")

    def __init__(self, t: DecoratedTriangulation):
        super().__init__()
        self.t, self.sums = t, t.angle_sums()

    def __missing__(self, g: int) -> Any:
        k = self[g] = self.t.corner(g) / self.sums[self.t.corner_vertex(g)]
        return k

    def flipped(self, t: DecoratedTriangulation, e: int) -> None:
        """``t`` is the previous triangulation with edge ``e`` flipped."""
        self.t = t
        for h in (e, ~e):
            for g in (h, t.next(h), t.prev(h)):
                self.pop(g, None)


def delaunay_with_integer_forms(
    t: DecoratedTriangulation, weight: Weight, max_flips: int = 100_000, forms: Sequence[IntForm] | None = None
) -> tuple[DecoratedTriangulation, list[int], tuple[IntForm, ...]]:
    """:func:`flip_to_delaunay`, also returning the :func:`integer_edge_forms` of the result
    (``forms``: those of ``t``, if the caller has them).

    After a flip of ``e`` in the square ``a, b, c, d`` only the forms of ``e, a, b, c, d`` change
    (the others see the same two triangles), so only those are recomputed; signs are taken on
    the integer forms (positive multiples of the exact ones).
    """
    weight = _check_weight(t, weight)
    flips: list[int] = []
    current = t
    forms = list(integer_edge_forms(t) if forms is None else forms)
    signs = [sign_at(f, weight) for f in forms]
    corners = _CornersOnDemand(t)
    while True:
        if -1 not in signs:
            return current, flips, tuple(forms)
        bad = signs.index(-1)  # the smallest label first
        if len(flips) >= max_flips:
            raise InternalError(f"the flip algorithm did not terminate within {max_flips} flips")
        if current.is_self_folded(bad):
            raise InternalError(f"self-folded edge {bad} is not Delaunay, which the theory rules out")
        current = current.flip(bad)
        flips.append(bad)
        corners.flipped(current, bad)
        for h in (bad, current.next(bad), current.prev(bad), current.next(~bad), current.prev(~bad)):
            e = current.edge(h)
            forms[e] = primitive_integer_vector(edge_form(current, e, corners))
            signs[e] = sign_at(forms[e], weight)

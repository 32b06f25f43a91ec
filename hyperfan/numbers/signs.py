"""Exact signs: of a number, of a linear form under lexicographic perturbation, and the
zero sets ("tight masks") of forms at points with the facets they give.

Every sign test of hyperfan's traversals is made here, exactly, on integers or exact
rationals of any backend.

**Lexicographic perturbation.**  A point ``p`` is pushed off the walls through it by
``p(t) = p + t d + t^2 e_0 + t^3 e_1 + ... + t^(n+1) e_(n-1)`` for ``t -> 0+`` (``d`` may be
absent).  A linear form ``f`` at ``p(t)`` is the polynomial ``f . p + t f . d + t^2 f_0 +
...``, so its sign for small ``t`` is the sign of the first non-zero number of

    (f . p, f . d, f_0, f_1, ..., f_(n-1)),

and only the zero form is zero there.  The flip algorithm at a perturbed weight
(:mod:`hyperfan.surface.delaunay`), the lower hull at perturbed heights
(:mod:`hyperfan.planar.lower_hull`) and the parent rule of reverse search
(:mod:`hyperfan.secondary.reverse_search`) all take their signs from :func:`perturbed_sign`
(dense forms) or :func:`sparse_perturbed_sign` (forms as sorted ``(index, coefficient)``
pairs), the same rule in two storage formats.

>>> perturbed_sign((1, -1, 0), (2, 2, 5))            # 0 at p; f_0 = 1 decides
1
>>> perturbed_sign((1, -1, 0), (2, 2, 5), (0, 1, 0))  # 0 at p; f . d = -1 decides
-1
>>> sparse_perturbed_sign(((1, -1), (2, 1)), (4, 3, 3))  # f = -e_1 + e_2: 0 at p, f_1 = -1
-1

**Tight masks and facets.**  For valid inequalities ``a . x >= 0`` of a cone with rays
``r_0, r_1, ...`` (every facet among them), the *tight mask* of ``a`` has bit ``i`` set when
``a . r_i = 0`` (:func:`tight_masks`).  The rays on which an inequality is tight form a face, and
the facets are the faces that are inclusion-maximal among the proper ones: among the masks
other than the full one, the maximal ones (:func:`maximal_masks`, :func:`facet_candidates`).
No rank is computed.

>>> masks = tight_masks([(1, 0), (0, 1), (1, 1)], [(1, 0), (0, 1)])
>>> [bin(m) for m in masks]
['0b10', '0b1', '0b0']
>>> facet_candidates(masks, 2)  # the first candidate of each facet, with its mask
[(0, 2), (1, 1)]
"""

from __future__ import annotations

from operator import mul
from typing import Any, Iterable, Sequence

__all__ = [
    "sign",
    "lex_sign",
    "perturbed_sign",
    "sparse_perturbed_sign",
    "tight_masks",
    "maximal_masks",
    "facet_candidates",
]


def sign(value: Any) -> int:
    """-1, 0 or 1: the sign of an exact number of any backend."""
    # not (value > 0) - (value < 0): sympy's comparisons return its own booleans
    return 1 if value > 0 else -1 if value < 0 else 0


def lex_sign(values: Iterable[Any]) -> int:
    """The sign of the first non-zero value (0 if there is none)."""
    for x in values:
        if x:
            return 1 if x > 0 else -1
    return 0


def perturbed_sign(form: Sequence[Any], base: Sequence[Any], direction: Sequence[Any] | None = None) -> int:
    """The sign of ``form . (base + t direction + t^2 e_0 + ...)`` for ``t -> 0+`` (see the
    module docstring); 0 only for the zero form.  ``form`` is dense: one entry per coordinate."""
    # The hot path of the flip algorithm: inlined, one pass unless the base is on the wall.
    value = sum(map(mul, form, base))
    if value:
        return 1 if value > 0 else -1
    if direction is not None:
        value = sum(map(mul, form, direction))
        if value:
            return 1 if value > 0 else -1
    for x in form:
        if x:
            return 1 if x > 0 else -1
    return 0


def sparse_perturbed_sign(
    form: Sequence[tuple[int, Any]], base: Sequence[Any], direction: Sequence[Any] | None = None
) -> int:
    """:func:`perturbed_sign` of a sparse form: ``(index, coefficient)`` pairs sorted by index,
    no zero coefficient (so the lowest index's coefficient is the first non-zero entry)."""
    value = 0
    for i, c in form:
        value += c * base[i]
    if not value and direction is not None:
        for i, c in form:
            value += c * direction[i]
    if not value:
        if not form:
            return 0
        value = form[0][1]
    return 1 if value > 0 else -1


def tight_masks(forms: Sequence[Sequence[Any]], points: Sequence[Sequence[Any]]) -> list[int]:
    """For each form, the bit mask of the points at which it vanishes (bit ``i`` for
    ``points[i]``)."""
    masks = []
    for f in forms:
        mask = 0
        for i, p in enumerate(points):
            if not sum(map(mul, f, p)):
                mask |= 1 << i
        masks.append(mask)
    return masks


def maximal_masks(masks: Iterable[int]) -> list[int]:
    """The inclusion-maximal masks among ``masks``, each once, by decreasing number of bits
    (ties in the order given)."""
    maximal: list[int] = []
    for mask in sorted(dict.fromkeys(masks), key=int.bit_count, reverse=True):
        for m in maximal:
            if mask & m == mask:
                break
        else:
            maximal.append(mask)
    return maximal


def facet_candidates(masks: Sequence[int], num_rays: int) -> list[tuple[int, int]]:
    """The facets of a cone with ``num_rays`` rays from the tight masks of valid inequalities
    among which every facet appears: ``(index of the first inequality with that mask, mask)``
    for each inclusion-maximal mask other than the full one (an inequality tight at every ray
    is an implicit equation), in the order of :func:`maximal_masks`."""
    everything = (1 << num_rays) - 1
    first: dict[int, int] = {}
    for index, mask in enumerate(masks):
        if mask != everything and mask not in first:
            first[mask] = index
    return [(first[mask], mask) for mask in maximal_masks(first)]

"""A small exact double description for cones inside the positive orthant.

Every cone of a surface fan is ``{w >= 0 : f . w >= 0 for f in forms}``.  For such cones this
module is the fast path: the Motzkin double description started from the orthant (whose
extreme rays are the unit vectors), adding one form at a time, in Python integers.  It is
about five times faster than a round trip through pycddlib's GMP arithmetic on the cones of
the 6-punctured sphere (fewer than twenty rays in dimension six), and the test suite checks
it against cdd on random surfaces.

Why it is exact.  The invariant is that ``rays`` is the set of extreme rays (primitive
integer vectors) of the cone ``P`` of the constraints added so far, with ``zero_sets[i]`` the
bitmask of the constraints tight at ``rays[i]``.  Adding ``f``: rays with ``f >= 0`` stay; a
ray with ``f < 0`` goes; the new extreme rays on ``f = 0`` are exactly the combinations
``(f.r) s - (f.s) r`` of *adjacent* pairs ``r`` (``f > 0``) and ``s`` (``f < 0``) (Motzkin et al.,
1953; Fukuda and Prodon, 1996).  ``P`` is pointed (it lies in the orthant), so ``r`` and ``s``
are adjacent iff no third extreme ray is tight on every constraint tight at both, i.e. iff
the smallest face containing both has no other extreme ray (the combinatorial test, exact,
no rank computation); such a face is cut out by at least ``n - 2`` tight constraints, a
cheap necessary condition tested first.  All arithmetic is on integers, divided by their gcd.

What the cones need is :func:`orthant_incidences`: the rays sorted, and per constraint the
rays where it vanishes.  The compiled module :mod:`._motzkin` (C, built with hyperfan when a C
compiler is there) computes it by the same Motzkin steps in the same order on 64-bit integers,
every operation checked for overflow; when a number or the constraint count does not fit it
declines and the Python version here answers, with unbounded integers.  So the result never
depends on which one ran; the tests compare them on random input.  It is about twenty times
faster on the cones of the bipyramids, where this double description was a third of the
traversal.  ``HYPERFAN_PURE_PYTHON=1`` in the environment turns the compiled path off.

Other pointed full-dimensional cones ``{x : a . x >= 0}`` (the secondary cones of planar
point sets, in quotient coordinates) go through the same kernel by a change of coordinates:
:func:`pointed_cone_incidences`.
"""

from __future__ import annotations

import math
import os
from functools import lru_cache
from operator import mul
from types import ModuleType
from typing import Optional, Sequence

from ..errors import InternalError
from ..numbers import primitive_integer_vector
from ..numbers.linalg import independent_rows, products, scaled_inverse

IntVector = tuple[int, ...]

__all__ = ["extreme_rays_in_orthant", "orthant_incidences", "pointed_cone_incidences", "python_orthant_incidences", "orthant_double_description", "add_inequality", "unit_vectors", "COMPILED"]


def _compiled_module() -> Optional[ModuleType]:
    if os.environ.get("HYPERFAN_PURE_PYTHON"):
        return None
    try:
        from . import _motzkin
    except ImportError:  # built without a C compiler: the Python version does everything
        return None
    return _motzkin


@lru_cache(maxsize=None)
def unit_vectors(n: int) -> tuple[IntVector, ...]:
    """The unit vectors of R^n, the extreme rays of the orthant."""
    return tuple(tuple(int(i == j) for j in range(n)) for i in range(n))


_COMPILED = _compiled_module()
COMPILED: bool = _COMPILED is not None
"""Whether the compiled double description is in use."""


def extreme_rays_in_orthant(forms: Sequence[IntVector], ambient_dim: int) -> tuple[IntVector, ...]:
    """Extreme rays (primitive integer vectors, sorted) of ``{w >= 0 : f . w >= 0 for f in forms}``.

    >>> extreme_rays_in_orthant([(1, 1, -1), (-1, 1, 1), (1, -1, 1)], 3)
    ((0, 1, 1), (1, 0, 1), (1, 1, 0))
    >>> extreme_rays_in_orthant([(-1, -1)], 2)
    ()
    """
    return orthant_incidences(forms, ambient_dim)[0]


def orthant_incidences(forms: Sequence[IntVector], ambient_dim: int) -> tuple[tuple[IntVector, ...], list[int]]:
    """The extreme rays of ``{w >= 0 : f . w >= 0 for f in forms}``, sorted, and for every
    constraint (``w_j >= 0`` for ``j < n``, then the forms in order) the bit mask of the rays
    (bit ``i`` for the ``i``-th) at which it vanishes: the zero sets, transposed.  Compiled
    when :data:`COMPILED` and the numbers fit, else :func:`python_orthant_incidences`.

    >>> orthant_incidences([(1, -1)], 2)
    (((1, 0), (1, 1)), [0, 1, 2])
    """
    if _COMPILED is not None:
        answer = _COMPILED.orthant_incidences(forms, ambient_dim)
        if answer is not None:
            return answer
    return python_orthant_incidences(forms, ambient_dim)


def pointed_cone_incidences(rows: Sequence[IntVector], dim: int) -> tuple[list[IntVector], list[int]]:
    """The extreme rays (primitive integer vectors) of the pointed full-dimensional cone
    ``{x in R^dim : row . x >= 0 for every row}`` and, for every row, the bit mask of the rays
    (bit ``i`` for the ``i``-th) at which it vanishes.

    The orthant's double description after a change of coordinates: with ``B`` the first
    ``dim`` linearly independent rows, ``y = B x`` maps the cone onto ``{y >= 0 : (row B^-1) .
    y >= 0 for the other rows}``, whose rays ``y`` give the rays ``x = B^-1 y`` (both scaled by
    positive integers, so the signs and zero sets are the same).  :class:`InternalError` if
    the rows do not have full rank (the cone is not pointed and full-dimensional).

    >>> rays, masks = pointed_cone_incidences([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, -1)], 3)
    >>> sorted(rays)
    [(0, 1, 0), (0, 1, 1), (1, 0, 0), (1, 0, 1)]
    >>> [m.bit_count() for m in masks]  # rays on each row's hyperplane
    [2, 2, 2, 2]
    """
    basis = independent_rows(rows)
    if len(basis) < dim:
        raise InternalError("double description: the inequalities do not define a pointed full-dimensional cone")
    inverse = scaled_inverse([rows[j] for j in basis])  # a positive multiple of B^-1
    chosen = set(basis)
    others = [i for i in range(len(rows)) if i not in chosen]
    columns = [tuple(column) for column in zip(*inverse)]
    forms = [primitive_integer_vector(f) for f in products([rows[i] for i in others], columns)]
    y_rays, masks = orthant_incidences(forms, dim)
    rays = [primitive_integer_vector(x) for x in products(y_rays, inverse)]
    row_masks = [0] * len(rows)
    for position, row in enumerate((*basis, *others)):
        row_masks[row] = masks[position]
    return rays, row_masks


def python_orthant_incidences(forms: Sequence[IntVector], ambient_dim: int) -> tuple[tuple[IntVector, ...], list[int]]:
    """:func:`orthant_incidences` in Python's unbounded integers (what the compiled version
    computes when its numbers fit, and the answer when they do not)."""
    rays, zero_sets = orthant_double_description(forms, ambient_dim)
    order = sorted(range(len(rays)), key=rays.__getitem__)
    masks = [0] * (ambient_dim + len(forms))
    for new, old in enumerate(order):
        zero = zero_sets[old]
        while zero:
            low = zero & -zero
            masks[low.bit_length() - 1] |= 1 << new
            zero ^= low
    return tuple(rays[i] for i in order), masks


def orthant_double_description(forms: Sequence[IntVector], ambient_dim: int) -> tuple[list[IntVector], list[int]]:
    """The extreme rays of ``{w >= 0 : f . w >= 0 for f in forms}`` with their zero sets:
    bit ``j < n`` of ``zero_sets[i]`` says ``w_j = 0`` at ``rays[i]``, bit ``n + k`` that
    ``forms[k]`` vanishes there.  The reference version, in Python's unbounded integers.

    >>> orthant_double_description([(1, -1)], 2)  # (1, 0) has w_1 = 0; (1, 1) is on the form
    ([(1, 0), (1, 1)], [2, 4])
    """
    n = ambient_dim
    rays: list[IntVector] = list(unit_vectors(n))
    everything = (1 << n) - 1
    zero_sets = [everything ^ (1 << i) for i in range(n)]
    for k, form in enumerate(forms):
        rays, zero_sets = add_inequality(rays, zero_sets, form, 1 << (n + k), n)
    return rays, zero_sets


def add_inequality(
    rays: list[IntVector], zero_sets: list[int], form: Sequence[int], bit: int, dim: int
) -> tuple[list[IntVector], list[int]]:
    """One Motzkin step: the extreme rays and zero sets of the cone cut by ``form . x >= 0``,
    from those of a pointed cone in R^dim; ``bit`` marks ``form`` in the zero sets."""
    values = [sum(map(mul, form, r)) for r in rays]
    negative = [i for i, v in enumerate(values) if v < 0]
    if not negative:
        return rays, [z | bit if values[i] == 0 else z for i, z in enumerate(zero_sets)]
    positive = [i for i, v in enumerate(values) if v > 0]
    new_rays, new_zero_sets = [], []
    for i, v in enumerate(values):
        if v >= 0:
            new_rays.append(rays[i])
            new_zero_sets.append(zero_sets[i] | bit if v == 0 else zero_sets[i])
    for i in positive:
        zi, vi, ri = zero_sets[i], values[i], rays[i]
        for j in negative:
            common = zi & zero_sets[j]
            # a 2-face is cut out by at least dim - 2 tight constraints: a cheap necessary test
            if common.bit_count() < dim - 2:
                continue
            on_face = 0  # rays tight wherever both are; i and j themselves count
            for z in zero_sets:
                if z & common == common:
                    on_face += 1
                    if on_face > 2:
                        break
            if on_face > 2:
                continue  # not adjacent: a third ray lies on their smallest common face
            vj, rj = values[j], rays[j]
            combined = [vi * b - vj * a for a, b in zip(ri, rj)]
            g = math.gcd(*combined)
            new_rays.append(tuple(x // g for x in combined) if g > 1 else tuple(combined))
            new_zero_sets.append(common | bit)
    return new_rays, new_zero_sets

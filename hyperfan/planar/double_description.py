"""A small exact double description for pointed full-dimensional cones, in Python integers.

The secondary cones of a planar configuration are small (``n - 3`` dimensions, a few dozen
inequalities, most of them redundant) and there are thousands of them.  For such cones
the fixed cost of a GMP double description (about a millisecond in pycddlib) dominates,
so this module does the same computation in Python integers, keeping for every ray the
set of inequalities tight on it as a bit mask:

1. choose ``d`` linearly independent inequalities; their cone is simplicial, its rays are
   the kernels of ``d - 1`` of them;
2. add the other inequalities one by one with the Motzkin step of
   :func:`hyperfan.polyhedra.double_description.add_inequality`: rays on the wrong side go,
   each pair of adjacent rays on opposite sides gives a new ray on the hyperplane.
   Adjacency is the combinatorial test: no third ray is tight on every inequality that
   both are tight on (Fukuda and Prodon, Proposition 7).

All vectors stay primitive integer vectors; nothing is approximated.  The result is
checked against pycddlib in the tests.  :class:`~hyperfan.errors.InternalError` if the
cone is not full-dimensional and pointed (the inequalities do not have full rank).

>>> rays, tight = pointed_cone_rays([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, -1)], 3)
>>> sorted(rays)
[(0, 1, 0), (0, 1, 1), (1, 0, 0), (1, 0, 1)]
>>> [bin(m).count("1") for m in tight]  # inequalities tight on each ray
[2, 2, 2, 2]
"""

from __future__ import annotations

import math
from typing import Sequence

from ..errors import InternalError
from ..polyhedra.double_description import add_inequality

__all__ = ["pointed_cone_rays"]

IntVector = tuple[int, ...]


def _primitive(vector: list[int]) -> IntVector:
    g = math.gcd(*vector)
    return tuple(x // g for x in vector) if g > 1 else tuple(vector)


def _independent_rows(rows: Sequence[IntVector], dim: int) -> list[int]:
    """Indices of ``dim`` linearly independent rows, greedily in order (fraction-free
    elimination); fewer if the rows do not have full rank."""
    chosen: list[int] = []
    reduced: list[tuple[int, list[int]]] = []  # (pivot column, row) in echelon form
    for index, row in enumerate(rows):
        v = list(row)
        for pivot, r in reduced:
            if v[pivot]:
                a, b = r[pivot], v[pivot]
                v = [a * x - b * y for x, y in zip(v, r)]
        column = next((k for k, x in enumerate(v) if x), None)
        if column is None:
            continue
        g = math.gcd(*v)
        reduced.append((column, [x // g for x in v]))
        chosen.append(index)
        if len(chosen) == dim:
            break
    return chosen


def _simplicial_rays(matrix: Sequence[IntVector]) -> list[IntVector]:
    """For an invertible integer matrix ``B``, the primitive columns of ``B^-1``: ray ``j`` is
    positive on row ``j`` and vanishes on the others (Gauss-Jordan in integers)."""
    d = len(matrix)
    work = [list(row) + [int(i == j) for j in range(d)] for i, row in enumerate(matrix)]
    for col in range(d):
        pivot = next(r for r in range(col, d) if work[r][col])
        work[col], work[pivot] = work[pivot], work[col]
        p_row = work[col]
        a = p_row[col]
        for r in range(d):
            if r != col and work[r][col]:
                b = work[r][col]
                row = [a * x - b * y for x, y in zip(work[r], p_row)]
                g = math.gcd(*row)
                work[r] = [x // g for x in row] if g > 1 else row
    # row i now reads c_i e_i | c_i (B^-1)_i, so (B^-1)_ij = work[i][d + j] / c_i
    scale = [work[i][i] for i in range(d)]
    common = math.lcm(*(abs(c) for c in scale))
    factors = [common // c for c in scale]
    return [_primitive([work[i][d + j] * factors[i] for i in range(d)]) for j in range(d)]


def pointed_cone_rays(rows: Sequence[IntVector], dim: int) -> tuple[list[IntVector], list[int]]:
    """Extreme rays of ``{x in R^dim : row . x >= 0 for every row}`` (primitive integer
    vectors) and, for each ray, the bit mask of the rows (by index) that vanish on it."""
    basis = _independent_rows(rows, dim)
    if len(basis) < dim:
        raise InternalError("double description: the inequalities do not define a pointed full-dimensional cone")
    rays = _simplicial_rays([rows[j] for j in basis])
    masks = []  # tight masks over the rows added so far (only the basis rows at first)
    for ray in rays:
        mask = 0
        for j in basis:
            if not sum(a * b for a, b in zip(rows[j], ray)):
                mask |= 1 << j
        masks.append(mask)
    for index, row in enumerate(rows):
        if index not in basis:
            rays, masks = add_inequality(rays, masks, row, 1 << index, dim)
    return rays, masks

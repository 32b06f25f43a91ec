"""Regular triangulations and subdivisions from heights: the lower hull, exactly.

Heights ``h`` lift point ``i`` to ``(x_i, y_i, h_i)``; the lower faces of the lifted points
project to the *regular subdivision* of ``h``.  Every orientation test of the lower hull is
the sign of a lifting form (``triangulation.lifting_form``), which is *linear* in the
heights.  That makes symbolic perturbation cheap and exact: at the heights

    h(t) = base + t * direction + t^2 e_0 + t^3 e_1 + ... + t^(n+1) e_(n-1),   t -> 0+,

the sign of a form ``F`` is the sign of the first non-zero number in
``(F . base, F . direction, F_0, F_1, ...)``
(:func:`hyperfan.numbers.signs.sparse_perturbed_sign`).  A form is never identically zero there, so
the lifted points are in general position: the lower hull is a triangulation, and for
small ``t`` it is the regular triangulation of every ``h(t)``.  It refines the regular
subdivision of ``base`` (and, if ``base`` lies on a wall and ``direction`` points off it,
it is the triangulation on the side ``direction`` points to).

The hull is built by gift wrapping: the boundary of the lower hull is the lower chain of
the points on each edge of the convex hull; from each known edge the triangle on its open
side is the candidate point below the planes of all other candidates.  Cost: ``O(n)``
sign tests per triangle, ``O(n^2)`` per triangulation.

>>> from hyperfan.planar.points import PointConfiguration
>>> A = PointConfiguration([(0, 0), (2, 0), (0, 2), (2, 2), (1, 1)])
>>> regular_triangulation(A, [0, 0, 0, 0, -1]).triangles
((0, 1, 4), (0, 2, 4), (1, 3, 4), (2, 3, 4))
>>> regular_triangulation(A, [0, 0, 0, 0, 1]).triangles
Traceback (most recent call last):
...
hyperfan.errors.InputError: the heights are not generic: the regular subdivision has a cell with 4 points, (0, 1, 2, 3)
>>> regular_subdivision(A, [0, 0, 0, 0, 1])
((0, 1, 2, 3),)
>>> lower_hull_triangulation(A, PerturbedHeights((0, 0, 0, 0, 1))).triangles
((0, 1, 2), (1, 2, 3))
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

from ..errors import InputError, InternalError
from ..numbers import to_fraction
from ..numbers.signs import sparse_perturbed_sign
from .points import PointConfiguration
from .triangulation import SparseForm, Triangulation, lifting_form

__all__ = [
    "PerturbedHeights",
    "lower_hull_triangulation",
    "regular_triangulation",
    "regular_subdivision",
    "integer_heights",
]


def integer_heights(config: PointConfiguration, heights: Sequence[Any]) -> tuple[int, ...]:
    """Exact rational heights scaled by a positive integer to integers (the lower hull does
    not change)."""
    if isinstance(heights, (str, bytes)) or len(heights) != config.num_points:
        raise InputError(f"expected {config.num_points} heights, one per point")
    fractions = [to_fraction(config.backend.parse(h, what=f"height {i}")) for i, h in enumerate(heights)]
    lcm = math.lcm(*(f.denominator for f in fractions))
    return tuple(int(f * lcm) for f in fractions)


@dataclass(frozen=True)
class PerturbedHeights:
    """``base + t direction + t^2 e_0 + t^3 e_1 + ...`` for ``t -> 0+`` (integer vectors)."""

    base: tuple[int, ...]
    direction: tuple[int, ...] | None = None

    def sign(self, form: SparseForm) -> int:
        """The sign of ``form`` (sorted by index, no zero coefficients) at these heights;
        never 0 (:func:`~hyperfan.numbers.signs.sparse_perturbed_sign`)."""
        return sparse_perturbed_sign(form, self.base, self.direction)


def _lower_chain(config: PointConfiguration, chain: Sequence[int], heights: PerturbedHeights) -> list[int]:
    """The points of a collinear chain that are vertices of its lifted lower hull."""
    (xs, ys) = config.coordinates[chain[0]]
    (xe, ye) = config.coordinates[chain[-1]]
    dx, dy = xe - xs, ye - ys
    along = {i: (config.coordinates[i][0] - xs) * dx + (config.coordinates[i][1] - ys) * dy for i in chain}
    stack: list[int] = []
    for c in chain:
        while len(stack) >= 2:
            a, b = stack[-2], stack[-1]
            # b on or above the segment of a and c: (s_c - s_a) h_b - (s_c - s_b) h_a - (s_b - s_a) h_c >= 0
            entries = sorted(((b, along[c] - along[a]), (a, along[b] - along[c]), (c, along[a] - along[b])))
            if heights.sign(tuple(entries)) > 0:
                stack.pop()
            else:
                break
        stack.append(c)
    return stack


def lower_hull_triangulation(config: PointConfiguration, heights: PerturbedHeights) -> Triangulation:
    """The regular triangulation at the perturbed heights (see the module docstring)."""
    n = config.num_points
    if len(heights.base) != n or (heights.direction is not None and len(heights.direction) != n):
        raise InputError(f"expected {n} heights, one per point")
    table = config.orientations
    base, direction = heights.base, heights.direction

    def below(a: int, b: int, c: int, q: int) -> bool:
        # q strictly below the plane of the lifted triangle a b c (counter-clockwise)
        o_abc, o_qbc, o_aqc, o_abq = table[a][b][c], table[q][b][c], table[a][q][c], table[a][b][q]
        value = o_abc * base[q] - o_qbc * base[a] - o_aqc * base[b] - o_abq * base[c]
        if value:
            return value < 0
        form = tuple(e for e in sorted(((q, o_abc), (a, -o_qbc), (b, -o_aqc), (c, -o_abq))) if e[1])
        return sparse_perturbed_sign(form, base, direction) < 0

    boundary: list[tuple[int, int]] = []
    for chain in config.hull_chains:
        kept = _lower_chain(config, chain, heights) if len(chain) > 2 else list(chain)
        boundary.extend(zip(kept, kept[1:]))
    outside = {(b, a) for a, b in boundary}  # directed edges with the outside on their left
    done: set[tuple[int, int]] = set()
    triangles: list[tuple[int, int, int]] = []
    todo = list(boundary)
    while todo:
        a, b = todo.pop()
        if (a, b) in done:
            continue
        row = table[a][b]
        best = -1
        for q in range(n):
            if row[q] <= 0:
                continue
            if best < 0 or below(a, b, best, q):
                best = q
        if best < 0:
            raise InternalError(f"lower hull: no triangle on the inner side of edge {a}-{b}")
        c = best
        triangles.append((a, b, c))
        for edge in ((a, b), (b, c), (c, a)):
            if edge in done:
                raise InternalError(f"lower hull: edge {edge[0]}-{edge[1]} found twice")
            done.add(edge)
        for edge in ((c, b), (a, c)):
            if edge not in done and edge not in outside:
                todo.append(edge)
    area = sum(config.orientation(*t) for t in triangles)
    if area != config.hull_area2:
        raise InternalError("lower hull: the triangles found do not cover the convex hull")
    return Triangulation(config, triangles, check=False)


def _subdivision_cells(config: PointConfiguration, heights: tuple[int, ...]) -> tuple[tuple[int, ...], ...]:
    t = lower_hull_triangulation(config, PerturbedHeights(heights))
    index = {tri: k for k, tri in enumerate(t.oriented)}
    parent = list(range(len(index)))

    def find(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    def value(form: SparseForm) -> int:
        return sum(c * heights[i] for i, c in form)

    by_edge: dict[tuple[int, int], list[int]] = {}
    for k, tri in enumerate(t.oriented):
        for u, v in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            by_edge.setdefault((min(u, v), max(u, v)), []).append(k)
    for wall in t.walls():
        if wall.kind == "edge" and value(wall.form) == 0:
            first, second = by_edge[wall.where]
            parent[find(first)] = find(second)
    cells: dict[int, set[int]] = {}
    for k, tri in enumerate(t.oriented):
        cells.setdefault(find(k), set()).update(tri)
    for l in t.unused_points:
        for k, tri in enumerate(t.oriented):
            if config.in_triangle(l, tri) and value(lifting_form(config, tri, l)) == 0:
                cells[find(k)].add(l)
    return tuple(sorted(tuple(sorted(c)) for c in cells.values()))


def regular_subdivision(config: PointConfiguration, heights: Sequence[Any]) -> tuple[tuple[int, ...], ...]:
    """The regular subdivision of exact ``heights``: each cell as the sorted indices of all
    points on its lower face (vertices and points on its edges or inside), cells sorted."""
    return _subdivision_cells(config, integer_heights(config, heights))


def regular_triangulation(config: PointConfiguration, heights: Sequence[Any]) -> Triangulation:
    """The regular triangulation of generic exact ``heights``; :class:`InputError` if the
    regular subdivision has a cell that is not a triangle (use :func:`regular_subdivision`,
    or :func:`lower_hull_triangulation` for the lexicographic refinement)."""
    cells = regular_subdivision(config, heights)
    for cell in cells:
        if len(cell) != 3:
            raise InputError(f"the heights are not generic: the regular subdivision has a cell with {len(cell)} points, {cell}")
    return Triangulation(config, cells, check=False)

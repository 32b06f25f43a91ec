"""Independent computations for the tests: edge forms straight from the thesis' formulas,
and the cone of three punctures by exact polygon clipping (no cdd)."""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Sequence

from hyperfan.numbers import to_fraction
from hyperfan.surface.triangulation import DecoratedTriangulation


def forms_from_thesis(t: DecoratedTriangulation) -> list[tuple[Fraction, ...]]:
    """Inequality (6) in w-coordinates, from the faces alone.

    In face ``(h, b, c)`` the corner opposite ``h`` is ``l(h) / (l(b) l(c))`` (formula (1)) and
    sits at the tail of ``c``.  A corner at ``v`` contributes ``corner / S_v * w_v`` with ``S_v``
    the angle sum at ``v``.  Edge ``e`` is Delaunay iff the four corners next to it outweigh
    the two opposite it.
    """
    length = {h: to_fraction(t.length(h)) for h in t.half_edges}
    where: dict[int, tuple[int, int]] = {}  # half-edge -> (face index, position)
    for index, face in enumerate(t.faces):
        for i, h in enumerate(face):
            where[h] = (index, i)

    def rotate(h: int) -> tuple[int, int]:
        face = t.faces[where[h][0]]
        i = where[h][1]
        return face[(i + 1) % 3], face[(i + 2) % 3]

    corner, vertex = {}, {}
    for h in t.half_edges:
        b, c = rotate(h)
        corner[h] = length[h] / (length[b] * length[c])
        vertex[h] = t.tail(c)
    sums = [Fraction(0)] * t.num_punctures
    for h in t.half_edges:
        sums[vertex[h]] += corner[h]
    forms = []
    for e in range(t.num_edges):
        coefficients = [Fraction(0)] * t.num_punctures
        for h in (e, ~e):
            b, c = rotate(h)
            for g in (b, c):  # corners opposite b and c are the ones touching edge e
                coefficients[vertex[g]] += corner[g] / sums[vertex[g]]
            coefficients[vertex[h]] -= corner[h] / sums[vertex[h]]
        forms.append(tuple(coefficients))
    return forms


def simplex_slice(forms: Sequence[Sequence[Any]]) -> list[tuple[Fraction, Fraction, Fraction]]:
    """Vertices of ``{w >= 0 : sum w = 1, f . w >= 0 for every form}`` in R^3, exactly, by
    clipping the standard triangle with one half-plane after the other."""
    polygon = [(Fraction(1), Fraction(0), Fraction(0)), (Fraction(0), Fraction(1), Fraction(0)), (Fraction(0), Fraction(0), Fraction(1))]
    for form in forms:
        f = [to_fraction(x) for x in form]
        value = [sum(a * p for a, p in zip(f, point)) for point in polygon]
        clipped = []
        for i, point in enumerate(polygon):
            j = (i + 1) % len(polygon)
            if value[i] >= 0:
                clipped.append(point)
            if value[i] * value[j] < 0:
                s = value[i] / (value[i] - value[j])
                clipped.append(tuple(p + s * (q - p) for p, q in zip(point, polygon[j])))
        polygon = list(dict.fromkeys(clipped))
        if not polygon:
            break
    return polygon


def cone_of_three_punctures(forms: Sequence[Sequence[Any]]) -> tuple[int, tuple[tuple[int, ...], ...]]:
    """(dimension, primitive integer rays sorted) of ``{w >= 0 : f . w >= 0}`` in R^3."""
    points = simplex_slice(forms)
    if not points:
        return 0, ()
    differences = [tuple(p - q for p, q in zip(point, points[0])) for point in points[1:]]
    return _rank(differences) + 1, tuple(sorted(_primitive(p) for p in points))


def _primitive(point: Sequence[Fraction]) -> tuple[int, ...]:
    lcm = math.lcm(*(x.denominator for x in point))
    ints = [int(x * lcm) for x in point]
    g = math.gcd(*ints)
    return tuple(i // g for i in ints)


def _rank(rows: list[tuple[Fraction, ...]]) -> int:
    rows = [list(r) for r in rows]
    rank, column = 0, 0
    while rows and column < len(rows[0]):
        pivot = next((r for r in rows[rank:] if r[column] != 0), None)
        if pivot is None:
            column += 1
            continue
        rows.remove(pivot)
        rows.insert(rank, pivot)
        for r in rows[rank + 1 :]:
            factor = r[column] / pivot[column]
            for k in range(column, len(r)):
                r[k] -= factor * pivot[k]
        rank, column = rank + 1, column + 1
        if rank == len(rows):
            break
    return rank

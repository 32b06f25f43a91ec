"""Triangulations of a planar point configuration, their GKZ vectors and lifting forms.

A triangulation is a set of triangles (triples of point indices) that covers the convex
hull and meets edge to edge; it need not use every point (a *fine* triangulation does).
It is stored canonically, each triangle sorted and the triangles sorted, so ``==`` means
the same triangulation.

The inequalities of its secondary cone are *lifting forms*: for a triangle ``i j k``
(counter-clockwise) and a point ``l``,

    F(h) = O(i,j,k) h_l - O(l,j,k) h_i - O(i,l,k) h_j - O(i,j,l) h_k,

with ``O`` twice the signed area, is ``>= 0`` iff the lifted point ``(l, h_l)`` lies on or
above the plane through the lifted triangle (``O(l,j,k) / O(i,j,k)`` ... are ``l``'s
barycentric coordinates).  The cone of ``T`` is given by one form per interior edge (the
fourth point against the triangle on the other side: local convexity) and one per unused
point (against a triangle containing it).  Every form vanishes on affine heights.

>>> from hyperfan.planar.points import PointConfiguration
>>> A = PointConfiguration([(0, 0), (1, 0), (0, 1), (1, 1)])
>>> T = Triangulation(A, [(0, 1, 3), (0, 2, 3)])
>>> T.is_fine, T.gkz_vector()
(True, (2, 1, 1, 2))
>>> [w.form for w in T.walls()]
[((0, -1), (1, 1), (2, 1), (3, -1))]
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable, Sequence

from ..cached import cached_property
from ..errors import InputError
from .points import PointConfiguration

__all__ = ["Triangulation", "Wall", "lifting_form", "sparse_to_dense"]

SparseForm = tuple[tuple[int, int], ...]  # ((point index, coefficient), ...) sorted by index


def lifting_form(config: PointConfiguration, triangle: Sequence[int], point: int) -> SparseForm:
    """The primitive form that is ``>= 0`` iff ``point`` lifts on or above the plane of the
    lifted ``triangle`` (given counter-clockwise)."""
    i, j, k = triangle
    l = point
    o = config.orientation
    entries = {l: o(i, j, k), i: -o(l, j, k), j: -o(i, l, k), k: -o(i, j, l)}
    g = math.gcd(*entries.values())
    return tuple((index, c // g) for index, c in sorted(entries.items()) if c)


def sparse_to_dense(form: SparseForm, length: int) -> tuple[int, ...]:
    dense = [0] * length
    for index, c in form:
        dense[index] = c
    return tuple(dense)


@dataclass(frozen=True)
class Wall:
    """One inequality of a triangulation's cone: ``form`` (sparse, primitive) is ``>= 0`` on
    the cone; ``kind`` is ``"edge"`` (local convexity across the interior edge ``where``) or
    ``"point"`` (the unused point ``where[0]`` lies above); ``circuit`` the points the form
    involves."""

    form: SparseForm
    kind: str
    where: tuple[int, ...]

    @property
    def circuit(self) -> tuple[int, ...]:
        return tuple(index for index, _ in self.form)


class Triangulation:
    """A triangulation of ``config``; ``check=True`` verifies that it is one."""

    def __init__(self, config: PointConfiguration, triangles: Iterable[Sequence[int]], check: bool = True):
        self.config = config
        self.triangles: tuple[tuple[int, int, int], ...] = tuple(sorted(tuple(sorted(t)) for t in triangles))  # type: ignore[misc]
        if check:
            self._check()

    # -- validation -------------------------------------------------------------------------

    def _check(self) -> None:
        config, n = self.config, self.config.num_points
        for t in self.triangles:
            if len(t) != 3 or len(set(t)) != 3:
                raise InputError(f"triangle {list(t)} does not have three distinct points")
            for i in t:
                if not isinstance(i, int) or not 0 <= i < n:
                    raise InputError(f"triangle {list(t)}: {i!r} is not a point index (0 .. {n - 1})")
            if config.orientation(*t) == 0:
                raise InputError(f"triangle {list(t)} is degenerate (its points are on one line)")
        if len(set(self.triangles)) != len(self.triangles):
            raise InputError("a triangle is listed twice")
        area = sum(abs(config.orientation(*t)) for t in self.triangles)
        if area != config.hull_area2:
            raise InputError("the triangles do not cover the convex hull exactly once (their areas do not add up)")
        on_hull_line = {}
        for chain in config.hull_chains:
            for index in chain:
                on_hull_line.setdefault(index, set()).add(chain)
        for edge, sides in self.edge_sides.items():
            a, b = edge
            if len(sides) == 1:
                if not on_hull_line.get(a, set()) & on_hull_line.get(b, set()):
                    raise InputError(f"edge {a}-{b} has a triangle on one side only but is not on the boundary")
            elif len(sides) != 2 or (config.orientation(a, b, sides[0]) > 0) == (config.orientation(a, b, sides[1]) > 0):
                raise InputError(f"edge {a}-{b}: its triangles overlap")

    # -- combinatorics ------------------------------------------------------------------------

    @cached_property
    def oriented(self) -> tuple[tuple[int, int, int], ...]:
        """The triangles counter-clockwise, in the order of :attr:`triangles`."""
        o = self.config.orientation
        return tuple((a, b, c) if o(a, b, c) > 0 else (a, c, b) for a, b, c in self.triangles)

    @cached_property
    def edge_sides(self) -> dict[tuple[int, int], list[int]]:
        """Each edge ``(a, b)``, ``a < b``, with the third points of its triangles."""
        sides: dict[tuple[int, int], list[int]] = {}
        for a, b, c in self.triangles:
            for u, v, w in ((a, b, c), (a, c, b), (b, c, a)):
                sides.setdefault((u, v), []).append(w)
        return sides

    @property
    def interior_edges(self) -> tuple[tuple[int, int], ...]:
        return tuple(e for e, s in self.edge_sides.items() if len(s) == 2)

    @cached_property
    def used_points(self) -> frozenset[int]:
        return frozenset(i for t in self.triangles for i in t)

    @property
    def unused_points(self) -> tuple[int, ...]:
        return tuple(i for i in range(self.config.num_points) if i not in self.used_points)

    @property
    def is_fine(self) -> bool:
        """Whether every point is a vertex of some triangle."""
        return len(self.used_points) == self.config.num_points

    def containing_triangle(self, point: int) -> tuple[int, int, int]:
        """A triangle (counter-clockwise) that contains ``point`` (closed)."""
        for t in self.oriented:
            if self.config.in_triangle(point, t):
                return t
        raise InputError(f"point {point} lies in no triangle")

    # -- the cone's inequalities and the GKZ vector ---------------------------------------------

    def walls(self) -> list[Wall]:
        """The inequalities of the secondary cone (see the module docstring), edges first."""
        o = self.config.orientation
        result = []
        for (a, b), sides in self.edge_sides.items():
            if len(sides) != 2:
                continue
            c, d = sides if o(a, b, sides[0]) > 0 else sides[::-1]
            result.append(Wall(lifting_form(self.config, (a, b, c), d), "edge", (a, b)))
        for l in self.unused_points:
            result.append(Wall(lifting_form(self.config, self.containing_triangle(l), l), "point", (l,)))
        return result

    def gkz_vector(self) -> tuple[Any, ...]:
        """Coordinate ``i``: the total normalised volume (twice the area, in the input
        coordinates) of the triangles having point ``i`` as a vertex.  Python integers for
        integer points, rationals of the configuration's backend otherwise."""
        scaled = self.scaled_gkz_vector()
        s2 = self.config.scale**2
        if s2 == 1:
            return scaled
        return tuple(self.config.backend.rational(x, s2) for x in scaled)

    def scaled_gkz_vector(self) -> tuple[int, ...]:
        """The GKZ vector in the integer coordinates (``scale**2`` times :meth:`gkz_vector`)."""
        vector = [0] * self.config.num_points
        for t in self.triangles:
            volume = abs(self.config.orientation(*t))
            for i in t:
                vector[i] += volume
        return tuple(vector)

    # -- identity -------------------------------------------------------------------------------

    def to_data(self) -> list[list[int]]:
        return [list(t) for t in self.triangles]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Triangulation) and self.triangles == other.triangles and self.config == other.config

    def __hash__(self) -> int:
        return hash(self.triangles)

    def __repr__(self) -> str:
        return f"Triangulation({self.config!r}, {[list(t) for t in self.triangles]})"

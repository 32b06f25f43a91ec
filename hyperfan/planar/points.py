"""Point configurations in the plane: exact coordinates, orientations, the convex hull.

A :class:`PointConfiguration` keeps the points exactly as given (rational coordinates of
the number layer) and, for all computations, the same points scaled by the least common
denominator ``scale`` to integers.  Triangulations, regularity and the secondary fan do
not change under that scaling; volumes are divided by ``scale**2`` again where they are
reported.  Collinear points (on the boundary or inside) are normal input; repeated points
and configurations on one line are refused.

>>> A = PointConfiguration([(0, 0), (2, 0), (1, 0), (0, 1)])
>>> A.num_points, A.hull_vertices
(4, (0, 1, 3))
>>> A.hull_chains
((0, 2, 1), (1, 3), (3, 0))
>>> A.orientation(0, 1, 3)          # twice the signed area, in the scaled coordinates
2
>>> PointConfiguration([(0, 0), (1, 1), (2, 2)])
Traceback (most recent call last):
...
hyperfan.errors.PointConfigurationError: all 3 points lie on one line; a planar configuration needs three points not on a line
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Iterable, Sequence

from ..cached import cached_property
from ..errors import PointConfigurationError
from ..numbers import format_rational, get_backend, to_fraction
from ..numbers.linalg import canonical_basis

__all__ = ["PointConfiguration"]

IntVector = tuple[int, ...]


class PointConfiguration:
    """Distinct points in the plane with rational coordinates, indexed ``0 .. num_points-1``."""

    def __init__(self, points: Iterable[Sequence[Any]], backend: Any = None):
        self.backend = get_backend(backend)
        parsed = []
        for index, point in enumerate(points):
            if isinstance(point, (str, bytes)) or not isinstance(point, Sequence) or len(point) != 2:
                raise PointConfigurationError(f"point {index}: {point!r} is not a pair of coordinates (x, y)")
            parsed.append(tuple(self.backend.parse(c, what=f"point {index}, coordinate {'xy'[k]}") for k, c in enumerate(point)))
        self.points: tuple[tuple[Any, Any], ...] = tuple(parsed)  # type: ignore[assignment]
        fractions = [tuple(to_fraction(c) for c in p) for p in parsed]
        self.scale: int = math.lcm(*(c.denominator for p in fractions for c in p)) if fractions else 1
        self.coordinates: tuple[tuple[int, int], ...] = tuple(
            (int(x * self.scale), int(y * self.scale)) for x, y in fractions
        )
        self._check()

    def _check(self) -> None:
        n = self.num_points
        if n < 3:
            raise PointConfigurationError(f"{n} point{'s' if n != 1 else ''}: a planar configuration needs at least 3 points")
        seen: dict[tuple[int, int], int] = {}
        for index, p in enumerate(self.coordinates):
            if p in seen:
                raise PointConfigurationError(
                    f"points {seen[p]} and {index} are the same point ({self.format_point(index)})"
                )
            seen[p] = index
        if self.affine_basis is None:
            raise PointConfigurationError(
                f"all {n} points lie on one line; a planar configuration needs three points not on a line"
            )

    # -- basic data -----------------------------------------------------------------------

    @property
    def num_points(self) -> int:
        return len(self.coordinates)

    def format_point(self, index: int) -> str:
        return " ".join(format_rational(c) for c in self.points[index])

    def orientation(self, i: int, j: int, k: int) -> int:
        """Twice the signed area of the triangle ``i j k`` in the integer coordinates
        (positive: counter-clockwise)."""
        (xi, yi), (xj, yj), (xk, yk) = self.coordinates[i], self.coordinates[j], self.coordinates[k]
        return (xj - xi) * (yk - yi) - (xk - xi) * (yj - yi)

    def normalised_volume(self, triangle: Sequence[int]) -> Fraction:
        """The normalised volume (twice the area) of a triangle, in the input coordinates."""
        return Fraction(abs(self.orientation(*triangle)), self.scale * self.scale)

    @cached_property
    def affine_basis(self) -> tuple[int, int, int] | None:
        """Three affinely independent points: the first two points and the first one off their
        line (``None`` if there is none).  The secondary fan's quotient coordinates are the
        heights of the other points once these three are lifted to height 0."""
        for k in range(2, self.num_points):
            if self.orientation(0, 1, k) != 0:
                return (0, 1, k)
        return None

    @cached_property
    def free_indices(self) -> tuple[int, ...]:
        """The points not in :attr:`affine_basis`, in order (the quotient coordinates)."""
        basis = set(self.affine_basis or ())
        return tuple(i for i in range(self.num_points) if i not in basis)

    @cached_property
    def free_position(self) -> tuple[int, ...]:
        """For each point its position in :attr:`free_indices`, or -1 for a basis point."""
        position = [-1] * self.num_points
        for k, i in enumerate(self.free_indices):
            position[i] = k
        return tuple(position)

    @cached_property
    def orientations(self) -> list[list[list[int]]]:
        """The table ``orientations[i][j][k] = orientation(i, j, k)`` (``n^3`` integers)."""
        n = self.num_points
        return [[[self.orientation(i, j, k) for k in range(n)] for j in range(n)] for i in range(n)]

    @cached_property
    def lineality(self) -> tuple[IntVector, ...]:
        """A canonical integer basis of the heights that are affine functions (reduced row
        echelon form, rows primitive): the lineality space of the secondary fan."""
        rows = [tuple(1 for _ in self.coordinates), tuple(x for x, _ in self.coordinates), tuple(y for _, y in self.coordinates)]
        return canonical_basis(rows, self.num_points)

    # -- convex hull ------------------------------------------------------------------------

    @cached_property
    def hull_vertices(self) -> tuple[int, ...]:
        """The vertices of the convex hull, counter-clockwise, starting at the lowest-leftmost."""
        order = sorted(range(self.num_points), key=lambda i: self.coordinates[i])

        def half(indices: list[int]) -> list[int]:
            chain: list[int] = []
            for i in indices:
                while len(chain) >= 2 and self.orientation(chain[-2], chain[-1], i) <= 0:
                    chain.pop()
                chain.append(i)
            return chain

        lower, upper = half(order), half(order[::-1])
        return tuple(lower[:-1] + upper[:-1])

    @cached_property
    def hull_chains(self) -> tuple[tuple[int, ...], ...]:
        """The boundary edges of the convex hull, counter-clockwise: for each pair of
        consecutive hull vertices the points on that edge in order, both ends included."""
        vertices = self.hull_vertices
        chains = []
        for position, start in enumerate(vertices):
            end = vertices[(position + 1) % len(vertices)]
            (xs, ys), (xe, ye) = self.coordinates[start], self.coordinates[end]
            dx, dy = xe - xs, ye - ys
            inside = []
            for i, (x, y) in enumerate(self.coordinates):
                if i in (start, end) or self.orientation(start, end, i) != 0:
                    continue
                along = (x - xs) * dx + (y - ys) * dy
                if 0 < along < dx * dx + dy * dy:
                    inside.append((along, i))
            chains.append((start, *(i for _, i in sorted(inside)), end))
        return tuple(chains)

    @cached_property
    def hull_area2(self) -> int:
        """Twice the area of the convex hull, in the integer coordinates."""
        v = self.hull_vertices
        return sum(self.orientation(v[0], v[i], v[i + 1]) for i in range(1, len(v) - 1))

    def in_triangle(self, point: int, triangle: Sequence[int]) -> bool:
        """Whether ``point`` lies in the closed triangle (given counter-clockwise)."""
        a, b, c = triangle
        return self.orientation(a, b, point) >= 0 and self.orientation(b, c, point) >= 0 and self.orientation(c, a, point) >= 0

    # -- identity ---------------------------------------------------------------------------

    def to_data(self) -> list[list[str]]:
        """The points as lists of exact strings, as in the JSON input."""
        return [[format_rational(c) for c in p] for p in self.points]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PointConfiguration) and self.points == other.points

    def __hash__(self) -> int:
        return hash(self.points)

    def __repr__(self) -> str:
        return f"PointConfiguration({[tuple(format_rational(c) for c in p) for p in self.points]})"

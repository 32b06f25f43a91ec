"""The cone of one decorated triangulation in the orthant of horocycle lengths.

``C(T) = { w >= 0 : every edge form of T is >= 0 at w }``; it can be full-dimensional,
lower-dimensional or ``{0}`` (thesis, section 5.2).

>>> from hyperfan.surface.library import thrice_punctured_sphere
>>> tc = triangulation_cone(thrice_punctured_sphere())
>>> tc.cone.rays
((0, 1, 1), (1, 0, 1), (1, 1, 0))
>>> [tc.weakly_delaunay_on_facet(i) for i in range(len(tc.cone.facets))]
[(1,), (2,), (0,)]
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

from ..numbers import dot, primitive_integer_vector
from ..numbers.linalg import products
from ..polyhedra.cone import Cone
from ..surface.delaunay import edge_forms
from ..surface.triangulation import DecoratedTriangulation

__all__ = ["TriangulationCone", "triangulation_cone"]


class TriangulationCone:
    """A triangulation together with its cone and its edge forms."""

    def __init__(self, triangulation: DecoratedTriangulation, forms: tuple | None = None):
        # ``forms``: the edge forms of ``triangulation`` if already known (the flip algorithm has them)
        self.triangulation = triangulation
        self.forms = edge_forms(triangulation) if forms is None else forms

    @cached_property
    def integer_forms(self) -> tuple[tuple[int, ...], ...]:
        """Each edge form scaled to a primitive integer vector (same half-space)."""
        return tuple(primitive_integer_vector(f) for f in self.forms)

    @cached_property
    def cone(self) -> Cone:
        return Cone.in_orthant(self.integer_forms, self.triangulation.num_punctures)

    @cached_property
    def trivial_edges(self) -> tuple[int, ...]:
        """Edges whose inequality is identically zero (weakly Delaunay at every weight)."""
        return tuple(e for e, f in enumerate(self.integer_forms) if not any(f))

    def weakly_delaunay_at(self, point: Any) -> tuple[int, ...]:
        """Edges whose form vanishes at ``point`` (trivial ones included)."""
        return tuple(e for e, f in enumerate(self.integer_forms) if dot(f, point) == 0)

    @cached_property
    def _facet_values(self) -> list[list[int]]:
        """``values[e][i]``: the integer form of edge ``e`` at the interior point of facet ``i``."""
        return products(self.integer_forms, self.cone.facet_interior_points)

    @cached_property
    def weakly_delaunay_on_cone(self) -> tuple[int, ...]:
        """Edges whose form vanishes on the whole cone: the trivial ones, and for a
        lower-dimensional cone also those whose hyperplane contains it."""
        return self.weakly_delaunay_at(self.cone.relative_interior_point())

    def weakly_delaunay_on_facet(self, index: int) -> tuple[int, ...]:
        """The thesis' flips at facet ``index`` of :attr:`cone`: the edges weakly Delaunay on the
        whole facet but not on the whole cone."""
        on_cone = self.weakly_delaunay_on_cone
        return tuple(e for e, values in enumerate(self._facet_values) if values[index] == 0 and e not in on_cone)

    def facet_in_orthant_boundary(self, index: int) -> bool:
        """Whether the facet lies in a coordinate hyperplane ``w_v = 0``."""
        return 0 in self.cone.facet_interior_point(index)


def triangulation_cone(triangulation: DecoratedTriangulation) -> TriangulationCone:
    """The cone of ``triangulation`` (see the module docstring)."""
    return TriangulationCone(triangulation)

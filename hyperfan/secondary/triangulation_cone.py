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
from ..polyhedra.cone import Cone
from ..surface.delaunay import edge_forms
from ..surface.triangulation import DecoratedTriangulation

__all__ = ["TriangulationCone", "triangulation_cone"]


class TriangulationCone:
    """A triangulation together with its cone and its edge forms."""

    def __init__(self, triangulation: DecoratedTriangulation):
        self.triangulation = triangulation
        self.forms = edge_forms(triangulation)

    @cached_property
    def integer_forms(self) -> tuple[tuple[int, ...], ...]:
        """Each edge form scaled to a primitive integer vector (same half-space)."""
        return tuple(primitive_integer_vector(f) for f in self.forms)

    @cached_property
    def cone(self) -> Cone:
        n = self.triangulation.num_punctures
        orthant = [tuple(int(i == j) for j in range(n)) for i in range(n)]
        return Cone.from_inequalities([f for f in self.integer_forms if any(f)] + orthant, ambient_dim=n)

    @cached_property
    def trivial_edges(self) -> tuple[int, ...]:
        """Edges whose inequality is identically zero (weakly Delaunay at every weight)."""
        return tuple(e for e, f in enumerate(self.integer_forms) if not any(f))

    def weakly_delaunay_at(self, point: Any) -> tuple[int, ...]:
        """Edges whose form vanishes at ``point`` (trivial ones included)."""
        return tuple(e for e, f in enumerate(self.integer_forms) if dot(f, point) == 0)

    def weakly_delaunay_on_facet(self, index: int) -> tuple[int, ...]:
        """The thesis' flips at facet ``index`` of :attr:`cone`: the edges weakly Delaunay on the
        whole facet but not on the whole cone (trivial edges are left out)."""
        point = self.cone.facet_cone(index).relative_interior_point()
        return tuple(e for e in self.weakly_delaunay_at(point) if e not in self.trivial_edges)

    def facet_in_orthant_boundary(self, index: int) -> bool:
        """Whether the facet lies in a coordinate hyperplane ``w_v = 0``."""
        point = self.cone.facet_cone(index).relative_interior_point()
        return any(x == 0 for x in point)


def triangulation_cone(triangulation: DecoratedTriangulation) -> TriangulationCone:
    """The cone of ``triangulation`` (see the module docstring)."""
    return TriangulationCone(triangulation)

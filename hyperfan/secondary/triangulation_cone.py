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

from operator import mul
from typing import Any

from ..cached import cached_property
from ..errors import InternalError
from ..numbers import dot, primitive_integer_vector
from ..polyhedra.cone import Cone
from ..polyhedra.face_lattice import bit_indices
from ..surface.delaunay import PerturbedWeight, delaunay_with_integer_forms, edge_forms, integer_edge_forms
from ..surface.triangulation import DecoratedTriangulation

__all__ = ["TriangulationWithCone", "triangulation_cone"]


class TriangulationWithCone:
    """A decorated triangulation together with its cone (a :class:`~hyperfan.polyhedra.cone.Cone`)
    and its edge forms: the traversal's working object, not a second cone type."""

    def __init__(self, triangulation: DecoratedTriangulation, integer_forms: tuple | None = None):
        # ``integer_forms``: the triangulation's :attr:`integer_forms` if already known (the
        # flip algorithm has them).
        self.triangulation = triangulation
        if integer_forms is not None:
            self.__dict__["integer_forms"] = integer_forms

    @cached_property
    def forms(self) -> tuple:
        """The edge forms of the triangulation (exact rationals), in edge order."""
        return edge_forms(self.triangulation)

    @cached_property
    def integer_forms(self) -> tuple[tuple[int, ...], ...]:
        """Each edge form scaled to a primitive integer vector (same half-space)."""
        if "forms" in self.__dict__:
            return tuple(primitive_integer_vector(f) for f in self.forms)
        return integer_edge_forms(self.triangulation)

    @cached_property
    def cone(self) -> Cone:
        return self._cone_and_edge_masks[0]

    @cached_property
    def edge_masks(self) -> tuple[int, ...]:
        """For each edge, the bit mask of the cone's rays at which its form vanishes."""
        return self._cone_and_edge_masks[1]

    @cached_property
    def _cone_and_edge_masks(self) -> tuple[Cone, tuple[int, ...]]:
        return Cone.in_orthant_with_incidences(self.integer_forms, self.triangulation.num_punctures, primitive=True)

    @cached_property
    def trivial_edges(self) -> tuple[int, ...]:
        """Edges whose inequality is identically zero (weakly Delaunay at every weight)."""
        return tuple(e for e, f in enumerate(self.integer_forms) if not any(f))

    def weakly_delaunay_at(self, point: Any) -> tuple[int, ...]:
        """Edges whose form vanishes at ``point`` (trivial ones included)."""
        return tuple(e for e, f in enumerate(self.integer_forms) if dot(f, point) == 0)

    @cached_property
    def weakly_delaunay_on_cone(self) -> tuple[int, ...]:
        """Edges whose form vanishes on the whole cone: the trivial ones, and for a
        lower-dimensional cone also those whose hyperplane contains it.  (The forms are
        non-negative on the cone, so vanishing on it means vanishing at every ray.)"""
        everything = (1 << len(self.cone.rays)) - 1
        return tuple(e for e, mask in enumerate(self.edge_masks) if mask == everything)

    def weakly_delaunay_on_facet(self, index: int) -> tuple[int, ...]:
        """The thesis' flips at facet ``index`` of :attr:`cone`: the edges weakly Delaunay on the
        whole facet (their forms vanish at every ray of it) but not on the whole cone."""
        facet = self.cone.facet_masks[index]
        everything = (1 << len(self.cone.rays)) - 1
        return tuple(e for e, mask in enumerate(self.edge_masks) if facet & mask == facet and mask != everything)

    def release_crossing_data(self) -> None:
        """Free what only crossing this cone's facets needs (the edge forms, their integer
        versions and incidences, the cone's candidate inequalities) once all its facets are
        crossed; the triangulation, the cone, its facets and the trivial edges stay, and what
        was freed is recomputed from the triangulation if asked for again."""
        self.trivial_edges, self.weakly_delaunay_on_cone  # computed from the forms, kept
        self.cone.compact()
        for derived in ("forms", "integer_forms", "_cone_and_edge_masks", "edge_masks"):
            self.__dict__.pop(derived, None)  # recomputed from the triangulation if asked for again

    def cross(self, index: int) -> tuple["TriangulationWithCone", list[int]]:
        """The maximal cone across facet ``index`` and the flips that lead to its triangulation:
        the perturbed flip algorithm from the facet's interior point, pushed off it to the far
        side (mathematics.md).  Checked: the cone reached is full-dimensional, on the far side,
        and has the facet's rays."""
        cone = self.cone
        normal = cone.facets[index]
        crossed, flips, forms = delaunay_with_integer_forms(
            self.triangulation, PerturbedWeight(cone.facet_interior_point(index), tuple(-x for x in normal)), forms=self.integer_forms
        )
        other = TriangulationWithCone(crossed, forms)
        _check_neighbour(cone, index, other.cone)
        return other, flips

    def facet_in_orthant_boundary(self, index: int) -> bool:
        """Whether the facet lies in a coordinate hyperplane ``w_v = 0``."""
        if self.cone.is_full_dimensional:
            # the facet spans its hyperplane: it is w_v = 0 iff the inner normal is e_v
            normal = self.cone.facets[index]
            return normal.count(0) == len(normal) - 1 and 1 in normal
        return 0 in self.cone.facet_interior_point(index)  # an interior point has w_v = 0 iff all of it has


def _check_neighbour(cone: Cone, facet: int, other: Cone) -> None:
    if not other.is_full_dimensional:
        raise InternalError("crossing a facet led to a triangulation whose cone is not full-dimensional")
    on_other = set(other.rays)
    if any(cone.rays[j] not in on_other for j in bit_indices(cone.facet_masks[facet])):
        raise InternalError("the cone across a facet does not have that facet's rays as rays")
    normal = cone.facets[facet]
    side = [sum(map(mul, normal, r)) for r in other.rays]
    if any(v > 0 for v in side) or not any(side):
        raise InternalError("the cone across a facet is not on the facet's far side")


def triangulation_cone(triangulation: DecoratedTriangulation) -> TriangulationWithCone:
    """The cone of ``triangulation`` (see the module docstring)."""
    return TriangulationWithCone(triangulation)

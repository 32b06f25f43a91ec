"""Exact polyhedral cones.

A :class:`Cone` is ``{x in R^n : a . x >= 0 for its facets a, b . x = 0 for its equations b}``,
equivalently ``cone(rays) + span(lineality)``.  Both descriptions are computed once, exactly
(pycddlib's GMP double description behind :mod:`.cdd_adapter`), and cached; every vector is a
tuple of Python integers.

Canonical form, which ``==`` and ``hash`` use: the lineality space by its reduced row echelon
basis; the rays projected orthogonally onto the complement of the lineality space, made
primitive and sorted; facet normals projected onto the linear span of the cone, primitive,
sorted.  Two cones are equal iff they are the same set of points.

>>> c = Cone.from_inequalities([(1, 0), (-1, 2)])
>>> c.rays
((0, 1), (2, 1))
>>> c.dim, c.facets
(2, ((-1, 2), (1, 0)))
>>> c.contains((1, 1)), c.contains((3, 1))
(True, False)
>>> c == Cone.from_rays([(2, 1), (0, 5), (2, 3)])
True
"""

from __future__ import annotations

from typing import Any, Iterable, Sequence

from ..cached import cached_property
from ..errors import InputError, InternalError
from ..numbers import dot, primitive_integer_vector
from ..numbers.linalg import canonical_basis, kernel, project_orthogonally, rank
from ..numbers.signs import facet_candidates, tight_masks
from ..numbers.text import format_vectors
from .double_description import orthant_incidences, pointed_cone_incidences, unit_vectors
from .face_lattice import FaceLattice, bit_indices, build_face_lattice, cone_faces

IntVector = tuple[int, ...]

__all__ = ["Cone"]


def _integer_vectors(vectors: Iterable[Sequence[Any]], ambient_dim: int | None, what: str) -> tuple[list[IntVector], int | None]:
    result = []
    for v in vectors:
        vec = primitive_integer_vector(v)
        if ambient_dim is None:
            ambient_dim = len(vec)
        elif len(vec) != ambient_dim:
            raise InputError(f"{what} {list(v)} has {len(vec)} coordinates, expected {ambient_dim}")
        result.append(vec)
    return result, ambient_dim


class Cone:
    """An exact polyhedral cone in R^n; build it with :meth:`from_inequalities` or :meth:`from_rays`."""

    __slots__ = (
        "ambient_dim",
        "rays",
        "lineality",
        "_candidates",
        "_candidate_masks",
        "__dict__",
    )

    def __init__(self, rays: Sequence[IntVector], lineality: Sequence[IntVector], candidates: Sequence[IntVector], ambient_dim: int):
        # Private: rays and lineality generate the cone; candidates are valid inequalities,
        # primitive integer vectors, among which every facet appears.  Use the class methods.
        self.ambient_dim = ambient_dim
        self.lineality: tuple[IntVector, ...] = canonical_basis(lineality, ambient_dim)
        projected = project_orthogonally(rays, self.lineality)
        self.rays: tuple[IntVector, ...] = tuple(sorted({r for r in projected if any(r)}))
        self._candidates = tuple(candidates)
        self._candidate_masks: tuple[int, ...] | None = None  # rays where each candidate vanishes, when known

    # -- construction -------------------------------------------------------------------

    @classmethod
    def from_inequalities(
        cls,
        inequalities: Iterable[Sequence[Any]],
        equations: Iterable[Sequence[Any]] = (),
        ambient_dim: int | None = None,
    ) -> "Cone":
        """The cone ``{x : a . x >= 0 for a in inequalities, b . x = 0 for b in equations}``.

        Entries may be integers or exact rationals of any backend; the inequalities may be
        redundant.
        """
        ineqs, ambient_dim = _integer_vectors(inequalities, ambient_dim, "inequality")
        eqs, ambient_dim = _integer_vectors(equations, ambient_dim, "equation")
        if ambient_dim is None:
            raise InputError("a cone without inequalities needs its ambient dimension")
        from . import cdd_adapter  # pycddlib loads only when a cone needs it

        rays, lineality = cdd_adapter.generators_of(ineqs, eqs, ambient_dim)
        candidates = ineqs + eqs + [tuple(-x for x in e) for e in eqs]
        return cls(rays, lineality, candidates, ambient_dim)

    @classmethod
    def from_rays(
        cls,
        rays: Iterable[Sequence[Any]],
        lineality: Iterable[Sequence[Any]] = (),
        ambient_dim: int | None = None,
    ) -> "Cone":
        """The cone ``cone(rays) + span(lineality)``; rays may be redundant."""
        ray_list, ambient_dim = _integer_vectors(rays, ambient_dim, "ray")
        lin_list, ambient_dim = _integer_vectors(lineality, ambient_dim, "lineality vector")
        if ambient_dim is None:
            raise InputError("a cone without rays needs its ambient dimension")
        if not lin_list:
            fast = cls._full_dimensional_pointed(ray_list, ambient_dim)
            if fast is not None:
                return fast
        return cls._from_rays_cdd(ray_list, lin_list, ambient_dim)

    @classmethod
    def _full_dimensional_pointed(cls, rays: list[IntVector], ambient_dim: int) -> "Cone | None":
        # The facets of a full-dimensional pointed cone(R) are the extreme rays of its dual
        # {y : <y, r> >= 0 for r in R}, a pointed full-dimensional cone when R has full rank:
        # the compiled double description gives them, and the zero sets say which r are
        # extreme (r is, iff no other ray lies on every facet through r).  None when R does
        # not have full rank or cone(R) is not pointed (some r has no facet missing it).
        distinct = sorted({r for r in rays if any(r)})
        if len(distinct) < ambient_dim:
            return None
        try:
            normals, masks = pointed_cone_incidences(distinct, ambient_dim)
        except InternalError:
            return None
        everything = (1 << len(normals)) - 1
        if not normals or everything in masks:
            return None
        # the zero sets transposed (per normal, the rays on it), then r_i is extreme iff the
        # rays on every facet through r_i are r_i alone (bit loops inline: this runs per cone)
        on = [0] * len(normals)
        for i, mask in enumerate(masks):
            bit = 1 << i
            while mask:
                low = mask & -mask
                on[low.bit_length() - 1] |= bit
                mask ^= low
        kept = []
        everyone = (1 << len(distinct)) - 1
        for i, mask in enumerate(masks):
            common = everyone
            while mask:
                low = mask & -mask
                common &= on[low.bit_length() - 1]
                mask ^= low
            if common == 1 << i:
                kept.append(i)
        cone = cls.__new__(cls)  # the rays are primitive, distinct and sorted already
        cone.ambient_dim, cone.lineality, cone._candidates = ambient_dim, (), tuple(normals)
        cone.rays = tuple(distinct[i] for i in kept)
        cone.__dict__["dim"] = ambient_dim
        if len(kept) < len(distinct):  # over the kept rays (in the same order)
            on = [sum(1 << position for position, i in enumerate(kept) if row >> i & 1) for row in on]
        cone._candidate_masks = tuple(on)  # no scalar product is computed again for the facets
        return cone

    @classmethod
    def _from_rays_cdd(cls, ray_list: list[IntVector], lin_list: list[IntVector], ambient_dim: int) -> "Cone":
        from . import cdd_adapter

        ineqs, eqs = cdd_adapter.inequalities_of(ray_list, lin_list, ambient_dim)
        # cdd's V->H output is irredundant; going back H->V gives the extreme rays only.
        rays_out, lin_out = cdd_adapter.generators_of(ineqs, eqs, ambient_dim)
        candidates = ineqs + eqs + [tuple(-x for x in e) for e in eqs]
        return cls(rays_out, lin_out, candidates, ambient_dim)

    @classmethod
    def in_orthant(cls, inequalities: Iterable[Sequence[Any]], ambient_dim: int) -> "Cone":
        """``{x >= 0 : a . x >= 0 for a in inequalities}``, by the fast exact double description
        of :mod:`.double_description` (no cdd round trip).  Used for every surface cone."""
        return cls.in_orthant_with_incidences(inequalities, ambient_dim)[0]

    @classmethod
    def in_orthant_with_incidences(
        cls, inequalities: Iterable[Sequence[Any]], ambient_dim: int, primitive: bool = False
    ) -> tuple["Cone", tuple[int, ...]]:
        """:meth:`in_orthant`, and for each inequality the bit mask of the indices of the
        cone's rays at which it vanishes (bit ``i`` for ``rays[i]``), from the double
        description's zero sets: no scalar product is computed again, and the facets come
        from the same zero sets.  ``primitive=True`` promises that the inequalities are
        already primitive integer tuples of length ``ambient_dim`` (they are not converted).

        >>> cone, masks = Cone.in_orthant_with_incidences([(1, -1), (0, 0)], 2)
        >>> cone.rays, masks
        (((1, 0), (1, 1)), (2, 3))
        """
        ineqs = inequalities if primitive else _integer_vectors(inequalities, ambient_dim, "inequality")[0]
        n = ambient_dim
        nonzero = [a for a in ineqs if any(a)]
        rays, constraint_masks = orthant_incidences(nonzero, n)  # w_0 >= 0, ..., w_{n-1} >= 0, nonzero
        everything = (1 << len(rays)) - 1
        form_masks = constraint_masks[n:]
        cone = cls.__new__(cls)
        cone.ambient_dim = n
        cone.lineality = ()
        cone.rays = rays  # sorted, primitive and distinct already
        cone._candidates = (*nonzero, *unit_vectors(n))
        cone._candidate_masks = (*form_masks, *constraint_masks[:n])
        if rays and everything not in constraint_masks:
            # No constraint vanishes on the whole cone, so the sum of its rays satisfies every
            # one strictly: an interior point (the rank is not needed).
            cone.__dict__["dim"] = n
        if len(nonzero) == len(ineqs):
            return cone, tuple(form_masks)
        masks = iter(form_masks)
        return cone, tuple(next(masks) if any(a) else everything for a in ineqs)

    @classmethod
    def orthant(cls, ambient_dim: int) -> "Cone":
        """The closed positive orthant of R^n."""
        unit = unit_vectors(ambient_dim)
        return cls(unit, [], unit, ambient_dim)

    # -- derived data ---------------------------------------------------------------------

    @cached_property
    def dim(self) -> int:
        """Dimension of the cone (of its linear span)."""
        return rank([*self.rays, *self.lineality])

    @cached_property
    def lineality_dim(self) -> int:
        return len(self.lineality)

    @cached_property
    def equations(self) -> tuple[IntVector, ...]:
        """A canonical basis of the orthogonal complement of the cone's linear span."""
        if self.dim == self.ambient_dim:
            return ()
        return kernel([*self.rays, *self.lineality], self.ambient_dim)

    @cached_property
    def _facet_data(self) -> tuple[tuple[IntVector, int], ...]:
        # (inner normal, bit mask of the rays on the facet), sorted by normal.  Every candidate
        # inequality is valid and every facet is among them, so the facets are the maximal
        # tight masks (:func:`~hyperfan.numbers.signs.facet_candidates`): no rank is needed.
        if self.dim == self.lineality_dim:
            return ()  # a linear subspace has no proper faces but itself
        masks = self._candidate_masks or tight_masks(self._candidates, self.rays)
        found = facet_candidates(masks, len(self.rays))
        normals = [self._candidates[i] for i, _ in found]  # primitive, as every candidate is
        if self.equations:
            normals = project_orthogonally(normals, self.equations)
        return tuple(sorted(zip(normals, (mask for _, mask in found))))

    def compact(self) -> None:
        """Free what was kept only to find the facets (the candidate inequalities and their
        incidences), for long traversals holding many cones.  The cone, its
        rays, facets and their ray masks stay (incidences are rebuilt from the masks when asked
        for); the facets become the candidates."""
        self._candidates = self.facets
        self._candidate_masks = None
        self.__dict__.pop("facet_incidences", None)

    @cached_property
    def facets(self) -> tuple[IntVector, ...]:
        """Inner facet normals (``a . x >= 0`` on the cone), canonical, sorted."""
        return tuple(normal for normal, _ in self._facet_data)

    @cached_property
    def facet_incidences(self) -> tuple[frozenset[int], ...]:
        """For each facet (in the order of :attr:`facets`), the indices of the rays on it."""
        return tuple(frozenset(bit_indices(mask)) for mask in self.facet_masks)

    @cached_property
    def facet_masks(self) -> tuple[int, ...]:
        """:attr:`facet_incidences` as bit masks (bit ``i`` for ``rays[i]``)."""
        return tuple(mask for _, mask in self._facet_data)

    def facet_cone(self, index: int) -> "Cone":
        """The facet number ``index`` as a cone of its own."""
        normal, mask = self._facet_data[index]
        candidates = [*self._candidates, normal, tuple(-x for x in normal)]
        return Cone([self.rays[i] for i in bit_indices(mask)], self.lineality, candidates, self.ambient_dim)

    @property
    def is_full_dimensional(self) -> bool:
        return self.dim == self.ambient_dim

    @property
    def is_pointed(self) -> bool:
        return not self.lineality

    def facet_interior_point(self, index: int) -> IntVector:
        """An integer point in the relative interior of facet ``index`` (the sum of its rays)."""
        mask = self._facet_data[index][1]
        if not mask:
            return (0,) * self.ambient_dim
        return tuple(map(sum, zip(*[self.rays[i] for i in bit_indices(mask)])))

    @property
    def facet_interior_points(self) -> tuple[IntVector, ...]:
        """:meth:`facet_interior_point` of every facet, in the order of :attr:`facets`."""
        return tuple(self.facet_interior_point(i) for i in range(len(self._facet_data)))

    def relative_interior_point(self) -> IntVector:
        """An integer point in the relative interior (the sum of the rays)."""
        return tuple(sum(col) for col in zip(*self.rays)) if self.rays else (0,) * self.ambient_dim

    def contains(self, other: "Cone | Sequence[Any]") -> bool:
        """Whether a point (exact coordinates) or a whole cone lies in this cone."""
        if isinstance(other, Cone):
            if other.ambient_dim != self.ambient_dim:
                return False
            return all(self.contains(r) for r in other.rays) and all(
                self.contains(v) and self.contains(tuple(-x for x in v)) for v in other.lineality
            )
        if len(other) != self.ambient_dim:
            raise InputError(f"point {list(other)} has {len(other)} coordinates, the cone lives in R^{self.ambient_dim}")
        return all(dot(e, other) == 0 for e in self.equations) and all(dot(a, other) >= 0 for a in self.facets)

    def relative_interior_contains(self, point: Sequence[Any]) -> bool:
        """Whether ``point`` lies in the relative interior (in the span, strictly inside every facet)."""
        return self.contains(point) and all(dot(a, point) > 0 for a in self.facets)

    def face_containing(self, point: Sequence[Any]) -> frozenset[int]:
        """The smallest face containing ``point``, as the indices of its rays.

        >>> octant = Cone.orthant(3)
        >>> [octant.rays[i] for i in sorted(octant.face_containing((0, 2, 5)))]
        [(0, 0, 1), (0, 1, 0)]
        """
        if not self.contains(point):
            raise InputError(f"point {list(point)} is not in the cone {self!r}")
        face = frozenset(range(len(self.rays)))
        for a, incident in zip(self.facets, self.facet_incidences):
            if dot(a, point) == 0:
                face &= incident
        return face

    def face_cone(self, ray_indices: Iterable[int]) -> "Cone":
        """The face with these rays (indices into :attr:`rays`, as in :attr:`face_lattice`) as a cone."""
        indices = frozenset(ray_indices)
        candidates = [*self.facets, *self._candidates]
        return Cone([self.rays[i] for i in sorted(indices)], self.lineality, candidates, self.ambient_dim)

    @cached_property
    def face_lattice(self) -> FaceLattice:
        """Every face (the minimal one, ``{0}`` or the lineality space, is the empty ray set) with
        its dimension and covering relations, built once from the ray-facet incidences.

        >>> square = Cone.from_rays([(1, 0, 1), (0, 1, 1), (-1, 0, 1), (0, -1, 1)])
        >>> square.face_lattice.f_vector
        (1, 4, 4, 1)
        """
        everything = frozenset(range(len(self.rays)))
        return build_face_lattice(*cone_faces(everything, self.dim, self.facet_incidences, self.lineality_dim))

    def intersection(self, other: "Cone") -> "Cone":
        """The intersection of two cones in the same space.

        >>> Cone.orthant(2).intersection(Cone.from_rays([(1, -1), (1, 1)])).rays
        ((1, 0), (1, 1))
        """
        if other.ambient_dim != self.ambient_dim:
            raise InputError(f"cannot intersect a cone in R^{self.ambient_dim} with one in R^{other.ambient_dim}")
        return Cone.from_inequalities(
            [*self.facets, *other.facets], [*self.equations, *other.equations], ambient_dim=self.ambient_dim
        )

    def is_face_of(self, other: "Cone") -> bool:
        """Whether this cone is a face of ``other`` (the cone itself and its minimal face included).

        >>> Cone.from_rays([(1, 0)]).is_face_of(Cone.orthant(2)), Cone.from_rays([(1, 1)]).is_face_of(Cone.orthant(2))
        (True, False)
        """
        if other.ambient_dim != self.ambient_dim or not other.contains(self):
            return False
        return other.face_cone(other.face_containing(self.relative_interior_point())) == self

    # -- identity -------------------------------------------------------------------------

    @cached_property
    def key(self) -> tuple:
        """The canonical form: (ambient dimension, lineality basis, sorted rays)."""
        return (self.ambient_dim, self.lineality, self.rays)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Cone) and self.key == other.key

    def __hash__(self) -> int:
        return hash(self.key)

    def __repr__(self) -> str:
        rays = format_vectors(self.rays)
        if self.lineality:
            return f"Cone.from_rays({rays}, lineality={format_vectors(self.lineality)})"
        return f"Cone.from_rays({rays}, ambient_dim={self.ambient_dim})"

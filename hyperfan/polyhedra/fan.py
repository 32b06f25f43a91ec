"""Exact polyhedral fans.

A :class:`Fan` is a finite collection of maximal cones (exact :class:`~.cone.Cone` objects)
with a common lineality space, together with one list of rays: primitive integer vectors,
projected onto the orthogonal complement of the lineality space.  Every cone is named by the
set of indices of its rays (Sage's convention), so faces of different maximal cones with the
same rays are the same cone of the fan.  Building a fan does not check the fan axioms; that
is :func:`hyperfan.polyhedra.verify.verify` (also :meth:`Fan.verify`).

This is the one fan type of hyperfan: the secondary fans of surfaces
(:class:`~hyperfan.secondary.traversal.SurfaceFan`) and of planar point sets
(:class:`~hyperfan.planar.fan.PlanarFan`) are subclasses that know their cones exactly and
add their data to each :class:`FanCone` (the triangulation) and :class:`FanFacet` (flips,
circuits).  Every fan has :attr:`Fan.fan_cones`, the maximal cones with their facets and
neighbours, and the same methods: ``verify``, ``polytopality``, ``write``, ``plot``,
``cone_containing``.

The fan of the projective plane, three cones around the origin:

>>> fan = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])
>>> fan.f_vector, fan.is_pure, fan.is_simplicial, fan.is_complete
((3, 3), True, True, True)
>>> fan.verify(support="complete").is_valid
True
>>> [sorted(c) for c in fan.cones(1)]
[[0], [1], [2]]
>>> fan.fan_cones[0].facets[0]
FanFacet(rays=frozenset({0}), normal=(0, 1), neighbour=2, weakly_delaunay=(), flip_sequence=(), circuit=())
>>> fan.cone_containing((-1, 5)), fan
(1, Fan([[1, 0], [0, 1], [-1, -1]], [[0, 1], [1, 2], [0, 2]]))

Refinement: the fan with the positive diagonal ray added refines it.

>>> finer = Fan([(1, 0), (0, 1), (-1, -1), (1, 1)], [[0, 3], [3, 1], [1, 2], [2, 0]])
>>> finer.refines(fan), fan.refines(finer)
(True, False)
>>> fan.common_refinement(finer) == finer
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Iterable, NamedTuple, Optional, Sequence

from ..cached import cached_property
from ..errors import InputError
from ..numbers import primitive_integer_vector
from ..numbers.linalg import canonical_basis, project_orthogonally
from ..numbers.text import format_vectors
from .cone import Cone
from .face_lattice import FaceLattice, build_face_lattice, fan_f_vector, fan_faces

if TYPE_CHECKING:  # pragma: no cover
    from .polytopal import Polytopality
    from .verify import Report

IntVector = tuple[int, ...]

__all__ = ["Fan", "FanCone", "FanFacet"]


class FanFacet(NamedTuple):
    """A facet of a maximal cone of a fan, the one facet type of every fan.

    ``rays``: its rays (global indices); ``normal``: the cone's inner normal there (primitive
    integer); ``neighbour``: the maximal cone across it, ``None`` in the support's boundary.
    Secondary fans add what crossing it means: a surface fan's ``weakly_delaunay`` (the
    thesis' flips, seen from this cone) and ``flip_sequence`` (the flips the perturbed flip
    algorithm made to cross it from this cone, empty when crossed from the other side); a
    planar fan's ``circuit`` (the points of the wall's circuit).  A named tuple: immutable,
    and quick to make (a fan has one per facet of every maximal cone)."""

    rays: frozenset[int]
    normal: IntVector
    neighbour: Optional[int]
    weakly_delaunay: tuple[int, ...] = ()
    flip_sequence: tuple[int, ...] = ()
    circuit: tuple[int, ...] = ()

    @property
    def in_boundary(self) -> bool:
        return self.neighbour is None


@dataclass
class FanCone:
    """A maximal cone in its fan, the one such record of every fan: the exact :class:`Cone`,
    the global indices of its rays (in the order of ``cone.rays``) and its facets with their
    neighbours.  Secondary fans add the triangulation the cone belongs to (a surface fan's
    :class:`~hyperfan.surface.triangulation.DecoratedTriangulation`, Delaunay on the cone,
    with ``removed_edges`` weakly Delaunay on all of it; a planar fan's regular
    :class:`~hyperfan.planar.triangulation.Triangulation`)."""

    cone: Cone
    ray_indices: tuple[int, ...]
    facets: list[FanFacet] = field(default_factory=list)
    triangulation: Any = None
    removed_edges: tuple[int, ...] = ()


class Fan:
    """A fan given by rays and, for each maximal cone, the indices of its rays.

    ``rays`` are exact vectors (integers or rationals); ``cones`` index lists into them;
    ``lineality`` generators of the common lineality space.  The ray order is kept, so the
    indices in reports are the caller's; repeated rays are allowed in a cone's list (only its
    extreme rays are kept in :attr:`cone_rays`).
    """

    def __init__(
        self,
        rays: Sequence[Sequence[Any]],
        cones: Iterable[Iterable[int]],
        lineality: Sequence[Sequence[Any]] = (),
        ambient_dim: int | None = None,
    ):
        vectors = [primitive_integer_vector(r) for r in rays]
        lin = [primitive_integer_vector(v) for v in lineality]
        dims = {len(v) for v in [*vectors, *lin]}
        if ambient_dim is not None:
            dims.add(ambient_dim)
        if len(dims) != 1:
            raise InputError(
                "the rays and lineality generators of a fan must all have the same number of coordinates"
                if len(dims) > 1 else "a fan without rays needs its ambient dimension"
            )
        self.ambient_dim: int = dims.pop()
        self.lineality: tuple[IntVector, ...] = canonical_basis(lin, self.ambient_dim)
        projected = project_orthogonally(vectors, self.lineality)
        for i, r in enumerate(projected):
            if not any(r):
                raise InputError(f"ray {i} {list(vectors[i])} is zero modulo the lineality space")
        self.rays: tuple[IntVector, ...] = tuple(projected)
        index: dict[IntVector, int] = {}
        for i, r in enumerate(self.rays):
            index.setdefault(r, i)
        cone_list: list[Cone] = []
        cone_rays: list[frozenset[int]] = []
        for k, indices in enumerate(cones):
            indices = list(indices)
            for i in indices:
                if not isinstance(i, int) or isinstance(i, bool) or not 0 <= i < len(self.rays):
                    raise InputError(f"cone {k} refers to ray {i!r}, but there are {len(self.rays)} rays")
            cone = Cone.from_rays([self.rays[i] for i in indices], self.lineality, ambient_dim=self.ambient_dim)
            cone_list.append(cone)
            if cone.lineality == self.lineality:
                cone_rays.append(frozenset(index[r] for r in cone.rays))
            else:  # rays r and -r: a bigger lineality space, which verify reports
                cone_rays.append(frozenset(index[self.rays[i]] for i in indices))
        self.maximal_cones: tuple[Cone, ...] = tuple(cone_list)
        self.cone_rays: tuple[frozenset[int], ...] = tuple(cone_rays)
        self._ray_index = index

    def _init_known(self, rays: Sequence[IntVector], fan_cones: Sequence[FanCone], lineality: Sequence[IntVector], ambient_dim: int) -> None:
        """The constructor of fans whose cones are known exactly (the traversals' results):
        ``rays`` primitive and orthogonal to ``lineality`` (a canonical basis), each cone's
        ``ray_indices`` into them; nothing is recomputed."""
        self.ambient_dim = ambient_dim
        self.lineality = canonical_basis(lineality, ambient_dim) if lineality else ()
        self.rays = tuple(rays)
        self._ray_index = {r: i for i, r in enumerate(self.rays)}
        self.fan_cones: tuple[FanCone, ...] = tuple(fan_cones)
        self.maximal_cones = tuple(c.cone for c in self.fan_cones)
        self.cone_rays = tuple(frozenset(c.ray_indices) for c in self.fan_cones)

    @classmethod
    def from_cones(cls, cones: Iterable[Cone]) -> "Fan":
        """The fan with these maximal cones (their rays are collected and sorted)."""
        cones = list(cones)
        if not cones:
            raise InputError("a fan needs at least one cone (the origin is Cone.from_rays([], ambient_dim=n))")
        rays = sorted({r for c in cones for r in c.rays})
        index = {r: i for i, r in enumerate(rays)}
        return cls(rays, [[index[r] for r in c.rays] for c in cones], cones[0].lineality, cones[0].ambient_dim)

    @cached_property
    def fan_cones(self) -> tuple[FanCone, ...]:
        """The maximal cones with their place in the fan (:class:`FanCone`): ray indices, and
        facets with the cone across each (``None`` when no other maximal cone has it)."""
        facets = self.facet_map()
        out = []
        for k, cone in enumerate(self.maximal_cones):
            local = tuple(self._ray_index.get(r, -1) for r in cone.rays)
            records = []
            for normal, incident in zip(cone.facets, cone.facet_incidences):
                key = frozenset(local[i] for i in incident)
                others = [j for j, _ in facets[key] if j != k]
                records.append(FanFacet(key, normal, others[0] if others else None))
            out.append(FanCone(cone, local, records))
        return tuple(out)

    # -- basic invariants -----------------------------------------------------------------

    def __len__(self) -> int:
        return len(self.maximal_cones)

    @property
    def lineality_dim(self) -> int:
        return len(self.lineality)

    @cached_property
    def dim(self) -> int:
        """The largest dimension of a cone (the lineality dimension for a fan without cones)."""
        if self.full_dimensional:
            return self.ambient_dim if self.maximal_cones else self.lineality_dim
        return max((c.dim for c in self.maximal_cones), default=self.lineality_dim)

    @property
    def is_pure(self) -> bool:
        return all(c.dim == self.dim for c in self.maximal_cones)

    @property
    def is_simplicial(self) -> bool:
        """Whether every cone's rays are linearly independent modulo the lineality space."""
        return all(len(c.rays) + self.lineality_dim == c.dim for c in self.maximal_cones)

    def ray_index(self, vector: Sequence[Any]) -> int:
        """The index of a ray (any positive multiple, any representative modulo the lineality)."""
        projected = project_orthogonally([primitive_integer_vector(vector)], self.lineality)[0]
        try:
            return self._ray_index[projected]
        except KeyError:
            raise InputError(f"{list(vector)} is not a ray of this fan") from None

    def cone(self, ray_indices: Iterable[int]) -> Cone:
        """The cone generated by these rays (and the lineality space)."""
        return Cone.from_rays([self.rays[i] for i in ray_indices], self.lineality, ambient_dim=self.ambient_dim)

    # -- faces ----------------------------------------------------------------------------

    @cached_property
    def face_lattice(self) -> FaceLattice:
        """Every cone of the fan (faces of the maximal cones, the minimal one as the empty set),
        by its ray indices, with dimensions and covering relations, each face once
        (:func:`.face_lattice.fan_faces`).  Meaningful for a valid fan."""
        cones = []
        for k, cone in enumerate(self.maximal_cones):
            if cone.lineality != self.lineality:
                raise InputError(f"cone {k} has a larger lineality space than the fan: these cones are not a fan (verify says why)")
            local = [self._ray_index[r] for r in cone.rays]
            cones.append((local, cone.dim, [[local[i] for i in f] for f in cone.facet_incidences]))
        dims, covers = fan_faces(cones, self.lineality_dim, covers=True)
        return build_face_lattice(dims, covers)

    def cones(self, dim: int | None = None) -> tuple[frozenset[int], ...]:
        """The cones of dimension ``dim`` (all cones without it) as ray index sets."""
        lattice = self.face_lattice
        return lattice.faces if dim is None else lattice.faces_of_dim(dim)

    @property
    def cones_by_dimension(self) -> dict[int, tuple[frozenset[int], ...]]:
        lattice = self.face_lattice
        return {d: lattice.faces_of_dim(d) for d in sorted(set(lattice.dims))}

    @cached_property
    def faces(self) -> dict[frozenset[int], int]:
        """Every cone of the fan but the minimal one (the lineality space), as a set of ray
        indices, with its dimension: each face once, top down from the maximal cones' facets
        (:func:`.face_lattice.fan_faces`).  Meaningful for a valid fan."""
        bottom = self.lineality_dim
        return fan_faces(self._cones_for_faces(), bottom, lowest=bottom + 1)[0]

    @cached_property
    def f_vector(self) -> tuple[int, ...]:
        """Numbers of cones of dimensions ``lineality_dim + 1 .. dim`` (polymake's ``F_VECTOR``:
        without the minimal cone), counted without holding every face
        (:func:`.face_lattice.fan_f_vector`) unless :attr:`faces` is known already."""
        return self.count_faces()

    def count_faces(self, progress: Any = None) -> tuple[int, ...]:
        """:attr:`f_vector`, computed now (once) with ``progress(faces done, faces known)``."""
        if "f_vector" in self.__dict__:
            return self.__dict__["f_vector"]
        bottom = self.lineality_dim
        if "faces" in self.__dict__:
            counts = [0] * (self.dim - bottom)
            for dim in self.faces.values():
                counts[dim - bottom - 1] += 1
            result = tuple(counts)
        else:
            by_dim = fan_f_vector(self._cones_for_faces(), bottom, bottom + 1, progress)
            result = tuple(by_dim.get(d, 0) for d in range(bottom + 1, self.dim + 1))
        self.__dict__["f_vector"] = result
        return result

    def _cones_for_faces(self) -> Iterable[tuple[tuple[int, ...], int, list[frozenset[int]]]]:
        if self.full_dimensional:  # every maximal cone has the ambient dimension: no rank to compute
            n = self.ambient_dim
            return ((c.ray_indices, n, [f.rays for f in c.facets]) for c in self.fan_cones)
        for k, cone in enumerate(self.maximal_cones):
            if cone.lineality != self.lineality:
                raise InputError(f"cone {k} has a larger lineality space than the fan: these cones are not a fan (verify says why)")
        return ((c.ray_indices, c.cone.dim, [f.rays for f in c.facets]) for c in self.fan_cones)

    def facet_map(self) -> dict[frozenset[int], list[tuple[int, IntVector]]]:
        """For each facet of a maximal cone (as ray indices) the maximal cones having it, each
        with its inner normal there."""
        facets: dict[frozenset[int], list[tuple[int, IntVector]]] = {}
        if "fan_cones" in self.__dict__:
            for k, c in enumerate(self.fan_cones):
                for f in c.facets:
                    facets.setdefault(f.rays, []).append((k, f.normal))
            return facets
        for k, cone in enumerate(self.maximal_cones):
            local = [self._ray_index.get(r) for r in cone.rays]
            for normal, incident in zip(cone.facets, cone.facet_incidences):
                key = frozenset(local[i] for i in incident)
                facets.setdefault(key, []).append((k, normal))
        return facets

    @property
    def is_complete(self) -> bool:
        """For a valid fan: whether its support is all of R^n (pure, full-dimensional, every facet
        in two maximal cones).  ``verify(fan, support="complete")`` proves it."""
        if not self.maximal_cones or not self.is_pure or self.dim != self.ambient_dim:
            return False
        return all(len(cones) == 2 for cones in self.facet_map().values())

    def cone_sets(self) -> set[frozenset[IntVector]]:
        """The maximal cones as sets of their rays (for comparing fans exactly)."""
        return {frozenset(self.rays[i] for i in c) for c in self.cone_rays}

    def boundary_facets(self) -> list[frozenset[int]]:
        """Facets of maximal cones that lie in only one maximal cone (the support's boundary,
        for a valid pure fan)."""
        return sorted((f for f, cones in self.facet_map().items() if len(cones) == 1), key=sorted)

    def convex_hull(self) -> Cone:
        """The smallest convex cone containing the support (all rays plus the lineality)."""
        return Cone.from_rays(self.rays, self.lineality, ambient_dim=self.ambient_dim)

    # -- checks ---------------------------------------------------------------------------

    full_dimensional = False  # True for fans known to be pure and full-dimensional (the secondary fans)
    source_format: str | None = None  # the format of the file it was read from, if any
    support: Any = None  # the support the fan claims ("complete", "orthant", a Cone) if known

    def verify(self, support: Any = None) -> "Report":
        """Check the fan axioms and the support exactly (the fan's own :attr:`support` if none
        is given); see :func:`.verify.verify`."""
        from .verify import verify

        return verify(self, support=self.support if support is None else support)

    def polytopality(self) -> "Polytopality":
        """Whether the fan is the normal fan of a polyhedron, with a certificate either way;
        see :func:`.polytopal.polytopality`."""
        from .polytopal import polytopality

        return polytopality(self)

    def write(self, path: Any, format: str = "hyperfan", command: str | None = None) -> None:
        """Write the fan to ``path`` atomically in ``format``: ``hyperfan`` (``hyperfan-fan/1``),
        ``jsonl`` (the stream ``hyperfan-fan-stream/1``, surface fans only), ``polymake`` or
        ``gfan``; see :func:`hyperfan.io.write_fan`."""
        from ..io import write_fan

        write_fan(self, path, format=format, command=command)

    def plot(self, output: Any = None, **options: Any) -> Any:
        """Draw the fan (matplotlib, ``pip install 'hyperfan[plot]'``) and return the picture;
        it shows itself in a notebook.  See :func:`hyperfan.plot.fan_pictures.plot_fan`."""
        from ..plot.fan_pictures import plot_fan

        return plot_fan(self, output, **options)

    def cone_containing(self, point: Sequence[Any]) -> Optional[int]:
        """The index of a maximal cone containing ``point`` (exact), ``None`` outside the
        support.  A general fan tests containment cone by cone, the smallest index winning;
        a secondary fan finds the cone from the point itself (the flip algorithm or the lower
        hull at the perturbed point), without a scan."""
        for k, cone in enumerate(self.maximal_cones):
            if cone.contains(point):
                return k
        return None

    @cached_property
    def _index_of_cone(self) -> dict[tuple, int]:
        return {cone.key: k for k, cone in enumerate(self.maximal_cones)}

    def index_of(self, cone: Cone) -> int:
        """The index of a maximal cone (the same point set) in :attr:`maximal_cones`."""
        try:
            return self._index_of_cone[cone.key]
        except KeyError:
            raise InputError(f"{cone!r} is not a maximal cone of this fan") from None

    def refines(self, other: "Fan") -> bool:
        """Whether every cone of this fan lies in a cone of ``other`` and both have the same
        support (both assumed valid fans).

        Cost: one containment test per (ray, maximal cone of ``other``), then one verification
        per maximal cone of ``other`` of the cones inside it.
        """
        if other.ambient_dim != self.ambient_dim:
            return False
        host = self._hosts(other)
        if host is None:
            return False
        inside: dict[int, list[int]] = {}
        for k, h in enumerate(host):
            inside.setdefault(h, []).append(k)
        from .verify import verify

        for h, big in enumerate(other.maximal_cones):
            pieces = [self.maximal_cones[k] for k in inside.get(h, [])]
            if not pieces or not verify(Fan.from_cones(pieces), support=big).is_valid:
                return False
        return True

    def _hosts(self, other: "Fan") -> list[int] | None:
        """For each maximal cone of this fan one maximal cone of ``other`` containing it."""
        containing = [frozenset(k for k, c in enumerate(other.maximal_cones) if c.contains(r)) for r in self.rays]
        lineality_ok = all(c.contains(v) and c.contains(tuple(-x for x in v)) for v in self.lineality for c in other.maximal_cones)
        if not lineality_ok:
            return None
        hosts = []
        for rays in self.cone_rays:
            common = frozenset(range(len(other.maximal_cones)))
            for i in rays:
                common &= containing[i]
            if not common:
                return None
            hosts.append(min(common))
        return hosts

    def common_refinement(self, other: "Fan") -> "Fan":
        """The fan of all intersections of a cone of this fan with one of ``other`` (maximal ones).

        For two valid fans with the same support this is their coarsest common refinement.
        Cost: a cheap separation test per pair of maximal cones, an exact intersection for
        the pairs that survive it.
        """
        if other.ambient_dim != self.ambient_dim:
            raise InputError("the two fans live in spaces of different dimensions")
        pieces: dict[Cone, None] = {}
        for a in self.maximal_cones:
            for b in other.maximal_cones:
                if not _separated(a, b):
                    pieces.setdefault(a.intersection(b))
        found = list(pieces)
        if self.is_pure and other.is_pure and self.dim == other.dim == self.ambient_dim:
            maximal = [c for c in found if c.dim == self.ambient_dim]
        else:
            maximal = [c for c in found if not any(c != d and d.contains(c) for d in found)]
        return Fan.from_cones(maximal)

    def product(self, other: "Fan") -> "Fan":
        """The product fan in R^(m+n): the cones C x D.  Its rays are this fan's rays (then
        zeros) followed by ``other``'s (after zeros), so ray ``i`` of ``other`` is ray
        ``len(self.rays) + i``; maximal cones in the order (C, D), C slowest.  A product of fans
        with convex supports is polytopal iff both factors are (a polyhedron P x Q, and back:
        the heights restricted to a slice)."""
        m, n = self.ambient_dim, other.ambient_dim
        rays = [*_padded(self.rays, 0, n), *_padded(other.rays, m, 0)]
        lineality = [*_padded(self.lineality, 0, n), *_padded(other.lineality, m, 0)]
        shift = len(self.rays)
        cones = [[*sorted(c), *(shift + r for r in sorted(d))] for c in self.cone_rays for d in other.cone_rays]
        return Fan(rays, cones, lineality, ambient_dim=m + n)

    # -- identity -------------------------------------------------------------------------

    @cached_property
    def key(self) -> tuple:
        return (self.ambient_dim, self.lineality, frozenset(c.key for c in self.maximal_cones))

    def __eq__(self, other: object) -> bool:
        """The same set of maximal cones (as point sets), whatever the order of rays and cones."""
        return isinstance(other, Fan) and self.key == other.key

    def __hash__(self) -> int:
        return hash(self.key)

    def __repr__(self) -> str:
        # pastes back (tests/polyhedra/test_reprs.py); long integers through the number layer
        cones = [sorted(c) for c in self.cone_rays]
        rays = format_vectors(self.rays)
        if self.lineality:
            return f"Fan({rays}, {cones}, lineality={format_vectors(self.lineality)})"
        if not self.rays:
            return f"Fan({rays}, {cones}, ambient_dim={self.ambient_dim})"
        return f"Fan({rays}, {cones})"


def _separated(a: Cone, b: Cone) -> bool:
    """A facet hyperplane of one cone has the other on its far side (closed): then the
    intersection lies in that hyperplane, so it is not full-dimensional when both cones are."""
    if a.dim != a.ambient_dim or b.dim != b.ambient_dim:
        return False
    for first, second in ((a, b), (b, a)):
        for normal in first.facets:
            if all(sum(x * y for x, y in zip(normal, r)) <= 0 for r in second.rays):
                return True
    return False


def _padded(vectors: Sequence[IntVector], before: int, after: int) -> list[IntVector]:
    """The vectors with ``before`` zeros in front and ``after`` zeros behind."""
    return [(0,) * before + tuple(v) + (0,) * after for v in vectors]

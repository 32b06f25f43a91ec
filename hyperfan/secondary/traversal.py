"""The complete secondary fan of a decorated surface, by crossing facets exactly.

Start: the flip algorithm at the perturbed weight ``(1,...,1) + t e_1 + t^2 e_2 + ...`` turns
any triangulation (also one whose own cone is lower-dimensional or ``{0}``) into one whose
cone is full-dimensional.  Then breadth first: for every facet ``F`` of a maximal cone ``C``
that is not in a coordinate hyperplane, run the flip algorithm from ``C``'s triangulation at
``p + t d + t^2 e_1 + ...`` with ``p`` the sum of ``F``'s rays (all ``p_v > 0``) and ``d = -n_F``.
Every sign is decided exactly and only identically zero forms are zero, so the algorithm
stops at a triangulation Delaunay on a full-dimensional cone that contains ``p`` and points
on the far side of ``F``: the neighbour across ``F``.  This is robust where the thesis' "flip
every weakly Delaunay edge" is ambiguous (several such edges at one facet, flips that do
not commute, trivial inequalities, several triangulations per cone).

Each neighbour is checked as it is found (full-dimensional, it has ``F`` as a facet, it lies
on the other side); a failure is an :class:`InternalError`, never a silently wrong fan.
Cones are identified by their canonical form, never by a triangulation.

>>> from hyperfan.surface.library import thrice_punctured_sphere
>>> fan = secondary_fan(thrice_punctured_sphere())
>>> len(fan.maximal_cones), fan.f_vector
(4, (6, 9, 4))
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from typing import NamedTuple, Optional

from ..cached import cached_property
from ..errors import InternalError
from ..gc_pause import paused_garbage_collector
from ..polyhedra.cone import Cone
from ..polyhedra.face_lattice import bit_indices, fan_f_vector, fan_faces
from ..surface.delaunay import PerturbedWeight, flip_to_delaunay
from ..surface.triangulation import DecoratedTriangulation, half_edge_label
from .triangulation_cone import TriangulationCone
from ..progress import ProgressCallback

__all__ = ["FanFacet", "FanCone", "SurfaceFan", "secondary_fan", "first_maximal_cone"]

IntVector = tuple[int, ...]


class FanFacet(NamedTuple):
    """A facet of a maximal cone: its rays (global indices), inner normal, the cone across it
    (``None`` in the orthant's boundary), the edges weakly Delaunay on it (the thesis' flips)
    and the flips the perturbed flip algorithm made to cross it from this cone (empty when it
    was crossed from the other side: those flips need not lead across from here).  A named
    tuple: immutable, and quick to make (a fan has one per facet of every maximal cone)."""

    rays: frozenset[int]
    normal: IntVector
    neighbour: Optional[int]
    weakly_delaunay: tuple[int, ...]
    flip_sequence: tuple[int, ...] = ()

    @property
    def in_boundary(self) -> bool:
        return self.neighbour is None


@dataclass
class FanCone:
    """A maximal cone with a triangulation that is Delaunay on it."""

    cone: Cone
    ray_indices: tuple[int, ...]
    triangulation: DecoratedTriangulation
    removed_edges: tuple[int, ...]
    facets: list[FanFacet] = field(default_factory=list)

    def epstein_penner_cells(self) -> list[tuple[int, ...]]:
        """The cells of the Epstein-Penner decomposition: the triangulation with the edges
        weakly Delaunay on the whole cone removed, each cell as its boundary cycle."""
        return epstein_penner_cells(self.triangulation, self.removed_edges)


def epstein_penner_cells(t: DecoratedTriangulation, removed: tuple[int, ...]) -> list[tuple[int, ...]]:
    """Boundary cycles of the polygons left when the edges ``removed`` are erased from ``t``."""
    gone = set(removed)
    seen: set[int] = set()
    cells = []
    for face in t.faces:
        for h in face:
            if h in seen or t.edge(h) in gone:
                continue
            cycle = []
            g = h
            while g not in seen:
                seen.add(g)
                cycle.append(g)
                g = t.next(g)
                while t.edge(g) in gone:  # turn around the removed edge into the next triangle
                    g = t.next(~g)
            cells.append(tuple(cycle))
    return cells


def format_cycle(cycle: tuple[int, ...]) -> str:
    return "(" + ",".join(half_edge_label(h) for h in cycle) + ")"


class SurfaceFan:
    """The secondary fan of a decorated surface (see :func:`secondary_fan`).

    ``rays`` are primitive integer vectors sorted lexicographically; ``maximal_cones`` are
    :class:`FanCone` sorted by their ray indices; the numbering of punctures (coordinates) is
    the input surface's.
    """

    def __init__(self, surface: DecoratedTriangulation, rays: list[IntVector], cones: list[FanCone], seconds: float,
                 crossings: int | None = None):
        self.surface = surface
        self.rays = rays
        self.maximal_cones = cones
        self.seconds = seconds
        self.crossings = crossings  # facets crossed by the flip algorithm (and checked), if known

    @property
    def ambient_dim(self) -> int:
        return self.surface.num_punctures

    @cached_property
    def faces(self) -> dict[frozenset[int], int]:
        """Every non-zero cone of the fan, as a set of ray indices, with its dimension (each
        face once, top down from the maximal cones' facets: :func:`fan_faces`)."""
        with paused_garbage_collector():
            return fan_faces(self._cones_for_faces(), 0, lowest=1)[0]

    @cached_property
    def f_vector(self) -> tuple[int, ...]:
        """Numbers of cones of dimension 1, 2, ..., n (the zero cone left out, as polymake does),
        counted without holding every face (:func:`fan_f_vector`)."""
        return self.count_faces()

    def count_faces(self, progress: ProgressCallback | None = None) -> tuple[int, ...]:
        """:attr:`f_vector`, computed now (once) with ``progress(faces done, faces known)``."""
        if "f_vector" in self.__dict__:
            return self.__dict__["f_vector"]
        if "faces" in self.__dict__:
            counts = [0] * self.ambient_dim
            for dim in self.faces.values():
                counts[dim - 1] += 1
            result = tuple(counts)
        else:
            with paused_garbage_collector():
                by_dim = fan_f_vector(self._cones_for_faces(), 0, 1, progress)
            result = tuple(by_dim.get(d, 0) for d in range(1, self.ambient_dim + 1))
        self.__dict__["f_vector"] = result
        return result

    def _cones_for_faces(self):
        return ((c.ray_indices, self.ambient_dim, [f.rays for f in c.facets]) for c in self.maximal_cones)

    def boundary_facets(self) -> list[frozenset[int]]:
        """Facets of maximal cones that lie in the orthant's boundary."""
        return sorted({f.rays for c in self.maximal_cones for f in c.facets if f.in_boundary}, key=sorted)

    def interior_facets(self) -> dict[frozenset[int], list[int]]:
        """Each interior facet with the maximal cones it belongs to."""
        result: dict[frozenset[int], list[int]] = {}
        for index, c in enumerate(self.maximal_cones):
            for f in c.facets:
                if not f.in_boundary:
                    result.setdefault(f.rays, []).append(index)
        return result

    def facets_needing_several_flips(self) -> list[frozenset[int]]:
        """Interior facets where more than one edge is weakly Delaunay (seen from either side)."""
        return sorted({f.rays for c in self.maximal_cones for f in c.facets if not f.in_boundary and len(f.weakly_delaunay) > 1}, key=sorted)

    def facets_with_noncommuting_flips(self) -> list[frozenset[int]]:
        """Interior facets whose weakly Delaunay edges include two that share a triangle, so
        that flipping them in different orders differs (thesis, 5.2)."""
        found = set()
        for c in self.maximal_cones:
            t = c.triangulation
            for f in c.facets:
                if f.in_boundary:
                    continue
                faces = [{t.face(e), t.face(~e)} for e in f.weakly_delaunay]
                if any(faces[i] & faces[j] for i in range(len(faces)) for j in range(i)):
                    found.add(f.rays)
        return sorted(found, key=sorted)

    def cone_sets(self) -> set[frozenset[IntVector]]:
        """The maximal cones as sets of their rays (for comparing fans exactly)."""
        return {frozenset(self.rays[i] for i in c.ray_indices) for c in self.maximal_cones}

    def summary(self) -> dict[str, object]:
        return {
            "punctures": self.ambient_dim,
            "genus": self.surface.genus,
            "edges": self.surface.num_edges,
            "maximal cones": len(self.maximal_cones),
            "rays": len(self.rays),
            "f-vector": " ".join(map(str, self.f_vector)),
            "facets needing several flips": len(self.facets_needing_several_flips()),
            "facets with non-commuting flips": len(self.facets_with_noncommuting_flips()),
            "time": f"{self.seconds:.2f} s",
        }


def first_maximal_cone(surface: DecoratedTriangulation) -> DecoratedTriangulation:
    """A triangulation with a full-dimensional cone, from any starting triangulation: the
    flip algorithm at ``(1,...,1) + t e_1 + t^2 e_2 + ...``."""
    n = surface.num_punctures
    start, _ = flip_to_delaunay(surface, PerturbedWeight(tuple(surface.backend.one for _ in range(n))))
    return start


def secondary_fan(
    surface: DecoratedTriangulation, progress: ProgressCallback | None = None, cross_every_facet: bool = False
) -> SurfaceFan:
    """The complete secondary fan of ``surface`` in the orthant of horocycle lengths.

    A facet is crossed (flip algorithm plus one exact cone computation) only when no known
    maximal cone has it as a facet yet; otherwise the cone that has it is its neighbour, as
    every interior facet of a fan lies in exactly two maximal cones.  So a fan with ``N``
    maximal cones costs ``N - 1`` crossings.  ``cross_every_facet=True`` crosses every
    interior facet anyway and checks that it arrives where the fan structure says (slower;
    a self-test; :attr:`SurfaceFan.crossings` counts them).  ``progress(done, known)`` is
    called after each maximal cone (``known`` grows as cones are found).
    """
    with paused_garbage_collector():
        return _secondary_fan(surface, progress, cross_every_facet)


def _secondary_fan(surface: DecoratedTriangulation, progress: ProgressCallback | None, cross_every_facet: bool) -> SurfaceFan:
    started = time.perf_counter()
    start = TriangulationCone(first_maximal_cone(surface))
    if not start.cone.is_full_dimensional:
        raise InternalError("the perturbed flip algorithm from (1,...,1) ended at a cone that is not full-dimensional")
    ray_index: dict[IntVector, int] = {}
    found: list[TriangulationCone] = []
    ray_lists: list[tuple[int, ...]] = []
    index_of: dict[tuple, int] = {}
    # facet (global ray set) -> (that set, the known cones having it): one set object per facet
    owners: dict[frozenset[int], tuple[frozenset[int], list[int]]] = {}
    facet_keys: list[list[frozenset[int]]] = []  # per cone, its facets' global ray sets
    queue: deque[int] = deque()

    def discover(tc: TriangulationCone) -> int:
        index = len(found)
        found.append(tc)
        index_of[tc.cone.key] = index
        rays = tuple([ray_index.setdefault(r, len(ray_index)) for r in tc.cone.rays])
        ray_lists.append(rays)
        keys = []
        for mask in tc.cone.facet_masks:
            key = frozenset([rays[j] for j in bit_indices(mask)])
            key, having = owners.setdefault(key, (key, []))
            keys.append(key)
            having.append(index)
            if len(having) > 2:
                raise InternalError("three maximal cones share a facet: the cones found do not form a fan")
        facet_keys.append(keys)
        queue.append(index)
        return index

    discover(start)
    facets: list[list[FanFacet]] = []
    crossings = 0
    while queue:
        current = queue.popleft()
        tc = found[current]
        cone = tc.cone
        records = []
        for i, normal in enumerate(cone.facets):
            rays = facet_keys[current][i]
            weak = tc.weakly_delaunay_on_facet(i)
            if tc.facet_in_orthant_boundary(i):
                records.append(FanFacet(rays, normal, None, weak))
                continue
            others = [c for c in owners[rays][1] if c != current]
            if others and not cross_every_facet:
                records.append(FanFacet(rays, normal, others[0], weak))  # crossed from the other side
                continue
            other, flips = tc.cross(i)
            crossings += 1
            key = other.cone.key
            if key in index_of:
                neighbour = index_of[key]
                if neighbour not in others:
                    raise InternalError("crossing a facet reached a known cone that does not have that facet")
            else:
                if others:
                    raise InternalError("crossing a facet reached a new cone, but a known cone already has that facet")
                neighbour = discover(other)
                if current not in owners[rays][1]:
                    raise InternalError("the cone across a facet does not have that facet as a facet")
            records.append(FanFacet(rays, normal, neighbour, weak, tuple(flips)))
        facets.append(records)
        tc.release_crossing_data()
        if progress is not None:
            progress(len(facets), len(found))
    owners.clear()
    index_of.clear()
    fan = _canonical_fan(surface, found, ray_lists, facets, ray_index, time.perf_counter() - started)
    fan.crossings = crossings
    return fan


def _canonical_fan(surface, found, ray_lists, facets, ray_index, seconds) -> SurfaceFan:
    old_rays = sorted(ray_index, key=ray_index.__getitem__)
    order = sorted(range(len(old_rays)), key=lambda i: old_rays[i])
    new_of_old = {old: new for new, old in enumerate(order)}
    rays = [old_rays[i] for i in order]
    cone_keys = [tuple(sorted(new_of_old[i] for i in rl)) for rl in ray_lists]
    cone_order = sorted(range(len(found)), key=lambda i: cone_keys[i])
    new_cone = {old: new for new, old in enumerate(cone_order)}
    cones = []
    renamed: dict[frozenset[int], frozenset[int]] = {}  # one set object per facet, shared by its two cones
    for old in cone_order:
        tc = found[old]
        local_to_global = tuple(new_of_old[i] for i in ray_lists[old])
        old_facets, facets[old] = facets[old], []  # freed as we go
        records = [
            FanFacet(
                _renamed(renamed, f.rays, new_of_old),
                f.normal,
                None if f.neighbour is None else new_cone[f.neighbour],
                f.weakly_delaunay,
                f.flip_sequence,
            )
            for f in old_facets
        ]
        cones.append(FanCone(tc.cone, local_to_global, tc.triangulation, tc.trivial_edges, records))
    return SurfaceFan(surface, rays, cones, seconds)


def _renamed(renamed: dict[frozenset[int], frozenset[int]], rays: frozenset[int], new_of_old: dict[int, int]) -> frozenset[int]:
    """``rays`` renumbered; the second time a facet's set is asked for (its other cone), the
    same object as the first, and forgotten."""
    if rays in renamed:
        return renamed.pop(rays)
    result = renamed[rays] = frozenset(new_of_old[i] for i in rays)
    return result

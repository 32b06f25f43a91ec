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
from typing import Any, Optional, Sequence

from ..errors import InputError, InternalError
from ..polyhedra.fan import Fan, FanCone, FanFacet
from ..polyhedra.fan_builder import FanBuilder
from ..surface.delaunay import PerturbedWeight, flip_to_delaunay
from ..surface.triangulation import DecoratedTriangulation, half_edge_label
from .triangulation_cone import TriangulationWithCone
from ..progress import ProgressCallback

__all__ = ["SurfaceFan", "secondary_fan", "first_maximal_cone", "epstein_penner_cells"]

IntVector = tuple[int, ...]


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


class SurfaceFan(Fan):
    """The secondary fan of a decorated surface (see :func:`secondary_fan`): a
    :class:`~hyperfan.polyhedra.fan.Fan` in the orthant of horocycle lengths whose
    :attr:`fan_cones` carry, per maximal cone, a triangulation Delaunay on it and its edges
    weakly Delaunay on the whole cone, and per facet the thesis' flips and the flips that
    crossed it.

    ``rays`` are primitive integer vectors sorted lexicographically; the maximal cones are
    sorted by their ray indices; the numbering of punctures (coordinates) is the input
    surface's.  ``orbits`` is set when the fan was traversed by orbits of its isometry group
    (:func:`hyperfan.secondary.orbits.symmetric_fan`).
    """

    support = "orthant"
    full_dimensional = True

    def __init__(self, surface: DecoratedTriangulation, rays: Sequence[IntVector], cones: Sequence[FanCone], seconds: float = 0.0,
                 orbits: Any = None, crossings: int | None = None):
        self._init_known(rays, cones, (), surface.num_punctures)
        self.surface = surface
        self.seconds = seconds
        self.orbits = orbits
        self.crossings = crossings  # facets crossed by the flip algorithm (and checked), if known

    def __repr__(self) -> str:
        return f"<SurfaceFan of {self.surface!r}: {len(self.fan_cones)} maximal cones, {len(self.rays)} rays, f-vector {self.f_vector}>"

    def epstein_penner_cells(self, index: int) -> list[tuple[int, ...]]:
        """The cells of the Epstein-Penner decomposition on maximal cone ``index``: its
        triangulation with the edges weakly Delaunay on the whole cone removed."""
        c = self.fan_cones[index]
        return epstein_penner_cells(c.triangulation, c.removed_edges)

    def cone_containing(self, point: Sequence[Any]) -> Optional[int]:
        """The maximal cone whose triangulation is Delaunay at the decoration ``point``
        (horocycle lengths, all ``>= 0``, not all 0): the flip algorithm from the surface at
        the perturbed weight ``point + t e_1 + t^2 e_2 + ...`` ends at a triangulation whose
        cone is full-dimensional and contains ``point``; the Epstein-Penner decomposition at
        ``point`` is that triangulation with the edges weakly Delaunay at ``point`` removed.
        The cone is found by its canonical form (a dictionary look-up), not by a scan.
        ``None`` for a point outside the orthant."""
        numbers = self.surface.backend
        weight = tuple(numbers.parse(x) if isinstance(x, str) else x for x in point)
        if len(weight) != self.ambient_dim:
            raise InputError(f"a decoration of this surface has {self.ambient_dim} horocycle lengths, not {len(weight)}")
        if any(x < 0 for x in weight) or not any(weight):
            return None
        t, _ = flip_to_delaunay(self.surface, PerturbedWeight(weight))
        index = self._index_of_cone.get(TriangulationWithCone(t).cone.key)
        if index is None:
            raise InternalError("the flip algorithm ended at a cone that is not a maximal cone of the fan")
        return index

    def interior_facets(self) -> dict[frozenset[int], list[int]]:
        """Each interior facet with the maximal cones it belongs to."""
        result: dict[frozenset[int], list[int]] = {}
        for index, c in enumerate(self.fan_cones):
            for f in c.facets:
                if not f.in_boundary:
                    result.setdefault(f.rays, []).append(index)
        return result

    def facets_needing_several_flips(self) -> list[frozenset[int]]:
        """Interior facets where more than one edge is weakly Delaunay (seen from either side)."""
        return sorted({f.rays for c in self.fan_cones for f in c.facets if not f.in_boundary and len(f.weakly_delaunay) > 1}, key=sorted)

    def facets_with_noncommuting_flips(self) -> list[frozenset[int]]:
        """Interior facets whose weakly Delaunay edges include two that share a triangle, so
        that flipping them in different orders differs (thesis, 5.2)."""
        found = set()
        for c in self.fan_cones:
            t = c.triangulation
            for f in c.facets:
                if f.in_boundary:
                    continue
                faces = [{t.face(e), t.face(~e)} for e in f.weakly_delaunay]
                if any(faces[i] & faces[j] for i in range(len(faces)) for j in range(i)):
                    found.add(f.rays)
        return sorted(found, key=sorted)

    def summary(self) -> dict[str, object]:
        return {
            "punctures": self.ambient_dim,
            "genus": self.surface.genus,
            "edges": self.surface.num_edges,
            "maximal cones": len(self.fan_cones),
            "rays": len(self.rays),
            "f-vector": " ".join(map(str, self.f_vector)),
            "facets needing several flips": len(self.facets_needing_several_flips()),
            "facets with non-commuting flips": len(self.facets_with_noncommuting_flips()),
            **(self.orbits.summary() if self.orbits is not None else {}),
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
    return _secondary_fan(surface, progress, cross_every_facet)


def _secondary_fan(surface: DecoratedTriangulation, progress: ProgressCallback | None, cross_every_facet: bool) -> SurfaceFan:
    started = time.perf_counter()
    start = TriangulationWithCone(first_maximal_cone(surface))
    if not start.cone.is_full_dimensional:
        raise InternalError("the perturbed flip algorithm from (1,...,1) ended at a cone that is not full-dimensional")
    builder = FanBuilder()
    owners, facet_keys = builder.owners, builder.facet_keys
    found: list[TriangulationWithCone] = []
    queue: deque[int] = deque()

    def discover(tc: TriangulationWithCone) -> int:
        found.append(tc)
        queue.append(builder.add_masks(tc.cone.rays, tc.cone.facet_masks))
        return len(found) - 1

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
            neighbour = builder.find(other.cone.rays)
            if neighbour is not None:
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
    fan = _canonical_fan(surface, builder, found, facets, time.perf_counter() - started)
    fan.crossings = crossings
    return fan


def _canonical_fan(surface, builder: FanBuilder, found, facets, seconds) -> SurfaceFan:
    """The fan numbered canonically (:meth:`FanBuilder.numbering`), its facets' records
    renumbered (the facet records are freed as they are renumbered)."""
    numbering = builder.numbering()
    builder.owners.clear()
    new_cone = numbering.new_cone
    cones = []
    for old in numbering.cone_order:
        tc = found[old]
        old_facets, facets[old] = facets[old], []  # freed as we go
        records = [
            FanFacet(
                numbering.facet(old, i),
                f.normal,
                None if f.neighbour is None else new_cone[f.neighbour],
                f.weakly_delaunay,
                f.flip_sequence,
            )
            for i, f in enumerate(old_facets)
        ]
        cones.append(FanCone(tc.cone, numbering.local_rays(old), records, tc.triangulation, tc.trivial_edges))
    return SurfaceFan(surface, numbering.rays, cones, seconds)

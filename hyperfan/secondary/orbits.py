"""The secondary fan traversed by orbits of the isometry group (:mod:`.isometries`).

:func:`symmetric_fan` runs the plain breadth-first traversal on orbits: it crosses facets of
one maximal cone per orbit only, and registers every member of each new orbit with the one
fan builder (:class:`~hyperfan.polyhedra.fan_builder.FanBuilder`; their rays are the
representative's, permuted), so that a facet shared with a known cone is never crossed.
Members' triangulations are the representative's with the punctures renamed (the same arcs
moved by the isometry; their lengths are those of the moved decoration ``f_* d``, which is
why only the normalised edge forms, hence the cone, are the same as for the input
decoration).  The full fan is assembled and checked like a reverse-search result
(:mod:`.assembly`: every interior facet in exactly two cones); it is a
:class:`~hyperfan.secondary.traversal.SurfaceFan` whose ``orbits`` hold the group, one
record per orbit with its size, and the number of facets crossed.

>>> from hyperfan.surface.library import tetrahedron
>>> fan = symmetric_fan(tetrahedron())
>>> len(fan.maximal_cones), len(fan.orbits.representatives), fan.orbits.crossings
(47, 5, 4)
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Sequence

from ..errors import InternalError
from ..polyhedra.fan_builder import FanBuilder
from ..surface.formats import from_data
from ..surface.triangulation import DecoratedTriangulation
from .assembly import assemble_fan
from .isometries import IsometryGroup, Permutation, act, closure, isometry_group, rename_punctures
from .records import ConeRecord
from .traversal import SurfaceFan, first_maximal_cone
from .triangulation_cone import TriangulationWithCone

__all__ = ["Orbits", "symmetric_fan", "expand_orbits", "orbit_records", "image_record", "cycles_text"]


@dataclass
class Orbits:
    """How a fan was traversed by orbits: the isometry group, one record per orbit of
    maximal cones with the orbit's size, and the number of facets crossed."""

    group: IsometryGroup | None
    representatives: list[tuple[ConeRecord, int]]
    crossings: int
    permutations: list[Permutation]

    def generators(self) -> list[Permutation]:
        from .isometries import generators_of

        return self.group.generators() if self.group is not None else generators_of(self.permutations)

    def summary(self) -> dict[str, object]:
        result: dict[str, object] = {}
        if self.group is not None:
            result["isometries"] = f"{self.group.order} ({self.group.orientation_reversing} orientation-reversing)"
        result["acting on the fan"] = f"{len(self.permutations)} permutations of the punctures"
        result["generators"] = " ".join(cycles_text(g) for g in self.generators()) or "none"
        result["orbits of maximal cones"] = len(self.representatives)
        result["facets crossed"] = self.crossings
        return result


def cycles_text(sigma: Permutation) -> str:
    """A permutation in cycle notation, fixed points left out (``()`` for the identity)."""
    seen, out = set(), []
    for v in range(len(sigma)):
        if v in seen or sigma[v] == v:
            continue
        cycle, w = [], v
        while w not in seen:
            seen.add(w)
            cycle.append(w)
            w = sigma[w]
        out.append("(" + " ".join(map(str, cycle)) + ")")
    return "".join(out) or "()"


def _record_of(tc: TriangulationWithCone, flips: dict[int, tuple[int, ...]]) -> ConeRecord:
    cone = tc.cone
    facets = []
    for i, normal in enumerate(cone.facets):
        facets.append(
            (
                normal,
                tuple(sorted(cone.facet_incidences[i])),
                tc.facet_in_orthant_boundary(i),
                tc.weakly_delaunay_on_facet(i),
                flips.get(i),
            )
        )
    return ConeRecord(list(cone.rays), facets, tc.triangulation, tc.trivial_edges)


def image_record(record: ConeRecord, sigma: Permutation, backend: Any = None) -> ConeRecord:
    """The record of the cone ``sigma . C`` from the record of ``C``."""
    moved = [act(sigma, r) for r in record.rays]
    order = sorted(range(len(moved)), key=lambda i: moved[i])
    new_index = {old: new for new, old in enumerate(order)}
    facets = [
        (act(sigma, normal), tuple(sorted(new_index[j] for j in local)), boundary, weak, flips)
        for normal, local, boundary, weak, flips in record.facets
    ]
    t = record.triangulation
    if isinstance(t, dict):
        t = from_data(t, backend)
    moved_t = rename_punctures(t, sigma, check=False)
    return ConeRecord([moved[i] for i in order], facets, moved_t, record.removed_edges)


def symmetric_fan(
    surface: DecoratedTriangulation,
    group: IsometryGroup | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> SurfaceFan:
    """The secondary fan, crossing facets of one maximal cone per orbit of the isometry group
    (see the module docstring); its ``orbits`` say how."""
    started = time.perf_counter()
    group = group or isometry_group(surface)
    perms = group.permutations
    start = TriangulationWithCone(first_maximal_cone(surface))
    if not start.cone.is_full_dimensional:
        raise InternalError("the perturbed flip algorithm from (1,...,1) ended at a cone that is not full-dimensional")
    builder = FanBuilder()
    reps: list[tuple[TriangulationWithCone, int]] = []  # representative, its index in the builder
    sizes: list[int] = []

    def discover(tc: TriangulationWithCone) -> None:
        rays, incidences = tc.cone.rays, tc.cone.facet_incidences
        first = len(builder)
        members = 0
        for s in perms:  # the identity first (the permutations are sorted)
            moved = [act(s, r) for r in rays]
            if members and builder.find(moved) is not None:
                continue  # a member met already, through another permutation
            builder.add(moved, incidences)
            members += 1
        reps.append((tc, first))
        sizes.append(members)

    discover(start)
    records: list[tuple[ConeRecord, int]] = []
    crossings = 0
    index = 0
    while index < len(reps):
        tc, own = reps[index]
        flips: dict[int, tuple[int, ...]] = {}
        for i in range(len(tc.cone.facets)):
            if tc.facet_in_orthant_boundary(i) or builder.others(own, i):
                continue  # the boundary, or the cone across is known (a member of a known orbit)
            other, flip_list = tc.cross(i)
            crossings += 1
            flips[i] = tuple(flip_list)
            if builder.find(other.cone.rays) is not None:
                raise InternalError("crossing a facet reached a known orbit whose members do not have that facet")
            discover(other)
            if not builder.others(own, i):
                raise InternalError("the cone across a facet does not have that facet as a facet")
        records.append((_record_of(tc, flips), sizes[index]))
        index += 1
        if progress is not None:
            progress(index, len(reps))
    representatives = [record for record, _ in records]
    full = orbit_records(representatives, perms, surface.backend)
    fan = assemble_fan(surface, full, 0.0, orbits=(representatives, perms))
    fan.seconds = time.perf_counter() - started
    fan.orbits = Orbits(group, records, crossings, perms)
    return fan


def expand_orbits(surface: DecoratedTriangulation, generators: Sequence[Permutation], representatives: Sequence[tuple[ConeRecord, int]]) -> SurfaceFan:
    """The full fan of orbit representatives under the group these permutations generate
    (what a ``hyperfan-fan-orbits/1`` file holds, :mod:`hyperfan.io.orbits`)."""
    group = sorted(closure([tuple(g) for g in generators], surface.num_punctures))
    records = [record for record, _ in representatives]
    fan = assemble_fan(surface, orbit_records(records, group, surface.backend), 0.0, orbits=(records, group))
    fan.orbits = Orbits(None, list(representatives), 0, group)
    return fan


def orbit_records(representatives: Iterable[ConeRecord], group: Sequence[Permutation], backend: Any = None) -> list[ConeRecord]:
    """The records of every cone of the orbits of ``representatives``, each cone once."""
    full = []
    for record in representatives:
        seen = set()
        for sigma in group:
            image = image_record(record, sigma, backend)
            if tuple(image.rays) not in seen:
                seen.add(tuple(image.rays))
                full.append(image)
    return full

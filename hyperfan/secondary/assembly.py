"""The secondary fan of a complete collection of cone records, checked.

Reverse search (:mod:`.reverse_search`), its parallel runs, streamed fan files and orbit
expansions produce :class:`~.records.ConeRecord` objects in any order; :func:`assemble_fan`
hands them to the one fan builder (:class:`~hyperfan.polyhedra.fan_builder.FanBuilder`),
which finds neighbours through shared facets, numbers everything canonically and checks that
the collection is a complete fan closed under crossing interior facets, with no cone twice.
"""

from __future__ import annotations

from typing import Iterable, Sequence

from ..errors import InternalError
from ..polyhedra.fan import FanCone, FanFacet
from ..polyhedra.fan_builder import FanBuilder
from ..surface.triangulation import DecoratedTriangulation
from .isometries import act
from .records import ConeRecord, cone_of, triangulation_of
from .traversal import SurfaceFan

__all__ = ["assemble_fan"]


def assemble_fan(
    surface: DecoratedTriangulation,
    records: Iterable[ConeRecord],
    seconds: float,
    check: bool = True,
    orbits: tuple[Sequence[ConeRecord], Sequence[tuple[int, ...]]] | None = None,
) -> SurfaceFan:
    """The :class:`SurfaceFan` of a complete collection of cone records (in any order).

    Rays get global indices (sorted), cones are sorted by their ray indices, neighbours are
    found through shared facets.  ``check`` verifies that the collection is a complete fan
    closed under crossing interior facets, with no cone twice (see the module docstring).
    ``orbits``: the records are the orbits of these representatives under this group of
    coordinate permutations (the f-vector is then counted from the representatives).
    """
    n = surface.num_punctures
    records = list(records)
    builder = FanBuilder()
    try:
        for rec in records:
            builder.add(rec.rays, [local for _, local, *_ in rec.facets])
    except InternalError as error:
        if "found twice" in str(error):
            raise InternalError("reverse search found a maximal cone twice: the parent graph is not a tree") from None
        raise
    if check:
        builder.check_closed(lambda k, i: records[k].facets[i][2])
    numbering = builder.numbering()
    cones = []
    for k in numbering.cone_order:
        rec = records[k]
        facet_records = [
            FanFacet(numbering.facet(k, i), normal, None if boundary else numbering.neighbour(k, i), weak, flips or ())
            for i, (normal, local, boundary, weak, flips) in enumerate(rec.facets)
        ]
        triangulation = triangulation_of(rec.triangulation, surface.backend)
        cones.append(FanCone(cone_of(rec, n), numbering.local_rays(k), facet_records, triangulation, rec.removed_edges))
    fan = SurfaceFan(surface, numbering.rays, cones, seconds)
    if check and orbits is not None:
        covered = sum(len({tuple(sorted(act(sigma, r) for r in rec.rays)) for sigma in orbits[1]}) for rec in orbits[0])
        if covered != len(records):
            raise InternalError("the orbits of the representatives are not the cones assembled")
    return fan

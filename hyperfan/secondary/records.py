"""Cone records: one maximal cone of a secondary fan as plain, JSON-ready data.

A record names its rays by their vectors, not by global indices, so it needs no knowledge
of the other cones: what a reverse-search worker sends back, what a line of the streamed fan
file holds (:mod:`hyperfan.io.stream`), and what an orbit representative is
(:mod:`.orbits`).  :mod:`.assembly` turns a complete collection of them into the
:class:`~hyperfan.secondary.traversal.SurfaceFan`; :func:`records_of_fan` goes back.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Optional

from ..numbers import get_backend
from ..polyhedra.cone import Cone
from ..surface.formats import from_data, to_data
from ..surface.triangulation import DecoratedTriangulation, parse_cycles

__all__ = ["ConeRecord", "records_of_fan"]

IntVector = tuple[int, ...]


@dataclass
class ConeRecord:
    """One maximal cone as reverse search reports it: plain data, JSON-ready, no global indices.

    ``rays``: the cone's primitive rays (sorted); ``facets``: per facet ``(normal, local ray
    indices, in_boundary, weakly_delaunay, flips)`` where ``flips`` is ``None`` when the facet was
    not crossed from this side; ``triangulation``: hyperfan surface data of a triangulation
    Delaunay on the cone; ``removed_edges``: its edges weakly Delaunay on the whole cone.
    ``lower_dimensional``: fingerprints of intermediate triangulations of multi-flip
    crossings whose cones are not full-dimensional, as ``(fingerprint, dimension)`` (only
    collected on request, for the census).
    """

    rays: list[IntVector]
    facets: list[tuple[IntVector, tuple[int, ...], bool, tuple[int, ...], Optional[tuple[int, ...]]]]
    triangulation: dict[str, Any] | DecoratedTriangulation  # surface data, or the object itself
    removed_edges: tuple[int, ...]
    lower_dimensional: tuple[tuple[str, int], ...] = ()

    def to_json(self) -> dict[str, Any]:
        t = self.triangulation
        data: dict[str, Any] = {
            "rays": [list(r) for r in self.rays],
            "triangulation": t if isinstance(t, dict) else to_data(t),
            "removed_edges": list(self.removed_edges),
            "facets": [
                {
                    "normal": list(normal),
                    "rays": list(rays),
                    "boundary": boundary,
                    "weakly_delaunay": list(weak),
                    "flips": None if flips is None else list(flips),
                }
                for normal, rays, boundary, weak, flips in self.facets
            ],
        }
        if self.lower_dimensional:
            data["lower_dimensional"] = [list(x) for x in self.lower_dimensional]
        return data

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "ConeRecord":
        return cls(
            [tuple(r) for r in data["rays"]],
            [
                (
                    tuple(f["normal"]),
                    tuple(f["rays"]),
                    bool(f["boundary"]),
                    tuple(f["weakly_delaunay"]),
                    None if f["flips"] is None else tuple(f["flips"]),
                )
                for f in data["facets"]
            ],
            data["triangulation"],
            tuple(data["removed_edges"]),
            tuple((str(a), int(b)) for a, b in data.get("lower_dimensional", ())),
        )


@lru_cache(maxsize=1 << 16)
def _parsed_length(numbers: Any, text: Any) -> Any:
    # The cones of a fan share most of their lengths (a flip changes one), and parsing a
    # fraction string is most of the time of reading a cone; the numbers are immutable.
    return numbers.parse(text)


def triangulation_of(data: dict[str, Any] | DecoratedTriangulation, backend: Any) -> DecoratedTriangulation:
    """A record's triangulation.  Records are hyperfan's own output (``to_data`` of a valid
    triangulation, punctures explicit), so the validation of ``from_data`` is skipped: reading
    is then a few times faster, which matters for fans of 10^4-10^5 cones."""
    if isinstance(data, DecoratedTriangulation):
        return data
    if "punctures" not in data:
        return from_data(data, backend)
    numbers = get_backend(backend)
    lengths = [_parsed_length(numbers, x) if type(x) is str else numbers.parse(x) for x in data["lengths"]]
    return DecoratedTriangulation(parse_cycles(data["triangulation"]), lengths, data["punctures"], numbers, check=False)


def cone_of(record: ConeRecord, ambient_dim: int) -> Cone:
    # Rays and facet normals are the cone's canonical (exact) data; the facets are re-derived
    # from the normals as candidates, without another double description.
    return Cone(record.rays, (), [normal for normal, *_ in record.facets], ambient_dim)


def records_of_fan(fan: Any) -> list[ConeRecord]:
    """The cone records of a fan (for writing it as a stream)."""
    records = []
    for c in fan.fan_cones:
        local_of = {g: i for i, g in enumerate(c.ray_indices)}
        facets = [
            (
                f.normal,
                tuple(sorted(local_of[g] for g in f.rays)),
                f.in_boundary,
                f.weakly_delaunay,
                f.flip_sequence or None,
            )
            for f in c.facets
        ]
        records.append(ConeRecord([fan.rays[g] for g in c.ray_indices], facets, to_data(c.triangulation), c.removed_edges))
    return records

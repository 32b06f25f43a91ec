"""Face lattices of cones and fans, built once from ray-facet incidences.

A face is named by the set of indices of its rays (Sage's convention): for a cone, indices
into :attr:`Cone.rays`; for a fan, indices into :attr:`Fan.rays`.  The minimal face (the
origin, or the lineality space of a cone that is not pointed) is the empty set.  Faces are
sorted by dimension, then by their sorted ray indices, so the minimal face comes first and
the maximal ones last; ``covers[i]`` lists the faces one dimension lower that face ``i``
contains (its facets), which is the Hasse diagram.

>>> from hyperfan.polyhedra.cone import Cone
>>> lattice = Cone.orthant(3).face_lattice
>>> lattice.f_vector
(1, 3, 3, 1)
>>> [sorted(lattice.faces[j]) for j in lattice.covers[-1]]
[[0, 1], [0, 2], [1, 2]]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

__all__ = ["FaceLattice", "build_face_lattice", "cone_faces"]


@dataclass(frozen=True)
class FaceLattice:
    """Faces (ray index sets), their dimensions and the covering relation."""

    faces: tuple[frozenset[int], ...]
    dims: tuple[int, ...]
    covers: tuple[tuple[int, ...], ...]

    def __len__(self) -> int:
        return len(self.faces)

    def index(self, face: Iterable[int]) -> int:
        """Position of the face with these rays (``KeyError`` if it is not a face)."""
        return self._positions[frozenset(face)]

    @property
    def _positions(self) -> dict[frozenset[int], int]:
        cached = self.__dict__.get("_positions_cache")
        if cached is None:
            cached = {face: i for i, face in enumerate(self.faces)}
            object.__setattr__(self, "_positions_cache", cached)
        return cached

    def __contains__(self, face: object) -> bool:
        return isinstance(face, (set, frozenset)) and frozenset(face) in self._positions

    def faces_of_dim(self, dim: int) -> tuple[frozenset[int], ...]:
        return tuple(f for f, d in zip(self.faces, self.dims) if d == dim)

    def covered_by(self, index: int) -> tuple[int, ...]:
        """The faces one dimension higher that contain face ``index``."""
        return tuple(j for j, below in enumerate(self.covers) if index in below)

    @property
    def f_vector(self) -> tuple[int, ...]:
        """Number of faces of each dimension, from the minimal face's up to the maximal one."""
        low, high = min(self.dims), max(self.dims)
        counts = [0] * (high - low + 1)
        for d in self.dims:
            counts[d - low] += 1
        return tuple(counts)


def build_face_lattice(dims: dict[frozenset[int], int], covers: dict[frozenset[int], set[frozenset[int]]]) -> FaceLattice:
    """The lattice with these faces (face -> dimension) and covering relations (face -> the
    faces it covers), sorted by dimension and rays."""
    ordered = sorted(dims, key=lambda f: (dims[f], sorted(f)))
    position = {face: i for i, face in enumerate(ordered)}
    return FaceLattice(
        tuple(ordered),
        tuple(dims[f] for f in ordered),
        tuple(tuple(sorted(position[g] for g in covers.get(f, ()))) for f in ordered),
    )


def cone_faces(top: frozenset[int], top_dim: int, facets: Iterable[frozenset[int]], bottom_dim: int) -> tuple[dict[frozenset[int], int], dict[frozenset[int], set[frozenset[int]]]]:
    """Faces of a cone from its ray-facet incidences: the facets of a face G are the maximal
    sets among the ``G & F`` (F a facet of the cone) other than G; dimensions drop by one at
    each cover.  Cost: (number of faces) x (number of facets) intersections of bit sets.
    """
    masks = [sum(1 << i for i in f) for f in facets]
    top_mask = sum(1 << i for i in top)
    dims = {top_mask: top_dim}
    covers: dict[int, list[int]] = {}
    frontier = [top_mask]
    while frontier:
        new = []
        for face in frontier:
            if dims[face] == bottom_dim:
                continue
            candidates = sorted({face & f for f in masks} - {face}, key=lambda m: -m.bit_count())
            below: list[int] = []
            for c in candidates:
                if not any(c & b == c for b in below):
                    below.append(c)
            covers[face] = below
            for c in below:
                if c not in dims:
                    dims[c] = dims[face] - 1
                    new.append(c)
        frontier = new
    named = {m: frozenset(i for i in range(m.bit_length()) if m >> i & 1) for m in dims}
    return (
        {named[m]: d for m, d in dims.items()},
        {named[m]: {named[c] for c in below} for m, below in covers.items()},
    )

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

from ..numbers.signs import maximal_masks
from ..progress import ProgressCallback

__all__ = ["FaceLattice", "bit_indices", "build_face_lattice", "cone_faces", "fan_faces", "fan_f_vector"]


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
    """Faces of one cone from its ray-facet incidences (see :func:`fan_faces`), with the
    covering relations."""
    return fan_faces([(top, top_dim, facets)], bottom_dim, covers=True)


def fan_faces(
    cones: Iterable[tuple[Iterable[int], int, Iterable[Iterable[int]]]], bottom_dim: int, covers: bool = False, lowest: int | None = None
) -> tuple[dict[frozenset[int], int], dict[frozenset[int], set[frozenset[int]]]]:
    """Every face of a collection of cones that meet in common faces (a fan, or one cone),
    each once: ``cones`` are ``(ray indices, dimension, facets as ray index sets)`` with global
    ray indices; ``bottom_dim`` is the dimension of the minimal face (the lineality space's).

    Top down, and each face once however many cones contain it: the facets of a face ``G``
    of a cone ``C`` are the maximal sets among ``G & F`` (``F`` a facet of ``C``) other than
    ``G``, whichever cone containing ``G`` is used, and a face whose rays are independent
    (as many as its dimension above ``bottom_dim``) is simplicial: its facets drop one ray
    each.  Dimensions drop by one at each cover, so no rank is computed.  Each face is
    worked on as a bit mask over the rays of one cone containing it (small integers) and
    named by the sorted tuple of its global ray indices only to meet it again from another
    cone (the answer names it by the set of those indices).  Cost:
    (number of faces) x (facets of a cone containing each) intersections of bit masks.
    Faces below dimension ``lowest`` (default ``bottom_dim``) are not listed.

    Returns face -> dimension and, with ``covers=True``, face -> the faces it covers.
    """
    dims: dict[frozenset[int], int] = {}
    below_of: dict[frozenset[int], set[frozenset[int]]] = {}
    names: dict[tuple[int, ...], frozenset[int]] = {}

    def named(face: tuple[int, ...]) -> frozenset[int]:
        name = names.get(face)
        if name is None:
            name = names[face] = frozenset(face)
        return name

    def visit(face: tuple[int, ...], dim: int, children: list[tuple[int, ...]] | None) -> None:
        dims[named(face)] = dim
        if covers and children is not None:
            below_of[named(face)] = {named(c) for c in children}

    _walk_faces(cones, bottom_dim, bottom_dim if lowest is None else lowest, visit, covers)
    return dims, below_of


def fan_f_vector(
    cones: Iterable[tuple[Iterable[int], int, Iterable[Iterable[int]]]],
    bottom_dim: int,
    lowest: int,
    progress: ProgressCallback | None = None,
) -> dict[int, int]:
    """The number of faces of each dimension ``>= lowest`` (see :func:`fan_faces`), holding
    only two dimensions' faces at a time: what a fan of 10^5 cones and 10^7 faces needs.
    ``progress(faces done, faces known)`` is called every few thousand faces; the faces of a
    dimension become known as the one above is worked through, so the total grows."""
    return _walk_faces(cones, bottom_dim, lowest, None, False, progress)


PROGRESS_STEP = 4096  # faces between two progress reports


def _walk_faces(cones, bottom_dim: int, lowest: int, visit, with_children: bool, progress=None) -> dict[int, int]:
    """The top-down walk of :func:`fan_faces` and :func:`fan_f_vector`: ``visit(face, dim,
    children)`` is called on every face (if given), ``progress(done, known)`` every
    :data:`PROGRESS_STEP` faces; the number of faces of each dimension is returned.

    A face is named by the sorted tuple of its global ray indices and worked on as a mask
    over the rays of one cone containing it, its host, whose rays are kept sorted so that the
    name of a sub-face is read off its mask.  (Bit masks over all rays as names are quicker on
    small fans but take kilobytes each on a fan with 10^4 rays.)

    Why one long function: this loop runs once per face, 10^7 times on the largest fans (the
    f-vector of ``hyperfan fan``), and its two cases (a simplicial face drops one ray at a
    time; any other face takes the maximal intersections with its host's facets) are inlined
    there, so that no Python call is made per face beyond :func:`maximal_masks` on the
    non-simplicial ones.
    """
    hosts: list[tuple[tuple[int, ...], list[int]]] = []  # per host: its sorted global rays, its facets as local masks
    pending: dict[int, dict[tuple[int, ...], tuple[int, int]]] = {}  # dim -> face -> (host, local mask)
    for rays, dim, facets in cones:
        ids = tuple(sorted(rays))
        local = {r: i for i, r in enumerate(ids)}
        masks = []
        for f in facets:
            m = 0
            for r in f:
                m |= 1 << local[r]
            masks.append(m)
        level = pending.setdefault(dim, {})
        if ids not in level:
            hosts.append((ids, masks))
            level[ids] = (len(hosts) - 1, (1 << len(ids)) - 1)
    counts: dict[int, int] = {}
    done = 0
    for dim in range(max(pending, default=lowest), lowest - 1, -1):
        level = pending.pop(dim, {})
        if level:
            counts[dim] = len(level)
        following = pending.setdefault(dim - 1, {})
        for face, (host, mask) in level.items():
            done += 1
            if progress is not None and done % PROGRESS_STEP == 0:
                progress(done, sum(counts.values()) + len(following))
            if dim == lowest:
                if visit is not None:
                    visit(face, dim, None)
                continue
            ids, facets = hosts[host]
            children = []
            if mask.bit_count() == dim - bottom_dim:  # simplicial: drop one ray
                rest = mask
                for j in range(len(face)):  # face[j] is the ray of the j-th set bit of mask
                    low = rest & -rest
                    child = face[:j] + face[j + 1 :]
                    if child not in following:
                        following[child] = (host, mask ^ low)
                    if with_children:
                        children.append(child)
                    rest ^= low
            else:
                need = dim - 1 - bottom_dim  # a facet of the face spans dim - 1: at least that many rays
                meets = {m for m in (mask & f for f in facets) if m != mask and m.bit_count() >= need}
                for c in maximal_masks(meets):
                    child = tuple([ids[i] for i in bit_indices(c)])
                    if child not in following:
                        following[child] = (host, c)
                    children.append(child)
            if visit is not None:
                visit(face, dim, children if with_children else None)
    if progress is not None:
        progress(done, done)
    return counts


def bit_indices(mask: int) -> list[int]:
    """The positions of the set bits of ``mask``, lowest first.

    >>> bit_indices(0b101100)
    [2, 3, 5]
    """
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out

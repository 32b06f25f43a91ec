"""Isometries of a decorated surface acting on its secondary fan, and a traversal of orbits.

The group
---------

An isometry ``f`` of the hyperbolic surface permutes the punctures (``v -> sigma(v)``) and maps
the Epstein-Penner decomposition of a weight ``w`` (horocycle lengths) to the decomposition of
``sigma . w``, ``(sigma . w)_{sigma(v)} = w_v``; so ``sigma`` maps maximal cones to maximal
cones.  The isometries are found combinatorially on one canonical object: the Epstein-Penner
decomposition ``D`` at **equal horocycle lengths** ``w = (1, ..., 1)``, which every isometry
preserves (it maps horocycles of length 1 to horocycles of length 1).  Not on one of the
triangulations refining ``D``: an isometry need not map such a triangulation to itself.

``D`` is a cell complex of ideal polygons.  An automorphism of it is a bijection of its
half-edges that commutes with the twin map and with ``next`` along the cell boundaries
(orientation-preserving) or takes ``next`` to ``prev`` (orientation-reversing; **both kinds are
included**, each reported with its orientation).  It is an isometry iff it preserves the
shapes of the cells: a decorated ideal polygon is determined up to isometry by the
lambda-lengths between all pairs of its corners, and the decoration with equal horocycle
lengths is canonical, so the invariants compared are ``mu(i, j) = S_i S_j lambda(i, j)^2``
for every pair of corners of every cell, ``S`` being the horocycle lengths (angle sums) of the
input decoration (``mu`` is the squared lambda-length after rescaling every horocycle to length
1, and does not depend on the input decoration; squares avoid square roots).  The lambda-lengths
of the diagonals of a cell are computed by Ptolemy relations from any triangulation of it;
they do not depend on that triangulation.  Adjacent cells are then glued compatibly (an
isometry of decorated geodesics is fixed by their horocycles), so such an automorphism
extends to an isometry of the surface preserving the equal-length horocycles, and every
isometry arises this way.  The search fixes one half-edge ``h0`` and tries every image with
both orientations; the complex is connected, so each try propagates to the whole complex or
fails: ``O(edges^2)`` work.

:func:`brute_force_isometries` counts the same group another way (tests compare): it lists
every triangulation refining ``D`` (all triangulations of all cells, by flips of the diagonals)
and counts all edge-length-preserving combinatorial isomorphisms from one of them to each;
every isometry maps the first to exactly one of them.

The fan sees only the image of the group in the permutations of the punctures (an isometry
fixing every puncture, such as the reflection of the thrice-punctured sphere, acts trivially).

The orbit traversal
-------------------

:func:`symmetric_fan` runs the plain breadth-first traversal on orbits: it crosses facets of
one maximal cone per orbit only, registers the facets of every member of each new orbit (their
rays are the representative's, permuted), so that a facet shared with a known cone is never
crossed.  Members' triangulations are the representative's with the punctures renamed (the
same arcs moved by the isometry; their lengths are those of the moved decoration ``f_* d``,
which is why only the normalised edge forms, hence the cone, are the same as for the input
decoration).  The full fan is assembled and checked like a reverse-search result (every
interior facet in exactly two cones).

>>> from hyperfan.surface.library import tetrahedron
>>> group = isometry_group(tetrahedron())
>>> group.order, group.orientation_reversing, len(group.permutations)
(24, 12, 24)
>>> result = symmetric_fan(tetrahedron())
>>> len(result.fan.maximal_cones), len(result.representatives)
(47, 5)
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Optional, Sequence

from .. import __version__
from ..errors import InternalError
from ..numbers.text import json_dumps
from ..surface.delaunay import edge_forms, flip_to_delaunay
from ..surface.formats import from_data, to_data
from ..surface.triangulation import DecoratedTriangulation
from .checkpoint import atomic_write_text
from .reverse_search import ConeRecord, act, assemble_fan
from .traversal import SurfaceFan, epstein_penner_cells, first_maximal_cone
from .triangulation_cone import TriangulationCone

__all__ = [
    "Decomposition",
    "epstein_penner_decomposition",
    "Isometry",
    "IsometryGroup",
    "isometry_group",
    "brute_force_isometries",
    "SymmetricFan",
    "symmetric_fan",
    "write_orbits",
    "ORBITS_FORMAT",
]

Permutation = tuple[int, ...]
ORBITS_FORMAT = "hyperfan-fan-orbits/1"


# -- the decomposition at equal horocycle lengths ---------------------------------------------


@dataclass
class Decomposition:
    """The Epstein-Penner decomposition at ``w = (1,...,1)``, refined by ``triangulation``."""

    triangulation: DecoratedTriangulation
    removed: frozenset[int]  # edges of the triangulation inside cells
    cells: list[tuple[int, ...]]  # boundary cycles of kept half-edges
    cell_of: dict[int, int]  # kept half-edge -> cell index
    position: dict[int, int]  # kept half-edge -> index in its cell's cycle (its tail corner)
    next_cell: dict[int, int]
    prev_cell: dict[int, int]
    mu: list[dict[tuple[int, int], Any]]  # per cell: (corner i, corner j), i < j -> mu


def _diagonal_positions(t: DecoratedTriangulation, removed: frozenset[int], cycle: Sequence[int]) -> dict[int, int]:
    """Tail corner (index in ``cycle``) of every half-edge of ``t`` inside the cell ``cycle``."""
    k = len(cycle)
    pos = {g: i for i, g in enumerate(cycle)}
    for i in range(k):
        g = t.next(cycle[i - 1])
        while t.edge(g) in removed:
            pos[g] = i
            g = t.next(~g)
        if g != cycle[i]:
            raise InternalError("the cells of the Epstein-Penner decomposition are not consistent")
    return pos


def _polygon_lambdas(
    t: DecoratedTriangulation, removed: frozenset[int], k: int, pos: dict[int, int]
) -> dict[tuple[int, int], Any]:
    """Lambda-lengths between all pairs of corners of a cell, by Ptolemy flips inside it."""
    lam: dict[tuple[int, int], Any] = {}
    triangles: set[frozenset[int]] = set()
    for h, i in pos.items():
        # a diagonal ends where its twin starts; a side of the cell ends at the next corner
        # (its twin may lie on this cell's boundary too, at another corner)
        j = pos[~h] if t.edge(h) in removed else (i + 1) % k
        lam[(min(i, j), max(i, j))] = t.length(h)
        a, b = t.next(h), t.prev(h)
        triangles.add(frozenset((i, pos[a], pos[b])))

    def get(i: int, j: int) -> Any:
        return lam[(min(i, j), max(i, j))]

    for apex in range(k):
        while True:
            far = [tri for tri in triangles if apex not in tri]
            if not far:
                break
            flipped = False
            for t1 in [tri for tri in triangles if apex in tri]:
                a, c = sorted(t1 - {apex})
                for t2 in far:
                    if a in t2 and c in t2:
                        (b,) = t2 - {a, c}
                        value = (get(apex, a) * get(c, b) + get(apex, c) * get(a, b)) / get(a, c)
                        lam[(min(apex, b), max(apex, b))] = value
                        triangles -= {t1, t2}
                        triangles |= {frozenset((apex, a, b)), frozenset((apex, c, b))}
                        flipped = True
                        break
                if flipped:
                    break
            if not flipped:
                raise InternalError("a cell of the Epstein-Penner decomposition is not a triangulated polygon")
    return lam


def epstein_penner_decomposition(surface: DecoratedTriangulation) -> Decomposition:
    """The decomposition at equal horocycle lengths with its cell shapes (``mu``)."""
    n = surface.num_punctures
    one = surface.backend.one
    t, _ = flip_to_delaunay(surface, tuple(one for _ in range(n)))
    removed = frozenset(e for e, form in enumerate(edge_forms(t)) if sum(form) == 0)
    cells = epstein_penner_cells(t, tuple(sorted(removed)))
    cell_of, position, next_cell, prev_cell = {}, {}, {}, {}
    sums = t.angle_sums()
    mu = []
    for c, cycle in enumerate(cells):
        k = len(cycle)
        for i, g in enumerate(cycle):
            cell_of[g] = c
            position[g] = i
            next_cell[g] = cycle[(i + 1) % k]
            prev_cell[g] = cycle[i - 1]
        pos = _diagonal_positions(t, removed, cycle)
        lam = _polygon_lambdas(t, removed, k, pos)
        corner_puncture = [t.tail(g) for g in cycle]
        mu.append(
            {
                (i, j): sums[corner_puncture[i]] * sums[corner_puncture[j]] * value * value
                for (i, j), value in lam.items()
            }
        )
    return Decomposition(t, removed, cells, cell_of, position, next_cell, prev_cell, mu)


# -- automorphisms -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Isometry:
    """An isometry: the permutation of the punctures (``sigma[v]`` is the image of ``v``) and
    whether it reverses the orientation; ``half_edges`` maps the decomposition's half-edges."""

    sigma: Permutation
    reverses_orientation: bool
    half_edges: tuple[tuple[int, int], ...]


def _propagate(
    d: Decomposition, h0: int, image: int, reverse: bool, tail_of: Callable[[int], int], head_of: Callable[[int], int]
) -> Optional[Isometry]:
    phi = {h0: image}
    queue = deque([h0])
    while queue:
        h = queue.popleft()
        g = phi[h]
        for source, target in ((~h, ~g), (d.next_cell[h], d.prev_cell[g] if reverse else d.next_cell[g])):
            if source in phi:
                if phi[source] != target:
                    return None
            else:
                phi[source] = target
                queue.append(source)
    if len(set(phi.values())) != len(phi) or len(phi) != len(d.cell_of):
        return None
    sigma: dict[int, int] = {}
    for h, g in phi.items():
        v, w = tail_of(h), (head_of(g) if reverse else tail_of(g))
        if sigma.setdefault(v, w) != w:
            return None
    # shapes: every pair of corners of every cell
    for c, cycle in enumerate(d.cells):
        corner_image = []
        for g in cycle:
            h = phi[g]
            if reverse:
                h = d.next_cell[h]  # the corner at tail(g) goes to the head of phi(g)
            corner_image.append((d.cell_of[h], d.position[h]))
        target_cell = corner_image[0][0]
        for (i, j), value in d.mu[c].items():
            a, b = corner_image[i][1], corner_image[j][1]
            if d.mu[target_cell][(min(a, b), max(a, b))] != value:
                return None
    perm = tuple(sigma[v] for v in range(len(sigma)))
    return Isometry(perm, reverse, tuple(sorted(phi.items())))


@dataclass
class IsometryGroup:
    """The isometries of a decorated surface (with orientation-reversing ones) and their image
    in the permutations of the punctures, which is the group acting on the fan."""

    isometries: list[Isometry]
    num_punctures: int

    @property
    def order(self) -> int:
        return len(self.isometries)

    @property
    def orientation_reversing(self) -> int:
        return sum(1 for i in self.isometries if i.reverses_orientation)

    @property
    def permutations(self) -> list[Permutation]:
        """The distinct permutations of the punctures (the group acting on the fan), sorted."""
        return sorted({i.sigma for i in self.isometries})

    def generators(self) -> list[Permutation]:
        """A small generating set of :attr:`permutations` (greedy, deterministic)."""
        return generators_of(self.permutations)


def compose(a: Permutation, b: Permutation) -> Permutation:
    """``a`` after ``b``."""
    return tuple(a[b[v]] for v in range(len(b)))


def closure(generators: Iterable[Permutation], degree: int) -> set[Permutation]:
    """The group generated by permutations of ``range(degree)``."""
    gens = list(generators)
    identity = tuple(range(degree))
    group = {identity}
    frontier = [identity]
    while frontier:
        new = []
        for x in frontier:
            for g in gens:
                y = compose(g, x)
                if y not in group:
                    group.add(y)
                    new.append(y)
        frontier = new
    return group


def generators_of(group: Sequence[Permutation]) -> list[Permutation]:
    """A generating set of ``group``: greedily, each element not generated by the ones before."""
    if not group:
        return []
    gens: list[Permutation] = []
    generated = closure(gens, len(group[0]))
    for g in group:
        if g not in generated:
            gens.append(g)
            generated = closure(gens, len(g))
    return gens


def isometry_group(surface: DecoratedTriangulation, orientation_reversing: bool = True) -> IsometryGroup:
    """All isometries of the decorated surface, found on its Epstein-Penner decomposition at
    equal horocycle lengths (see the module docstring)."""
    d = epstein_penner_decomposition(surface)
    t = d.triangulation
    kept = sorted(d.cell_of)
    h0 = kept[0]
    size0 = len(d.cells[d.cell_of[h0]])
    found = []
    for reverse in (False, True) if orientation_reversing else (False,):
        for image in kept:
            if len(d.cells[d.cell_of[image]]) != size0:
                continue
            iso = _propagate(d, h0, image, reverse, t.tail, t.head)
            if iso is not None:
                found.append(iso)
    if not any(i.sigma == tuple(range(surface.num_punctures)) and not i.reverses_orientation for i in found):
        raise InternalError("the identity is not among the isometries found")
    return IsometryGroup(found, surface.num_punctures)


def _triangulation_isomorphisms(a: DecoratedTriangulation, b: DecoratedTriangulation, weights_a, weights_b) -> int:
    """Number of combinatorial isomorphisms ``a -> b`` of both orientations that preserve the
    normalised squared edge lengths (``weights``, per edge)."""
    count = 0
    h0 = 0
    for reverse in (False, True):
        for image in b.half_edges:
            phi = {h0: image}
            queue = deque([h0])
            ok = True
            while queue and ok:
                h = queue.popleft()
                g = phi[h]
                for source, target in ((~h, ~g), (a.next(h), b.prev(g) if reverse else b.next(g))):
                    if source in phi:
                        if phi[source] != target:
                            ok = False
                            break
                    else:
                        phi[source] = target
                        queue.append(source)
            if not ok or len(set(phi.values())) != 2 * a.num_edges:
                continue
            if all(weights_a[a.edge(h)] == weights_b[b.edge(g)] for h, g in phi.items()):
                count += 1
    return count


def brute_force_isometries(surface: DecoratedTriangulation) -> int:
    """The number of isometries, counted without the cell complex (see the module docstring)."""
    n = surface.num_punctures
    one = surface.backend.one
    start, _ = flip_to_delaunay(surface, tuple(one for _ in range(n)))
    sums = start.angle_sums()

    def weights(t: DecoratedTriangulation) -> list[Any]:
        return [sums[t.tail(e)] * sums[t.tail(~e)] * t.lengths[e] * t.lengths[e] for e in range(t.num_edges)]

    def arcs(t: DecoratedTriangulation) -> frozenset:
        # a triangulation refining the decomposition, as a set of arcs: kept edges keep their
        # labels under flips of diagonals; a diagonal is named by its cell and its two corners
        removed = frozenset(e for e, form in enumerate(edge_forms(t)) if sum(form) == 0)
        names = set()
        for cycle in epstein_penner_cells(t, tuple(sorted(removed))):
            first = cycle.index(min(cycle))  # name cells and corners by the smallest kept half-edge
            cycle = cycle[first:] + cycle[:first]
            pos = _diagonal_positions(t, removed, cycle)
            for h, i in pos.items():
                if t.edge(h) in removed:
                    names.add((cycle[0], frozenset((i, pos[~h]))))
        return frozenset(names)

    seen = {arcs(start): start}
    queue = deque([start])
    while queue:
        t = queue.popleft()
        for e, form in enumerate(edge_forms(t)):
            if sum(form) == 0 and not t.is_self_folded(e):
                other = t.flip(e)
                key = arcs(other)
                if key not in seen:
                    seen[key] = other
                    queue.append(other)
    wa = weights(start)
    return sum(_triangulation_isomorphisms(start, t, wa, weights(t)) for t in seen.values())


# -- the orbit traversal -----------------------------------------------------------------------


def orbit_key(rays: Iterable[tuple[int, ...]], group: Sequence[Permutation]) -> tuple:
    rays = list(rays)
    return min(tuple(sorted(act(s, r) for r in rays)) for s in group)


def rename_punctures(t: DecoratedTriangulation, sigma: Permutation, check: bool = True) -> DecoratedTriangulation:
    """The same triangulation with puncture ``v`` renamed ``sigma[v]`` (``check=False`` skips
    the validation, for triangulations known to be valid)."""
    punctures = [(sigma[a], sigma[b]) for a, b in t.punctures()]
    return DecoratedTriangulation(t.faces, t.lengths, punctures=punctures, backend=t.backend, check=check)


def _record_of(tc: TriangulationCone, flips: dict[int, tuple[int, ...]]) -> ConeRecord:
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


@dataclass
class SymmetricFan:
    """Result of :func:`symmetric_fan`: the group, one record per orbit with its size, and the
    full fan (assembled from the orbits)."""

    group: IsometryGroup
    representatives: list[tuple[ConeRecord, int]]
    fan: SurfaceFan
    crossings: int
    seconds: float
    extra: dict[str, Any] = field(default_factory=dict)

    def summary(self) -> dict[str, object]:
        result = dict(self.fan.summary())
        time_line = result.pop("time")
        result["isometries"] = f"{self.group.order} ({self.group.orientation_reversing} orientation-reversing)"
        result["acting on the fan"] = f"{len(self.group.permutations)} permutations of the punctures"
        result["generators"] = " ".join(_cycles(g) for g in self.group.generators()) or "none"
        result["orbits of maximal cones"] = len(self.representatives)
        result["facets crossed"] = self.crossings
        result["time"] = time_line
        return result


def _cycles(sigma: Permutation) -> str:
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


def symmetric_fan(
    surface: DecoratedTriangulation,
    group: IsometryGroup | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> SymmetricFan:
    """The secondary fan, crossing facets of one maximal cone per orbit of the isometry group."""
    started = time.perf_counter()
    group = group or isometry_group(surface)
    perms = group.permutations
    start = TriangulationCone(first_maximal_cone(surface))
    if not start.cone.is_full_dimensional:
        raise InternalError("the perturbed flip algorithm from (1,...,1) ended at a cone that is not full-dimensional")
    reps: list[TriangulationCone] = []
    orbit_of: dict[tuple, int] = {}
    owners: dict[frozenset, set[tuple]] = {}  # facet (set of ray vectors) -> member cones (sorted rays)
    sizes: list[int] = []

    def discover(tc: TriangulationCone) -> None:
        key = orbit_key(tc.cone.rays, perms)
        orbit_of[key] = len(reps)
        reps.append(tc)
        members = set()
        for s in perms:
            rays = tuple(sorted(act(s, r) for r in tc.cone.rays))
            if rays in members:
                continue
            members.add(rays)
            for local in tc.cone.facet_incidences:
                facet = frozenset(act(s, tc.cone.rays[j]) for j in local)
                having = owners.setdefault(facet, set())
                having.add(rays)
                if len(having) > 2:
                    raise InternalError("three maximal cones share a facet: the orbits found do not form a fan")
        sizes.append(len(members))

    discover(start)
    records: list[tuple[ConeRecord, int]] = []
    crossings = 0
    index = 0
    while index < len(reps):
        tc = reps[index]
        cone = tc.cone
        own = tuple(cone.rays)
        flips: dict[int, tuple[int, ...]] = {}
        for i, normal in enumerate(cone.facets):
            if tc.facet_in_orthant_boundary(i):
                continue
            facet = frozenset(cone.rays[j] for j in cone.facet_incidences[i])
            if owners[facet] - {own}:
                continue  # the cone across is known (a member of a known orbit)
            other, flip_list = tc.cross(i)
            crossings += 1
            flips[i] = tuple(flip_list)
            key = orbit_key(other.cone.rays, perms)
            if key in orbit_of:
                raise InternalError("crossing a facet reached a known orbit whose members do not have that facet")
            discover(other)
            if not owners[facet] - {own}:
                raise InternalError("the cone across a facet does not have that facet as a facet")
        records.append((_record_of(tc, flips), sizes[index]))
        index += 1
        if progress is not None:
            progress(index, len(reps))
    reps = [record for record, _ in records]
    full = orbit_records(reps, perms, surface.backend)
    fan = assemble_fan(surface, full, time.perf_counter() - started, orbits=(reps, perms))
    fan.seconds = time.perf_counter() - started
    return SymmetricFan(group, records, fan, crossings, fan.seconds)


def orbits_to_data(result: SymmetricFan, command: str | None = None) -> dict[str, Any]:
    """The document ``hyperfan-fan-orbits/1`` (see :func:`write_orbits`)."""
    return {
        "format": ORBITS_FORMAT,
        "generator": f"hyperfan {__version__}",
        "command": command,
        "surface": to_data(result.fan.surface),
        "ambient_dim": result.fan.ambient_dim,
        "group": {
            "isometries": result.group.order,
            "orientation_reversing": result.group.orientation_reversing,
            "acting_order": len(result.group.permutations),
            "generators": [list(g) for g in result.group.generators()],
        },
        "maximal_cones": len(result.fan.maximal_cones),
        "f_vector": list(result.fan.f_vector),
        "representatives": [dict(record.to_json(), orbit_size=size) for record, size in result.representatives],
    }


def write_orbits(result: SymmetricFan, path: str | Path, command: str | None = None) -> None:
    """Write orbit representatives and the group's generators, ``hyperfan-fan-orbits/1``: a JSON
    object with ``surface``, ``group`` (``isometries``, ``orientation_reversing``,
    ``acting_order`` and ``generators``, permutations ``sigma`` of the punctures with
    ``sigma[v]`` the image of ``v``, acting on weights and rays by ``(sigma x)_{sigma(v)} = x_v``),
    ``maximal_cones`` and ``f_vector`` of the full fan, and ``representatives``: one cone per
    orbit in the layout of a streamed fan file's cone lines plus its ``orbit_size``.
    :func:`expand_orbits` rebuilds the full fan."""
    atomic_write_text(path, json_dumps(orbits_to_data(result, command), separators=(",", ":")) + "\n")


def expand_orbits(data: dict[str, Any]) -> SurfaceFan:
    """The full fan of a ``hyperfan-fan-orbits/1`` document."""
    surface = from_data(data["surface"])
    gens = [tuple(g) for g in data["group"]["generators"]]
    group = sorted(closure(gens, surface.num_punctures))
    records = [ConeRecord.from_json(rep) for rep in data["representatives"]]
    return assemble_fan(surface, orbit_records(records, group, surface.backend), 0.0, orbits=(records, group))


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

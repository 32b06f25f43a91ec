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

The tests count the same group another way (``tests/secondary/brute_force_isometries.py``):
they list every triangulation refining ``D`` (all triangulations of all cells, by flips of the
diagonals) and count all edge-length-preserving combinatorial isomorphisms from one of them to
each; every isometry maps the first to exactly one of them.

The fan sees only the image of the group in the permutations of the punctures (an isometry
fixing every puncture, such as the reflection of the thrice-punctured sphere, acts trivially).

>>> from hyperfan.surface.library import tetrahedron
>>> group = isometry_group(tetrahedron())
>>> group.order, group.orientation_reversing, len(group.permutations)
(24, 12, 24)
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable, Iterable, Optional, Sequence

from ..errors import InternalError
from ..surface.delaunay import edge_forms, flip_to_delaunay
from ..surface.triangulation import DecoratedTriangulation
from .traversal import epstein_penner_cells

__all__ = [
    "Decomposition",
    "epstein_penner_decomposition",
    "Isometry",
    "IsometryGroup",
    "isometry_group",
    "act",
    "compose",
    "closure",
    "generators_of",
    "rename_punctures",
]

Permutation = tuple[int, ...]
IntVector = tuple[int, ...]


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



@lru_cache(maxsize=4096)
def _inverse(sigma: tuple[int, ...]) -> tuple[int, ...]:
    out = [0] * len(sigma)
    for v, w in enumerate(sigma):
        out[w] = v
    return tuple(out)


def act(sigma: tuple[int, ...], vector: Sequence[int]) -> IntVector:
    """``(sigma . x)_{sigma(v)} = x_v``: how a permutation of the punctures moves weights and
    rays."""
    return tuple([vector[v] for v in _inverse(tuple(sigma))])


def rename_punctures(t: DecoratedTriangulation, sigma: Permutation, check: bool = True) -> DecoratedTriangulation:
    """The same triangulation with puncture ``v`` renamed ``sigma[v]`` (``check=False`` skips
    the validation, for triangulations known to be valid)."""
    punctures = [(sigma[a], sigma[b]) for a, b in t.punctures()]
    return DecoratedTriangulation(t.faces, t.lengths, punctures=punctures, backend=t.backend, check=check)

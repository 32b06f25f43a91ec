"""The isometries of a decorated surface counted without the cell complex, to check
:func:`hyperfan.secondary.isometries.isometry_group` (moved here from the library: only the
tests need it).

Every triangulation refining the Epstein-Penner decomposition ``D`` at equal horocycle
lengths is listed (all triangulations of all cells, by flips of the diagonals) and all
edge-length-preserving combinatorial isomorphisms from one of them to each are counted;
every isometry maps the first to exactly one of them.
"""

from __future__ import annotations

from collections import deque
from typing import Any

from hyperfan.secondary.isometries import _diagonal_positions
from hyperfan.secondary.traversal import epstein_penner_cells
from hyperfan.surface.delaunay import edge_forms, flip_to_delaunay
from hyperfan.surface.triangulation import DecoratedTriangulation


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

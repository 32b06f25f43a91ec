"""Reverse search (Avis-Fukuda) over the secondary fan: a traversal without a visited set.

The plain traversal (:func:`~hyperfan.secondary.traversal.secondary_fan`) keeps every cone it
has found, to know whether a cone across a facet is new.  Reverse search instead fixes a
*parent* for every maximal cone but the root, by a rule that looks at that cone alone.  The
parent pointers form a tree, so walking it down from the root (a cone's children are the
neighbours whose parent it is) meets every maximal cone exactly once, and any subtree can be
walked by a different process or machine without talking to the others
(:mod:`hyperfan.secondary.parallel`).  gfan traverses Gröbner fans the same way.

The parent rule
---------------

Let ``C0`` be the root (the first maximal cone, as in the plain traversal) and ``q`` the sum
of its primitive rays, symbolically perturbed: ``q(eps) = q + eps e_1 + eps^2 e_2 + ... +
eps^n e_n`` for ``eps -> 0+``.  For a maximal cone ``C`` with primitive inner facet normals
``a_i`` let ``p`` be the sum of its primitive rays (an interior point; canonical, it depends
on the cone only) and follow the segment ``s(x) = p + x (q(eps) - p)``, ``0 <= x <= 1``.  The
facets it can leave ``C`` through are those with ``a_i . q(eps) < 0`` (signs of
``(a_i . q, a_i[0], ..., a_i[n-1])`` decided lexicographically); facet ``i`` is hit at
``x_i = P_i / (P_i - Q_i)`` with ``P_i = a_i . p > 0`` and ``Q_i = a_i . q(eps)``.  The
**parent facet** is the one hit first, the smallest ``x_i``, equivalently the lexicographically
smallest vector ``(a_i . q, a_i[0], ..., a_i[n-1]) / P_i``; comparisons are made by
cross-multiplying integers, exactly.  The **parent** is the maximal cone across that facet.

Why every non-root cone has exactly one parent.  ``q(eps)`` lies in the interior of ``C0`` for
small ``eps``; the interiors of distinct maximal cones are disjoint and a full-dimensional cone
is the intersection of its facet half-spaces, so for ``C != C0`` some ``a_i . q(eps) < 0``: the
candidate set is not empty.  Two distinct facets of a full-dimensional cone have
non-proportional normals, so the vectors ``(a_i . q, a_i) / P_i`` are pairwise distinct and
the smallest is unique.  A facet in a coordinate hyperplane ``w_v = 0`` has ``a_i = e_v`` and
``e_v . q(eps) > 0``, so it is never a candidate: the parent facet is interior and lies in
exactly one other maximal cone (a fan's interior facets lie in exactly two).  The root has no
parent by definition (and none of its facets is a candidate anyway).

Why the parent graph is a tree.  By Joswig, Löwe and Springborn (arXiv 1708.08714) the
secondary fan is the inner normal fan of a polyhedron ``P = conv(V) + R^n_{>=0}``: maximal
cone ``C`` is the set of ``w`` minimising ``<w, .>`` over ``P`` at its vertex ``v_C``.  If ``D`` is
across facet ``F`` of ``C`` then ``F`` lies in ``{<w, v_D - v_C> = 0}`` and ``<w, v_D - v_C> >= 0`` on
``C``, so ``C``'s inner normal at ``F`` is a positive multiple of ``v_D - v_C``.  A parent step
crosses a facet with ``a_F . q(eps) < 0``, hence ``<q(eps), v_D> < <q(eps), v_C>``: the linear
function ``<q(eps), .>`` strictly decreases along parent pointers (each parent step is an
improving simplex pivot on ``P``).  So there are no cycles; following parents from any cone
ends, after finitely many steps, at a cone without parent, which is ``C0``.  The parent graph
is therefore a spanning tree rooted at ``C0``, and walking it from the root reaches every
maximal cone exactly once.

Independently of that theorem, :func:`assemble_fan` checks the result: every interior facet
of every cone found must be a facet of exactly two cones found and no cone may appear
twice.  The maximal cones of a fan with convex full-dimensional support are connected
through interior facets, so a collection closed under crossing interior facets is the whole
fan; a failure is an :class:`~hyperfan.errors.InternalError`, never a silently short fan.

Cost: a cone's children are found by crossing its facets with ``a . q(eps) > 0`` (the others
cannot lead to a child) and computing the parent facet of each cone reached; so every
interior facet is crossed once, from the side that does not face ``q``.  That is more
crossings than the plain traversal's ``N - 1`` (about half the number of facet incidences),
the price of needing no shared state.

>>> from hyperfan.surface.library import tetrahedron
>>> from hyperfan.secondary.traversal import secondary_fan
>>> fan = reverse_search_fan(tetrahedron())
>>> len(fan.maximal_cones), fan.f_vector
(47, (42, 132, 138, 47))
>>> fan.cone_sets() == secondary_fan(tetrahedron()).cone_sets()
True
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Iterable, Optional, Sequence

from ..errors import InternalError
from ..numbers import dot
from ..polyhedra.cone import Cone
from ..surface.formats import from_data, to_data
from ..numbers import get_backend
from ..surface.triangulation import DecoratedTriangulation, parse_cycles
from .traversal import FanCone, FanFacet, SurfaceFan, first_maximal_cone
from .triangulation_cone import TriangulationCone
from ..progress import ProgressCallback

__all__ = [
    "root_of",
    "parent_facet",
    "ConeRecord",
    "expand",
    "explore",
    "reverse_search_fan",
    "assemble_fan",
    "records_of_fan",
]

IntVector = tuple[int, ...]


def root_of(surface: DecoratedTriangulation) -> tuple[TriangulationCone, IntVector]:
    """The root cone (as in the plain traversal) and ``q``, the sum of its primitive rays."""
    root = TriangulationCone(first_maximal_cone(surface))
    if not root.cone.is_full_dimensional:
        raise InternalError("the perturbed flip algorithm from (1,...,1) ended at a cone that is not full-dimensional")
    return root, root.cone.relative_interior_point()


def _lex_sign(values: Iterable[int]) -> int:
    for x in values:
        if x:
            return 1 if x > 0 else -1
    return 0


def faces_root(normal: Sequence[int], q: Sequence[int]) -> bool:
    """Whether the facet with inner normal ``normal`` separates its cone from ``q(eps)``, i.e.
    ``normal . q(eps) < 0`` (so the facet may be the cone's parent facet)."""
    return _lex_sign((dot(normal, q), *normal)) < 0


def parent_facet(cone: Cone, q: Sequence[int]) -> Optional[int]:
    """Index (into ``cone.facets``) of the parent facet of a maximal cone, ``None`` for the root.

    See the module docstring for the rule; exact integer comparisons only.
    """
    p = cone.relative_interior_point()
    best: Optional[int] = None
    best_key: tuple[int, ...] = ()
    best_scale = 1
    for i, a in enumerate(cone.facets):
        if not faces_root(a, q):
            continue
        scale = dot(a, p)
        if scale <= 0:
            raise InternalError("the sum of a full-dimensional cone's rays is not in its interior")
        key = (dot(a, q), *a)
        # key / scale < best_key / best_scale  <=>  key * best_scale < best_key * scale
        if best is None or tuple(x * best_scale for x in key) < tuple(x * scale for x in best_key):
            best, best_key, best_scale = i, key, scale
    return best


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


def triangulation_fingerprint(t: DecoratedTriangulation) -> str:
    """A label-free fingerprint of a decorated triangulation: its primitive integer edge forms
    with their lengths, sorted.  (Edges are arcs; an arc's form and length do not depend on
    how the edges are labelled.)"""
    tc = TriangulationCone(t)
    pairs = sorted(
        (form, str(length)) for form, length in zip(tc.integer_forms, t.lengths)
    )
    return repr(pairs)


def _intermediates(start: DecoratedTriangulation, flips: Sequence[int]) -> list[tuple[str, int]]:
    found = []
    current = start
    for e in flips[:-1]:
        current = current.flip(e)
        cone = TriangulationCone(current).cone
        if not cone.is_full_dimensional:
            found.append((triangulation_fingerprint(current), cone.dim))
    return found


def expand(
    tc: TriangulationCone, q: IntVector, inspect: bool = False
) -> tuple[ConeRecord, list[TriangulationCone]]:
    """The record of maximal cone ``tc`` and its children in the reverse-search tree.

    Every interior facet that does not face ``q`` is crossed (perturbed flip algorithm, as in
    the plain traversal); the cone reached is a child iff its parent facet is that facet.
    ``inspect=True`` also computes the cones of the intermediate triangulations of crossings
    with several flips (for the census).
    """
    cone = tc.cone
    facets = []
    children = []
    lower: list[tuple[str, int]] = []
    for i, normal in enumerate(cone.facets):
        local = tuple(sorted(cone.facet_incidences[i]))
        weak = tc.weakly_delaunay_on_facet(i)
        if tc.facet_in_orthant_boundary(i):
            facets.append((normal, local, True, weak, None))
            continue
        if faces_root(normal, q):
            facets.append((normal, local, False, weak, None))
            continue
        other, flips = tc.cross(i)
        if inspect and len(flips) > 1:
            lower.extend(_intermediates(tc.triangulation, flips))
        facets.append((normal, local, False, weak, tuple(flips)))
        j = parent_facet(other.cone, q)
        if j is None:
            raise InternalError("crossing a facet reached the root cone from a facet that does not face the root point")
        facet_rays = {cone.rays[k] for k in cone.facet_incidences[i]}
        if {other.cone.rays[k] for k in other.cone.facet_incidences[j]} == facet_rays:
            children.append(other)
    record = ConeRecord(list(cone.rays), facets, to_data(tc.triangulation), tc.trivial_edges, tuple(lower))
    return record, children


Task = list[dict[str, Any]]  # roots of subtrees still to walk, as hyperfan surface data


def explore(
    roots: Sequence[TriangulationCone | dict[str, Any]],
    q: Sequence[int],
    budget: int | None = None,
    inspect: bool = False,
    backend: Any = None,
) -> tuple[list[ConeRecord], Task]:
    """Walk the subtrees below ``roots`` depth first, expanding at most ``budget`` cones.

    Returns the records of the cones expanded and the roots of the parts not walked yet
    (triangulation data: they can be shipped to another process).  The roots' subtrees are
    disjoint, so the records of all calls over a partition of the tree are the fan, each cone
    once.
    """
    q = tuple(q)
    stack = [r if isinstance(r, TriangulationCone) else TriangulationCone(from_data(r, backend)) for r in reversed(roots)]
    records = []
    while stack and (budget is None or len(records) < budget):
        tc = stack.pop()
        record, children = expand(tc, q, inspect)
        records.append(record)
        stack.extend(reversed(children))
    return records, [to_data(tc.triangulation) for tc in reversed(stack)]


def explore_task(payload: tuple[Task, IntVector, int | None, bool, str]) -> tuple[list[dict[str, Any]], Task]:
    """:func:`explore` on plain data, for worker processes: ``(roots, q, budget, inspect,
    backend name)`` -> ``(records as JSON data, roots left)``."""
    roots, q, budget, inspect, backend = payload
    records, left = explore(roots, q, budget, inspect, backend)
    return [r.to_json() for r in records], left


def reverse_search_fan(surface: DecoratedTriangulation, progress: ProgressCallback | None = None) -> SurfaceFan:
    """The secondary fan by reverse search, serially (same fan as the plain traversal)."""
    started = time.perf_counter()
    root, q = root_of(surface)
    stack = [root]
    records = []
    while stack:
        record, children = expand(stack.pop(), q)
        records.append(record)
        stack.extend(reversed(children))
        if progress is not None:
            progress(len(records), len(records) + len(stack))
    return assemble_fan(surface, records, time.perf_counter() - started)


@lru_cache(maxsize=4096)
def _inverse(sigma: tuple[int, ...]) -> tuple[int, ...]:
    out = [0] * len(sigma)
    for v, w in enumerate(sigma):
        out[w] = v
    return tuple(out)


def act(sigma: tuple[int, ...], vector: Sequence[int]) -> IntVector:
    """``(sigma . x)_{sigma(v)} = x_v``: how a permutation of the punctures moves weights and
    rays (:mod:`hyperfan.secondary.symmetry`)."""
    return tuple([vector[v] for v in _inverse(tuple(sigma))])


def _triangulation_of(data: dict[str, Any] | DecoratedTriangulation, backend: Any) -> DecoratedTriangulation:
    """A record's triangulation.  Records are hyperfan's own output (``to_data`` of a valid
    triangulation, punctures explicit), so the validation of ``from_data`` is skipped: reading
    is then a few times faster, which matters for fans of 10^4-10^5 cones."""
    if isinstance(data, DecoratedTriangulation):
        return data
    if "punctures" not in data:
        return from_data(data, backend)
    numbers = get_backend(backend)
    lengths = [numbers.parse(x) for x in data["lengths"]]
    return DecoratedTriangulation(parse_cycles(data["triangulation"]), lengths, data["punctures"], numbers, check=False)


def _cone_of(record: ConeRecord, ambient_dim: int) -> Cone:
    # Rays and facet normals are the cone's canonical (exact) data; the facets are re-derived
    # from the normals as candidates, without another double description.
    return Cone(record.rays, (), [normal for normal, *_ in record.facets], ambient_dim)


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
    ray_set = sorted({r for rec in records for r in rec.rays})
    index = {r: i for i, r in enumerate(ray_set)}
    cone_rays = [tuple(sorted(index[r] for r in rec.rays)) for rec in records]
    order = sorted(range(len(records)), key=lambda k: cone_rays[k])
    if check:
        for a, b in zip(order, order[1:]):
            if cone_rays[a] == cone_rays[b]:
                raise InternalError("reverse search found a maximal cone twice: the parent graph is not a tree")
    position = {old: new for new, old in enumerate(order)}
    owners: dict[frozenset[int], list[int]] = {}
    facet_sets: list[list[frozenset[int]]] = []
    for k, rec in enumerate(records):
        sets = []
        for normal, local, boundary, weak, flips in rec.facets:
            rays = frozenset(index[rec.rays[j]] for j in local)
            sets.append(rays)
            if not boundary:
                owners.setdefault(rays, []).append(position[k])
        facet_sets.append(sets)
    if check:
        for rays, having in owners.items():
            if len(having) != 2:
                raise InternalError(
                    f"an interior facet lies in {len(having)} of the maximal cones found, not 2: "
                    "the traversal missed cones or the cones do not form a fan"
                )
    cones = []
    for k in order:
        rec = records[k]
        me = position[k]
        facet_records = []
        for (normal, local, boundary, weak, flips), rays in zip(rec.facets, facet_sets[k]):
            neighbour = None
            if not boundary:
                neighbour = next((c for c in owners[rays] if c != me), None)
            facet_records.append(FanFacet(rays, normal, neighbour, weak, flips or ()))
        triangulation = _triangulation_of(rec.triangulation, surface.backend)
        local_to_global = tuple(index[r] for r in rec.rays)
        cones.append(FanCone(_cone_of(rec, n), local_to_global, triangulation, rec.removed_edges, facet_records))
    fan = SurfaceFan(surface, ray_set, cones, seconds)
    if check and orbits is not None:
        covered = sum(len({tuple(sorted(act(sigma, r) for r in rec.rays)) for sigma in orbits[1]}) for rec in orbits[0])
        if covered != len(records):
            raise InternalError("the orbits of the representatives are not the cones assembled")
    return fan


def records_of_fan(fan: SurfaceFan) -> list[ConeRecord]:
    """The cone records of a fan (for writing it as a stream)."""
    records = []
    for c in fan.maximal_cones:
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

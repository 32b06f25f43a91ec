"""Reverse search (Avis-Fukuda) over the secondary fan: a traversal without a visited set.

The plain traversal (:func:`~hyperfan.secondary.traversal.secondary_fan`) keeps every cone it
has found, to know whether a cone across a facet is new.  Reverse search instead fixes a
*parent* for every maximal cone but the root, by a rule that looks at that cone alone.  The
parent pointers form a tree, so walking it down from the root (a cone's children are the
neighbours whose parent it is) meets every maximal cone exactly once, and any subtree can be
walked by a different process or machine without talking to the others
(:mod:`hyperfan.secondary.parallel`).  gfan traverses Gröbner fans the same way.

The parent rule (:mod:`.parent_rule`) fixes each cone's parent; the records each cone
becomes are :mod:`.records`; the fan is assembled from them and checked by
:mod:`.assembly` (every interior facet in exactly two cones, no cone twice).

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
from typing import Any, Sequence

from ..errors import InternalError
from ..surface.formats import from_data, to_data
from ..surface.triangulation import DecoratedTriangulation
from .assembly import assemble_fan
from .parent_rule import faces_root, parent_facet
from .records import ConeRecord
from .traversal import SurfaceFan, first_maximal_cone
from .triangulation_cone import TriangulationWithCone
from ..progress import ProgressCallback

__all__ = ["root_of", "expand", "explore", "explore_task", "reverse_search_fan", "triangulation_fingerprint"]

IntVector = tuple[int, ...]


def root_of(surface: DecoratedTriangulation) -> tuple[TriangulationWithCone, IntVector]:
    """The root cone (as in the plain traversal) and ``q``, the sum of its primitive rays."""
    root = TriangulationWithCone(first_maximal_cone(surface))
    if not root.cone.is_full_dimensional:
        raise InternalError("the perturbed flip algorithm from (1,...,1) ended at a cone that is not full-dimensional")
    return root, root.cone.relative_interior_point()


def triangulation_fingerprint(t: DecoratedTriangulation) -> str:
    """A label-free fingerprint of a decorated triangulation: its primitive integer edge forms
    with their lengths, sorted.  (Edges are arcs; an arc's form and length do not depend on
    how the edges are labelled.)"""
    tc = TriangulationWithCone(t)
    pairs = sorted(
        (form, str(length)) for form, length in zip(tc.integer_forms, t.lengths)
    )
    return repr(pairs)


def _intermediates(start: DecoratedTriangulation, flips: Sequence[int]) -> list[tuple[str, int]]:
    found = []
    current = start
    for e in flips[:-1]:
        current = current.flip(e)
        cone = TriangulationWithCone(current).cone
        if not cone.is_full_dimensional:
            found.append((triangulation_fingerprint(current), cone.dim))
    return found


def expand(
    tc: TriangulationWithCone, q: IntVector, inspect: bool = False
) -> tuple[ConeRecord, list[TriangulationWithCone]]:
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
    roots: Sequence[TriangulationWithCone | dict[str, Any]],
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
    stack = [r if isinstance(r, TriangulationWithCone) else TriangulationWithCone(from_data(r, backend)) for r in reversed(roots)]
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



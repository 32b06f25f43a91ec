"""The reverse-search parent rule: which neighbour of a maximal cone is its parent.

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
"""

from __future__ import annotations

from typing import Optional, Sequence

from ..errors import InternalError
from ..numbers import dot
from ..numbers.signs import perturbed_sign
from ..polyhedra.cone import Cone

__all__ = ["faces_root", "parent_facet"]


def faces_root(normal: Sequence[int], q: Sequence[int]) -> bool:
    """Whether the facet with inner normal ``normal`` separates its cone from ``q(eps)``, i.e.
    ``normal . q(eps) < 0`` (so the facet may be the cone's parent facet)."""
    return perturbed_sign(normal, q) < 0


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

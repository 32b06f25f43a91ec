"""The secondary polytope and the exact check that the secondary fan is its normal fan.

The secondary polytope of a point configuration is the convex hull of the GKZ vectors of
its triangulations; its vertices are the GKZ vectors of the regular ones (Gelfand,
Kapranov, Zelevinsky).  Scale: normalised volume (twice the area).  Its dimension is
``n - 3``, because ``<l, phi_T>`` is the same for every triangulation ``T`` when ``l`` is an
affine height.

Sign convention (inner normal fans, ``docs/mathematics.md``): for heights ``h`` in
the cone of ``T``, ``phi_T`` minimises ``<h, .>`` over the polytope.  Indeed
``<h, phi_T> = 3 * (integral of the piecewise affine function of h on T)``, and the lower
hull's function is the pointwise smallest one.

:func:`check_normal_fan` recomputes, for every vertex ``phi_T``, its normal cone
``N_T = {h : <h, phi_S - phi_T> >= 0 for all S}`` exactly, against all the other vertices,
and compares its canonical form (extreme rays in quotient coordinates) with the fan's
maximal cone of ``T``.  Cost: a few double descriptions per vertex plus one scalar product
of every vertex with every distinct ray met, about ``N * (rays)`` products overall
(0.2 s for the 387 vertices of the 3x3 grid).

>>> from hyperfan.planar.points import PointConfiguration
>>> from hyperfan.planar.fan import secondary_fan
>>> fan = secondary_fan(PointConfiguration([(0, 0), (1, 0), (0, 1), (1, 1), (2, 1)]))
>>> polytope = SecondaryPolytope(fan)
>>> polytope.dim, len(polytope.vertices), sorted(polytope.vertices)[0]
(2, 5, (1, 3, 2, 2, 1))
>>> check_normal_fan(fan).ok
True
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from ..errors import InternalError
from ..numbers import primitive_integer_vector
from ..numbers.linalg import rank
from ..polyhedra import cdd_adapter
from ..polyhedra.cone import Cone
from .fan import PlanarFan

__all__ = ["SecondaryPolytope", "NormalFanCheck", "check_normal_fan"]

IntVector = tuple[int, ...]


class SecondaryPolytope:
    """The secondary polytope: ``vertices[i]`` is the GKZ vector of ``fan.fan_cones[i]``'s triangulation."""

    def __init__(self, fan: PlanarFan):
        self.fan = fan
        self.vertices: list[tuple[Any, ...]] = [c.triangulation.gkz_vector() for c in fan.fan_cones]

    @property
    def ambient_dim(self) -> int:
        return self.fan.ambient_dim

    @property
    def dim(self) -> int:
        scaled = [c.triangulation.scaled_gkz_vector() for c in self.fan.fan_cones]
        return rank([tuple(a - b for a, b in zip(v, scaled[0])) for v in scaled[1:]])

    def edges(self) -> list[tuple[int, int]]:
        """Pairs of vertices joined by an edge: the maximal cones sharing a facet."""
        return sorted({tuple(sorted((i, f.neighbour))) for i, c in enumerate(self.fan.fan_cones) for f in c.facets})  # type: ignore[misc]

    def normal_cone(self, index: int) -> Cone:
        """The inner normal cone at vertex ``index``, as an exact cone in ``R^n``."""
        scaled = [c.triangulation.scaled_gkz_vector() for c in self.fan.fan_cones]
        rows = [tuple(a - b for a, b in zip(v, scaled[index])) for j, v in enumerate(scaled) if j != index]
        return Cone.from_inequalities(rows, ambient_dim=self.ambient_dim)


@dataclass(frozen=True)
class NormalFanCheck:
    """The outcome of :func:`check_normal_fan`: ``ok`` iff every normal cone equals the
    fan's maximal cone; ``mismatches`` lists the indices of the cones that differ."""

    ok: bool
    cones_checked: int
    mismatches: tuple[int, ...]
    seconds: float


def check_normal_fan(fan: PlanarFan) -> NormalFanCheck:
    """Whether ``fan`` is exactly the inner normal fan of the secondary polytope.

    The normal cone ``N_T`` of every vertex is computed exactly by a cutting-plane loop
    that looks at every vertex: start with the inequalities of the vertices that the fan
    says are adjacent (only a first guess: any subset of the inequalities defines a cone
    ``K`` containing ``N_T``), take the extreme rays of ``K`` by double description, and
    test each ray ``r`` against all vertices (``<phi_S, r> >= <phi_T, r>`` for every ``S``);
    add the violated inequalities and repeat.  When no ray violates any inequality,
    ``K = N_T`` exactly.  Its rays are then compared with the fan's cone.
    """
    started = time.perf_counter()
    config = fan.config
    free = config.free_indices
    gkz = [c.triangulation.scaled_gkz_vector() for c in fan.fan_cones]
    if len(set(gkz)) != len(gkz):
        raise InternalError("two regular triangulations have the same GKZ vector")
    vectors = [tuple(g[k] for k in free) for g in gkz]
    minima: dict[IntVector, tuple[int, list[int]]] = {}

    def minimum(ray: IntVector) -> tuple[int, list[int]]:
        """The minimum of <phi_S, ray> over all vertices S, and the vertices attaining it."""
        if ray not in minima:
            values = [sum(a * b for a, b in zip(v, ray)) for v in vectors]
            low = min(values)
            minima[ray] = (low, [j for j, value in enumerate(values) if value == low])
        return minima[ray]

    mismatches = []
    for i, cone in enumerate(fan.fan_cones):
        expected = {fan.quotient_rays[k] for k in cone.ray_indices}
        if not free:
            if len(fan.maximal_cones) != 1:
                mismatches.append(i)
            continue
        active = {f.neighbour for f in cone.facets}
        while True:
            rows = sorted({primitive_integer_vector(vectors[j][k] - vectors[i][k] for k in range(len(free))) for j in active})
            rays, lineality = cdd_adapter.generators_of(rows, [], len(free)) if rows else ([], [None])
            if lineality:  # not pointed yet: use every vertex
                grown = set(range(len(gkz))) - {i}
            else:
                grown = set(active)
                for r in rays:
                    low, attained = minimum(r)
                    if low < sum(a * b for a, b in zip(vectors[i], r)):
                        grown.update(attained)
            if grown == active:
                break
            active = grown
        if lineality or set(rays) != expected or len(rays) != len(expected):
            mismatches.append(i)
    return NormalFanCheck(not mismatches, len(fan.maximal_cones), tuple(mismatches), time.perf_counter() - started)

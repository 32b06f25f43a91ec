"""Exact sections of a fan in the orthant by fixing some coordinates.

A fan in the orthant of ``R^n`` is seen in the simplex ``w_0 + ... + w_{n-1} = 1``.  Fixing
the coordinates ``w_j = c_j`` for ``j`` in a set ``J`` (with ``sum c_j < 1``) cuts that simplex
in a smaller simplex on the free coordinates ``F``; its points are, up to scaling, those of the
linear subspace

    L = { w : w_j = (c_j / s) * sum_{i in F} w_i  for j in J },   s = 1 - sum_j c_j,

parametrised by the free coordinates ``y = w_F >= 0``.  A cone ``{w : a . w >= 0}`` meets
``L`` in the cone ``{y >= 0 : a_F . y + (a_J . c / s) * sum(y) >= 0}`` of ``R^|F|``, so the
section of the fan is again a fan in the orthant, of dimension ``|F|``, drawn like the fan of a
surface with ``|F|`` punctures.  Everything is exact (the fast double description of
:meth:`~.cone.Cone.in_orthant`); only the cones whose section is full-dimensional are kept.

The section of a cone is computed from its facet normals alone (its rays, and the lineality
space, only serve to skip at once, by exact signs, the cones whose generators all lie strictly on
one side of a hyperplane containing the slice), so a fan with a lineality space ``L`` is cut the
same way: its cones are ``{w : a . w >= 0}`` with every normal ``a`` vanishing on ``L``, and the
section is that of the fan restricted to the orthant, whose cones are pointed (no quotient by
``L`` is needed).  For the secondary fan of a planar point set (heights ``w``, ``L`` the affine
functions) this loses nothing: ``L`` holds the constants, so every class of heights modulo ``L``
has representatives in the orthant, and the section of the complete fan tiles the smaller
simplex.  At the barycentre (every fixed height ``1/n``) the slice passes through the constant
heights, which lie in every cone: every section cone holds the centre ``(1, ..., 1)`` of the
smaller simplex.  With ``n - 4`` of ``n`` heights fixed the slice has dimension 3 and, when no
affine function vanishes at the fixed points and sums to zero over the free ones, maps one to
one into ``R^n / L``; for six points it is then a neighbourhood of the origin there, met by
every maximal cone (the 14 triangulations of a hexagon, below).

>>> from hyperfan.polyhedra.fan import Fan
>>> fan = Fan([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)], [[0, 1, 3], [1, 2, 3], [0, 2, 3]])
>>> cut = fan_section(fan, {2: Fraction(1, 4)})
>>> cut.free, cut.fixed, cut.cones
((0, 1), {2: Fraction(1, 4)}, (0, 1, 2))

The line ``w_2 = 1/4`` of the triangle crosses all three cones (the rays of the section are in
the free coordinates; ``cut.lift(y)`` is the point of the simplex):

>>> [[cut.lift(cut.fan.rays[i]) for i in sorted(c.ray_indices)] for c in cut.fan.fan_cones][0]
[(Fraction(1, 4), Fraction(1, 2), Fraction(1, 4)), (Fraction(1, 2), Fraction(1, 4), Fraction(1, 4))]

At ``w_2 = 1/3`` the first cone meets the line in the point ``(1/3, 1/3, 1/3)`` only, and is
left out:

>>> fan_section(fan, {2: Fraction(1, 3)}).cones
(1, 2)

The hexagon's secondary fan (in ``R^6``, with a 3-dimensional lineality space) at the
barycentre: every one of its 14 cones meets the section, and holds its centre.

>>> from hyperfan.planar.fan import secondary_fan
>>> from hyperfan.planar.points import PointConfiguration
>>> hexagon = secondary_fan(PointConfiguration([(2, 0), (1, 2), (-1, 2), (-2, 0), (-1, -2), (1, -2)]))
>>> cut = fan_section(hexagon, barycentre_values(6, [4, 5]))
>>> len(hexagon.fan_cones), len(cut.cones), cut.fan.ambient_dim, cut.fan.lineality
(14, 14, 4, ())
>>> all(cone.cone.contains((1, 1, 1, 1)) for cone in cut.fan.fan_cones)
True
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import lcm
from typing import Any, Mapping, Sequence

from ..errors import InputError
from .cone import Cone
from .fan import Fan, FanCone

__all__ = ["CoordinateSection", "fan_section", "barycentre_values"]


@dataclass
class CoordinateSection:
    """The section of a fan by fixing coordinates: ``fan`` (a :class:`~.fan.Fan` in the orthant
    of the free coordinates; its cones keep their original cones' triangulations, its facets
    the flips of the original facets they lie in), ``original`` the fan cut, ``cones[k]`` the index in the original fan of the cone whose section
    is ``fan.fan_cones[k]``, ``free`` and ``fixed`` the coordinates, and ``facets[k]`` for each
    facet of ``fan.fan_cones[k]`` the facet (its rays, in the original fan) of the original cone
    it lies in, ``None`` when it is in the boundary of the smaller simplex only."""

    fan: Fan
    original: Fan
    cones: tuple[int, ...]
    free: tuple[int, ...]
    fixed: dict[int, Fraction]
    facets: tuple[tuple[frozenset[int] | None, ...], ...]

    @property
    def scale(self) -> Fraction:
        return 1 - sum(self.fixed.values(), Fraction(0))

    def lift(self, y: Sequence[Any]) -> tuple[Fraction, ...]:
        """The point of the simplex ``sum w = 1`` over the free coordinates ``y`` (any positive
        multiple), exactly."""
        total = sum((Fraction(v) for v in y), Fraction(0))
        if total <= 0:
            raise InputError("a point of the section needs positive free coordinates")
        point = [Fraction(0)] * (len(self.free) + len(self.fixed))
        for i, v in zip(self.free, y):
            point[i] = self.scale * Fraction(v) / total
        for j, c in self.fixed.items():
            point[j] = c
        return tuple(point)


def barycentre_values(ambient_dim: int, fixed: Sequence[int]) -> dict[int, Fraction]:
    """Fix the coordinates ``fixed`` at the barycentre of the simplex: each at ``1/n``."""
    return {j: Fraction(1, ambient_dim) for j in fixed}


def _check(fan: Fan, fixed: Mapping[int, Any]) -> dict[int, Fraction]:
    n = fan.ambient_dim
    values: dict[int, Fraction] = {}
    for j, c in fixed.items():
        if not isinstance(j, int) or not 0 <= j < n:
            raise InputError(f"cannot fix coordinate {j!r}: the coordinates are 0..{n - 1}")
        try:
            value = Fraction(c)
        except (TypeError, ValueError, ZeroDivisionError):
            raise InputError(f"cannot fix w{j} at {c!r}: give an exact number such as 1/6") from None
        if value < 0:
            raise InputError(f"cannot fix w{j} at {value}: the section lies in the orthant (values >= 0)")
        values[j] = value
    if len(values) >= n - 1:
        raise InputError(f"fixing {len(values)} of {n} coordinates leaves no section of positive dimension")
    if sum(values.values(), Fraction(0)) >= 1:
        raise InputError("the fixed coordinates must sum to less than 1 (the section lies in the simplex sum w = 1)")
    return values


def fan_section(fan: Fan, fixed: Mapping[int, Any]) -> CoordinateSection:
    """The section of ``fan`` (in the orthant, or restricted to it) by the coordinates ``fixed`` (``{j: c_j}``, exact
    numbers): see the module docstring."""
    values = _check(fan, fixed)
    n = fan.ambient_dim
    free = tuple(i for i in range(n) if i not in values)
    s = 1 - sum(values.values(), Fraction(0))
    m = len(free)
    cones: list[Cone] = []
    origin: list[int] = []
    sources: list[list[tuple[tuple[int, ...], frozenset[int]]]] = []  # per section cone: (inequality, facet)
    # A cone meets the slice beyond the origin only if its generators lie on both sides of each
    # hyperplane g_j(w) = s w_j - c_j sum_F w_i = 0 that the slice lies in (or on one): a sign test
    # of every ray once, exact, so that the double description runs only for the cones that can meet it.
    def signs(vector: Sequence[int]) -> tuple[int, ...]:
        total = sum(vector[i] for i in free)
        return tuple((g > 0) - (g < 0) for g in (s * vector[j] - c * total for j, c in values.items()))

    ray_signs = [signs(r) for r in fan.rays]
    both_ways = [any(signs(v)[k] for v in fan.lineality) for k in range(len(values))]  # a lineality direction crosses

    def may_meet(record: FanCone) -> bool:
        for k, crossed in enumerate(both_ways):
            if not crossed:
                seen = {ray_signs[i][k] for i in record.ray_indices}
                if seen == {1} or seen == {-1}:
                    return False
        return True

    for index, record in enumerate(fan.fan_cones):
        if not may_meet(record):
            continue
        rows = []
        for facet in record.facets:
            a = facet.normal
            shift = sum((a[j] * c for j, c in values.items()), Fraction(0)) / s
            row = [a[i] + shift for i in free]
            d = lcm(*(x.denominator for x in row))
            rows.append((tuple(int(x * d) for x in row), facet.rays))
        cone = Cone.in_orthant([r for r, _ in rows], m)
        if cone.dim < m:
            continue
        cones.append(cone)
        origin.append(index)
        sources.append(rows)
    if not cones:
        raise InputError("the section is empty: no maximal cone meets the fixed coordinates in its interior")
    rays = sorted({r for c in cones for r in c.rays})
    where = {r: i for i, r in enumerate(rays)}
    # the facets and neighbours of the section fan, by the one fan model (Fan.fan_cones)
    plain = Fan(rays, [[where[r] for r in c.rays] for c in cones], ambient_dim=m)
    facets, records = [], []
    for index, rows, record in zip(origin, sources, plain.fan_cones):
        whole = fan.fan_cones[index]
        by_rays = {f.rays: f for f in whole.facets}
        own: list[frozenset[int] | None] = []
        kept = []
        for facet in record.facets:
            on = [rays[i] for i in facet.rays]
            hit = [f for row, f in rows if any(row) and all(sum(x * y for x, y in zip(row, r)) == 0 for r in on)]
            own.append(hit[0] if hit else None)
            if hit:  # what crossing it means is what crossing the original facet means
                o = by_rays[hit[0]]
                facet = facet._replace(weakly_delaunay=o.weakly_delaunay, flip_sequence=o.flip_sequence, circuit=o.circuit)
            kept.append(facet)
        facets.append(tuple(own))
        records.append(FanCone(record.cone, record.ray_indices, kept, whole.triangulation, whole.removed_edges))
    # the one fan model; each cone keeps its original cone's triangulation and facets' flips
    section_fan = Fan.__new__(Fan)
    section_fan._init_known(rays, records, (), m)
    return CoordinateSection(section_fan, fan, tuple(origin), free, values, tuple(facets))

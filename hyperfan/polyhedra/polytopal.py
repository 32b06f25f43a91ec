"""Polytopality: is a fan the inner normal fan of a polyhedron?  Exact, with certificates.

Conventions (``docs/mathematics.md``): inner normal fans; the cone of a vertex v of P
is the set of w whose minimum over P is attained at v.  A fan with convex support S is such a
normal fan iff there is a continuous function phi, linear on each maximal cone
(``phi(w) = <v_C, w>`` on C), concave, and strictly so across every interior wall: for
adjacent C, C' and a ray r of C' not in C, ``<v_C, r> > <v_C', r>``.  Then P is
``conv(v_C) + S^dual`` (the recession cone is the dual of the support: the orthant for
surface fans, ``{0}`` for complete fans).

The linear program.  phi is determined by its values h_r at the rays.  Unknowns: h (one per
ray of the fan) and t.  For every maximal cone, each linear relation ``sum l_r r = 0`` among
its rays gives ``sum l_r h_r = 0`` (phi is linear there).  For every interior wall F between
C and C', a relation ``R`` among the rays of F and one ray p of C and q of C' off F, with
``R_q > 0``, gives ``R . h <= -t``: indeed on C, ``sum_F R_r h_r = <v_C, sum_F R_r r> =
-R_p h_p - R_q <v_C, q>``, so ``R . h = R_q (<v_C', q> - <v_C, q>)``, negative exactly when
phi bends the right way at F.  Maximise t <= 1 exactly (cdd's GMP simplex).

* t > 0: the heights give v_C (solve ``<v_C, r> = h_r``); the certificate is the v_C and the
  polyhedron ``conv(v_C) + S^dual``, whose normal fan is computed (cdd, exactly) and compared
  with the fan: the inner facet normals through v_C must be exactly the rays of C.
* t = 0: a Farkas certificate: multipliers y_F >= 0 (not all zero) on the wall relations and
  z on the cone relations with ``sum y_F R_F + sum z E = 0``.  Any admissible h would give
  ``0 > sum y_F R_F . h = -sum z E . h = 0``.  :func:`check_certificate` verifies it
  from the fan alone, without the LP.

A fan whose support is not convex is not a normal fan; the result says so, with a witness
(a point of the convex hull of the support that no cone covers).

The "mother of all examples" (Sage's ``RationalPolyhedralFan.is_polytopal``):

>>> from hyperfan.polyhedra.examples import mother_of_all_examples as mother
>>> polytopality(mother(0)).polytopal, polytopality(mother("1/2")).polytopal
(False, True)
>>> result = polytopality(mother(0))
>>> check_certificate(mother(0), result.certificate_data())
'not polytopal: Farkas certificate checked'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional

from ..errors import CertificateError, InternalError
from ..numbers import dot, format_integer, format_rational, get_backend, parse_rational, primitive_integer_vector, to_fraction
from ..numbers.linalg import canonical_basis, kernel, products, project_orthogonally, rank, solve
from ..progress import ProgressCallback, no_progress
from . import cdd_adapter
from .cone import Cone
from .fan import Fan
from .verify import Report, verify

IntVector = tuple[int, ...]

__all__ = ["Polytopality", "polytopality", "check_certificate", "CERTIFICATE_FORMAT"]

CERTIFICATE_FORMAT = "hyperfan-polytopality/1"
POLYTOPAL = "polytopal"
NOT_POLYTOPAL = "not polytopal"
NON_CONVEX = "non-convex support"
NOT_A_FAN = "not a fan"


@dataclass(frozen=True)
class Wall:
    """An interior wall: the two cones, the rays of the wall, the relation (ray, coefficient)."""

    cones: tuple[int, int]
    rays: frozenset[int]
    relation: tuple[tuple[int, int], ...]


@dataclass(frozen=True)
class Polytopality:
    """The answer, with its certificate (see the module docstring)."""

    fan: Fan
    reason: str
    report: Report
    support: Optional[Cone] = None
    heights: Optional[tuple[tuple[Any, ...], ...]] = None
    polyhedron: Optional[dict[str, Any]] = None
    wall_multipliers: Optional[tuple[tuple[Wall, Any], ...]] = None

    @property
    def polytopal(self) -> bool:
        return self.reason == POLYTOPAL

    def certificate_data(self) -> dict[str, Any]:
        """The certificate as JSON data (format documented in ``docs/polyhedra.md``)."""
        fan = self.fan
        data: dict[str, Any] = {
            "format": CERTIFICATE_FORMAT,
            "polytopal": self.polytopal,
            "reason": self.reason,
            "ambient_dim": fan.ambient_dim,
            "rays": [list(r) for r in fan.rays],
            "maximal_cones": [sorted(c) for c in fan.cone_rays],
            "lineality": [list(v) for v in fan.lineality],
        }
        if self.heights is not None:
            data["heights"] = [[format_rational(x) for x in v] for v in self.heights]
            data["polyhedron"] = self.polyhedron
        if self.wall_multipliers is not None:
            data["walls"] = [
                {"cones": list(w.cones), "relation": [list(p) for p in w.relation], "multiplier": format_rational(y)}
                for w, y in self.wall_multipliers
            ]
        if not self.report.is_valid:
            data["violations"] = [v.to_data() for v in self.report.violations]
        return data


def _relation(vectors: list[IntVector], must_use: int) -> Optional[tuple[int, ...]]:
    """A linear relation among ``vectors`` whose coefficient ``must_use`` is positive."""
    if not vectors:
        return None
    columns = [[v[c] for v in vectors] for c in range(len(vectors[0]))]
    for rel in kernel(columns, len(vectors)):
        if rel[must_use]:
            return rel if rel[must_use] > 0 else tuple(-x for x in rel)
    return None


def walls_of(fan: Fan) -> list[Wall]:
    """The interior walls of a pure fan, each with its relation (see the module docstring)."""
    walls = []
    for key, entries in fan.facet_map().items():
        if len(entries) != 2:
            continue
        (i, _), (j, _) = entries
        p = min(fan.cone_rays[i] - key)
        q = min(fan.cone_rays[j] - key)
        order = [p, q, *sorted(key)]
        rel = _relation([fan.rays[r] for r in order], 1)
        if rel is None or rel[0] <= 0:
            raise InternalError(f"no wall relation across the facet {sorted(key)} of cones {i} and {j}")
        walls.append(Wall((i, j), key, tuple((r, c) for r, c in zip(order, rel) if c)))
    return walls


def cone_relations(fan: Fan) -> list[tuple[int, tuple[tuple[int, int], ...]]]:
    """A basis of the linear relations among the rays of each maximal cone."""
    result = []
    for k, rays in enumerate(fan.cone_rays):
        order = sorted(rays)
        vectors = [fan.rays[r] for r in order]
        columns = [[v[c] for v in vectors] for c in range(fan.ambient_dim)]
        for rel in kernel(columns, len(order)) if len(order) > 1 else ():
            result.append((k, tuple((r, c) for r, c in zip(order, rel) if c)))
    return result


def piecewise_linear_basis(fan: Fan, gauge: bool = False) -> tuple[tuple[int, ...], ...]:
    """A basis of the continuous functions linear on every maximal cone, as their values at
    the rays: the h with ``sum l_r h_r = 0`` for every relation l among the rays of a cone.
    With ``gauge``, also ``h_r = 0`` at independent rays of the first cone (this removes
    the global linear functions)."""
    n = len(fan.rays)
    rows = []
    for _k, rel in cone_relations(fan):
        row = [0] * n
        for r, c in rel:
            row[r] = c
        rows.append(row)
    if gauge and fan.cone_rays:
        chosen: list[IntVector] = []
        for r in sorted(fan.cone_rays[0]):
            if rank([*chosen, fan.rays[r]]) > len(chosen):
                chosen.append(fan.rays[r])
                rows.append([int(i == r) for i in range(n)])
    return kernel(rows, n) if rows else kernel([], n)


POLYTOPALITY_STEPS = 4  # verify, walls and basis, the linear program, the answer: for progress reports


def polytopality(fan: Fan, progress: ProgressCallback | None = None) -> Polytopality:
    """Decide exactly whether ``fan`` is the inner normal fan of a polyhedron;
    ``progress(steps done, POLYTOPALITY_STEPS)`` is called as it goes."""
    step = progress or no_progress
    hull = fan.convex_hull()
    report = verify(fan, support=hull)
    step(1, POLYTOPALITY_STEPS)
    if not report.is_valid:
        if verify(fan, support=None).is_valid:
            return Polytopality(fan, NON_CONVEX, report, hull)
        return Polytopality(fan, NOT_A_FAN, report, hull)
    walls = walls_of(fan)
    basis = piecewise_linear_basis(fan, gauge=True)
    n = len(fan.rays)
    wall_rows = [[0] * n for _ in walls]
    for row, wall in zip(wall_rows, walls):
        for r, c in wall.relation:
            row[r] = c
    jumps = products(wall_rows, basis) if basis else [[] for _ in walls]  # R_F . b for each basis b
    k = len(basis)
    rows = [[0, *(-x for x in jump), -1] for jump in jumps]
    rows.append([1] + [0] * k + [-1])
    step(2, POLYTOPALITY_STEPS)
    status, value, point = cdd_adapter.linear_program(rows, [0] * (k + 1) + [1], maximize=True)
    if status != "optimal" or value is None or point is None:
        raise InternalError(f"the polytopality LP ended with status {status}")
    step(3, POLYTOPALITY_STEPS)
    if value > 0:
        values = [sum((point[j] * b[r] for j, b in enumerate(basis) if b[r]), get_backend().zero) for r in range(n)]
        heights = _heights(fan, hull, values)
        return Polytopality(fan, POLYTOPAL, report, hull, heights, _polyhedron_data(fan, hull, heights))
    return Polytopality(fan, NOT_POLYTOPAL, report, hull, wall_multipliers=_farkas(walls, jumps, k))


def _complement_basis(fan: Fan, support: Cone) -> tuple[IntVector, ...]:
    """A basis of W^perp, W = span(support) intersected with the complement of the lineality."""
    return canonical_basis([*fan.lineality, *support.equations], fan.ambient_dim)


def _heights(fan: Fan, support: Cone, values: list[Any]) -> tuple[tuple[Any, ...], ...]:
    perp = _complement_basis(fan, support)
    zero = get_backend().zero
    heights = []
    for k, rays in enumerate(fan.cone_rays):
        order = sorted(rays)
        v = solve([*(fan.rays[r] for r in order), *perp], [*(values[r] for r in order), *([zero] * len(perp))])
        if v is None:
            raise InternalError(f"the LP heights are not linear on cone {k}")
        heights.append(tuple(v))
    return tuple(heights)


def _normal_fan_mismatch(fan: Fan, support: Cone, heights: tuple[tuple[Any, ...], ...], exhaustive: bool = False) -> Optional[str]:
    """Compare the inner normal fan of P = conv(heights) + support^dual with the fan; None if
    they agree, otherwise what differs.

    The normal cone N(v_C) of v_C contains C iff every ray r of C attains ``min_u <r, u>``
    (over all v_u) at v_C (the recession directions are nonnegative on r, as r is in the
    support).  If that holds for every C and the v_C are distinct, then N(v_C) = C: a generic
    w in N(v_C) outside C lies in the interior of some C' in N(v_C'), so both v_C and v_C'
    minimise w, but v_C is the unique minimiser of an interior point of its normal cone.
    Every vertex of P is some v_C, so the normal fan is exactly the fan.  Cost: one integer
    matrix product (rays x vertices).  ``exhaustive`` also computes P's facets with cdd and
    checks that the facet normals through each v_C are exactly the rays of C.
    """
    if len(set(map(tuple, heights))) != len(heights):
        return "two maximal cones have the same vertex"
    denominator = 1
    for v in heights:
        for x in v:
            denominator = math.lcm(denominator, int(to_fraction(x).denominator))
    scaled = [[int(to_fraction(x) * denominator) for x in v] for v in heights]
    values = products(list(fan.rays), scaled)
    minima = [min(row) for row in values]
    for k, rays in enumerate(fan.cone_rays):
        for r in rays:
            if values[r][k] != minima[r]:
                return f"the ray {list(fan.rays[r])} of cone {k} does not attain its minimum over the polyhedron at the cone's vertex"
    if exhaustive:
        perp = _complement_basis(fan, support)
        facets, _equations = cdd_adapter.polyhedron_inequalities(heights, list(support.facets), fan.ambient_dim)
        normals = [primitive_integer_vector(a) for a in project_orthogonally([f[1:] for f in facets], perp)]
        for k, (v, rays) in enumerate(zip(heights, fan.cone_rays)):
            through = {normal for normal, f in zip(normals, facets) if f[0] + dot(f[1:], v) == 0}
            expected = {fan.rays[r] for r in rays}
            if through != expected:
                return f"the normal cone of the vertex of cone {k} has rays {sorted(map(list, through))}, the cone has {sorted(map(list, expected))}"
    return None


def _polyhedron_data(fan: Fan, support: Cone, heights: tuple[tuple[Any, ...], ...]) -> dict[str, Any]:
    problem = _normal_fan_mismatch(fan, support, heights)
    if problem is not None:
        raise InternalError(f"the polyhedron of the LP heights has another normal fan: {problem}")
    inequalities = []
    for r, ray in enumerate(fan.rays):
        bound = min(dot(ray, heights[k]) for k, rays in enumerate(fan.cone_rays) if r in rays)
        inequalities.append([format_rational(-bound), *map(format_integer, ray)])
    return {
        "vertices": [[format_rational(x) for x in v] for v in heights],
        "recession_rays": [list(a) for a in support.facets],
        "inequalities": inequalities,
        "equations": [list(e) for e in _complement_basis(fan, support)],
    }


def _farkas(walls: list[Wall], jumps: list[list[int]], k: int) -> tuple[tuple[Wall, Any], ...]:
    """Multipliers y >= 0 with sum 1 and ``sum y_F R_F . b = 0`` for every basis function b
    (a second exact LP): ``sum y_F R_F`` vanishes on every piecewise linear function."""
    width = 1 + len(walls)
    rows: list[list[int]] = []
    for w in range(len(walls)):
        row = [0] * width
        row[1 + w] = 1
        rows.append(row)
    for j in range(k):
        row = [0, *(jump[j] for jump in jumps)]
        if any(row):
            rows.append(row)
            rows.append([-x for x in row])
    total = [-1] + [1] * len(walls)
    rows.append(total)
    rows.append([-x for x in total])
    status, _value, point = cdd_adapter.linear_program(rows, [0] * width, maximize=False)
    if status != "optimal" or point is None:
        raise InternalError(f"the polytopality LP has no strictly feasible point, but the Farkas LP ended with status {status}")
    return tuple((wall, y) for wall, y in zip(walls, point) if y != 0)


# -- the independent checker ------------------------------------------------------------------


def check_certificate(fan: Fan, data: dict[str, Any], exhaustive: bool = False) -> str:
    """Check a certificate (as :meth:`Polytopality.certificate_data` writes it) against ``fan``
    exactly, without solving an LP; return what was proved, raise :class:`CertificateError`.
    ``exhaustive`` also recomputes the polyhedron's facets with cdd (slow for big fans)."""
    if not isinstance(data, dict) or data.get("format") != CERTIFICATE_FORMAT:
        raise CertificateError(f'not a polytopality certificate (expected "format": "{CERTIFICATE_FORMAT}")')
    same = (
        [tuple(primitive_integer_vector(r)) for r in data.get("rays", [])] == list(fan.rays)
        and [frozenset(c) for c in data.get("maximal_cones", [])] == list(fan.cone_rays)
    )
    if not same:
        raise CertificateError("the certificate is about another fan (rays or maximal cones differ)")
    hull = fan.convex_hull()
    reason = data.get("reason")
    if reason in (NON_CONVEX, NOT_A_FAN):
        if verify(fan, support=hull).is_valid:
            raise CertificateError(f"the certificate says {reason}, but the fan is valid with convex support")
        fan_ok = verify(fan, support=None).is_valid
        if fan_ok != (reason == NON_CONVEX):
            raise CertificateError(f"the certificate says {reason}, but verify says otherwise")
        return f"{reason}: checked by the verifier"
    if not verify(fan, support=hull).is_valid:
        raise CertificateError("the fan is not a valid fan with convex support")
    if data.get("polytopal") is True:
        return _check_heights(fan, hull, data, exhaustive)
    if data.get("polytopal") is False:
        return _check_farkas(fan, data)
    raise CertificateError('the certificate has no "polytopal": true or false')


def _check_heights(fan: Fan, support: Cone, data: dict[str, Any], exhaustive: bool) -> str:
    try:
        heights = tuple(tuple(parse_rational(x) for x in v) for v in data["heights"])
    except (KeyError, TypeError):
        raise CertificateError('a polytopal certificate needs "heights", one vector per maximal cone') from None
    if len(heights) != len(fan.cone_rays) or any(len(v) != fan.ambient_dim for v in heights):
        raise CertificateError("the heights do not match the maximal cones")
    for key, entries in fan.facet_map().items():
        if len(entries) != 2:
            continue
        (i, _), (j, _) = entries
        difference = [a - b for a, b in zip(heights[i], heights[j])]
        if any(dot(difference, fan.rays[r]) != 0 for r in key):
            raise CertificateError(f"the function is not continuous across the wall {sorted(key)} of cones {i} and {j}")
        q = min(fan.cone_rays[j] - key)
        if not dot(difference, fan.rays[q]) > 0:
            raise CertificateError(f"the function is not strictly concave across the wall {sorted(key)} of cones {i} and {j}")
    problem = _normal_fan_mismatch(fan, support, heights, exhaustive)
    if problem is not None:
        raise CertificateError(problem)
    return "polytopal: heights checked (continuous, strictly concave at every wall) and the normal fan of the polyhedron equals the fan"


def _ray_relation(fan: Fan, pairs: Any, what: str) -> dict[int, Any]:
    try:
        rel = {int(r): parse_rational(c) for r, c in pairs}
    except (TypeError, ValueError):
        raise CertificateError(f"cannot read the relation of {what}") from None
    if any(not 0 <= r < len(fan.rays) for r in rel):
        raise CertificateError(f"the relation of {what} names a ray that does not exist")
    total = [sum((c * fan.rays[r][x] for r, c in rel.items()), get_backend().zero) for x in range(fan.ambient_dim)]
    if any(total):
        raise CertificateError(f"the relation of {what} is not a linear relation among the rays")
    return rel


def _check_farkas(fan: Fan, data: dict[str, Any]) -> str:
    facets = fan.facet_map()
    combined: dict[int, Any] = {}
    positive = False
    for entry in data.get("walls", []):
        i, j = entry["cones"]
        key = fan.cone_rays[i] & fan.cone_rays[j]
        if sorted(k for k, _ in facets.get(key, [])) != sorted((i, j)):
            raise CertificateError(f"cones {i} and {j} do not share a wall")
        rel = _ray_relation(fan, entry["relation"], f"the wall between cones {i} and {j}")
        off = [r for r in rel if r not in key]
        sides = sorted(((r in fan.cone_rays[i]), (r in fan.cone_rays[j])) for r in off)
        if sides != [(False, True), (True, False)] or any(rel[r] <= 0 for r in off):
            raise CertificateError(f"the relation of the wall between cones {i} and {j} does not have one positive ray on each side")
        y = parse_rational(entry["multiplier"])
        if y < 0:
            raise CertificateError("a wall multiplier is negative")
        positive |= y > 0
        for r, c in rel.items():
            combined[r] = combined.get(r, 0) + y * c
    if not positive:
        raise CertificateError("all wall multipliers are zero")
    for b in piecewise_linear_basis(fan):
        if sum((c * b[r] for r, c in combined.items()), get_backend().zero) != 0:
            raise CertificateError("the combination of the wall relations does not vanish on every piecewise linear function")
    return "not polytopal: Farkas certificate checked"

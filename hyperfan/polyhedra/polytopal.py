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
phi bends the right way at F.  Maximise t <= 1.

How it is solved.  Planar secondary fans first try their GKZ vectors (no LP).  Otherwise,
untrusted, in floating point (:mod:`.float_lp`, HiGHS's interior point method) on the
propagation plan of :mod:`.pl_functions` (the cone relations replaced by one equation per
ray that a cone determines, the wall relations by the bend at one ray per wall), the values
at the plan's free rays fitted to the floats by least squares, extended exactly along the
plan, and checked exactly; if the bend is not positive, the form above proposes Farkas
multipliers, made exact and checked; if nothing survives, exactly (cdd's GMP simplex over a
basis of the piecewise linear functions), within a size bound.

* t > 0: the heights give v_C (solve ``<v_C, r> = h_r``); the certificate is the v_C and the
  polyhedron ``conv(v_C) + S^dual``.
* t = 0: a Farkas certificate: multipliers y_F >= 0 (not all zero) on the wall relations and
  z on the cone relations with ``sum y_F R_F + sum z E = 0``.  Any admissible h would give
  ``0 > sum y_F R_F . h = -sum z E . h = 0``.  :func:`check_certificate` verifies it
  from the fan alone, without the LP (linear in the certificate when it lists the z).

The heights are checked by the local criterion of :func:`_local_problem` (continuity and
strict concavity at every interior wall), which for a valid fan with convex support is
equivalent to the normal fan of the polyhedron being the fan: linear in the fan.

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

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Optional

import flint

from ..errors import CertificateError, InputError, InternalError
from ..limits import WorkTooLargeError, check_memory
from ..numbers import dot, format_integer, format_rational, get_backend, parse_rational, primitive_integer_vector
from ..numbers.linalg import canonical_basis, kernel, products, project_orthogonally, rank, solve, to_fmpq
from ..progress import ProgressCallback, no_progress
from . import cdd_adapter, float_lp, pl_functions
from .cone import Cone
from .fan import Fan
from .verify import Report, verify

IntVector = tuple[int, ...]

__all__ = ["Polytopality", "polytopality", "check_certificate", "CERTIFICATE_FORMAT", "POLYTOPALITY_STEPS", "WorkTooLargeError"]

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
    cone_multipliers: Optional[tuple[tuple[int, tuple[tuple[int, int], ...], Any], ...]] = None
    method: str = ""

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
        if self.cone_multipliers is not None:
            data["cone_relations"] = [
                {"cone": k, "relation": [list(p) for p in rel], "multiplier": format_rational(z)} for k, rel, z in self.cone_multipliers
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


POLYTOPALITY_STEPS = 4  # for progress reports: the steps of POLYTOPALITY_PHASES
POLYTOPALITY_PHASES = ("walls", "solve", "check", "answer")  # progress(k, 4): the first k are done
METHODS = ("auto", "float", "exact")
BEND = 1e-9  # the smallest normalised bend the proposer must reach before its heights are tried
DENOMINATORS = (10**6, 10**12, None)  # rational reconstruction bounds of Farkas multipliers, None: the floats themselves
EXACT_LP_ENTRIES = 4_000_000  # (walls or cone relations) x rays: beyond this the exact LP is refused


def polytopality(fan: Fan, progress: ProgressCallback | None = None, method: str = "auto") -> Polytopality:
    """Decide exactly whether ``fan`` is the inner normal fan of a polyhedron;
    ``progress(k, POLYTOPALITY_STEPS)`` when the first k of :data:`POLYTOPALITY_PHASES`
    (verifier and walls, the solve, the exact check, the answer) are done.

    ``method``: ``"auto"`` (the floating-point proposer of :mod:`.float_lp`, its answer made
    exact and checked; the exact LP if it does not survive or ``highspy`` is missing), ``"float"``
    (the proposer only), ``"exact"`` (the exact LP only).  Whatever the method, what is
    returned has been checked exactly by the local criterion of :func:`check_certificate`.
    """
    if method not in METHODS:
        raise InputError(f"unknown polytopality method {method!r}: use one of {', '.join(METHODS)}")
    step = progress or no_progress
    result = _decide(fan, step, method)
    step(POLYTOPALITY_STEPS, POLYTOPALITY_STEPS)
    return result


def _decide(fan: Fan, step: ProgressCallback, method: str) -> Polytopality:
    hull = fan.convex_hull()
    report = verify(fan, support=hull)
    if not report.is_valid:
        if verify(fan, support=None).is_valid:
            return Polytopality(fan, NON_CONVEX, report, hull)
        return Polytopality(fan, NOT_A_FAN, report, hull)
    known = getattr(fan, "gkz_heights", None)  # planar secondary fans: the GKZ vectors are heights
    if known is not None and method == "auto":
        step(1, POLYTOPALITY_STEPS)
        heights = tuple(tuple(v) for v in known())
        step(2, POLYTOPALITY_STEPS)
        if _local_problem(fan, heights) is None:
            step(3, POLYTOPALITY_STEPS)
            return Polytopality(fan, POLYTOPAL, report, hull, heights, _polyhedron_data(fan, hull, heights), method="GKZ vectors, checked")
    earlier_form = None  # (walls, cone relations) of the earlier form of the LP: made at most once
    if method != "exact":
        if not float_lp.available():
            if method == "float":
                raise InputError("the method 'float' needs highspy: pip install 'hyperfan[lp]'")
        else:
            found, bend = _proposed_by_plan(fan, hull, report, step)
            if found is not None:
                return found
            if bend is not None and bend <= BEND:
                earlier_form = walls, relations = walls_of(fan), cone_relations(fan)
                check_memory("the floating-point Farkas LP", PROPOSER_BYTES * sum(len(rel) + 1 for rel in [*(w.relation for w in walls), *(r for _, r in relations)]))
                found = _proposed_farkas(fan, hull, report, walls, relations, step)
                if found is not None:
                    return found
            if method == "float":
                raise InternalError("the floating-point proposal did not survive the exact check")
    walls, relations = earlier_form or (walls_of(fan), cone_relations(fan))
    step(1, POLYTOPALITY_STEPS)
    return _exact(fan, hull, report, walls, relations, step)


PROPOSER_BYTES = 400  # memory of the proposer per nonzero of its matrix (HiGHS, NumPy and the Python rows), generously


def _reconstructed(floats: list[float], bound: Optional[int]) -> list[Fraction]:
    """Exact rationals near ``floats``: the best with denominator at most ``bound``, or the
    floats' own (dyadic) values."""
    return [Fraction(x) if bound is None else Fraction(x).limit_denominator(bound) for x in floats]


def _wall_triples(fan: Fan) -> list[tuple[int, int, int]]:
    """The interior walls as (cone, cone across, a ray of the cone across off the wall)."""
    return [(i, j, min(fan.cone_rays[j] - key)) for key, ((i, _), (j, _)) in
            ((key, entries) for key, entries in fan.facet_map().items() if len(entries) == 2)]


SCALES = (2**30, 2**40, 2**52)  # common denominators of the free values tried, in the scaled variables
VALUE_BITS = 3  # the exact extension's values have about this many times d times the rays' bits (measured: 2.5 on the generic six-punctured sphere)


def _proposed_by_plan(fan: Fan, hull: Cone, report: Report, step: ProgressCallback) -> tuple[Optional[Polytopality], Optional[float]]:
    """Heights proposed by HiGHS on the propagation plan (:mod:`.pl_functions`), fitted to the
    plan's free rays, extended exactly and checked; (result or None, the proposer's bend t)."""
    perp = _complement_basis(fan, hull)
    plan = pl_functions.propagation_plan(fan.rays, fan.cone_rays, perp)
    if plan is None:
        return None, None
    walls = _wall_triples(fan)
    step(1, POLYTOPALITY_STEPS)
    d = fan.ambient_dim
    check_memory("the floating-point LP", PROPOSER_BYTES * ((len(fan.rays) - len(plan.free) + len(plan.solved)) * (d + 1) + len(walls) * (d + 2)))
    scales = [max(abs(x) for x in ray) for ray in fan.rays]
    bend, floats = float_lp.propose_heights_planned(fan.rays, scales, plan, walls)
    if bend is None or floats is None or bend <= BEND:
        step(2, POLYTOPALITY_STEPS)
        return None, bend
    fitted = float_lp.fit_to_plan(fan.rays, scales, plan, floats)
    bits = max((abs(x).bit_length() for r in fan.rays for x in r), default=1)
    check_memory("the exact extension of the heights", 2 * (len(fan.rays) + len(fan) * d) * (1 + len(plan.solved)) * (VALUE_BITS * d * bits / 8 + 64))
    step(2, POLYTOPALITY_STEPS)
    for scale in SCALES:
        extended = pl_functions.extend(fan.rays, plan, [Fraction(round(f * scale), scale) * m for f, m in zip(fitted, (scales[r] for r in plan.free))])
        if extended is None:
            continue
        heights = tuple(extended)
        if _local_problem(fan, heights) is None:
            step(3, POLYTOPALITY_STEPS)
            return Polytopality(fan, POLYTOPAL, report, hull, heights, _polyhedron_data(fan, hull, heights),
                                method="floating-point LP on the propagation plan, extended exactly and checked"), bend
    return None, bend


def _proposed_farkas(fan: Fan, hull: Cone, report: Report, walls: list[Wall], relations: list, step: ProgressCallback) -> Optional[Polytopality]:
    """The proposer's Farkas multipliers (the heights LP's bend was not positive), made exact
    and checked; None if they do not survive."""
    rows = [w.relation for w in walls]
    cone_rows = [rel for _, rel in relations]
    scales = [max(abs(x) for x in ray) for ray in fan.rays]
    multipliers = float_lp.propose_farkas(len(fan.rays), rows, cone_rows, scales)
    if multipliers is None:
        return None
    wall_scales, cone_scales = float_lp.row_scales(rows, scales), float_lp.row_scales(cone_rows, scales)
    for bound in DENOMINATORS:
        wall_y = [max(f, Fraction(0)) / s for f, s in zip(_reconstructed(multipliers[0], bound), wall_scales)]
        cone_z = [f / s for f, s in zip(_reconstructed(multipliers[1], bound), cone_scales)]
        if not any(wall_y):
            continue
        combined: dict[int, Fraction] = {}
        for multiplier, rel in [*zip(wall_y, rows), *zip(cone_z, cone_rows)]:
            if multiplier:
                for r, c in rel:
                    combined[r] = combined.get(r, 0) + multiplier * c
        if not any(combined.values()):
            step(3, POLYTOPALITY_STEPS)
            return Polytopality(
                fan, NOT_POLYTOPAL, report, hull,
                wall_multipliers=tuple((w, m) for w, m in zip(walls, wall_y) if m),
                cone_multipliers=tuple((k, rel, m) for (k, rel), m in zip(relations, cone_z) if m),
                method="floating-point LP, made exact and checked",
            )
    return None


def _exact(fan: Fan, hull: Cone, report: Report, walls: list[Wall], relations: list, step: ProgressCallback) -> Polytopality:
    """The exact LP (cdd's GMP simplex) over a basis of the piecewise linear functions."""
    functions = len(fan.rays)  # at most: the piecewise linear functions, from a kernel of (relations x rays)
    entries = max(len(walls), len(relations)) * functions
    if entries > EXACT_LP_ENTRIES:
        bits = max((abs(x).bit_length() for r in fan.rays for x in r), default=1)
        gib = entries * (48 + fan.ambient_dim * bits // 4) / 2**30
        raise WorkTooLargeError(
            f"the exact polytopality LP would have {len(walls)} rows and up to {functions} columns, after a kernel of "
            f"{len(relations)} x {functions} "
            f"({entries:,} entries, about {gib:.1f} GiB, and time growing with it); not started. "
            + ("The floating-point proposer (highspy) did not give a certificate that survives the exact check."
               if float_lp.available() else "Install highspy (pip install 'hyperfan[lp]') for the floating-point proposer.")
        )
    bits = max((abs(x).bit_length() for r in fan.rays for x in r), default=1)
    check_memory("the exact polytopality LP", entries * (48 + fan.ambient_dim * bits // 4))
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
    status, value, point = cdd_adapter.linear_program(rows, [0] * (k + 1) + [1], maximize=True)
    if status != "optimal" or value is None or point is None:
        raise InternalError(f"the polytopality LP ended with status {status}")
    step(2, POLYTOPALITY_STEPS)
    if value > 0:
        values = [sum((point[j] * b[r] for j, b in enumerate(basis) if b[r]), get_backend().zero) for r in range(n)]
        heights = _heights(fan, hull, values)
        problem = _local_problem(fan, heights)
        if problem is not None:
            raise InternalError(f"the exact LP heights fail the check: {problem}")
        step(3, POLYTOPALITY_STEPS)
        return Polytopality(fan, POLYTOPAL, report, hull, heights, _polyhedron_data(fan, hull, heights), method="exact LP")
    return Polytopality(fan, NOT_POLYTOPAL, report, hull, wall_multipliers=_farkas(walls, jumps, k), method="exact LP")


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


def _local_problem(fan: Fan, heights: tuple[tuple[Any, ...], ...]) -> Optional[str]:
    """The local criterion: None if phi (``<v_C, .>`` on C) is continuous across every interior
    wall and strictly concave there, otherwise what fails.

    *Claim.*  For a valid fan with convex support S (which the verifier proves) this holds iff
    the inner normal fan of P = conv(v_C) + S^dual is exactly the fan.  *Proof* (if).
    Continuity across walls makes phi continuous on S: two cones meeting in a face G are
    joined through cones containing G, consecutive ones sharing a wall (S is convex, so the
    star of G is connected through its walls).  Along a segment in S that meets no cone of
    codimension 2 (generic), phi is piecewise linear and its slope drops strictly at every
    wall crossed; so phi is concave on generic segments, hence on S by continuity, and
    ``phi(w) = min_C <v_C, w>``: the support function of P, so N(v_C) contains C.  If
    ``<v_C', w> = phi(w)`` for w in the interior of C, C' != C, then the linear function
    ``<v_C', .>`` and the concave phi agree on C' and at w, hence on the segments from w to
    C'; a generic one crosses a wall, where phi bends strictly: impossible.  So v_C is the
    only minimiser on the interior of C, no other cone's interior meets N(v_C) (a closed
    convex cone in S, the closure of its interior), and N(v_C) = C; every vertex of P is
    some v_C.  (Only if: the normal fan of P is the fan, so phi is its support function.)
    Cost: per interior wall, scalar products with its rays and one ray off it: linear.
    """
    columns = [flint.fmpq_mat(len(v), 1, [to_fmpq(x) for x in v]) for v in heights]
    lineality = [list(v) for v in fan.lineality]
    for key, entries in fan.facet_map().items():
        if len(entries) != 2:
            continue
        (i, _), (j, _) = entries
        q = min(fan.cone_rays[j] - key)
        # one product: <v_C - v_C', .> at the wall's rays, the lineality generators and q
        values = (flint.fmpz_mat([*(list(fan.rays[r]) for r in key), *lineality, list(fan.rays[q])]) * (columns[i] - columns[j])).entries()
        if any(values[:-1]):
            return f"the function is not continuous across the wall {sorted(key)} of cones {i} and {j}"
        if not values[-1] > 0:
            return f"the function is not strictly concave across the wall {sorted(key)} of cones {i} and {j}"
    return None


def _facets_mismatch(fan: Fan, support: Cone, heights: tuple[tuple[Any, ...], ...]) -> Optional[str]:
    """The exhaustive comparison: P's facets computed with cdd, the facet normals through each
    v_C compared with the rays of C (slow for big fans; the local criterion suffices)."""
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
    """P's description; its facet inequalities: one per ray a, ``<a, x> >= phi(a) = <a, v_C>``
    for any cone C containing a (the heights have been checked)."""
    first = [-1] * len(fan.rays)
    for k, rays in enumerate(fan.cone_rays):
        for r in rays:
            if first[r] < 0:
                first[r] = k
    inequalities = [[format_rational(-dot(ray, heights[first[r]])), *map(format_integer, ray)] for r, ray in enumerate(fan.rays)]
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
    problem = _local_problem(fan, heights) or (_facets_mismatch(fan, support, heights) if exhaustive else None)
    if problem is not None:
        raise CertificateError(problem)
    return "polytopal: heights checked (continuous, strictly concave at every wall), so the normal fan of the polyhedron is the fan"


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
    if "cone_relations" in data:
        for entry in data["cone_relations"]:
            try:
                k = int(entry["cone"])
                z = parse_rational(entry["multiplier"])
            except (KeyError, TypeError, ValueError):
                raise CertificateError("cannot read a cone relation of the certificate") from None
            if not 0 <= k < len(fan.cone_rays):
                raise CertificateError(f"a cone relation names the cone {k}, which does not exist")
            rel = _ray_relation(fan, entry["relation"], f"cone {k}")
            if not set(rel) <= fan.cone_rays[k]:
                raise CertificateError(f"the relation of cone {k} names rays that are not in the cone")
            for r, c in rel.items():
                combined[r] = combined.get(r, 0) + z * c
        if any(combined.values()):
            raise CertificateError("the combination of the wall and cone relations does not vanish")
        return "not polytopal: Farkas certificate checked"
    for b in piecewise_linear_basis(fan):
        if sum((c * b[r] for r, c in combined.items()), get_backend().zero) != 0:
            raise CertificateError("the combination of the wall relations does not vanish on every piecewise linear function")
    return "not polytopal: Farkas certificate checked"

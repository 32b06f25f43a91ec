"""The untrusted proposer: a floating-point LP (HiGHS, through ``highspy``) that suggests
heights or Farkas multipliers for :mod:`.polytopal`.  Nothing it returns is believed: the
caller turns the floats into exact rationals (a least-squares fit to the free rays of the
propagation plan of :mod:`.pl_functions` and its exact extension, or rational reconstruction
of Farkas multipliers) and checks them exactly (the local criterion of :mod:`.polytopal`).
This is the only module of ``hyperfan.polyhedra`` with floats in it (the plan's choice of
well-conditioned bases among exactly checked candidates is made here too).

``highspy`` (``pip install 'hyperfan[lp]'``) is optional: without it :func:`available` is
false and polytopality uses the exact LP only.  ``highspy`` rather than SciPy's
``linprog(method="highs")``: the same solver, but a 3 MB wheel needing only NumPy, imported in
about 0.1 s, where importing ``scipy.optimize`` takes seconds (``benchmarks/bench_polyhedra.py``
runs whole processes, and the 5-second target for small fans includes start-up).

The programs are posed in the scaled variables ``g_r = h_r / m_r`` (m_r: the largest entry of
ray r; surface fans have rays with thousands of bits, which as floats would overflow).

* Heights (:func:`propose_heights_planned`), posed with the propagation plan of
  :mod:`.pl_functions`: one equation per ray that a cone determines (``g_r`` as the
  combination of the cone's basis rays that r is), one per pinned conflict, and for every
  interior wall between C and C' the bend ``<v_C, q> - h_q >= t`` at a ray q of C' off the
  wall, ``v_C`` written through C's basis; maximise t with ``-1 <= g, t <= 1``.  The
  equations are independent (each defines a new ray, in the plan's order), so there are
  about as many rows as rays plus walls, with d + 1 nonzeros each, instead of one row per
  linear relation among the rays of every cone (~|C| - d per cone, mostly dependent: HiGHS's
  presolve spent most of its time finding that out).  Every coefficient comes from one
  floating-point d x d solve per cone (NumPy), no Python loop per entry.  HiGHS's interior
  point method without crossover: the optimum maximises the smallest bend, and an interior
  point is what rounding wants.  :func:`fit_to_plan` then fits the values at the plan's free
  rays to the whole of g (see there why).
* Farkas (:func:`propose_farkas`, when the bend is not positive): ``y >= 0``, ``sum y = 1``,
  ``sum y_F R_F + sum z_e E_e = 0`` over the wall relations R_F and the cone relations E
  (``(ray, coefficient)`` rows, every row divided by its largest coefficient); a basic solution.
"""

from __future__ import annotations

import os
import sys
from contextlib import contextmanager
from typing import Any, Iterator, Optional, Sequence

Row = Sequence[tuple[int, int]]

__all__ = ["available", "propose_heights_planned", "fit_to_plan", "propose_farkas", "row_scales", "scaled_rows", "best_conditioned"]


def scaled_rows(vectors: Sequence[Sequence[int]], width: Optional[int] = None) -> Any:
    """The integer vectors as floats, each divided by its largest entry (Python's correctly
    rounded integer division: entries of thousands of bits give sensible floats); a NumPy
    array with ``width`` columns (needed when there are no vectors)."""
    import numpy

    rows = [[x / m for x in v] for v, m in ((v, max(abs(y) for y in v)) for v in vectors)]
    return numpy.array(rows, dtype=float).reshape(len(rows), width if width is not None else len(vectors[0]))


def best_conditioned(candidates: Any, perp: Any, count: int) -> Optional[list[int]]:
    """``count`` indices into the rows of ``candidates`` (scaled rays) chosen greedily for
    conditioning: each time the row with the largest component orthogonal to ``perp`` and
    the rows chosen so far; None if they run out (the caller checks the choice exactly)."""
    import numpy

    residual = candidates.copy()
    for p in perp:
        q = p / numpy.linalg.norm(p)
        residual -= numpy.outer(residual @ q, q)
    chosen: list[int] = []
    for _ in range(count):
        norms = numpy.einsum("ij,ij->i", residual, residual)
        best = int(numpy.argmax(norms))
        if norms[best] <= 0:
            return None
        chosen.append(best)
        q = residual[best] / numpy.sqrt(norms[best])
        residual -= numpy.outer(residual @ q, q)
    return chosen


def available() -> bool:
    try:
        import highspy  # noqa: F401
    except ImportError:
        return False
    return True


def row_scales(rows: Sequence[Row], ray_scales: Sequence[int]) -> list[int]:
    """The exact integer each row is divided by: its largest coefficient in the scaled
    variables (``h_r = ray_scales[r] * g_r``)."""
    return [max((abs(c * ray_scales[r]) for r, c in row), default=1) for row in rows]


def _rows(rows: Sequence[Row], ray_scales: Sequence[int], extra: Optional[int] = None) -> tuple[list[int], list[int], list[float]]:
    """Row-wise sparse arrays (starts, indices, values) of the scaled, normalised rows
    (Python's correctly rounded integer division, so huge exact numbers give sensible floats);
    ``extra``: a column with coefficient 1 in every row."""
    starts: list[int] = []
    indices: list[int] = []
    values: list[float] = []
    for row, scale in zip(rows, row_scales(rows, ray_scales)):
        starts.append(len(values))
        for r, c in row:
            indices.append(r)
            values.append(c * ray_scales[r] / scale)
        if extra is not None:
            indices.append(extra)
            values.append(1.0)
    return starts, indices, values


@contextmanager
def _quiet() -> Iterator[None]:
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def highspy_inf() -> float:
    import highspy

    return float(highspy.kHighsInf)


def _solve(columns: int, lower: list[float], upper: list[float], cost: list[float], row_lower: list[float], row_upper: list[float],
           matrix: tuple[list[int], list[int], list[float]]) -> Optional[list[float]]:
    import numpy

    inf = highspy_inf()
    starts, indices, values = matrix
    x = _solve_arrays(columns, numpy.array([-inf if x is None else x for x in lower], dtype=float),
                      numpy.array([inf if x is None else x for x in upper], dtype=float), numpy.array(cost, dtype=float),
                      numpy.array(row_lower, dtype=float), numpy.array([inf if x is None else x for x in row_upper], dtype=float),
                      (numpy.array([*starts, len(values)]), numpy.array(indices), numpy.array(values, dtype=float)))
    return None if x is None else list(x)


def _solve_arrays(columns: int, lower: Any, upper: Any, cost: Any, row_lower: Any, row_upper: Any, matrix: tuple[Any, Any, Any],
                  interior: Optional[float] = None) -> Optional[Any]:
    """Maximise ``cost . x`` over the bounds and ``row_lower <= A x <= row_upper`` (A row-wise:
    starts with the end appended, column indices, values; NumPy arrays); with ``interior``
    HiGHS's interior point method without crossover, stopped at that relative optimality gap
    (its last iterate is returned whatever the status: it is only a proposal)."""
    import highspy
    import numpy

    lp = highspy.HighsLp()
    lp.num_col_ = columns
    lp.num_row_ = len(row_lower)
    lp.col_cost_ = cost
    lp.col_lower_ = lower
    lp.col_upper_ = upper
    lp.row_lower_ = row_lower
    lp.row_upper_ = row_upper
    starts, indices, values = matrix
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_ = numpy.asarray(starts, dtype=numpy.int32)
    lp.a_matrix_.index_ = numpy.asarray(indices, dtype=numpy.int32)
    lp.a_matrix_.value_ = numpy.asarray(values, dtype=float)
    lp.sense_ = highspy.ObjSense.kMaximize
    with _quiet():  # HiGHS prints a banner from C when it is created
        solver = highspy.Highs()
        solver.setOptionValue("output_flag", False)
        if interior is not None:
            solver.setOptionValue("solver", "ipm")
            solver.setOptionValue("run_crossover", "off")
            solver.setOptionValue("ipm_optimality_tolerance", interior)
        solver.passModel(lp)
        solver.run()
    status = solver.getModelStatus()
    if status != highspy.HighsModelStatus.kOptimal and not (interior and solver.getSolution().value_valid):
        return None
    return numpy.array(solver.getSolution().col_value)


def propose_farkas(num_rays: int, walls: Sequence[Row], cone_rows: Sequence[Row], ray_scales: Sequence[int]) -> Optional[tuple[list[float], list[float]]]:
    """(y', z') of the Farkas LP on the scaled rows: the multipliers of the exact relations
    are ``y'_F / row_scales(walls)[F]`` and ``z'_e / row_scales(cone_rows)[e]``; None if HiGHS
    finds none."""
    ws, wi, wv = _rows(walls, ray_scales)
    cs, ci, cv = _rows(cone_rows, ray_scales)
    # the transpose: one row per ray (sum y R + sum z E = 0), then sum y = 1
    per_ray: list[list[tuple[int, float]]] = [[] for _ in range(num_rays)]
    offset = len(walls)
    for base, starts, indices, values in ((0, ws, wi, wv), (offset, cs, ci, cv)):
        ends = [*starts[1:], len(values)]
        for k, (start, end) in enumerate(zip(starts, ends)):
            for position in range(start, end):
                per_ray[indices[position]].append((base + k, values[position]))
    starts, indices, values = [], [], []
    for entries in [*per_ray, [(k, 1.0) for k in range(len(walls))]]:
        starts.append(len(values))
        for k, v in entries:
            indices.append(k)
            values.append(v)
    columns = len(walls) + len(cone_rows)
    bounds = [0.0] * len(walls) + [None] * len(cone_rows)
    target = [0.0] * num_rays + [1.0]
    x = _solve(columns, bounds, [None] * columns, [0.0] * columns, target, target, (starts, indices, values))
    if x is None:
        return None
    return [float(v) for v in x[: len(walls)]], [float(v) for v in x[len(walls):]]


def propose_heights_planned(rays: Sequence[Sequence[int]], ray_scales: Sequence[int], plan: Any, walls: Sequence[tuple[int, int, int]]) -> tuple[Optional[float], Optional[Any]]:
    """(t, g) of the heights LP posed with ``plan`` (a :class:`~.pl_functions.Plan`; ``walls``:
    (cone, other cone, a ray of the other cone off the wall)), g as a NumPy array, or
    (None, None) if HiGHS fails."""
    import numpy

    n = len(rays)
    scaled = scaled_rows(rays)
    perp = scaled_rows(plan.perp, scaled.shape[1])
    targets = plan.pinned()
    wall_rows: dict[int, list[tuple[int, int]]] = {}
    for w, (i, _j, q) in enumerate(walls):
        wall_rows.setdefault(i, []).append((w, q))
    equality_rows, equality_cols, equality_vals = [], [], []
    wall_parts: list[tuple[Any, Any, Any]] = []
    row = 0
    for k in plan.order:
        basis = list(plan.basis[k])
        matrix = numpy.concatenate([perp, scaled[basis]]) if len(perp) else scaled[basis]
        equations = [*plan.determined[k], *targets.get(k, ())]
        bends = wall_rows.get(k, [])
        wanted = [*equations, *(q for _, q in bends)]
        if not wanted:
            continue
        alpha = numpy.linalg.solve(matrix.T, scaled[wanted].T).T[:, len(perp):]  # wanted x basis
        for e, r in enumerate(equations):
            equality_rows.append(numpy.full(len(basis) + 1, row))
            equality_cols.append(numpy.array([r, *basis]))
            equality_vals.append(numpy.concatenate([[1.0], -alpha[e]]))
            row += 1
        if bends:
            coefficients = alpha[len(equations):]
            largest = numpy.maximum(numpy.abs(coefficients).max(axis=1), 1.0)
            wall_parts.append((numpy.array([w for w, _ in bends]), numpy.array(basis), coefficients / largest[:, None],
                               numpy.array([q for _, q in bends]), -1.0 / largest))
    equalities = row
    empty = numpy.zeros(0, dtype=numpy.int64)
    rows, cols, vals = [empty, *equality_rows], [empty, *equality_cols], [numpy.zeros(0), *equality_vals]
    for w, basis, coefficients, q, minus in wall_parts:
        rows += [numpy.repeat(equalities + w, len(basis)), equalities + w, equalities + w]
        cols += [numpy.tile(basis, len(w)), q, numpy.full(len(w), n)]
        vals += [coefficients.ravel(), minus, numpy.full(len(w), -1.0)]
    all_rows, all_cols, all_vals = numpy.concatenate(rows), numpy.concatenate(cols), numpy.concatenate(vals)
    keep = all_vals != 0
    all_rows, all_cols, all_vals = all_rows[keep], all_cols[keep], all_vals[keep]
    order = numpy.lexsort((all_cols, all_rows))
    all_rows, all_cols, all_vals = all_rows[order], all_cols[order], all_vals[order]
    count = equalities + len(walls)
    starts = numpy.concatenate([[0], numpy.cumsum(numpy.bincount(all_rows, minlength=count))])
    inf = highspy_inf()
    for gap in GAPS:
        x = _solve_arrays(n + 1, numpy.full(n + 1, -1.0), numpy.full(n + 1, 1.0), numpy.concatenate([numpy.zeros(n), [1.0]]),
                          numpy.zeros(equalities + len(walls)), numpy.concatenate([numpy.zeros(equalities), numpy.full(len(walls), inf)]),
                          (starts, all_cols, all_vals), interior=gap)
        if x is not None and x[-1] > CLEAR_BEND:
            break
    if x is None:
        return None, None
    return float(x[-1]), x[:-1]


GAPS = (1e-3, 1e-8)  # relative optimality gaps of the interior point method: a quick point first, the optimum if it is not clear
CLEAR_BEND = 1e-6  # a smallest normalised bend that needs no second, tighter solve


def fit_to_plan(rays: Sequence[Sequence[int]], ray_scales: Sequence[int], plan: Any, g: Any) -> list[float]:
    """Values at ``plan.free`` (in the scaled variables g) whose piecewise linear extension is
    closest to ``g`` in the least-squares sense, the solved parameters eliminated (their
    entries 0; :func:`.pl_functions.extend` solves for them exactly).

    Why not simply ``g`` at the free rays: the extension from the free rays can amplify errors
    enormously (by 10^8 on the generic six-punctured sphere: long chains of thin cones), so
    HiGHS's 10^-9 becomes 10^-1 far away.  The least-squares fit over all rays, with the
    extension map computed in floating point by the same propagation, keeps the exact
    extension within about the LP's own accuracy of g."""
    import numpy

    n, m = len(rays), len(plan.free)
    scaled = scaled_rows(rays)
    perp = scaled_rows(plan.perp, scaled.shape[1])
    values = numpy.zeros((n, m))
    values[list(plan.free), numpy.arange(m)] = 1.0
    pins = plan.pinned()
    pinned = []
    for k in plan.order:
        basis = list(plan.basis[k])
        matrix = numpy.concatenate([perp, scaled[basis]]) if len(perp) else scaled[basis]
        known = numpy.concatenate([numpy.zeros((len(perp), m)), values[basis]])
        v = numpy.linalg.solve(matrix, known)
        if plan.determined[k]:
            values[list(plan.determined[k])] = scaled[list(plan.determined[k])] @ v
        for r in pins.get(k, ()):
            pinned.append(values[r] - scaled[r] @ v)
    solved = list(plan.solved)
    rest = sorted(set(range(m)) - set(solved))
    effective = values[:, rest]
    if solved:
        conflicts = numpy.array(pinned)
        effective = effective - values[:, solved] @ numpy.linalg.solve(conflicts[:, solved], conflicts[:, rest])
    fitted, *_ = numpy.linalg.lstsq(effective, numpy.asarray(g, dtype=float), rcond=None)
    result = [0.0] * m
    for i, x in zip(rest, fitted):
        result[i] = float(x)
    return result

"""The untrusted proposer: a floating-point LP (HiGHS, through ``highspy``) that suggests
heights or Farkas multipliers for :mod:`.polytopal`.  Nothing it returns is believed: the
caller turns the floats into exact rationals (rational reconstruction, an exact solve for the
cone relations) and checks them exactly (the local criterion of :mod:`.polytopal`).  This is
the only module of ``hyperfan.polyhedra`` with floats in it.

``highspy`` (``pip install 'hyperfan[lp]'``) is optional: without it :func:`available` is
false and polytopality uses the exact LP only.  ``highspy`` rather than SciPy's
``linprog(method="highs")``: the same solver, but a 3 MB wheel needing only NumPy, imported in
about 0.1 s, where importing ``scipy.optimize`` takes seconds (``benchmarks/bench_polyhedra.py``
runs whole processes, and the 5-second target for small fans includes start-up).

The programs, in the scaled variables ``g_r = h_r / m_r`` (m_r: the largest entry of ray r;
surface fans have rays with thousands of bits), every row divided by its largest coefficient
(``walls``: the wall relations R_F as ``(ray, coefficient)`` rows; ``cone_rows``: the linear
relations E among the rays of one cone):

* heights: maximise t subject to ``R_F . h + t <= 0``, ``E . h = 0``, ``-1 <= g, t <= 1``.
  The optimum maximises the smallest (normalised) bend, so a positive optimum is an interior
  point of the cone of admissible heights, far from its walls: robust to rounding.
* Farkas: ``y >= 0``, ``sum y = 1``, ``sum y_F R_F + sum z_e E_e = 0``; a basic solution.
"""

from __future__ import annotations

import os
import sys
from contextlib import contextmanager
from typing import Iterator, Optional, Sequence

Row = Sequence[tuple[int, int]]

__all__ = ["available", "propose_heights", "propose_farkas", "row_scales"]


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
    import highspy
    import numpy

    inf = highspy.kHighsInf
    lp = highspy.HighsLp()
    lp.num_col_ = columns
    lp.num_row_ = len(row_lower)
    lp.col_cost_ = numpy.array(cost, dtype=float)
    lp.col_lower_ = numpy.array([-inf if x is None else x for x in lower], dtype=float)
    lp.col_upper_ = numpy.array([inf if x is None else x for x in upper], dtype=float)
    lp.row_lower_ = numpy.array(row_lower, dtype=float)
    lp.row_upper_ = numpy.array([inf if x is None else x for x in row_upper], dtype=float)
    starts, indices, values = matrix
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_ = numpy.array([*starts, len(values)], dtype=numpy.int32)
    lp.a_matrix_.index_ = numpy.array(indices, dtype=numpy.int32)
    lp.a_matrix_.value_ = numpy.array(values, dtype=float)
    lp.sense_ = highspy.ObjSense.kMaximize
    with _quiet():  # HiGHS prints a banner from C when it is created
        solver = highspy.Highs()
        solver.setOptionValue("output_flag", False)
        solver.passModel(lp)
        solver.run()
    if solver.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    return list(solver.getSolution().col_value)


def propose_heights(num_rays: int, walls: Sequence[Row], cone_rows: Sequence[Row], ray_scales: Sequence[int]) -> tuple[Optional[float], Optional[list[float]]]:
    """(t, g) of the heights LP, or (None, None) if HiGHS fails."""
    ws, wi, wv = _rows(walls, ray_scales, extra=num_rays)
    cs, ci, cv = _rows(cone_rows, ray_scales)
    matrix = ([*ws, *(s + len(wv) for s in cs)], [*wi, *ci], [*wv, *cv])
    rows = len(walls) + len(cone_rows)
    x = _solve(num_rays + 1, [-1.0] * (num_rays + 1), [1.0] * (num_rays + 1), [0.0] * num_rays + [1.0],
               [-highspy_inf()] * len(walls) + [0.0] * len(cone_rows), [0.0] * rows, matrix)
    if x is None:
        return None, None
    return float(x[-1]), [float(v) for v in x[:-1]]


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

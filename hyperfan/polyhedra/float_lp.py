"""The untrusted proposer: a floating-point LP (HiGHS, through SciPy) that suggests heights or
Farkas multipliers for :mod:`.polytopal`.  Nothing it returns is believed: the caller turns
the floats into exact rationals (rounding, rational reconstruction) and checks them exactly
(:func:`.polytopal.check_certificate`'s local criterion).  This is the only module of
``hyperfan.polyhedra`` with floats in it.

SciPy (``pip install 'hyperfan[lp]'``) is optional: without it :func:`available` is false and
polytopality uses the exact LP only.  SciPy rather than ``highspy``: ``scipy.optimize.linprog``
with ``method="highs"`` is the same solver behind an interface that has been stable for years,
takes SciPy's sparse matrices directly and is found in most scientific environments already;
``highspy``'s own API has changed between minor releases.

The programs (``walls``: rows ``(ray, coefficient)`` of the wall relations R_F; ``cone_rows``:
the linear relations E among the rays of one cone):

* heights: maximise t subject to ``R_F . h / |R_F| + t <= 0``, ``E . h / |E| = 0``,
  ``-1 <= h <= 1``, ``t <= 1``.  The optimum maximises the smallest (normalised) bend, so a
  positive optimum is an interior point of the cone of admissible heights, far from its
  walls: robust to rounding.
* Farkas: ``y >= 0``, ``sum y = 1``, ``sum y_F R_F + sum z_e E_e = 0``; a basic solution.
"""

from __future__ import annotations

from typing import Optional, Sequence

Row = Sequence[tuple[int, int]]

__all__ = ["available", "propose_heights", "propose_farkas"]


def available() -> bool:
    try:
        import scipy.optimize  # noqa: F401
        import scipy.sparse  # noqa: F401
    except ImportError:
        return False
    return True


def _matrix(rows: Sequence[Row], columns: int, normalise: bool, extra: Optional[float] = None):
    from scipy.sparse import csr_matrix

    data: list[float] = []
    indices: list[int] = []
    pointers = [0]
    for row in rows:
        scale = max(abs(c) for _, c in row) if normalise and row else 1
        for r, c in row:
            data.append(c / scale)
            indices.append(r)
        if extra is not None:
            data.append(extra)
            indices.append(columns - 1)
        pointers.append(len(data))
    return csr_matrix((data, indices, pointers), shape=(len(rows), columns))


def propose_heights(num_rays: int, walls: Sequence[Row], cone_rows: Sequence[Row]) -> tuple[Optional[float], Optional[list[float]]]:
    """(t, h) of the heights LP, or (None, None) if HiGHS fails."""
    import numpy
    from scipy.optimize import linprog

    width = num_rays + 1
    objective = numpy.zeros(width)
    objective[-1] = -1.0
    upper = _matrix(walls, width, True, extra=1.0)
    equal = _matrix(cone_rows, width, True) if cone_rows else None
    bounds = [(-1.0, 1.0)] * num_rays + [(-1.0, 1.0)]
    result = linprog(objective, A_ub=upper, b_ub=numpy.zeros(len(walls)), A_eq=equal,
                     b_eq=numpy.zeros(len(cone_rows)) if cone_rows else None, bounds=bounds, method="highs")
    if result.status != 0 or result.x is None:
        return None, None
    return float(result.x[-1]), [float(x) for x in result.x[:-1]]


def propose_farkas(num_rays: int, walls: Sequence[Row], cone_rows: Sequence[Row]) -> Optional[tuple[list[float], list[float]]]:
    """(y, z) of the Farkas LP, or None if HiGHS finds none."""
    import numpy
    from scipy.optimize import linprog
    from scipy.sparse import csr_matrix, hstack, vstack

    walls_t = _matrix(walls, num_rays, False).transpose()
    parts = [walls_t]
    if cone_rows:
        parts.append(_matrix(cone_rows, num_rays, False).transpose())
    body = hstack(parts, format="csr")
    total = csr_matrix(numpy.concatenate([numpy.ones(len(walls)), numpy.zeros(len(cone_rows))]).reshape(1, -1))
    equal = vstack([body, total], format="csr")
    rhs = numpy.zeros(num_rays + 1)
    rhs[-1] = 1.0
    bounds = [(0.0, None)] * len(walls) + [(None, None)] * len(cone_rows)
    result = linprog(numpy.zeros(len(walls) + len(cone_rows)), A_eq=equal, b_eq=rhs, bounds=bounds, method="highs")
    if result.status != 0 or result.x is None:
        return None
    x = [float(v) for v in result.x]
    return x[: len(walls)], x[len(walls):]

"""Exact linear algebra on integer vectors (FLINT's ``fmpz_mat`` / ``fmpq_mat``).

Cones and fans store their rays and normals as tuples of Python integers; these helpers
compute ranks, kernels, canonical bases and projections exactly and hand back Python
integers again.  Costs are those of fraction-free Gaussian elimination, polynomial in the
(small) dimension.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Optional, Sequence

import flint

from . import primitive_integer_vector, to_fraction

IntVector = tuple[int, ...]


def rank(vectors: Sequence[Sequence[int]]) -> int:
    """Rank of the integer vectors (0 for none)."""
    if not vectors:
        return 0
    return flint.fmpz_mat([list(v) for v in vectors]).rank()


def products(rows: Sequence[Sequence[int]], columns: Sequence[Sequence[int]]) -> list[list[int]]:
    """The matrix of scalar products ``rows[i] . columns[j]`` (one FLINT multiplication)."""
    if not rows or not columns:
        return [[] for _ in rows]
    result = flint.fmpz_mat([list(r) for r in rows]) * flint.fmpz_mat([list(c) for c in columns]).transpose()
    return _to_ints(result)


def _to_ints(matrix: "flint.fmpz_mat") -> list[list[int]]:
    rows, cols = matrix.nrows(), matrix.ncols()
    entries = [int(x) for x in matrix.entries()]
    return [entries[i * cols : (i + 1) * cols] for i in range(rows)]


def canonical_basis(vectors: Sequence[Sequence[int]], ambient_dim: int) -> tuple[IntVector, ...]:
    """The reduced row echelon basis of the span, each row made primitive integral.

    Two families span the same subspace iff their canonical bases are equal.
    """
    if not vectors:
        return ()
    reduced, _den, r = flint.fmpz_mat([list(v) for v in vectors]).rref()
    rows = [primitive_integer_vector(row) for row in _to_ints(reduced)[:r]]
    # fmpz_mat.rref returns the echelon form times a denominator of either sign
    return tuple(row if next(x for x in row if x) > 0 else tuple(-x for x in row) for row in rows)


def kernel(vectors: Sequence[Sequence[int]], ambient_dim: int) -> tuple[IntVector, ...]:
    """A canonical integer basis of ``{x : v . x = 0 for all v}`` (the orthogonal complement)."""
    if not vectors:
        return tuple(tuple(int(i == j) for j in range(ambient_dim)) for i in range(ambient_dim))
    null, nullity = flint.fmpz_mat([list(v) for v in vectors]).nullspace()
    cols = _to_ints(null.transpose())[:nullity]
    return canonical_basis(cols, ambient_dim)


def project_orthogonally(
    vectors: Sequence[Sequence[int]], subspace: Sequence[Sequence[int]]
) -> list[IntVector]:
    """Primitive integer vectors of the orthogonal projections of ``vectors`` onto the
    orthogonal complement of ``subspace`` (given by a basis).  Zero projections stay zero.
    """
    if not subspace:
        return [primitive_integer_vector(v) for v in vectors]
    vectors = [tuple(v) for v in vectors]
    # A vector orthogonal to the subspace is its own projection (the usual case: the rays of
    # a fan's cones are projected already); one integer product finds the integer ones.
    integral = [i for i, v in enumerate(vectors) if all(type(x) is int for x in v)]
    orthogonal = {i for i, row in zip(integral, products([vectors[i] for i in integral], subspace)) if not any(row)}
    basis = flint.fmpq_mat([list(b) for b in subspace])  # k x n
    gram_inverse = (basis * basis.transpose()).inv()  # k x k
    result = []
    for index, v in enumerate(vectors):
        if index in orthogonal:
            result.append(primitive_integer_vector(v))
            continue
        column = flint.fmpq_mat([[x] for x in v])
        coeffs = gram_inverse * (basis * column)
        projected = column - basis.transpose() * coeffs
        entries = [Fraction(int(x.p), int(x.q)) for x in projected.entries()]
        result.append(primitive_integer_vector(entries))
    return result


def solve(rows: Sequence[Sequence[int]], rhs: Sequence[Any]) -> Optional[list[Any]]:
    """The x with ``rows[i] . x = rhs[i]`` for all i, for integer rows of full column rank and
    exact rational right-hand sides (any backend); ``None`` if there is no solution.  The
    answer is in FLINT's ``fmpq`` (through the normal equations, then checked exactly)."""
    matrix = flint.fmpq_mat([list(r) for r in rows])
    column = flint.fmpq_mat([[to_fmpq(b)] for b in rhs])
    transpose = matrix.transpose()
    x = (transpose * matrix).solve(transpose * column)
    if matrix * x != column:
        return None
    return list(x.entries())


def to_fmpq(value: Any) -> "flint.fmpq":
    """An exact rational of any backend as FLINT's ``fmpq``."""
    if isinstance(value, flint.fmpq):
        return value
    frac = to_fraction(value)
    return flint.fmpq(frac.numerator, frac.denominator)


class IntegerMatrix:
    """An integer matrix converted to FLINT once, for many products with vectors."""

    def __init__(self, rows: Sequence[Sequence[int]], ambient_dim: int):
        self.num_rows = len(rows)
        self._matrix = flint.fmpz_mat([list(r) for r in rows]) if rows else None
        self.ambient_dim = ambient_dim

    def times(self, vector: Sequence[int]) -> list[int]:
        """The scalar products of every row with ``vector`` (integers)."""
        if self._matrix is None:
            return []
        return [int(x) for x in (self._matrix * flint.fmpz_mat([[int(x)] for x in vector])).entries()]



def independent_rows(rows: Sequence[Sequence[int]]) -> list[int]:
    """Indices of a basis of the span of ``rows`` chosen greedily in order: each row is taken
    iff it is independent of the rows before it (the pivot columns of the transpose's reduced
    row echelon form)."""
    if not rows:
        return []
    reduced, _den, r = flint.fmpz_mat([list(v) for v in rows]).transpose().rref()
    pivots, j = [], 0
    for i in range(r):  # the pivots increase: a scan of the entries up to each, not of all
        while not reduced[i, j]:
            j += 1
        pivots.append(j)
        j += 1
    return pivots


def scaled_inverse(matrix: Sequence[Sequence[int]]) -> list[list[int]]:
    """A positive integer multiple of the inverse of an invertible square integer matrix
    (its numerator over the least common denominator)."""
    numerator, denominator = flint.fmpz_mat([list(r) for r in matrix]).inv().numer_denom()
    if denominator < 0:
        numerator = -numerator
    return _to_ints(numerator)

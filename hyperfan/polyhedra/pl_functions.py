"""Continuous piecewise linear functions on a fan, by propagation: the exact sparse solve of
the cone relations.

A function linear on every maximal cone is given by its values h_r at the rays.  On a cone
whose rays span a space of dimension d - |perp| (perp: the lineality space and the support's
equations, where the function is 0), the values at d - |perp| independent rays determine
``v_C`` and so the values at all its other rays.  :func:`propagation_plan` orders the cones so
that, as far as possible, each cone is entered with enough known rays: a greedy order
(the cone whose known rays have the highest rank first), choosing a *free* ray only when no
cone is determined.  The free rays' values are the parameters.

A free ray can be a bad choice: its value may be forced by a cycle of cones met later (a
*conflict*; the generic six-punctured sphere has one among 112 free rays).  A second pass
modulo the prime :data:`PRIME`, with the values as vectors of coefficients of the free
parameters (NumPy), finds the conflicts as residuals ``h_r - <v_C, r>`` at rays already known
when a cone is entered, and picks, by elimination, the free parameters they determine
(``plan.solved``).  The exact pass (:func:`extend`, FLINT's ``fmpq``) then propagates the given
values at the other free rays, keeps the solved parameters as symbols (each value an affine
function of them), solves the residual equations for them exactly and substitutes.  Nothing
modulo the prime is trusted: a wrong guess (a rank that drops modulo the prime) makes
:func:`extend` return ``None``, and every result is checked exactly by the caller.

Cost: one d x d solve per cone, and per ray of the cone one scalar product (times the number
of solved parameters plus one): linear in the fan, where the dense elimination of the
relations (about n^3 for n rays) or a sparse one in the natural order (fill-in) are not.
NumPy (which the extra ``lp`` brings with highspy; this module is used on that route only)
is imported inside the functions, so that the core stays importable without it.

Written by hand: FLINT has no sparse exact solver, and what the fan gives for free (an order
in which each step is a small solve) is what a general sparse solver would have to find.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Any, Optional, Sequence

import flint

from ..numbers.linalg import to_fmpq
from . import float_lp

IntVector = tuple[int, ...]

__all__ = ["Plan", "propagation_plan", "extend", "PRIME"]

PRIME = 67108859  # 2^26 - 5: products of d of them stay below 2^63 for d up to 2048 (NumPy int64)


@dataclass(frozen=True)
class Plan:
    """The order of the cones (``order``), each with its basis rays (``basis[k]``, after the
    ``perp`` vectors), the rays it determines (``determined[k]``) and those known before,
    where the function must agree (``checked[k]``); the free rays (in order of choice), the
    indices (into ``free``) of those whose values are solved for, and for each of them the
    (cone, checked ray) whose agreement pins it (``pins``)."""

    order: tuple[int, ...]
    basis: tuple[tuple[int, ...], ...]
    determined: tuple[tuple[int, ...], ...]
    checked: tuple[tuple[int, ...], ...]
    free: tuple[int, ...]
    solved: tuple[int, ...]
    pins: tuple[tuple[int, int], ...]
    perp: tuple[IntVector, ...]

    def pinned(self) -> dict[int, list[int]]:
        """The pinned rays of each cone (by cone): where the propagation meets a conflict."""
        by_cone: dict[int, list[int]] = {}
        for k, r in self.pins:
            by_cone.setdefault(k, []).append(r)
        return by_cone


class _Echelon:
    """An echelon basis modulo :data:`PRIME` of some vectors, for independence tests."""

    __slots__ = ("rows",)

    def __init__(self, vectors: Sequence[Sequence[int]] = ()):
        self.rows: list[tuple[int, list[int]]] = []
        for v in vectors:
            self.add(v)

    def add(self, vector: Sequence[int]) -> bool:
        """Add ``vector`` (entries modulo the prime) if it is independent; say whether it was."""
        v = list(vector)
        for col, row in self.rows:
            c = v[col]
            if c:
                v = [(a - c * b) % PRIME for a, b in zip(v, row)]
        for col, x in enumerate(v):
            if x:
                inverse = pow(x, -1, PRIME)
                self.rows.append((col, [y * inverse % PRIME for y in v]))
                return True
        return False


def propagation_plan(rays: Sequence[IntVector], cone_rays: Sequence[frozenset[int]], perp: Sequence[IntVector]) -> Optional[Plan]:
    """The propagation order (see the module docstring), or None if some cone never gets a
    basis (its rays do not span a space of dimension d - |perp| modulo the prime)."""
    import numpy

    n, count = len(rays), len(cone_rays)
    if not count:
        return None
    d = len(rays[0]) if rays else len(perp[0])
    modular = [tuple(x % PRIME for x in r) for r in rays]
    scaled, perp_scaled = float_lp.scaled_rows(rays), float_lp.scaled_rows(perp, d)
    perp_modular = [tuple(x % PRIME for x in v) for v in perp]
    cones = [sorted(c) for c in cone_rays]
    ray_cones: list[list[int]] = [[] for _ in range(n)]
    for k, c in enumerate(cones):
        for r in c:
            ray_cones[r].append(k)
    echelons = [_Echelon(perp_modular) for _ in range(count)]
    basis: list[list[int]] = [[] for _ in range(count)]
    determined: list[list[int]] = [[] for _ in range(count)]
    done = [False] * count
    known = [False] * n
    free: list[int] = []
    heap: list[tuple[int, int]] = [(-len(echelons[0].rows), 0)]

    def learn(r: int, skip: int) -> None:
        known[r] = True
        for k in ray_cones[r]:
            if k != skip and not done[k] and len(echelons[k].rows) < d and echelons[k].add(modular[r]):
                basis[k].append(r)
                heapq.heappush(heap, (-len(echelons[k].rows), k))

    order: list[int] = []
    while len(order) < count:
        if not heap:  # a part not reached through shared rays: start again there
            heap.append((-len(echelons[done.index(False)].rows), done.index(False)))
        rank, k = heapq.heappop(heap)
        if done[k] or -rank != len(echelons[k].rows):
            continue
        for r in cones[k]:
            if len(echelons[k].rows) == d:
                break
            if not known[r] and echelons[k].add(modular[r]):
                basis[k].append(r)
                free.append(r)
                learn(r, k)
        if len(echelons[k].rows) != d:
            return None
        basis[k] = _well_conditioned([r for r in cones[k] if known[r]], basis[k], scaled, perp_scaled, modular, perp_modular)
        done[k] = True
        order.append(k)
        for r in cones[k]:
            if not known[r]:
                determined[k].append(r)
                learn(r, k)
    checked = [tuple(r for r in cones[k] if r not in basis[k] and r not in determined[k]) for k in range(count)]
    solved, pins = _conflicts(modular, perp_modular, order, basis, determined, checked, free, numpy)
    return Plan(tuple(order), tuple(map(tuple, basis)), tuple(map(tuple, determined)), tuple(checked), tuple(free), solved, pins, tuple(map(tuple, perp)))


def _well_conditioned(candidates: list[int], fallback: list[int], scaled: Any, perp: Any, modular: list[IntVector],
                      perp_modular: list[IntVector]) -> list[int]:
    """A basis among the known rays of a cone chosen for conditioning (by the floating-point
    helper :func:`.float_lp.best_conditioned`): values at the other rays are then
    combinations with small coefficients, so that errors in floating-point values grow slowly
    along the propagation.  Checked to be a basis modulo the prime (so over the rationals),
    else ``fallback``, the first independent rays."""
    if len(candidates) == len(fallback):
        return fallback
    picked = float_lp.best_conditioned(scaled[candidates], perp, len(fallback))
    if picked is None:
        return fallback
    chosen = [candidates[i] for i in picked]
    rows = [*perp_modular, *(modular[r] for r in chosen)]
    if flint.nmod_mat(len(rows), len(rows), [x for row in rows for x in row], PRIME).rank() != len(rows):
        return fallback
    return chosen


def _conflicts(modular: list[IntVector], perp: list[IntVector], order: list[int], basis: list[list[int]],
               determined: list[list[int]], checked: list[tuple[int, ...]], free: list[int], numpy: Any) -> tuple[tuple[int, ...], tuple[tuple[int, int], ...]]:
    """The second pass modulo the prime: the free parameters that the residual equations
    determine (pivots of their echelon form, latest parameters first)."""
    m = len(free)
    values = numpy.zeros((len(modular), m), dtype=numpy.int64)
    for i, r in enumerate(free):
        values[r, i] = 1
    ray_matrix = numpy.array(modular, dtype=numpy.int64)
    perp_rows = numpy.zeros((len(perp), m), dtype=numpy.int64)
    echelon: list[tuple[int, Any]] = []  # (pivot column, row with 1 there)
    pins: list[tuple[int, int]] = []
    for k in order:
        rows = [*perp, *(modular[r] for r in basis[k])]
        inverse = flint.nmod_mat(len(rows), len(rows), [x for row in rows for x in row], PRIME).inv().entries()
        inverse = numpy.array([int(x) for x in inverse], dtype=numpy.int64).reshape(len(rows), len(rows))
        known_values = numpy.concatenate([perp_rows, values[list(basis[k])]]) if basis[k] else perp_rows
        v = _modular_product(inverse, known_values, numpy)
        if determined[k]:
            values[determined[k]] = _modular_product(ray_matrix[determined[k]], v, numpy)
        if checked[k]:
            residuals = (values[list(checked[k])] - _modular_product(ray_matrix[list(checked[k])], v, numpy)) % PRIME
            for i in numpy.flatnonzero(residuals.any(axis=1)):
                if _reduce_into(echelon, residuals[i], numpy):
                    pins.append((k, checked[k][i]))
    return tuple(col for col, _ in echelon), tuple(pins)


def _modular_product(a: Any, b: Any, numpy: Any) -> Any:
    """``a @ b`` modulo the prime, entries below it (int64, exact for inner dimensions < 2048)."""
    return (a @ b) % PRIME


def _reduce_into(echelon: list[tuple[int, Any]], row: Any, numpy: Any) -> bool:
    """Add ``row`` to the reduced echelon form if it is independent (say whether it was),
    its pivot the last nonzero column (the latest free parameter)."""
    row = row.copy()
    for col, pivot in echelon:
        if row[col]:
            row = (row - row[col] * pivot) % PRIME
    nonzero = numpy.flatnonzero(row)
    if len(nonzero):
        col = int(nonzero[-1])
        row = row * pow(int(row[col]), -1, PRIME) % PRIME
        for i, (other_col, other) in enumerate(echelon):
            if other[col]:
                echelon[i] = (other_col, (other - other[col] * row) % PRIME)
        echelon.append((col, row))
        return True
    return False


def extend(rays: Sequence[IntVector], plan: Plan, free_values: Sequence[Any]) -> Optional[list[tuple[Any, ...]]]:
    """Exactly: ``v_C`` for every cone (in the fan's order) of the function linear on every
    cone with the given values at the free rays that are not solved for (``free_values[i]``
    for ``plan.free[i]``; the entries at ``plan.solved`` are ignored); its value at a ray r of
    C is ``<v_C, r>``.  Only the pinned agreements are computed (they give the solved
    parameters); that the result is continuous is the caller's exact check.  None if the
    pinned equations have no solution (a bad guess modulo the prime)."""
    symbols = {index: s for s, index in enumerate(plan.solved)}
    width = 1 + len(symbols)
    zero = flint.fmpq(0)
    values: list[Optional[list[Any]]] = [None] * len(rays)
    for i, r in enumerate(plan.free):
        entry = [zero] * width
        if i in symbols:
            entry[1 + symbols[i]] = flint.fmpq(1)
        else:
            entry[0] = to_fmpq(free_values[i])
        values[r] = entry
    pins = plan.pinned()
    residuals: list[list[Any]] = []
    solutions: list[Any] = [None] * len(plan.basis)
    perp = [list(p) for p in plan.perp]
    perp_rows = [[zero] * width for _ in perp]
    for k in plan.order:
        chosen = plan.basis[k]
        try:
            inverse = flint.fmpq_mat([*perp, *(list(rays[r]) for r in chosen)]).inv()
        except ZeroDivisionError:  # singular over the rationals: the prime misled the plan
            return None
        v = inverse * flint.fmpq_mat([*perp_rows, *(values[r] for r in chosen)])  # type: ignore[misc]
        solutions[k] = v
        if plan.determined[k]:
            entries = (flint.fmpz_mat([list(rays[r]) for r in plan.determined[k]]) * v).entries()
            for i, r in enumerate(plan.determined[k]):
                values[r] = entries[i * width : (i + 1) * width]
        for r in pins.get(k, ()):
            residuals.append((flint.fmpq_mat([values[r]]) - flint.fmpz_mat([list(rays[r])]) * v).entries())  # type: ignore[list-item]
    unknowns = _solve_symbols(residuals, len(symbols))
    if unknowns is None:
        return None
    if not unknowns:
        return [tuple(v.entries()) for v in solutions]
    point = flint.fmpq_mat([[flint.fmpq(1)], *([u] for u in unknowns)])
    return [tuple((v * point).entries()) for v in solutions]


def _solve_symbols(residuals: list[list[Any]], count: int) -> Optional[list[Any]]:
    """The values of the symbols that make every residual (constant, coefficients) vanish."""
    if not count:
        return [] if not residuals else None
    chosen: list[list[Any]] = []
    for row in residuals:
        if len(chosen) == count:
            break
        candidate = [*(c[1:] for c in chosen), row[1:]]
        if flint.fmpq_mat(candidate).rank() == len(candidate):
            chosen.append(row)
    if len(chosen) < count:
        return None
    solution = flint.fmpq_mat([row[1:] for row in chosen]).solve(flint.fmpq_mat([[-row[0]] for row in chosen])).entries()
    for row in residuals:
        if row[0] + sum((a * b for a, b in zip(row[1:], solution)), flint.fmpq(0)) != 0:
            return None
    return list(solution)

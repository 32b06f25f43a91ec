"""Arithmetic-bound benchmarks, per exact backend (flint, fraction, gmpy2, sympy).

Run: ``python3 -m pytest benchmarks/bench_arithmetic.py`` (pytest-benchmark; ``--benchmark-json
FILE`` keeps the numbers).  Every benchmark gets fresh input in the backend's numbers for each
round (untimed), so no cached angle sum or form is reused.  The workloads are those of
``hyperfan bench`` (:mod:`hyperfan.bench.workloads`), which prints the ratio table.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperfan.bench.workloads import (
    bit_size,
    edge_inequality_workload,
    flip_algorithm_workload,
    once_punctured_torus,
    ptolemy_sequence,
)
from hyperfan.numbers import get_backend

ROOT = Path(__file__).resolve().parent.parent
BACKENDS = ["flint", "fraction", "gmpy2", "sympy"]
DETAIL = str(ROOT / "examples" / "tetrahedron_generic.json")


def pedantic(benchmark, workload, backend, rounds=5):
    return benchmark.pedantic(workload.run, setup=lambda: ((workload.prepare(get_backend(backend)),), {}), rounds=rounds, iterations=1)


@pytest.mark.parametrize("flips", [100, 300, 1000])
@pytest.mark.parametrize("backend", BACKENDS)
def bench_ptolemy_flips(benchmark, backend, flips):
    """Ptolemy flips 0,1,0,1,... on the once-punctured torus with lengths 2/3, 5/7, 3/2.

    Measures: ``flips`` flips, each a few products and one exact division.  The lengths grow
    exponentially, their bit size linearly (about 22 bits per flip; reported as
    ``extra_info["bits"]``), so the total time grows like ``flips * M(22 * flips)``:
    roughly quadratic-and-a-bit in ``flips`` for FLINT and GMP, cubic-ish for Python's
    integers (Fraction, sympy), whose gcd is quadratic in the bit size.
    """
    result = benchmark.pedantic(
        ptolemy_sequence, setup=lambda: ((once_punctured_torus(backend=backend), flips), {}), rounds=5, iterations=1
    )
    benchmark.extra_info["bits"] = bit_size(result)


@pytest.mark.parametrize("backend", BACKENDS)
def bench_edge_inequalities(benchmark, backend):
    """Edge forms of all 53 triangulations of the generic tetrahedron's fan, each evaluated at
    eight weights.

    Measures: pseudo-angles, normalised corners and the Delaunay inequality of every edge,
    and exact sign tests.  Linear in triangulations x edges x punctures; the numbers stay
    small (a few dozen bits), so this is the per-operation overhead of each backend.
    """
    pedantic(benchmark, edge_inequality_workload(DETAIL), backend)


@pytest.mark.parametrize("backend", BACKENDS)
def bench_flip_algorithm(benchmark, backend):
    """The flip algorithm from the generic tetrahedron's input triangulation to the Delaunay
    triangulation at the interior point of each of its fan's 53 maximal cones.

    Measures: flips plus the incremental update of five edge forms and their signs per
    flip.  Linear in the total number of flips (``extra_info["flips"]``).
    """
    workload = flip_algorithm_workload(DETAIL)
    result = pedantic(benchmark, workload, backend)
    benchmark.extra_info.update(workload.describe(result))

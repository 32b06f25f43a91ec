"""Whole secondary fans of the example surfaces, per exact backend.

Run: ``python3 -m pytest benchmarks/bench_backend_fans.py`` (about a minute).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperfan import read_surface, secondary_fan

ROOT = Path(__file__).resolve().parent.parent
BACKENDS = ["flint", "fraction", "gmpy2", "sympy"]
SURFACES = ["tetrahedron", "tetrahedron_generic", "torus3_polymake", "square_torus", "sphere5"]


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("backend", BACKENDS)
def bench_fan(benchmark, backend, surface):
    """``secondary_fan`` of ``examples/SURFACE.json`` converted to the backend.

    Measures: the whole traversal (flip algorithm per facet crossing, edge forms, exact
    cones, the f-vector).  Grows about linearly in the number of maximal cones (13 for
    torus3_polymake, 18 square_torus, 47 tetrahedron, 53 tetrahedron_generic, 286 sphere5)
    times the cost of one cone; the backend matters for the flips and forms only (the
    cones are in integers), so ratios between backends are smaller than for the Ptolemy
    sequence.
    """
    start = read_surface(ROOT / "examples" / f"{surface}.json")
    fan = benchmark.pedantic(secondary_fan, setup=lambda: ((start.with_backend(backend),), {}), rounds=3, iterations=1)
    benchmark.extra_info["maximal_cones"] = len(fan.maximal_cones)

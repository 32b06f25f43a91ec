"""Cone conversions, per exact backend, and their share of a fan's time.

Run: ``python3 -m pytest benchmarks/bench_cone_conversions.py``.
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from hyperfan import read_surface, secondary_fan
from hyperfan.bench.workloads import cone_conversion_workload
from hyperfan.numbers import get_backend

ROOT = Path(__file__).resolve().parent.parent
BACKENDS = ["flint", "fraction", "gmpy2", "sympy"]
SURFACE = str(ROOT / "examples" / "sphere5.json")
_FAN_SECONDS: dict[str, float] = {}


def fan_seconds(backend: str) -> float:
    """Best of three fans of the 5-punctured sphere with this backend (for the share)."""
    if backend not in _FAN_SECONDS:
        surface = read_surface(SURFACE).with_backend(backend)
        best = float("inf")
        for _ in range(3):
            started = time.perf_counter()
            secondary_fan(surface)
            best = min(best, time.perf_counter() - started)
        _FAN_SECONDS[backend] = best
    return _FAN_SECONDS[backend]


@pytest.mark.parametrize("through", ["pycddlib", "hyperfan"])
@pytest.mark.parametrize("backend", BACKENDS)
def bench_cone_conversions(benchmark, backend, through):
    """H-to-V conversion of all 286 cones of the 5-punctured sphere's fan.

    Measures: the edge forms (backend numbers) to primitive integer vectors, then the
    extreme rays, through pycddlib's GMP double description (``Cone.from_inequalities``) or
    hyperfan's own integer double description (``Cone.in_orthant``, what the traversal
    uses).  Linear in the number of cones; only the conversion to integers depends on the
    backend, so the backends should be within noise of each other.
    ``extra_info["share_of_fan"]``: this time over the time of the whole fan with the same
    backend (the traversal itself never calls pycddlib: the pycddlib share says what it
    would cost if it did).
    """
    workload = cone_conversion_workload(SURFACE, through)
    benchmark.pedantic(workload.run, setup=lambda: ((workload.prepare(get_backend(backend)),), {}), rounds=3, iterations=1)
    benchmark.extra_info["share_of_fan"] = benchmark.stats.stats.min / fan_seconds(backend)

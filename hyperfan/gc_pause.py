"""Pausing Python's cyclic garbage collector during a traversal.

A traversal of a fan allocates many small objects (vectors, bit masks, triangulations) and
makes no reference cycles, so reference counting frees everything all the same; without the
collector's repeated scans of the growing heap the surface traversal runs about 15% faster
and the planar one about 40% (``benchmarks/bench_fan.py``, ``benchmarks/bench_planar.py``).
"""

from __future__ import annotations

import gc
from contextlib import contextmanager
from typing import Iterator

__all__ = ["paused_garbage_collector"]


@contextmanager
def paused_garbage_collector() -> Iterator[None]:
    """Disable the cyclic collector inside the ``with`` block (restored afterwards, also on
    errors; nested uses are fine)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()

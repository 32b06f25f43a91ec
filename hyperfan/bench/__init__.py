"""Measuring the exact-arithmetic backends: the workloads and the ratio table.

Outside the exact core: this package only times the core's public functions (the timings are
floats; nothing exact depends on them) and never imports plotting.  The same workloads are
run by ``hyperfan bench`` (one table of backend ratios from one run, written to
``benchmarks/results/backends.json`` and ``.csv``) and by the pytest-benchmark suite in
``benchmarks/``.

>>> from hyperfan.bench.workloads import once_punctured_torus, ptolemy_sequence, bit_size
>>> t = ptolemy_sequence(once_punctured_torus(backend="fraction"), 20)
>>> bit_size(t) > 400          # about 22 bits more per flip with the lengths 2/3, 5/7, 3/2
True
"""

from .workloads import Workload, bit_size, default_workloads, once_punctured_torus, ptolemy_sequence

__all__ = ["Workload", "bit_size", "default_workloads", "once_punctured_torus", "ptolemy_sequence"]

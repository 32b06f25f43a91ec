"""Reverse search on worker processes and on a local Dask cluster with two workers (issue 8)."""

from __future__ import annotations

import os

import pytest

from hyperfan.secondary.parallel import run_reverse_search
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library


def _same(fan, other):
    assert fan.cone_sets() == other.cone_sets()
    assert fan.f_vector == other.f_vector


@pytest.mark.parametrize("budget", [None, 3])
def test_two_processes_give_the_plain_fan(budget):
    surface = library.random_surface(1, 3, seed=1)
    run = run_reverse_search(surface, jobs=2, budget=budget)
    assert run.kind == "processes" and run.workers == 2
    if budget:
        assert run.tasks > 10  # the tree really was split into many tasks
    _same(run.fan, secondary_fan(surface))


def test_serial_tasks_with_a_budget_give_the_plain_fan():
    surface = library.square_torus()
    run = run_reverse_search(surface, budget=2)
    assert run.tasks >= 9
    _same(run.fan, secondary_fan(surface))


def _require_dask():
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("dask.distributed is not installed (scripts/setup installs hyperfan[scale])")
        pytest.skip("dask.distributed is not installed")


def test_a_local_dask_cluster_with_two_workers_gives_the_plain_fan():
    _require_dask()
    surface = library.random_surface(1, 3, seed=1)
    run = run_reverse_search(surface, jobs=2, dask="local", budget=8)
    assert run.kind == "dask" and run.workers == 2
    assert run.tasks > 2
    _same(run.fan, secondary_fan(surface))

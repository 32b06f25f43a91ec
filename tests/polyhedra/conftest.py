"""Fixtures for the polyhedra tests: surface fans (computed once per session)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from hyperfan.polyhedra.fan import Fan
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.library import random_surface

ROOT = Path(__file__).resolve().parents[2]
RANDOM_SURFACES = [(0, 4, 1), (0, 4, 7), (1, 1, 3), (1, 2, 5), (0, 5, 11)]


def as_fan(surface_fan) -> Fan:
    return Fan(surface_fan.rays, [c.ray_indices for c in surface_fan.maximal_cones])


@pytest.fixture(scope="session")
def surface_fans() -> list[Fan]:
    """Secondary fans of random decorated surfaces (genus, punctures, seed)."""
    return [as_fan(secondary_fan(random_surface(g, n, seed))) for g, n, seed in RANDOM_SURFACES]


@pytest.fixture(scope="session")
def tetrahedron_fan_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("fans") / "tetrahedron.json"
    subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(ROOT / "examples" / "tetrahedron.json"), "-o", str(path), "--quiet"], check=True, capture_output=True)
    return path


@pytest.fixture(scope="session")
def sphere6_fan_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("fans") / "sphere6.json"
    subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(ROOT / "examples" / "sphere6.json"), "-o", str(path), "--quiet"], check=True, capture_output=True)
    return path

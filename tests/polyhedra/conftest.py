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
# (genus, punctures, seed, largest numerator and denominator of the random lengths): generic
# lengths on five punctures make rays of ~90 bits and the exact LP slow, so those use 1..2
RANDOM_SURFACES = [(0, 4, 1, 9, 4), (0, 4, 7, 9, 4), (1, 1, 3, 9, 4), (1, 2, 5, 9, 4), (1, 3, 2, 3, 2), (0, 5, 5, 2, 1)]


def as_fan(surface_fan) -> Fan:
    return Fan(surface_fan.rays, [c.ray_indices for c in surface_fan.maximal_cones])


@pytest.fixture(scope="session")
def surface_fans() -> list[Fan]:
    """Secondary fans of random decorated surfaces (genus, punctures, seed)."""
    return [
        as_fan(secondary_fan(random_surface(g, n, seed, max_numerator=num, max_denominator=den)))
        for g, n, seed, num, den in RANDOM_SURFACES
    ]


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

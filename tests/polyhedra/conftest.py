"""Fixtures for the polyhedra tests: surface fans (computed once per session)."""

from __future__ import annotations

import pytest

from hyperfan.polyhedra.fan import Fan
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.library import random_surface

# (genus, punctures, seed, largest numerator and denominator of the random lengths): generic
# lengths on five punctures make rays of ~90 bits and the exact LP slow, so those use 1..2
RANDOM_SURFACES = [(0, 4, 1, 9, 4), (0, 4, 7, 9, 4), (1, 1, 3, 9, 4), (1, 2, 5, 9, 4), (1, 3, 2, 3, 2), (0, 5, 5, 2, 1)]


@pytest.fixture(scope="session")
def surface_fans() -> list[Fan]:
    """Secondary fans of random decorated surfaces (genus, punctures, seed): surface fans are
    fans, so every polyhedral check takes them as they are."""
    return [
        secondary_fan(random_surface(g, n, seed, max_numerator=num, max_denominator=den))
        for g, n, seed, num, den in RANDOM_SURFACES
    ]

"""Fixtures for the picture tests: fans computed once per session, and the plotting extra."""

from __future__ import annotations

from fractions import Fraction

import pytest
from optional_packages import require_module

import hyperfan
from hyperfan.plot.fan_geometry import FanSection
from hyperfan.surface import library


def require_extra(module: str) -> None:
    """Skip without the ``plot`` extra on a developer's machine; fail under CI, which installs it."""
    require_module(module, "pip install 'hyperfan[plot]' or bash scripts/setup")


@pytest.fixture
def matplotlib_available():
    require_extra("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.fixture
def plotly_available():
    require_extra("plotly")


def perturbed_torus_lengths():
    lengths = [1] * 9
    lengths[3] = Fraction(6, 5)
    return lengths


@pytest.fixture(scope="session")
def fans():
    """FanSection of the surfaces the pictures are tested on."""
    surfaces = {
        "sphere": library.thrice_punctured_sphere(),
        "torus": library.hexagonal_torus(),
        "perturbed": library.hexagonal_torus(perturbed_torus_lengths()),
        "tetrahedron": library.tetrahedron(),
        "square_torus": library.square_torus(),
        "sphere5": library.sphere(5),
    }
    return {name: FanSection(hyperfan.secondary_fan(s)) for name, s in surfaces.items()}

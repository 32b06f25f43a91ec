"""hyperfan against polymake's stored answers in ``tests/data/surfaces/polymake.json``.

The file holds polymake's DCEL, lengths, number of maximal cones and f-vector for seven
surfaces (``tests/data/README.md`` says how it was made).  These tests need no polymake:
``test_polymake.py`` runs polymake itself.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from hyperfan.surface.formats import to_data

from . import reference_surfaces
from .reference_surfaces import polymake_surface

DATA = Path(__file__).resolve().parents[1] / "data" / "surfaces" / "polymake.json"
SURFACES = json.loads(DATA.read_text())["surfaces"]


@pytest.mark.parametrize("name", sorted(SURFACES))
def test_same_cones_and_f_vector_as_polymake(name):
    entry = SURFACES[name]
    fan = secondary_fan(polymake_surface(entry["dcel"], entry["lengths"]))
    assert (len(fan.maximal_cones), list(fan.f_vector)) == (entry["maximal_cones"], entry["f_vector"])


def test_the_tests_dcels_are_the_stored_ones():
    stored = {
        "SPHERE3_DCEL": "sphere3",
        "TORUS3_DCEL": "torus3_2_1",
        "TETRAHEDRON_DCEL": "tetrahedron",
        "TORUS2_DCEL": "torus2",
        "GENUS2_DCEL": "genus2_2punctures",
    }
    for constant, name in stored.items():
        assert getattr(reference_surfaces, constant) == SURFACES[name]["dcel"], constant
    assert SURFACES["torus3_ones"]["dcel"] == SURFACES["torus3_2_1"]["dcel"]
    assert SURFACES["tetrahedron_1_to_6"]["dcel"] == SURFACES["tetrahedron"]["dcel"]


def test_the_library_writes_these_dcels():
    """The pin-cushion and the tetrahedron of ``hyperfan.surface.library`` are polymake's."""
    assert to_data(library.thrice_punctured_sphere(), "polymake")["DCEL"][0] == SURFACES["sphere3"]["dcel"]
    assert to_data(library.tetrahedron(), "polymake")["DCEL"][0] == SURFACES["tetrahedron"]["dcel"]

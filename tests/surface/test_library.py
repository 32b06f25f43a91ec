"""The surface library: each constructor gives the surface its docstring names."""

from __future__ import annotations

import pytest
from hypothesis import given
from strategies import PROPERTY, SURFACE_TYPES, surface_types
from hypothesis import strategies as st

from hyperfan.errors import InputError
from hyperfan.surface import library
from hyperfan.surface.triangulation import DecoratedTriangulation


@pytest.mark.parametrize(
    "make, genus, punctures",
    [
        (library.thrice_punctured_sphere, 0, 3),
        (library.tetrahedron, 0, 4),
        (lambda: library.sphere(5), 0, 5),
        (lambda: library.sphere(7), 0, 7),
        (library.hexagonal_torus, 1, 3),
        (lambda: library.genus_three_punctures(2), 2, 3),
        (lambda: library.genus_three_punctures(3), 3, 3),
        (library.square_torus, 1, 4),
    ],
)
def test_constructors_give_the_named_surface(make, genus, punctures):
    t = make()
    assert (t.genus, t.num_punctures) == (genus, punctures)
    assert t.num_edges == 3 * (2 * genus + punctures - 2) and t.num_faces == 2 * (2 * genus + punctures - 2)
    assert all(x == 1 for x in t.lengths)


@PROPERTY
@given(surface_types(), st.integers(0, 2**32 - 1))
def test_random_surface_has_the_requested_type(gn, seed):
    genus, punctures = gn
    t = library.random_surface(genus, punctures, seed)
    assert (t.genus, t.num_punctures) == (genus, punctures)
    assert t == library.random_surface(genus, punctures, seed)  # reproducible from the seed
    assert all(x > 0 for x in t.lengths)


@pytest.mark.parametrize("genus, punctures", SURFACE_TYPES + [(3, 1), (3, 2)])
def test_random_surface_fallback_through_flips(monkeypatch, genus, punctures):
    """When no random pairing of triangles fits, random_surface flips a standard
    triangulation; force that path.  (Regression: the fan triangulation used for one
    puncture in genus >= 1 glued its last side the wrong way round, a non-orientable
    'surface' that the constructor refused.)"""
    monkeypatch.setattr(library, "_random_pairing", lambda num_faces, rng: [(0, 1, 2)] * num_faces)
    for seed in range(3):
        t = library.random_surface(genus, punctures, seed)
        assert (t.genus, t.num_punctures) == (genus, punctures)


def test_random_surfaces_are_not_a_fixed_list():
    seen = {library.random_surface(1, 2, seed).cycle_string() for seed in range(30)}
    assert len(seen) > 10


@pytest.mark.parametrize("genus, punctures", [(0, 2), (0, 1), (1, 0), (-1, 5)])
def test_random_surface_refuses_non_hyperbolic_types(genus, punctures):
    with pytest.raises(InputError, match="no hyperbolic surface"):
        library.random_surface(genus, punctures, 0)


def test_tetrahedron_is_polymakes():
    """``tests/data/surfaces/polymake.json``: polymake's four-punctured sphere has DCEL rows
    [head(2i), head(2i+1), next(2i), next(2i+1)] as below; the constructor claims the same
    edge order and puncture numbering."""
    from hyperfan.surface.formats import from_data

    dcel = [[1, 0, 2, 6], [2, 1, 4, 9], [0, 2, 0, 11], [3, 0, 8, 5], [1, 3, 1, 10], [2, 3, 3, 7]]
    assert from_data({"DCEL": dcel, "PENNER_COORDINATES": [1] * 6}) == library.tetrahedron()


def test_pin_cushion_is_polymakes_first_example():
    from hyperfan.surface.formats import from_data

    dcel = [[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 3]]
    assert from_data({"DCEL": dcel, "PENNER_COORDINATES": [1, 1, 1]}) == DecoratedTriangulation.from_string(
        "(0,1,2)(~0,~2,~1)", [1, 1, 1]
    )

"""Isometries of decorated surfaces acting on their fans, and the orbit traversal (issue 8)."""

from __future__ import annotations

import json

import pytest

from hyperfan.io import parse_fan
from hyperfan.io.orbits import fan_from_orbits, orbits_to_data
from hyperfan.secondary.isometries import act, epstein_penner_decomposition, isometry_group, rename_punctures
from hyperfan.secondary.orbits import symmetric_fan
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.secondary.triangulation_cone import TriangulationWithCone
from hyperfan.surface import library
from hyperfan.surface.formats import read_surface

from .brute_force_isometries import brute_force_isometries

# name -> (surface, isometries, orientation-reversing ones, permutations of the punctures)
STANDARD = {
    "thrice-punctured sphere": (library.thrice_punctured_sphere, 12, 6, 6),
    "tetrahedron": (library.tetrahedron, 24, 12, 24),
    "tetrahedron, lengths 1..6": (lambda: read_surface("examples/tetrahedron_generic.json"), 4, 0, 4),
    "hexagonal torus": (library.hexagonal_torus, 36, 18, 6),
    "square torus": (library.square_torus, 32, 16, 8),
    "sphere, 5 punctures": (lambda: library.sphere(5), 12, 6, 12),
    "sphere, 6 punctures (octahedron)": (lambda: library.sphere(6), 48, 24, 48),
    "genus 2, three punctures": (lambda: library.genus_three_punctures(2), 20, 10, 2),
    "three-punctured torus (polymake)": (lambda: read_surface("examples/torus3_polymake.json"), 4, 2, 2),
}


@pytest.mark.parametrize("name", STANDARD)
def test_group_orders_of_the_standard_surfaces_agree_with_a_brute_force_search(name):
    make, order, reversing, acting = STANDARD[name]
    surface = make()
    group = isometry_group(surface)
    assert (group.order, group.orientation_reversing, len(group.permutations)) == (order, reversing, acting)
    assert brute_force_isometries(surface) == order
    assert len(isometry_group(surface, orientation_reversing=False).isometries) == order - reversing


def test_a_generic_surface_has_no_symmetry():
    surface = library.random_surface(0, 5, seed=1)
    assert isometry_group(surface).order == brute_force_isometries(surface) == 1


def test_the_group_does_not_depend_on_the_decoration_or_the_triangulation():
    surface = library.sphere(5)
    rescaled = surface.rescale([1, 2, "1/3", 5, 1])
    flipped = surface.flip(0).flip(4)
    assert isometry_group(rescaled).order == isometry_group(flipped).order == 12


def test_cells_of_the_decomposition_cover_the_surface():
    d = epstein_penner_decomposition(library.square_torus())
    kept = {h for cycle in d.cells for h in cycle}
    assert len(kept) == 2 * (d.triangulation.num_edges - len(d.removed))


@pytest.mark.parametrize("name", ["tetrahedron", "tetrahedron, lengths 1..6", "square torus", "sphere, 5 punctures", "hexagonal torus"])
def test_every_permutation_maps_the_fan_to_itself_and_moves_triangulations(name):
    surface = STANDARD[name][0]()
    fan = secondary_fan(surface)
    cones = fan.cone_sets()
    group = isometry_group(surface)
    for sigma in group.permutations:
        assert {frozenset(act(sigma, r) for r in c) for c in cones} == cones
    for c in fan.fan_cones[:: max(1, len(fan.maximal_cones) // 5)]:
        for sigma in group.generators():
            moved = TriangulationWithCone(rename_punctures(c.triangulation, sigma)).cone
            assert set(moved.rays) == {act(sigma, r) for r in c.cone.rays}


@pytest.mark.parametrize("name", [n for n in STANDARD if "6 punctures" not in n] + ["random"])
def test_the_orbit_traversal_gives_the_plain_fan(name):
    surface = library.random_surface(1, 3, seed=1) if name == "random" else STANDARD[name][0]()
    plain = secondary_fan(surface)
    fan = symmetric_fan(surface)
    assert fan == plain and fan.cone_sets() == plain.cone_sets() and fan.rays == plain.rays
    assert fan.f_vector == plain.f_vector
    assert sum(size for _, size in fan.orbits.representatives) == len(plain.maximal_cones)
    assert fan.orbits.crossings == len(fan.orbits.representatives) - 1


def test_orbit_representatives_expand_to_the_full_fan():
    surface = library.sphere(5)
    fan = symmetric_fan(surface)
    data = json.loads(json.dumps(orbits_to_data(fan)))
    assert data["group"]["acting_order"] == 12 and len(data["representatives"]) == 36
    plain = secondary_fan(surface)
    assert fan_from_orbits(data).cone_sets() == plain.cone_sets()
    back = parse_fan(json.dumps(data))
    assert back == plain and back.source_format == "orbits" and back.orbits.permutations == fan.orbits.permutations
    for c in back.fan_cones[::7]:  # each member's triangulation (the representative's, moved) is Delaunay on it
        assert TriangulationWithCone(c.triangulation).cone == c.cone


@pytest.mark.parametrize("name", [n for n in STANDARD if "6 punctures" not in n])
def test_the_acting_group_against_all_permutations_of_the_punctures(name):
    """Brute force over S_n: the permutations mapping the fan to itself contain the image of the
    isometry group; they are equal on the standard surfaces except genus 2, whose 4-cone fan
    (the same as the thrice-punctured sphere's) has all 6 permutations as symmetries although
    only 2 come from isometries."""
    import itertools

    surface = STANDARD[name][0]()
    cones = secondary_fan(surface).cone_sets()
    n = surface.num_punctures
    symmetries = {p for p in itertools.permutations(range(n)) if {frozenset(act(p, r) for r in c) for c in cones} == cones}
    image = set(isometry_group(surface).permutations)
    assert image <= symmetries
    assert len(symmetries) == (6 if name.startswith("genus 2") else len(image))

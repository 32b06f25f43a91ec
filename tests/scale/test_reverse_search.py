"""Reverse search (issue 8): the parent rule is a tree and the fan is the plain traversal's."""

from __future__ import annotations

import pytest

from hyperfan.errors import InternalError
from hyperfan.secondary.assembly import assemble_fan
from hyperfan.secondary.parent_rule import parent_facet
from hyperfan.secondary.records import ConeRecord, records_of_fan
from hyperfan.secondary.reverse_search import explore, reverse_search_fan, root_of
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from hyperfan.surface.formats import read_surface

STANDARD = {
    "thrice-punctured sphere": library.thrice_punctured_sphere,
    "tetrahedron": library.tetrahedron,
    "tetrahedron, lengths 1..6": lambda: read_surface("examples/tetrahedron_generic.json"),
    "hexagonal torus": library.hexagonal_torus,
    "square torus": library.square_torus,
    "three-punctured torus (polymake)": lambda: read_surface("examples/torus3_polymake.json"),
    "genus 2, three punctures": lambda: library.genus_three_punctures(2),
    "sphere, 5 punctures": lambda: library.sphere(5),
}
RANDOM = [(0, 4, 1), (0, 4, 2), (0, 4, 3), (1, 2, 4), (1, 2, 5), (1, 3, 6), (1, 3, 7), (2, 1, 8)]


def _same(fan, other):
    assert fan.cone_sets() == other.cone_sets()
    assert fan.f_vector == other.f_vector
    assert fan.rays == other.rays


@pytest.mark.parametrize("name", STANDARD)
def test_same_fan_as_the_plain_traversal_on_the_standard_surfaces(name):
    surface = STANDARD[name]()
    _same(reverse_search_fan(surface), secondary_fan(surface))


@pytest.mark.parametrize("genus, punctures, seed", RANDOM)
def test_same_fan_as_the_plain_traversal_on_random_surfaces(genus, punctures, seed):
    surface = library.random_surface(genus, punctures, seed=seed)
    _same(reverse_search_fan(surface), secondary_fan(surface))


@pytest.mark.parametrize("name", ["tetrahedron", "square torus", "sphere, 5 punctures"])
def test_parent_pointers_form_a_tree_rooted_at_the_first_cone(name):
    """On the plain traversal's fan: every non-root cone has one interior parent facet, facing
    the root point, and following parents never cycles and ends at the root."""
    surface = STANDARD[name]()
    fan = secondary_fan(surface)
    root, q = root_of(surface)
    root_index = next(i for i, c in enumerate(fan.fan_cones) if c.cone == root.cone)
    parent = {}
    for index, c in enumerate(fan.fan_cones):
        i = parent_facet(c.cone, q)
        if index == root_index:
            assert i is None
            continue
        assert i is not None
        normal = c.cone.facets[i]
        record = next(f for f in c.facets if f.normal == normal)
        assert not record.in_boundary
        assert sum(a * b for a, b in zip(normal, q)) <= 0
        parent[index] = record.neighbour
    for index in parent:
        seen = set()
        while index != root_index:
            assert index not in seen, "a cycle of parent pointers"
            seen.add(index)
            index = parent[index]


def test_subtrees_partition_the_tree():
    """Walking with a small budget and continuing from the roots left gives each cone once."""
    surface = library.sphere(5)
    root, q = root_of(surface)
    records, left = explore([root], q, budget=5)
    tasks = [[t] for t in left]
    while tasks:
        found, more = explore(tasks.pop(), q, budget=7)
        records.extend(found)
        tasks.extend([t] for t in more)
    _same(assemble_fan(surface, records, 0.0), secondary_fan(surface))


def test_assembly_refuses_an_incomplete_or_repeated_collection():
    surface = library.tetrahedron()
    records = records_of_fan(reverse_search_fan(surface))
    with pytest.raises(InternalError, match="interior facet"):
        assemble_fan(surface, records[:-1], 0.0)
    with pytest.raises(InternalError, match="twice"):
        assemble_fan(surface, records + records[:1], 0.0)


def test_records_survive_json():
    surface = library.square_torus()
    records = [ConeRecord.from_json(r.to_json()) for r in records_of_fan(reverse_search_fan(surface))]
    _same(assemble_fan(surface, records, 0.0), secondary_fan(surface))

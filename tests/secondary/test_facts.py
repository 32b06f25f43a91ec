"""The facts of ``docs/mathematics.md`` ("Facts that tests can use") as named tests.

Expected values come from the thesis (sections 5.1-5.4), mathematics.md and polymake's
reference answers in ``tests/data/surfaces/polymake.json``; structural checks
(:mod:`.fan_checks`) recompute with their own exact arithmetic what a fan must satisfy.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest

from hyperfan.polyhedra.cone import Cone
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface import library
from hyperfan.surface.delaunay import edge_forms, is_delaunay
from hyperfan.surface.formats import read_surface

from .fan_checks import (
    all_permutations,
    check_fan_structure,
    dot,
    orthant_volume,
    permuted,
    random_positive_points,
    unit,
)
from .reference_surfaces import GENUS2_DCEL, TETRAHEDRON_DCEL, TORUS2_DCEL, TORUS3_DCEL, hexagonal_torus_with, polymake_surface

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

def thrice_punctured_sphere_cones() -> set[frozenset[tuple[int, ...]]]:
    """Thesis 5.1 / mathematics.md: the central cone spanned by e_i + e_j, and for each k the
    cone spanned by e_k, e_k + e_i, e_k + e_j."""
    central = frozenset({unit(3, 0, 1), unit(3, 0, 2), unit(3, 1, 2)})
    outer = {frozenset({unit(3, k), *(unit(3, k, i) for i in range(3) if i != k)}) for k in range(3)}
    return {central, *outer}


def combinatorial_class(t) -> tuple:
    """The triangulation up to relabelling and reversing edges, keeping puncture labels (an
    orientation-preserving isomorphism invariant): the smallest code of a breadth-first
    numbering of the half-edges from any root."""
    best = None
    for root in t.half_edges:
        number = {root: 0}
        order = [root]
        for h in order:
            for g in (t.next(h), ~h):
                if g not in number:
                    number[g] = len(order)
                    order.append(g)
        code = tuple((number[t.next(h)], number[~h], t.tail(h)) for h in order)
        best = code if best is None or code < best else best
    return best


def all_triangulation_classes(t) -> set[tuple]:
    """Every triangulation reachable by flips (the flip graph is connected), up to relabelling."""
    seen = {combinatorial_class(t): t}
    frontier = [t]
    while frontier:
        new = []
        for s in frontier:
            for e in range(s.num_edges):
                if s.is_flippable(e):
                    u = s.flip(e)
                    key = combinatorial_class(u)
                    if key not in seen:
                        seen[key] = u
                        new.append(u)
        frontier = new
    return set(seen)


def central_cone(fan):
    """The maximal cones that have no facet in the orthant's boundary."""
    return [c for c in fan.fan_cones if not any(f.in_boundary for f in c.facets)]


# -- the thrice-punctured sphere (thesis 5.1) ------------------------------------------------

SPHERE3_LENGTHS = [
    ("1", "1", "1"),
    ("3/2", "2", "5"),
    ("1/7", "9", "2"),
    ("100", "1", "1"),
    ("1", "1", "3"),  # l_2 = l_0 + l_1 + 1: far from the symmetric case
    ("5/3", "7/11", "13/2"),
]


@pytest.mark.parametrize("lengths", SPHERE3_LENGTHS, ids="-".join)
def test_thrice_punctured_sphere_same_fan_for_every_length(lengths):
    fan = secondary_fan(library.thrice_punctured_sphere(lengths))
    expected_rays = {unit(3, i) for i in range(3)} | {unit(3, i, j) for i in range(3) for j in range(i + 1, 3)}
    assert set(fan.rays) == expected_rays
    assert fan.cone_sets() == thrice_punctured_sphere_cones()
    assert len(fan.maximal_cones) == 4
    assert fan.f_vector == (6, 9, 4)
    check_fan_structure(fan)


def test_thrice_punctured_sphere_has_exactly_four_triangulations():
    """Thesis 5.1: the pin-cushion and the two-cones are its only triangulations (4 with the
    punctures labelled), and each is the triangulation of one maximal cone."""
    t = library.thrice_punctured_sphere(["3/2", "2", "5"])
    classes = all_triangulation_classes(t)
    assert len(classes) == 4
    fan = secondary_fan(t)
    assert {combinatorial_class(c.triangulation) for c in fan.fan_cones} == classes


def test_thrice_punctured_sphere_outer_cones_are_two_cones_with_loop_at_the_big_puncture():
    """Thesis 5.1: the pin-cushion is the central cone; flipping its edge opposite puncture k
    gives the two-cone triangulation (a loop at k, two self-folded edges), whose cone is the
    region where w_k is large, the one containing e_k."""
    fan = secondary_fan(library.thrice_punctured_sphere(["1/7", "9", "2"]))
    for c in fan.fan_cones:
        t = c.triangulation
        rays = {fan.rays[i] for i in c.ray_indices}
        loops = [e for e in range(3) if t.tail(e) == t.head(e) and not t.is_self_folded(e)]
        folded = [e for e in range(3) if t.is_self_folded(e)]
        units = [k for k in range(3) if unit(3, k) in rays]
        if not units:
            assert loops == [] and folded == []  # the pin-cushion
        else:
            (k,) = units
            assert len(folded) == 2 and len(loops) == 1
            assert t.tail(loops[0]) == k


def test_thrice_punctured_sphere_central_facets_need_one_flip_each():
    """Thesis 5.1: the three facets of the central cone correspond to the three edges; the
    neighbour is the pin-cushion with that edge flipped."""
    fan = secondary_fan(library.thrice_punctured_sphere())
    (central,) = central_cone(fan)
    assert sorted(f.weakly_delaunay for f in central.facets) == [(0,), (1,), (2,)]
    for f in central.facets:
        flipped = central.triangulation.flip(f.weakly_delaunay[0])
        assert triangulation_cone(flipped).cone == fan.fan_cones[f.neighbour].cone


# -- the hexagonal torus (thesis 5.2) --------------------------------------------------------


def test_hexagonal_torus_has_the_thrice_punctured_sphere_fan():
    fan = secondary_fan(library.hexagonal_torus())
    assert len(fan.maximal_cones) == 4
    assert fan.f_vector == (6, 9, 4)
    assert fan.cone_sets() == thrice_punctured_sphere_cones()
    check_fan_structure(fan)


def test_hexagonal_torus_central_facets_need_three_flips():
    fan = secondary_fan(library.hexagonal_torus())
    (central,) = central_cone(fan)
    assert len(central.facets) == 3
    assert [len(f.weakly_delaunay) for f in central.facets] == [3, 3, 3]
    # the nine edges, three per facet (the three edges joining the same two punctures)
    assert sorted(e for f in central.facets for e in f.weakly_delaunay) == list(range(9))
    t = central.triangulation
    for f in central.facets:
        assert len({frozenset((t.tail(e), t.head(e))) for e in f.weakly_delaunay}) == 1
    assert set(fan.facets_needing_several_flips()) == {f.rays for f in central.facets}


def test_hexagonal_torus_partial_flips_have_the_facet_as_cone():
    """Thesis 5.2: flipping one or two of the three edges at a facet of the central cone gives
    a triangulation whose cone is exactly that facet (six triangulations per facet)."""
    fan = secondary_fan(library.hexagonal_torus())
    (central,) = central_cone(fan)
    for f in central.facets:
        facet = Cone.from_rays([fan.rays[i] for i in f.rays], ambient_dim=3)
        a, b, c = f.weakly_delaunay
        for subset in [(a,), (b,), (c,), (a, b), (a, c), (b, c)]:
            cone = triangulation_cone(central.triangulation.flip_all(subset)).cone
            assert cone.dim == 2
            assert cone == facet


def test_perturbed_hexagonal_torus_has_noncommuting_flips_and_trivial_edges():
    """Thesis 5.2 (figures 10 and 11): one edge length changed (1 -> 6/5) gives facets whose
    weakly Delaunay edges share a triangle, so that flipping them in the two orders differs,
    and maximal cones with a trivial inequality, whose edge can be flipped without leaving
    the cone (a maximal cone with two triangulations)."""
    fan = secondary_fan(hexagonal_torus_with({0: Fraction(6, 5)}))
    check_fan_structure(fan)
    noncommuting = fan.facets_with_noncommuting_flips()
    assert noncommuting
    for facet in noncommuting:
        orders_differ = False
        for c in fan.fan_cones:
            t = c.triangulation
            for f in c.facets:
                if f.rays != facet:
                    continue
                for e in f.weakly_delaunay:
                    for g in f.weakly_delaunay:
                        if e < g and {t.face(e), t.face(~e)} & {t.face(g), t.face(~g)}:
                            orders_differ |= t.flip(e).flip(g) != t.flip(g).flip(e)
        assert orders_differ, f"facet {sorted(facet)}"
    with_trivial = [c for c in fan.fan_cones if c.removed_edges]
    assert with_trivial
    for c in with_trivial:
        for e in c.removed_edges:
            other = c.triangulation.flip(e)
            assert other != c.triangulation
            assert triangulation_cone(other).cone == c.cone


# -- the sphere with four punctures (thesis 5.4) ---------------------------------------------


@pytest.fixture(scope="module")
def tetrahedron_fan():
    return secondary_fan(library.tetrahedron())


def test_tetrahedron_has_47_cones(tetrahedron_fan):
    assert len(tetrahedron_fan.maximal_cones) == 47
    assert tetrahedron_fan.f_vector == (42, 132, 138, 47)
    assert len(tetrahedron_fan.rays) == 42
    check_fan_structure(tetrahedron_fan)


def test_tetrahedron_no_facet_needs_more_than_one_flip(tetrahedron_fan):
    assert tetrahedron_fan.facets_needing_several_flips() == []
    for c in tetrahedron_fan.fan_cones:
        for f in c.facets:
            if not f.in_boundary:
                assert len(f.weakly_delaunay) == 1


def test_tetrahedron_central_cube(tetrahedron_fan):
    """Thesis 5.4: a cube in the centre (8 rays, 6 facets), the initial triangulation's cone,
    each of its six sides corresponding to one of the six edges."""
    t = library.tetrahedron()
    (central,) = [c for c in tetrahedron_fan.fan_cones if c.cone.contains((1, 1, 1, 1))]
    assert central.cone == triangulation_cone(t).cone
    assert len(central.ray_indices) == 8 and len(central.facets) == 6
    assert all(not f.in_boundary for f in central.facets)
    assert sorted(e for f in central.facets for e in f.weakly_delaunay) == list(range(6))


def test_tetrahedron_fan_is_symmetric(tetrahedron_fan):
    """Thesis 5.4: by symmetry the same picture arises whichever face one projects onto: the
    fan is invariant under every permutation of the punctures."""
    cones = tetrahedron_fan.cone_sets()
    for permutation in all_permutations(4):
        assert permuted(cones, permutation) == cones


def test_tetrahedron_polymake_labels_and_lengths_1_to_6():
    t = polymake_surface(TETRAHEDRON_DCEL, [1, 2, 3, 4, 5, 6])
    assert t == library.tetrahedron([1, 2, 3, 4, 5, 6]) == read_surface(EXAMPLES / "tetrahedron_generic.json")
    fan = secondary_fan(t)
    assert len(fan.maximal_cones) == 53
    assert fan.f_vector == (60, 168, 162, 53)
    check_fan_structure(fan)


def test_tetrahedron_fans_cover_the_orthant(tetrahedron_fan):
    """The cones' sections with the simplex sum w = 1 add up to the simplex (exactly), and
    random positive weights lie in a maximal cone whose triangulation is Delaunay there."""
    assert orthant_volume(tetrahedron_fan) == 1
    for w in random_positive_points(4, 30, seed=4):
        having = [c for c in tetrahedron_fan.fan_cones if c.cone.contains(w)]
        assert having
        assert all(is_delaunay(c.triangulation, w) for c in having)


# -- polymake's three-punctured torus ----------------------------------------------------------


def test_polymake_torus_with_lengths_2_1_has_13_cones():
    t = polymake_surface(TORUS3_DCEL, [2, 1, 1, 1, 1, 1, 1, 1, 1])
    assert t == read_surface(EXAMPLES / "torus3_polymake.json")
    assert (t.genus, t.num_punctures) == (1, 3)
    fan = secondary_fan(t)
    assert len(fan.maximal_cones) == 13
    assert fan.f_vector == (14, 26, 13)
    check_fan_structure(fan)
    assert orthant_volume(fan) == 1
    # facets whose weakly Delaunay edges share a triangle: their flips do not commute
    noncommuting = fan.facets_with_noncommuting_flips()
    assert noncommuting
    assert set(noncommuting) <= set(fan.facets_needing_several_flips())


def test_polymake_torus_all_lengths_1_has_4_cones():
    fan = secondary_fan(polymake_surface(TORUS3_DCEL, [1] * 9))
    assert len(fan.maximal_cones) == 4
    assert fan.f_vector == (6, 9, 4)
    check_fan_structure(fan)


# -- the torus with four punctures (thesis 5.4) ---------------------------------------------


def test_square_torus_has_facets_needing_several_flips():
    t = library.square_torus()
    assert (t.genus, t.num_punctures) == (1, 4)
    assert t == read_surface(EXAMPLES / "square_torus.json")
    fan = secondary_fan(t)
    check_fan_structure(fan)
    assert orthant_volume(fan) == 1
    several = fan.facets_needing_several_flips()
    assert several
    for c in fan.fan_cones:
        for f in c.facets:
            if f.rays in several:
                assert len(f.weakly_delaunay) >= 2 or any(
                    len(g.weakly_delaunay) >= 2 for g in fan.fan_cones[f.neighbour].facets if g.rays == f.rays
                )


def test_square_torus_fan_is_not_symmetric():
    """Thesis 5.4: unlike the tetrahedron, projecting onto different faces gives different
    pictures: some permutation of the punctures does not preserve the fan."""
    cones = secondary_fan(library.square_torus()).cone_sets()
    assert any(permuted(cones, p) != cones for p in all_permutations(4))


# -- two punctures (peers README) --------------------------------------------------------------


@pytest.mark.parametrize(
    "dcel, genus",
    [(TORUS2_DCEL, 1), (GENUS2_DCEL, 2)],
    ids=["torus", "genus2"],
)
def test_two_punctured_surfaces_have_two_cones(dcel, genus):
    t = polymake_surface(dcel, [1] * len(dcel))
    assert (t.genus, t.num_punctures) == (genus, 2)
    fan = secondary_fan(t)
    assert len(fan.maximal_cones) == 2
    assert fan.f_vector == (3, 2)  # two cones in the quadrant: its two edges and one wall
    check_fan_structure(fan)
    assert orthant_volume(fan) == 1


# -- every fan -----------------------------------------------------------------------------

NAMED = {
    "sphere3": lambda: library.thrice_punctured_sphere(["3/2", "2", "5"]),
    "hexagonal_torus": library.hexagonal_torus,
    "tetrahedron": library.tetrahedron,
    "tetrahedron_1_to_6": lambda: library.tetrahedron([1, 2, 3, 4, 5, 6]),
    "torus3_polymake": lambda: polymake_surface(TORUS3_DCEL, [2, 1, 1, 1, 1, 1, 1, 1, 1]),
    "square_torus": library.square_torus,
    "genus2_2punctures": lambda: polymake_surface(GENUS2_DCEL, [1] * 12),
}


@pytest.mark.parametrize("name", NAMED)
def test_every_interior_facet_lies_in_exactly_two_cones(name):
    fan = secondary_fan(NAMED[name]())
    counts: dict[frozenset[int], int] = {}
    for c in fan.fan_cones:
        for f in c.facets:
            counts[f.rays] = counts.get(f.rays, 0) + 1
    for facet, count in counts.items():
        in_hyperplane = any(all(fan.rays[i][v] == 0 for i in facet) for v in range(fan.ambient_dim))
        assert count == (1 if in_hyperplane else 2), f"facet {sorted(facet)}"
    assert all(len(cones) == 2 for cones in fan.interior_facets().values())


@pytest.mark.parametrize("name", NAMED)
def test_boundary_facets_lie_in_coordinate_hyperplanes(name):
    fan = secondary_fan(NAMED[name]())
    assert fan.boundary_facets()
    for facet in fan.boundary_facets():
        zero = [v for v in range(fan.ambient_dim) if all(fan.rays[i][v] == 0 for i in facet)]
        assert len(zero) == 1
    # and the boundary facets tile the orthant's boundary: each coordinate hyperplane is covered
    for v in range(fan.ambient_dim):
        assert any(all(fan.rays[i][v] == 0 for i in facet) for facet in fan.boundary_facets())


@pytest.mark.parametrize("name", NAMED)
def test_cross_every_facet_gives_the_identical_fan(name):
    surface = NAMED[name]()
    fast, checked = secondary_fan(surface), secondary_fan(surface, cross_every_facet=True)
    assert checked.rays == fast.rays
    assert [c.ray_indices for c in checked.fan_cones] == [c.ray_indices for c in fast.fan_cones]
    assert [[(f.rays, f.normal, f.neighbour, f.weakly_delaunay) for f in c.facets] for c in checked.fan_cones] == [
        [(f.rays, f.normal, f.neighbour, f.weakly_delaunay) for f in c.facets] for c in fast.fan_cones
    ]
    assert checked.f_vector == fast.f_vector


@pytest.mark.parametrize("name", NAMED)
def test_each_cone_is_the_cone_of_its_triangulation(name):
    """Recomputed from scratch, the cone of each maximal cone's triangulation is that cone; its
    removed edges (the Epstein-Penner cells) are exactly the edges weakly Delaunay on the whole
    cone; the triangulation is Delaunay at an interior point."""
    fan = secondary_fan(NAMED[name]())
    for c in fan.fan_cones:
        assert triangulation_cone(c.triangulation).cone == c.cone
        assert {fan.rays[i] for i in c.ray_indices} == set(c.cone.rays)
        forms = edge_forms(c.triangulation)
        on_whole_cone = [e for e, form in enumerate(forms) if all(dot(form, fan.rays[i]) == 0 for i in c.ray_indices)]
        assert list(c.removed_edges) == on_whole_cone
        interior = tuple(sum(fan.rays[i][v] for i in c.ray_indices) for v in range(fan.ambient_dim))
        assert is_delaunay(c.triangulation, interior)
        for f in c.facets:
            assert dot(f.normal, interior) > 0


@pytest.mark.parametrize("name", ["sphere3", "hexagonal_torus", "torus3_polymake"])
def test_three_punctured_fans_cover_the_triangle(name):
    assert orthant_volume(secondary_fan(NAMED[name]())) == 1

"""The fan depends only on the hyperbolic surface (mathematics.md), on random surfaces.

In horocycle-length coordinates, with the puncture numbering carried through every
operation, the secondary fan must come out *exactly* the same (the same cones as sets of
the same integer rays) from

- another triangulation of the same surface (random flips; Ptolemy updates the lengths),
- another decoration of it (``l_e -> x_i x_j l_e`` at the ends ``i, j`` of ``e``),
- the same triangulation with its edges relabelled and reversed,
- a triangulation whose own cone is lower-dimensional or ``{0}``,
- a round trip through every surface format, or another exact arithmetic backend.
"""

from __future__ import annotations

import json
import random
from fractions import Fraction
from functools import lru_cache

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hyperfan.secondary.traversal import secondary_fan
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface import library
from hyperfan.surface.formats import FORMATS, from_data, to_data

from .fan_checks import check_fan_structure

# (genus, punctures) with small fans (at most a few hundred cones, well under a second)
TYPES = [(0, 3), (0, 4), (1, 1), (1, 2), (1, 3), (2, 1), (2, 2)]

SETTINGS = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@lru_cache(maxsize=None)
def surface_and_fan(genus: int, punctures: int, seed: int):
    t = library.random_surface(genus, punctures, seed=seed)
    return t, secondary_fan(t)


surfaces = st.tuples(st.sampled_from(TYPES), st.integers(0, 40))


def random_flips(t, rng: random.Random, count: int):
    flipped = []
    for _ in range(count):
        e = rng.randrange(t.num_edges)
        if t.is_flippable(e):
            t = t.flip(e)
            flipped.append(e)
    return t, flipped


@SETTINGS
@given(surfaces, st.integers(1, 25), st.randoms(use_true_random=False))
def test_same_fan_from_another_triangulation(kind, count, rng):
    (genus, punctures), seed = kind
    t, fan = surface_and_fan(genus, punctures, seed)
    other, flipped = random_flips(t, rng, count)
    # the surface is the same, the triangulation (usually) not: punctures are carried
    assert other.angle_sums() == t.angle_sums()
    assert secondary_fan(other).cone_sets() == fan.cone_sets()


@SETTINGS
@given(surfaces, st.data())
def test_same_fan_from_a_rescaled_decoration(kind, data):
    (genus, punctures), seed = kind
    t, fan = surface_and_fan(genus, punctures, seed)
    fraction = st.builds(Fraction, st.integers(1, 20), st.integers(1, 20))
    factors = data.draw(st.lists(fraction, min_size=punctures, max_size=punctures))
    rescaled = t.rescale(factors)
    for e in range(t.num_edges):
        expected = Fraction(str(t.lengths[e])) * factors[t.tail(e)] * factors[t.head(e)]
        assert Fraction(str(rescaled.lengths[e])) == expected
    assert secondary_fan(rescaled).cone_sets() == fan.cone_sets()


@SETTINGS
@given(surfaces, st.randoms(use_true_random=False))
def test_same_fan_from_a_relabelled_triangulation(kind, rng):
    (genus, punctures), seed = kind
    t, fan = surface_and_fan(genus, punctures, seed)
    permutation = list(range(t.num_edges))
    rng.shuffle(permutation)
    mapping = {e: permutation[e] if rng.random() < 0.5 else ~permutation[e] for e in range(t.num_edges)}
    relabelled = t.relabel(mapping)
    for e in range(t.num_edges):  # punctures and lengths move with their half-edges
        assert relabelled.tail(mapping[e]) == t.tail(e) and relabelled.head(mapping[e]) == t.head(e)
        assert relabelled.length(mapping[e]) == t.length(e)
    assert secondary_fan(relabelled).cone_sets() == fan.cone_sets()


@SETTINGS
@given(surfaces, st.randoms(use_true_random=False))
def test_flips_rescaling_and_relabelling_together(kind, rng):
    (genus, punctures), seed = kind
    t, fan = surface_and_fan(genus, punctures, seed)
    other, _ = random_flips(t, rng, 12)
    other = other.rescale([Fraction(rng.randint(1, 9), rng.randint(1, 9)) for _ in range(punctures)])
    other = other.relabel({e: ~e for e in range(other.num_edges) if rng.random() < 0.5})
    assert secondary_fan(other).cone_sets() == fan.cone_sets()


def test_random_fans_are_fans():
    """Structure (interior facets in two cones that name each other, boundary facets in
    coordinate hyperplanes, valid facet normals) on a few random surfaces of each type."""
    for genus, punctures in TYPES:
        for seed in range(3):
            _, fan = surface_and_fan(genus, punctures, seed)
            check_fan_structure(fan)
            assert len(fan.maximal_cones) >= 1
            assert fan.f_vector[0] == len(fan.rays) and fan.f_vector[-1] == len(fan.maximal_cones)


def test_full_fan_from_starts_whose_cone_is_not_full_dimensional():
    """Random flips of random surfaces almost always reach triangulations whose own cone is
    lower-dimensional or {0}; the traversal must still find the whole fan from there.  The
    search is seeded, and the test insists that both kinds of start were tried."""
    rng = random.Random(20240603)
    seen_dims: dict[int, int] = {}
    for genus, punctures in [(0, 4), (1, 2), (1, 3), (2, 2)]:
        for seed in range(6):
            t, fan = surface_and_fan(genus, punctures, seed)
            other, _ = random_flips(t, rng, 8)
            dim = triangulation_cone(other).cone.dim
            if dim == punctures:
                continue
            seen_dims[dim] = seen_dims.get(dim, 0) + 1
            assert secondary_fan(other).cone_sets() == fan.cone_sets()
    assert seen_dims.get(0, 0) >= 3, seen_dims
    assert any(0 < d for d in seen_dims), seen_dims


def test_full_fan_from_a_facet_cone_of_the_hexagonal_torus():
    """Thesis 5.2: flipping one of the three edges at a facet of the hexagonal torus' central
    cone gives a triangulation whose cone is that facet (dimension 2)."""
    t = library.hexagonal_torus()
    fan = secondary_fan(t)
    for e in range(9):
        start = t.flip(e)
        assert triangulation_cone(start).cone.dim == 2
        assert secondary_fan(start).cone_sets() == fan.cone_sets()


def test_full_fan_from_an_empty_cone():
    """The hexagonal torus with edges 4 and 7 (weakly Delaunay on two different facets of the
    standard fan) of length 1000: its triangulation's cone is {0}.  The fan from there equals
    the fan from any other triangulation of that surface."""
    lengths = [1] * 9
    lengths[4] = lengths[7] = 1000
    t = library.hexagonal_torus(lengths)
    assert triangulation_cone(t).cone.dim == 0
    fan = secondary_fan(t)
    check_fan_structure(fan)
    rng = random.Random(7)
    for _ in range(3):
        other, _ = random_flips(t, rng, 10)
        assert secondary_fan(other).cone_sets() == fan.cone_sets()
    for c in fan.fan_cones:  # and from each of the fan's own triangulations
        assert secondary_fan(c.triangulation).cone_sets() == fan.cone_sets()


@SETTINGS
@given(surfaces)
def test_same_fan_after_a_round_trip_through_every_surface_format(kind):
    """polymake's DCEL (punctures = its head labels) and the thesis' half-edges (punctures
    per half-edge) carry the numbering, so the fan comes out the same."""
    (genus, punctures), seed = kind
    t, fan = surface_and_fan(genus, punctures, seed)
    for fmt in FORMATS:
        back = from_data(json.loads(json.dumps(to_data(t, fmt))))
        assert back.punctures() == t.punctures(), fmt
        assert secondary_fan(back).cone_sets() == fan.cone_sets(), fmt


def test_same_fan_with_python_fractions():
    """The exact arithmetic backend does not change the fan (fmpq by default, Fraction here)."""
    for genus, punctures in TYPES:
        t, fan = surface_and_fan(genus, punctures, 1)
        other = secondary_fan(t.with_backend("fraction"))
        assert other.cone_sets() == fan.cone_sets()
        assert other.f_vector == fan.f_vector

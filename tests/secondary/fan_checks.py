"""Checks of a computed surface fan that do not trust the code that computed it.

Everything here works from the fan's rays (integer vectors) and its cones' ray indices and
facet normals, with exact ``Fraction`` arithmetic of its own: exact ranks, face lattices from
ray incidences, a pulling triangulation of each cone, and the volume of the section of each
cone with the simplex ``sum w = 1``.  A set of cones is a fan with support the orthant only if
(among other things) those volumes add up to the simplex's, which is what
:func:`orthant_volume` lets a test check exactly.
"""

from __future__ import annotations

import itertools
import random
from fractions import Fraction
from typing import Iterable, Sequence

IntVector = tuple[int, ...]


def rank(vectors: Iterable[Sequence[int]]) -> int:
    """Exact rank (Gaussian elimination over the rationals)."""
    rows = [[Fraction(x) for x in v] for v in vectors]
    r = 0
    columns = len(rows[0]) if rows else 0
    for c in range(columns):
        pivot = next((i for i in range(r, len(rows)) if rows[i][c] != 0), None)
        if pivot is None:
            continue
        rows[r], rows[pivot] = rows[pivot], rows[r]
        for i in range(len(rows)):
            if i != r and rows[i][c] != 0:
                factor = rows[i][c] / rows[r][c]
                rows[i] = [a - factor * b for a, b in zip(rows[i], rows[r])]
        r += 1
    return r


def determinant(matrix: Sequence[Sequence[int]]) -> Fraction:
    rows = [[Fraction(x) for x in row] for row in matrix]
    n = len(rows)
    result = Fraction(1)
    for c in range(n):
        pivot = next((i for i in range(c, n) if rows[i][c] != 0), None)
        if pivot is None:
            return Fraction(0)
        if pivot != c:
            rows[c], rows[pivot] = rows[pivot], rows[c]
            result = -result
        result *= rows[c][c]
        for i in range(c + 1, n):
            factor = rows[i][c] / rows[c][c]
            rows[i] = [a - factor * b for a, b in zip(rows[i], rows[c])]
    return result


def dot(a: Sequence, b: Sequence):
    return sum(x * y for x, y in zip(a, b))


def normalised(ray: Sequence) -> tuple[Fraction, ...]:
    """The ray scaled so that its first non-zero entry is 1 (polymake's convention)."""
    first = next(Fraction(x) for x in ray if x != 0)
    return tuple(Fraction(x) / first for x in ray)


def normalised_cone_sets(fan) -> set[frozenset[tuple[Fraction, ...]]]:
    """The maximal cones of a hyperfan fan as sets of normalised rays."""
    return {frozenset(normalised(fan.rays[i]) for i in c.ray_indices) for c in fan.fan_cones}


def facet_ray_sets(rays: Sequence[IntVector], normals: Iterable[Sequence[int]]) -> list[frozenset[int]]:
    """For each normal (valid on the cone), the indices of the rays it vanishes on."""
    return [frozenset(i for i, r in enumerate(rays) if dot(a, r) == 0) for a in normals]


def pulling_triangulation(rays: Sequence[IntVector], facets: list[frozenset[int]]) -> list[tuple[int, ...]]:
    """Simplicial cones (tuples of ray indices) triangulating the pointed cone spanned by
    ``rays``, whose facets have the ray index sets ``facets``: pull the first ray, recurse
    into the faces not containing it.  Faces come from intersecting facets (the face lattice
    of a polyhedral cone)."""

    def triangulate(face: frozenset[int], dim: int) -> list[tuple[int, ...]]:
        if dim == 1:
            return [(min(face),)]
        subfaces = {face & f for f in facets} - {face}
        subfacets = [g for g in subfaces if g and rank([rays[i] for i in g]) == dim - 1]
        apex = min(face)
        return [(apex, *simplex) for g in subfacets if apex not in g for simplex in triangulate(g, dim - 1)]

    whole = frozenset(range(len(rays)))
    return triangulate(whole, rank(rays))


def section_volume(rays: Sequence[IntVector], facets: list[frozenset[int]]) -> Fraction:
    """Volume of ``{w in cone : sum w = 1}`` relative to the simplex ``{w >= 0 : sum w = 1}``."""
    total = Fraction(0)
    for simplex in pulling_triangulation(rays, facets):
        matrix = [rays[i] for i in simplex]
        scale = 1
        for r in matrix:
            scale *= sum(r)
        total += abs(determinant(matrix)) / scale
    return total


def orthant_volume(fan) -> Fraction:
    """Sum of the section volumes of all maximal cones; 1 for a fan with support the orthant."""
    total = Fraction(0)
    for c in fan.fan_cones:
        rays = [fan.rays[i] for i in c.ray_indices]
        total += section_volume(rays, facet_ray_sets(rays, [f.normal for f in c.facets]))
    return total


def check_fan_structure(fan) -> None:
    """The structure every surface fan must have (asserts):

    rays primitive, non-negative, sorted; every maximal cone full-dimensional with facet
    normals that are valid and define facets; every facet either in a coordinate hyperplane
    (no neighbour) or shared by exactly two maximal cones, which name each other.
    """
    n = fan.ambient_dim
    assert list(fan.rays) == sorted(fan.rays)
    assert len(set(fan.rays)) == len(fan.rays)
    for r in fan.rays:
        assert len(r) == n and all(isinstance(x, int) and x >= 0 for x in r) and any(r)
        g = 0
        for x in r:
            g = _gcd(g, x)
        assert g == 1, f"ray {r} is not primitive"
    owners: dict[frozenset[int], list[int]] = {}
    for index, c in enumerate(fan.fan_cones):
        rays = [fan.rays[i] for i in c.ray_indices]
        assert rank(rays) == n, f"maximal cone {index} is not full-dimensional"
        for f in c.facets:
            assert f.rays <= set(c.ray_indices)
            on = {i for i in c.ray_indices if dot(f.normal, fan.rays[i]) == 0}
            assert on == set(f.rays), f"cone {index}: the normal {f.normal} does not cut out the facet's rays"
            assert all(dot(f.normal, fan.rays[i]) > 0 for i in set(c.ray_indices) - on)
            assert rank([fan.rays[i] for i in f.rays]) == n - 1
            in_hyperplane = any(all(fan.rays[i][v] == 0 for i in f.rays) for v in range(n))
            assert f.in_boundary == in_hyperplane, f"cone {index}: facet {sorted(f.rays)} boundary flag is wrong"
            if not f.in_boundary:
                owners.setdefault(f.rays, []).append(index)
    for facet, cones in owners.items():
        assert len(cones) == 2, f"interior facet {sorted(facet)} lies in {len(cones)} maximal cones"
        a, b = cones
        assert [f.neighbour for f in fan.fan_cones[a].facets if f.rays == facet] == [b]
        assert [f.neighbour for f in fan.fan_cones[b].facets if f.rays == facet] == [a]
    assert owners.keys() == fan.interior_facets().keys()
    assert all(sorted(v) == sorted(owners[k]) for k, v in fan.interior_facets().items())
    boundary = {f.rays for c in fan.fan_cones for f in c.facets if f.in_boundary}
    assert set(fan.boundary_facets()) == boundary


def _gcd(a: int, b: int) -> int:
    while b:
        a, b = b, a % b
    return abs(a)


def random_positive_points(n: int, count: int, seed: int) -> list[IntVector]:
    rng = random.Random(seed)
    return [tuple(rng.randint(1, 1000) for _ in range(n)) for _ in range(count)]


def permuted(cone_sets: set[frozenset[IntVector]], permutation: Sequence[int]) -> set[frozenset[IntVector]]:
    """The cones with coordinates permuted: coordinate ``v`` becomes ``permutation[v]``."""
    def move(r: IntVector) -> IntVector:
        out = [0] * len(r)
        for v, x in enumerate(r):
            out[permutation[v]] = x
        return tuple(out)

    return {frozenset(move(r) for r in cone) for cone in cone_sets}


def all_permutations(n: int):
    return itertools.permutations(range(n))


def unit(n: int, *indices: int) -> IntVector:
    """``e_i + e_j + ...`` in R^n."""
    return tuple(int(v in indices) for v in range(n))

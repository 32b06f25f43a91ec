"""The secondary fan of a planar point configuration, traversed across its facets.

Heights live in ``R^n`` (one per point); the fan is complete, with the 3-dimensional
lineality space ``L`` of affine heights, and has one maximal cone per regular
triangulation (fine or not).  Computations use *quotient coordinates*: lift the three
points of ``config.affine_basis`` to height 0, i.e. subtract the affine function that
agrees with ``h`` there, and keep the other ``n - 3`` heights.  Every lifting form vanishes
on ``L``, so in these coordinates it is the same form with the three basis entries dropped,
and every cone is pointed and full-dimensional; its extreme rays, as primitive integer
vectors, are its canonical form.

Traversal: start at the triangulation of the lexicographic heights ``t e_0 + t^2 e_1 + ...``.
For a regular triangulation ``T`` the cone is given by its walls (``Triangulation.walls``);
one exact double description (cdd) gives its extreme rays, and the facets are the walls
whose sets of tight rays are maximal.  A facet ``F`` with inner normal ``f`` is crossed at
the perturbed heights ``p + t d + t^2 e_0 + ...`` with ``p`` the sum of ``F``'s rays and
``d = -f``: the exact lower hull there (``lower_hull.lower_hull_triangulation``) is the
triangulation on the far side.  This covers every kind of flip alike, including circuits
with collinear points and points that leave or enter the triangulation.  A facet already
owned by a known cone is not crossed again, so ``N`` maximal cones cost ``N - 1`` lower
hulls and ``N`` double descriptions.  At the end every facet must lie in exactly two
maximal cones on opposite sides (else :class:`InternalError`).

Output representatives: a ray is reported as the primitive integer vector of the
orthogonal projection onto the complement of ``L`` (as :class:`~hyperfan.polyhedra.cone.Cone`
and gfan do); rays are sorted lexicographically, maximal cones by their ray indices.

>>> from hyperfan.planar.points import PointConfiguration
>>> fan = secondary_fan(PointConfiguration([(0, 0), (1, 0), (0, 1), (1, 1)]))
>>> fan.rays, [c.ray_indices for c in fan.maximal_cones]
([(-1, 1, 1, -1), (1, -1, -1, 1)], [(0,), (1,)])
>>> [c.triangulation.triangles for c in fan.maximal_cones]  # lifting 1 and 2 up: diagonal 0-3
[((0, 1, 3), (0, 2, 3)), ((0, 1, 2), (1, 2, 3))]
"""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any

from ..cached import cached_property
from ..errors import InternalError
from ..gc_pause import paused_garbage_collector
from ..numbers.linalg import project_orthogonally, rank
from ..polyhedra import cdd_adapter
from ..polyhedra.cone import Cone
from ..polyhedra.face_lattice import fan_faces
from .double_description import pointed_cone_rays
from .lower_hull import PerturbedHeights, lower_hull_triangulation
from .points import PointConfiguration
from .triangulation import Triangulation, sparse_to_dense
from ..progress import ProgressCallback

__all__ = ["PlanarFacet", "PlanarCone", "PlanarFan", "secondary_fan", "quotient_cone"]

IntVector = tuple[int, ...]


@dataclass(frozen=True)
class PlanarFacet:
    """A facet of a maximal cone: its rays (global indices), its inner normal (the wall's
    primitive lifting form, in ``R^n``; it vanishes on the lineality space), the points of
    that circuit, and the maximal cone across it."""

    rays: frozenset[int]
    normal: IntVector
    circuit: tuple[int, ...]
    neighbour: int


@dataclass
class PlanarCone:
    """A maximal cone of the secondary fan and its regular triangulation."""

    triangulation: Triangulation
    ray_indices: tuple[int, ...]
    facets: list[PlanarFacet] = field(default_factory=list)

    @property
    def is_fine(self) -> bool:
        return self.triangulation.is_fine

    def gkz_vector(self) -> tuple[Any, ...]:
        return self.triangulation.gkz_vector()


@dataclass
class QuotientCone:
    """The cone of a triangulation in quotient coordinates: extreme rays, and per facet the
    tight rays (indices), the normal in quotient coordinates and the wall it comes from."""

    rays: list[IntVector]
    facets: list[tuple[frozenset[int], IntVector, Any]]


def quotient_cone(config: PointConfiguration, t: Triangulation, method: str = "python") -> QuotientCone:
    """The cone of a regular triangulation in quotient coordinates (see the module docstring);
    :class:`InternalError` if it is not full-dimensional (``t`` is not regular).

    ``method`` is ``"python"`` (this package's integer double description, fast on small
    cones) or ``"cdd"`` (pycddlib's GMP double description); the tests compare the two.
    """
    free = config.free_indices
    dim = len(free)
    walls = t.walls()
    if dim == 0:
        return QuotientCone([], [])
    rows: list[IntVector] = []
    row_wall: list[int] = []
    position: dict[IntVector, int] = {}
    column = config.free_position
    for index, wall in enumerate(walls):
        entries = [0] * dim
        for i, c in wall.form:
            if column[i] >= 0:
                entries[column[i]] = c
        g = math.gcd(*entries)
        row = tuple(x // g for x in entries) if g > 1 else tuple(entries)
        if row not in position:  # the same circuit can come from several edges
            position[row] = len(rows)
            rows.append(row)
            row_wall.append(index)
    if method == "cdd":
        rays, lineality = cdd_adapter.generators_of(rows, [], dim)
        if lineality or len(rays) < dim or rank(rays) < dim:
            raise InternalError("the cone of a triangulation found by the traversal is not full-dimensional")
        row_masks = []
        for row in rows:
            mask = 0
            for k, r in enumerate(rays):
                if not sum(a * b for a, b in zip(row, r)):
                    mask |= 1 << k
            row_masks.append(mask)
    else:
        rays, ray_masks = pointed_cone_rays(rows, dim)
        row_masks = [0] * len(rows)
        for k, mask in enumerate(ray_masks):
            while mask:
                low = mask & -mask
                row_masks[low.bit_length() - 1] |= 1 << k
                mask ^= low
    full = (1 << len(rays)) - 1
    by_mask: dict[int, int] = {}
    for index, mask in enumerate(row_masks):
        if mask != full:
            by_mask.setdefault(mask, index)
    kept: list[int] = []
    for mask in sorted(by_mask, key=lambda m: -bin(m).count("1")):
        if not any(mask & other == mask for other in kept):
            kept.append(mask)
    facets = []
    for mask in kept:
        tight = frozenset(k for k in range(len(rays)) if mask >> k & 1)
        facets.append((tight, rows[by_mask[mask]], walls[row_wall[by_mask[mask]]]))
    return QuotientCone(rays, facets)


def _lift(config: PointConfiguration, u: IntVector) -> IntVector:
    h = [0] * config.num_points
    for j, value in zip(config.free_indices, u):
        h[j] = value
    return tuple(h)


class PlanarFan:
    """The secondary fan of a planar point configuration (see :func:`secondary_fan`)."""

    def __init__(self, config: PointConfiguration, rays: list[IntVector], quotient_rays: list[IntVector], cones: list[PlanarCone], seconds: float):
        self.config = config
        self.rays = rays
        self.quotient_rays = quotient_rays
        self.maximal_cones = cones
        self.seconds = seconds

    @property
    def ambient_dim(self) -> int:
        return self.config.num_points

    @property
    def lineality(self) -> tuple[IntVector, ...]:
        return self.config.lineality

    @property
    def num_regular(self) -> int:
        """Number of regular triangulations (= maximal cones)."""
        return len(self.maximal_cones)

    @property
    def num_fine_regular(self) -> int:
        return sum(1 for c in self.maximal_cones if c.is_fine)

    def cone(self, index: int) -> Cone:
        """Maximal cone ``index`` as an exact :class:`Cone` in ``R^n`` (with the lineality)."""
        c = self.maximal_cones[index]
        return Cone.from_rays([self.rays[i] for i in c.ray_indices], self.lineality, ambient_dim=self.ambient_dim)

    def cone_sets(self) -> set[frozenset[IntVector]]:
        """The maximal cones as sets of their ray representatives (for comparing fans)."""
        return {frozenset(self.rays[i] for i in c.ray_indices) for c in self.maximal_cones}

    @cached_property
    def faces(self) -> dict[frozenset[int], int]:
        """Every cone of the fan other than the lineality space, as a set of ray indices,
        with its dimension modulo the lineality space (each face once: :func:`fan_faces`)."""
        dim = self.ambient_dim - 3
        with paused_garbage_collector():
            return fan_faces(((c.ray_indices, dim, [f.rays for f in c.facets]) for c in self.maximal_cones), 0, lowest=1)[0]

    @cached_property
    def f_vector(self) -> tuple[int, ...]:
        """Numbers of cones of dimension 1, 2, ..., n - 3 modulo the lineality space (rays
        first, maximal cones last), as polymake counts them."""
        counts = [0] * (self.ambient_dim - 3)
        for dim in self.faces.values():
            counts[dim - 1] += 1
        return tuple(counts)

    def summary(self) -> dict[str, object]:
        return {
            "points": self.config.num_points,
            "regular triangulations": self.num_regular,
            "fine regular triangulations": self.num_fine_regular,
            "rays (modulo lineality)": len(self.rays),
            "maximal cones": len(self.maximal_cones),
            "f-vector (modulo lineality)": " ".join(map(str, self.f_vector)),
            "time": f"{self.seconds:.2f} s",
        }


def first_triangulation(config: PointConfiguration) -> Triangulation:
    """The regular triangulation of the heights ``t e_0 + t^2 e_1 + ...`` (all heights 0,
    perturbed lexicographically)."""
    return lower_hull_triangulation(config, PerturbedHeights((0,) * config.num_points))


def secondary_fan(config: PointConfiguration, progress: ProgressCallback | None = None, method: str = "python") -> PlanarFan:
    """The complete secondary fan of ``config`` (see the module docstring); ``method`` is
    the double description used for each cone (:func:`quotient_cone`)."""
    with paused_garbage_collector():
        return _secondary_fan(config, progress, method)


def _secondary_fan(config: PointConfiguration, progress: ProgressCallback | None, method: str) -> PlanarFan:
    started = time.perf_counter()
    ray_index: dict[IntVector, int] = {}
    found: list[Triangulation] = []
    index_of: dict[tuple, int] = {}
    ray_lists: list[tuple[int, ...]] = []
    cone_facets: list[list[tuple[frozenset[int], IntVector, Any]]] = []
    quotient: list[QuotientCone] = []
    owners: dict[frozenset[int], list[int]] = {}
    queue: deque[int] = deque()

    def discover(t: Triangulation) -> int:
        index = len(found)
        found.append(t)
        index_of[t.triangles] = index
        qc = quotient_cone(config, t, method)
        quotient.append(qc)
        rays = tuple(ray_index.setdefault(r, len(ray_index)) for r in qc.rays)
        ray_lists.append(rays)
        facets = []
        for tight, normal, wall in qc.facets:
            key = frozenset(rays[k] for k in tight)
            having = owners.setdefault(key, [])
            having.append(index)
            if len(having) > 2:
                raise InternalError("three maximal cones share a facet: the cones found do not form a fan")
            facets.append((key, normal, wall))
        cone_facets.append(facets)
        queue.append(index)
        return index

    discover(first_triangulation(config))
    while queue:
        current = queue.popleft()
        qc = quotient[current]
        for (key, normal, _wall), (tight, _, _) in zip(cone_facets[current], qc.facets):
            if len(owners[key]) == 2:
                continue
            point = tuple(sum(col) for col in zip(*(qc.rays[k] for k in tight)))
            heights = PerturbedHeights(_lift(config, point), _lift(config, tuple(-x for x in normal)))
            crossed = lower_hull_triangulation(config, heights)
            if crossed.triangles in index_of:
                raise InternalError("crossing a facet reached a known cone that does not have that facet")
            discover(crossed)
            if len(owners[key]) != 2:
                raise InternalError("the cone across a facet does not have that facet")
        if progress is not None:
            progress(len(found) - len(queue), len(found))
    _check_walls(owners, cone_facets, ray_lists, ray_index)
    return _canonical_fan(config, found, ray_lists, cone_facets, owners, ray_index, time.perf_counter() - started)


def _check_walls(owners, cone_facets, ray_lists, ray_index) -> None:
    """Every facet lies in exactly two maximal cones, and the rays of the other cone that
    are not on the facet are strictly on the far side of it."""
    rays_by_id = sorted(ray_index, key=ray_index.__getitem__)
    for index, facets in enumerate(cone_facets):
        for key, normal, _ in facets:
            having = owners[key]
            if len(having) != 2:
                raise InternalError("a facet of the secondary fan lies in only one maximal cone")
            other = having[0] if having[1] == index else having[1]
            off = [r for r in ray_lists[other] if r not in key]
            if not off or any(sum(a * b for a, b in zip(normal, rays_by_id[r])) >= 0 for r in off):
                raise InternalError("two maximal cones sharing a facet are not on opposite sides of it")


def _canonical_fan(config, found, ray_lists, cone_facets, owners, ray_index, seconds) -> PlanarFan:
    quotient_rays = sorted(ray_index, key=ray_index.__getitem__)
    representatives = project_orthogonally([_lift(config, r) for r in quotient_rays], config.lineality)
    order = sorted(range(len(quotient_rays)), key=lambda i: representatives[i])
    new_of_old = {old: new for new, old in enumerate(order)}
    cone_keys = [tuple(sorted(new_of_old[i] for i in rl)) for rl in ray_lists]
    cone_order = sorted(range(len(found)), key=lambda i: (cone_keys[i], found[i].triangles))
    new_cone = {old: new for new, old in enumerate(cone_order)}
    cones = []
    for old in cone_order:
        facets = []
        for key, _normal, wall in cone_facets[old]:
            a, b = owners[key]
            facets.append(
                PlanarFacet(
                    frozenset(new_of_old[i] for i in key),
                    sparse_to_dense(wall.form, config.num_points),
                    wall.circuit,
                    new_cone[b if a == old else a],
                )
            )
        facets.sort(key=lambda f: sorted(f.rays))
        cones.append(PlanarCone(found[old], cone_keys[old], facets))
    return PlanarFan(
        config,
        [representatives[i] for i in order],
        [quotient_rays[i] for i in order],
        cones,
        seconds,
    )

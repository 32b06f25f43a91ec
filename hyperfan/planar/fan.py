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
>>> fan.rays, [c.ray_indices for c in fan.fan_cones]
(((-1, 1, 1, -1), (1, -1, -1, 1)), [(0,), (1,)])
>>> [c.triangulation.triangles for c in fan.fan_cones]  # lifting 1 and 2 up: diagonal 0-3
[((0, 1, 3), (0, 2, 3)), ((0, 1, 2), (1, 2, 3))]
"""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass
from typing import Any, Optional, Sequence

from ..cached import cached_property
from ..errors import InputError, InternalError
from ..numbers import primitive_integer_vector
from ..numbers.linalg import project_orthogonally, rank, solve, to_fmpq
from ..numbers.signs import facet_candidates, tight_masks
from ..polyhedra import cdd_adapter
from ..polyhedra.cone import Cone
from ..polyhedra.double_description import pointed_cone_incidences
from ..polyhedra.fan import Fan, FanCone, FanFacet
from ..polyhedra.fan_builder import FanBuilder
from .lower_hull import PerturbedHeights, lower_hull_triangulation
from .points import PointConfiguration
from .triangulation import Triangulation, sparse_to_dense
from ..progress import ProgressCallback

__all__ = ["PlanarFan", "secondary_fan", "quotient_cone"]

IntVector = tuple[int, ...]


@dataclass
class QuotientDescription:
    """What one double description says of a triangulation's cone in quotient coordinates:
    the extreme rays in the order it found them, and per facet the tight rays (indices into
    ``rays``), the normal and the wall it comes from.  A working record of the traversal, not
    a second cone type: :class:`~hyperfan.polyhedra.fan_builder.FanBuilder` turns it into the
    fan's :class:`~hyperfan.polyhedra.fan.FanCone`."""

    rays: list[IntVector]
    facets: list[tuple[frozenset[int], IntVector, Any]]


def quotient_cone(config: PointConfiguration, t: Triangulation, method: str = "python") -> QuotientDescription:
    """The cone of a regular triangulation in quotient coordinates (see the module docstring);
    :class:`InternalError` if it is not full-dimensional (``t`` is not regular).

    ``method`` is ``"python"`` (this package's integer double description,
    :func:`~hyperfan.polyhedra.double_description.pointed_cone_incidences`, fast on small
    cones) or ``"cdd"`` (pycddlib's GMP double description); the tests compare the two.
    (About 60 lines: the rows, either double description, then the facets as the maximal
    tight masks, in one pass each.)
    """
    free = config.free_indices
    dim = len(free)
    walls = t.walls()
    if dim == 0:
        return QuotientDescription([], [])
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
        row_masks = tight_masks(rows, rays)
    else:
        rays, row_masks = pointed_cone_incidences(rows, dim)
    facets = []
    for index, mask in facet_candidates(row_masks, len(rays)):
        tight = frozenset(k for k in range(len(rays)) if mask >> k & 1)
        facets.append((tight, rows[index], walls[row_wall[index]]))
    return QuotientDescription(rays, facets)


def _lift(config: PointConfiguration, u: IntVector) -> IntVector:
    h = [0] * config.num_points
    for j, value in zip(config.free_indices, u):
        h[j] = value
    return tuple(h)


def quotient_ray(config: PointConfiguration, ray: Sequence[Any]) -> IntVector:
    """The quotient coordinates of heights ``ray`` (see the module docstring), primitive: the
    heights minus the affine function agreeing with them at the affine basis, at the free
    points."""
    basis = config.affine_basis
    rows = [[to_fmpq(1), *(to_fmpq(x) for x in config.coordinates[i])] for i in basis]
    coefficients = solve(rows, [ray[i] for i in basis])
    if coefficients is None:
        raise InternalError("the affine basis of a point configuration is not affinely independent")
    a, b, c = coefficients
    free = [to_fmpq(ray[j]) - (a + b * to_fmpq(config.coordinates[j][0]) + c * to_fmpq(config.coordinates[j][1])) for j in config.free_indices]
    return primitive_integer_vector(free)


class PlanarFan(Fan):
    """The secondary fan of a planar point configuration (see :func:`secondary_fan`): a
    complete :class:`~hyperfan.polyhedra.fan.Fan` in ``R^n`` with the lineality space of
    affine heights, whose :attr:`fan_cones` carry each maximal cone's regular triangulation
    and each facet's circuit.  ``quotient_rays`` are the rays in quotient coordinates (see the
    module docstring), in the order of ``rays``."""

    support = "complete"
    full_dimensional = True

    def __init__(self, config: PointConfiguration, rays: Sequence[IntVector], quotient_rays: Sequence[IntVector], cones: Sequence[FanCone], seconds: float = 0.0):
        self._init_known(rays, cones, config.lineality, config.num_points)
        self.config = config
        self.quotient_rays = list(quotient_rays)
        self.seconds = seconds

    def __repr__(self) -> str:
        return f"<PlanarFan of {self.config!r}: {len(self.fan_cones)} maximal cones, {len(self.rays)} rays, f-vector {self.f_vector}>"

    @property
    def num_regular(self) -> int:
        """Number of regular triangulations (= maximal cones)."""
        return len(self.fan_cones)

    @property
    def num_fine_regular(self) -> int:
        return sum(1 for c in self.fan_cones if c.triangulation.is_fine)

    def cone_containing(self, point: Sequence[Any]) -> Optional[int]:
        """The maximal cone of the regular triangulation of the heights ``point`` perturbed
        lexicographically (``point + t e_0 + t^2 e_1 + ...``): one exact lower hull
        (:func:`~.lower_hull.lower_hull_triangulation`) and a look-up by triangles, no scan."""
        if len(point) != self.ambient_dim:
            raise InputError(f"heights of this configuration are {self.ambient_dim} numbers, not {len(point)}")
        t = lower_hull_triangulation(self.config, PerturbedHeights(tuple(point)))
        index = self._index_of_triangulation.get(t.triangles)
        if index is None:
            raise InternalError("the lower hull gave a triangulation that is not a maximal cone's of the fan")
        return index

    def gkz_heights(self) -> list[tuple[Any, ...]]:
        """Heights for polytopality (:func:`~hyperfan.polyhedra.polytopal.polytopality` tries
        them before any LP): the GKZ vector of each maximal cone's triangulation, the vertex of
        the secondary polytope whose normal cone it is (``docs/mathematics.md``, section 8)."""
        return [c.triangulation.gkz_vector() for c in self.fan_cones]

    @cached_property
    def _index_of_triangulation(self) -> dict[tuple, int]:
        return {c.triangulation.triangles: k for k, c in enumerate(self.fan_cones)}

    def summary(self) -> dict[str, object]:
        return {
            "points": self.config.num_points,
            "regular triangulations": self.num_regular,
            "fine regular triangulations": self.num_fine_regular,
            "rays (modulo lineality)": len(self.rays),
            "maximal cones": len(self.fan_cones),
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
    return _secondary_fan(config, progress, method)


def _secondary_fan(config: PointConfiguration, progress: ProgressCallback | None, method: str) -> PlanarFan:
    started = time.perf_counter()
    builder = FanBuilder()
    found: list[Triangulation] = []
    known: dict[tuple, int] = {}
    quotient: list[QuotientDescription] = []
    queue: deque[int] = deque()

    def discover(t: Triangulation) -> int:
        known[t.triangles] = len(found)
        found.append(t)
        qc = quotient_cone(config, t, method)
        quotient.append(qc)
        index = builder.add(qc.rays, [tight for tight, _, _ in qc.facets])
        queue.append(index)
        return index

    discover(first_triangulation(config))
    while queue:
        current = queue.popleft()
        qc = quotient[current]
        for i, (tight, normal, _wall) in enumerate(qc.facets):
            if builder.neighbour(current, i) is not None:
                continue
            point = tuple(sum(col) for col in zip(*(qc.rays[k] for k in tight)))
            heights = PerturbedHeights(_lift(config, point), _lift(config, tuple(-x for x in normal)))
            crossed = lower_hull_triangulation(config, heights)
            if crossed.triangles in known:
                raise InternalError("crossing a facet reached a known cone that does not have that facet")
            discover(crossed)
            if builder.neighbour(current, i) is None:
                raise InternalError("the cone across a facet does not have that facet")
        if progress is not None:
            progress(len(found) - len(queue), len(found))
    builder.check_closed()
    _check_opposite_sides(builder, quotient)
    return _canonical_fan(config, builder, found, quotient, time.perf_counter() - started)


def _check_opposite_sides(builder: FanBuilder, quotient: list[QuotientDescription]) -> None:
    """The rays of the other cone at a facet that are not on the facet are strictly on its
    far side."""
    rays_by_id = [None] * len(builder.ray_index)
    for r, i in builder.ray_index.items():
        rays_by_id[i] = r
    for index, qc in enumerate(quotient):
        for i, (_tight, normal, _wall) in enumerate(qc.facets):
            key = builder.facet_keys[index][i]
            other = builder.neighbour(index, i)
            off = [r for r in builder.ray_lists[other] if r not in key]
            if not off or any(sum(a * b for a, b in zip(normal, rays_by_id[r])) >= 0 for r in off):
                raise InternalError("two maximal cones sharing a facet are not on opposite sides of it")


def _canonical_fan(config, builder: FanBuilder, found, quotient, seconds) -> PlanarFan:
    """Rays as projections orthogonal to the lineality space, sorted; cones sorted by their
    ray indices; each facet with its wall's form (in ``R^n``) and circuit."""
    lineality = config.lineality

    def representative(r: IntVector) -> IntVector:
        return project_orthogonally([_lift(config, r)], lineality)[0]

    numbering = builder.numbering(representative)
    n = config.num_points
    cones = []
    for old in numbering.cone_order:
        facets = [
            FanFacet(numbering.facet(old, i), sparse_to_dense(wall.form, n), numbering.neighbour(old, i), circuit=wall.circuit)
            for i, (_tight, _normal, wall) in enumerate(quotient[old].facets)
        ]
        ray_ids = numbering.cone_rays(old)
        cone = Cone([numbering.keys[i] for i in ray_ids], lineality, [f.normal for f in facets], n)
        facets.sort(key=lambda f: sorted(f.rays))
        cones.append(FanCone(cone, ray_ids, facets, found[old]))
    return PlanarFan(config, numbering.keys, numbering.rays, cones, seconds)

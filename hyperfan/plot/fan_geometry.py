"""What the fan pictures draw, computed before anything is drawn (no plotting library here).

A fan of a surface with ``n`` punctures lives in the orthant of ``R^n`` and every cone is
invariant under scaling, so it is seen completely in its *section* by the simplex
``w_1 + ... + w_n = 1`` (thesis, section 5): a ray ``r`` becomes the point ``r / sum(r)``
(exact, barycentric coordinates) and a maximal cone becomes the convex hull of its rays'
points, a polygon for three punctures, a polytope for four.  Everything here is exact
(``Fraction``) except the drawing coordinates, which are floats.

>>> from hyperfan.surface.library import thrice_punctured_sphere
>>> from hyperfan.secondary.traversal import secondary_fan
>>> data = FanSection(secondary_fan(thrice_punctured_sphere()))
>>> section = data.section_polygons()
>>> len(section), sum(p.area for p in section)
(4, Fraction(1, 1))
>>> sorted(data.facet_flip_counts().values())
[(1, 1), (1, 1), (1, 1)]

Facets are "marked with the number of flips they need": for every interior facet, the
number of edges weakly Delaunay on it as seen from each of its two cones (the thesis'
count; the two sides can differ when a cone's triangulation has an edge with a trivial
inequality).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any, Sequence

from ..cached import cached_property
from ..errors import FormatError

__all__ = [
    "FanSection",
    "SectionPolygon",
    "SectionPolytope",
    "cone_letters",
    "simplex_point",
    "face_projection",
    "greedy_colouring",
]

# Corners of the 2-simplex on the page: puncture 0 on top, 1 bottom left, 2 bottom right
# (the thesis draws its fans as an equilateral triangle standing on one side).
TRIANGLE = ((0.5, math.sqrt(3) / 2), (0.0, 0.0), (1.0, 0.0))
# Corners of the regular 3-simplex in space.
TETRAHEDRON = (
    (1.0, 1.0, 1.0),
    (1.0, -1.0, -1.0),
    (-1.0, 1.0, -1.0),
    (-1.0, -1.0, 1.0),
)


def cone_letters(count: int) -> list[str]:
    """``A, B, ..., Z, AA, AB, ...``: the names the pictures give to maximal cones."""
    names = []
    for i in range(count):
        name = ""
        i += 1
        while i:
            i, r = divmod(i - 1, 26)
            name = chr(65 + r) + name
        names.append(name)
    return names


def simplex_point(ray: Sequence[int]) -> tuple[Fraction, ...]:
    """The section point ``r / sum(r)`` of a ray, exactly."""
    total = sum(ray)
    if total <= 0:
        raise FormatError(f"ray {list(ray)} is not in the positive orthant")
    return tuple(Fraction(x, total) for x in ray)


def to_page(point: Sequence[Fraction], corners: Sequence[Sequence[float]]) -> tuple[float, ...]:
    """Barycentric coordinates to drawing coordinates (floats: pictures only)."""
    dim = len(corners[0])
    return tuple(sum(float(b) * corner[k] for b, corner in zip(point, corners)) for k in range(dim))


def face_projection(point: Sequence[Fraction], vertex: int) -> tuple[Fraction, ...]:
    """Orthogonal projection of a point of the regular 3-simplex onto the face opposite
    ``vertex`` (the thesis' figures 17-18), in barycentric coordinates of that face: the
    opposite vertex goes to the face's centre, ``b_i + b_vertex / 3`` for the other three."""
    third = point[vertex] / 3
    return tuple(b + third for i, b in enumerate(point) if i != vertex)


def _det3(a, b, c) -> Fraction:
    return (
        a[0] * (b[1] * c[2] - b[2] * c[1])
        - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
    )


@dataclass(frozen=True)
class SectionPolygon:
    """A maximal cone of a fan in R^3, cut by the simplex: a convex polygon."""

    cone: int
    label: str
    rays: tuple[int, ...]  # in boundary order (counter-clockwise on the page)
    points: tuple[tuple[Fraction, ...], ...]  # barycentric, exact
    area: Fraction  # as a fraction of the simplex's area, exact

    def page_points(self) -> list[tuple[float, float]]:
        return [to_page(p, TRIANGLE) for p in self.points]  # type: ignore[misc]

    def centroid(self) -> tuple[float, float]:
        """The area centroid on the page (where the label goes)."""
        pts = self.page_points()
        if len(pts) < 3:
            return pts[0]
        ax = ay = total = 0.0
        for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
            cross = x0 * y1 - x1 * y0
            total += cross
            ax += (x0 + x1) * cross
            ay += (y0 + y1) * cross
        if abs(total) < 1e-15:
            return (sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts))
        return (ax / (3 * total), ay / (3 * total))


@dataclass(frozen=True)
class SectionPolytope:
    """A maximal cone of a fan in R^4, cut by the simplex: a convex polytope, by its faces;
    ``points`` are the section points of all the fan's rays (barycentric, exact)."""

    cone: int
    label: str
    rays: tuple[int, ...]
    faces: tuple[tuple[int, ...], ...]  # each facet's rays in cyclic order
    points: Sequence[tuple[Fraction, ...]] = field(repr=False, compare=False)

    @cached_property
    def volume(self) -> Fraction:
        """The volume as a fraction of the simplex's, exactly (computed when asked: the
        pictures do not need it, and it is most of the cost of a section of 10^3 cones)."""
        points = self.points
        centre = tuple(sum(points[i][k] for i in self.rays) / len(self.rays) for k in range(4))
        volume = Fraction(0)
        for face in self.faces:
            a = points[face[0]]
            for b, c in zip((points[i] for i in face[1:-1]), (points[i] for i in face[2:])):
                # volume of the tetrahedron (centre, a, b, c) in barycentric coordinates 1..3,
                # as a fraction of the simplex's volume (which is 1/6 there)
                vectors = [[x[k] - centre[k] for k in (1, 2, 3)] for x in (a, b, c)]
                volume += abs(_det3(*vectors))
        return volume


class FanSection:
    """What the pictures of a fan draw: its section by the simplex, exactly, and its facets'
    flip counts (the fan is any :class:`~hyperfan.polyhedra.fan.Fan` in the orthant; a
    surface fan's facets know their flips, a plain fan's count none)."""

    def __init__(self, fan: Any):
        from ..polyhedra.fan import Fan
        from ..polyhedra.section import CoordinateSection

        self.cut: CoordinateSection | None = None  # the section by fixed coordinates drawn, if any
        if isinstance(fan, CoordinateSection):  # drawn as a fan of the free coordinates
            self.cut = fan
            self.original = FanSection(fan.original)
            fan = fan.fan
        if not isinstance(fan, Fan):
            raise TypeError(f"the pictures draw a Fan (hyperfan.read_fan reads one from a file), not {type(fan).__name__}")
        self.fan = fan
        self.ambient_dim: int = fan.ambient_dim
        self.rays: tuple[tuple[int, ...], ...] = fan.rays
        self.cones = fan.fan_cones
        self.surface = getattr(fan, "surface", None)
        # a planar point set's fan (or any fan with a lineality space): its cones live modulo
        # the lineality space, and every wall is crossed by one bistellar flip (its circuit)
        from ..planar.fan import PlanarFan

        self.planar: bool = isinstance(fan, PlanarFan) or bool(fan.lineality)
        self.labels = cone_letters(len(self.cones))
        # the coordinates the corners of the simplex stand for (w0, w1, ...)
        self.corner_names = [f"w{i}" for i in range(self.ambient_dim)]
        if self.cut is not None:
            self.surface = self.original.surface
            self.planar = self.original.planar
            self.labels = [self.original.labels[i] for i in self.cut.cones]
            self.corner_names = [f"w{i}" for i in self.cut.free]

    def section_text(self) -> str:
        """What the section fixes ("w4 = 1/5, w5 = 1/5"), empty for a fan drawn whole."""
        if self.cut is None:
            return ""
        return ", ".join(f"w{j} = {c}" for j, c in sorted(self.cut.fixed.items()))

    @property
    def f_vector(self) -> tuple[int, ...]:
        return self.fan.f_vector

    @classmethod
    def coerce(cls, fan: Any) -> "FanSection":
        """From a FanSection, a :class:`~hyperfan.polyhedra.fan.Fan` or a path to a fan file."""
        if isinstance(fan, FanSection):
            return fan
        if isinstance(fan, (str, Path)):
            from ..io import read_fan

            fan = read_fan(fan)
        return cls(fan)

    # -- facets -----------------------------------------------------------------------------

    def interior_facets(self) -> dict[frozenset[int], list[tuple[int, Any]]]:
        """Each interior facet (as its set of rays) with the (cone index, facet record) pairs having it."""
        if "_interior" in self.__dict__:
            return self.__dict__["_interior"]
        result: dict[frozenset[int], list[tuple[int, Any]]] = {}
        for index, cone in enumerate(self.cones):
            for facet in cone.facets:
                if facet.neighbour is not None:
                    result.setdefault(facet.rays, []).append((index, facet))
        self.__dict__["_interior"] = result
        return result

    def flips_across(self, facet: Any) -> int:
        """The number of flips crossing a facet takes: the edges weakly Delaunay on it
        (surfaces), or the one bistellar flip along its circuit (planar fans)."""
        return 1 if self.planar else len(facet.weakly_delaunay)

    def facet_flip_counts(self) -> dict[frozenset[int], tuple[int, ...]]:
        """For each interior facet, the number of edges weakly Delaunay on it as seen from each
        of its cones (sorted by cone index)."""
        return {
            rays: tuple(self.flips_across(f) for _, f in sorted(sides, key=lambda s: s[0]))
            for rays, sides in self.interior_facets().items()
        }

    def dual_graph(self) -> list[tuple[int, int, int]]:
        """Edges ``(cone, cone, flips)`` between maximal cones sharing a facet; ``flips`` is the
        larger of the two sides' counts."""
        edges = []
        for rays, sides in self.interior_facets().items():
            cones = sorted({c for c, _ in sides})
            if len(cones) == 2:
                edges.append((cones[0], cones[1], max(self.flips_across(f) for _, f in sides)))
        return sorted(edges)

    def noncommuting_facets(self) -> set[frozenset[int]]:
        """The interior facets (as sets of rays) whose flips do not commute (thesis, 5.2):
        asked of the surface fan, or of the fan a section cuts (through the facets the
        section's facets lie in); empty for other fans."""
        if self.cut is not None:
            found = self.original.noncommuting_facets()
            return {record.rays for k, cone in enumerate(self.cones) for record, whole in zip(cone.facets, self.cut.facets[k])
                    if whole in found and record.neighbour is not None}
        ask = getattr(self.fan, "facets_with_noncommuting_flips", None)
        return set(ask()) if ask is not None else set()

    def cone_orbits(self) -> list[int]:
        """For each maximal cone, the index of its orbit under the symmetries of the fan: the
        permutations of the punctures by the surface's isometries (those of the orbit traversal
        when it was one), acting on the rays; every cone its own orbit for other fans.  Orbits
        are numbered by their first cone."""
        count = len(self.cones)
        group = []
        if self.cut is None and self.surface is not None:
            orbits = getattr(self.fan, "orbits", None)
            if orbits is not None:
                group = list(orbits.permutations)
            else:
                from ..secondary.isometries import isometry_group

                group = isometry_group(self.surface).permutations
        if not group:
            return list(range(count))
        from ..secondary.isometries import act

        index = {r: i for i, r in enumerate(self.rays)}
        of_rays = {frozenset(c.ray_indices): k for k, c in enumerate(self.cones)}
        orbit = [-1] * count
        for k, cone in enumerate(self.cones):
            if orbit[k] >= 0:
                continue
            for sigma in group:
                image = frozenset(index[act(sigma, self.rays[r])] for r in cone.ray_indices)
                orbit[of_rays[image]] = k
        return orbit

    def triangulation_text(self, cone: int) -> str:
        tri = self.cones[cone].triangulation
        if tri is None:
            return "?"
        if not hasattr(tri, "num_punctures"):  # a planar triangulation: triangles of point indices
            return " ".join("(" + ",".join(map(str, triangle)) + ")" for triangle in tri.triangles)
        from ..surface.formats import to_data

        text = to_data(tri)["triangulation"]
        removed = self.cones[cone].removed_edges
        if removed:
            text += "  (weakly Delaunay on the whole cone: " + " ".join(map(str, removed)) + ")"
        return text

    # -- sections ---------------------------------------------------------------------------

    def section_points(self) -> list[tuple[Fraction, ...]]:
        return [simplex_point(r) for r in self.rays]

    def section_polygons(self) -> list[SectionPolygon]:
        """The maximal cones of a 3-dimensional fan as polygons in the 2-simplex."""
        if self.ambient_dim != 3:
            raise FormatError(f"polygons are the section of a fan in R^3; this fan is in R^{self.ambient_dim}")
        if "_polygons" in self.__dict__:
            return self.__dict__["_polygons"]
        points = self.section_points()
        polygons = []
        for index, cone in enumerate(self.cones):
            order = _polygon_order(cone, points)
            pts = tuple(points[i] for i in order)
            twice = sum(p[1] * q[2] - q[1] * p[2] for p, q in zip(pts, pts[1:] + pts[:1]))
            if twice < 0:
                order, pts, twice = order[::-1], pts[::-1], -twice
            polygons.append(SectionPolygon(index, self.labels[index], tuple(order), pts, twice))
        self.__dict__["_polygons"] = polygons
        return polygons

    def section_edges(self) -> list[tuple[int, int]]:
        """The 2-dimensional cones of the fan (pairs of rays), which the section draws as
        segments (n = 3) or as edges of the polytopes (n = 4)."""
        edges: set[tuple[int, int]] = set()
        if self.ambient_dim == 3:
            for p in self.section_polygons():
                for a, b in zip(p.rays, p.rays[1:] + p.rays[:1]):
                    edges.add((min(a, b), max(a, b)))
        elif self.ambient_dim == 4:
            for poly in self.section_polytopes():
                for face in poly.faces:
                    for a, b in zip(face, face[1:] + face[:1]):
                        edges.add((min(a, b), max(a, b)))
        return sorted(edges)

    def section_polytopes(self) -> list[SectionPolytope]:
        """The maximal cones of a 4-dimensional fan as polytopes in the 3-simplex."""
        if self.ambient_dim != 4:
            raise FormatError(f"polytopes are drawn for fans in R^4; this fan is in R^{self.ambient_dim}")
        if "_polytopes" in self.__dict__:
            return self.__dict__["_polytopes"]
        points = self.section_points()
        result = []
        for index, cone in enumerate(self.cones):
            faces = []
            for facet in cone.facets:
                faces.append(_order_face(tuple(sorted(facet.rays)), points))
            if not faces:
                raise FormatError(f"cone {index} has no facets in the fan file; cannot draw its polytope")
            result.append(SectionPolytope(index, self.labels[index], tuple(sorted(cone.ray_indices)), tuple(faces), points))
        self.__dict__["_polytopes"] = result
        return result


def _polygon_order(cone: Any, points: list[tuple[Fraction, ...]]) -> list[int]:
    """The rays of a 2-dimensional section polygon in cyclic order, from the facets (pairs
    of rays), else by angle."""
    rays = sorted(cone.ray_indices)
    pairs = [tuple(sorted(f.rays)) for f in cone.facets if len(f.rays) == 2]
    if len(pairs) == len(rays) >= 3:
        neighbours: dict[int, list[int]] = {}
        for a, b in pairs:
            neighbours.setdefault(a, []).append(b)
            neighbours.setdefault(b, []).append(a)
        order = [pairs[0][0]]
        previous = None
        while len(order) < len(rays):
            here = order[-1]
            step = [x for x in neighbours[here] if x != previous][0]
            previous = here
            order.append(step)
        return order
    return _angle_order(rays, [to_page(points[i], TRIANGLE) for i in rays])


def _angle_order(ids: list[int], page: list[tuple[float, ...]]) -> list[int]:
    cx = sum(p[0] for p in page) / len(page)
    cy = sum(p[1] for p in page) / len(page)
    keyed = sorted(zip(ids, page), key=lambda item: math.atan2(item[1][1] - cy, item[1][0] - cx))
    return [i for i, _ in keyed]


def _order_face(face: tuple[int, ...], points: list[tuple[Fraction, ...]]) -> tuple[int, ...]:
    """The vertices of a planar convex polygon in space (a facet of a section polytope) in
    cyclic order (floats only to sort)."""
    if len(face) <= 3:
        return face
    xyz = [to_page(points[i], TETRAHEDRON) for i in face]
    centre = [sum(p[k] for p in xyz) / len(xyz) for k in range(3)]
    rel = [[p[k] - centre[k] for k in range(3)] for p in xyz]
    u = max(rel, key=lambda v: sum(x * x for x in v))
    normal = [0.0, 0.0, 0.0]
    for v in rel:  # the largest cross product with u is a good plane normal
        cross = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        if sum(x * x for x in cross) > sum(x * x for x in normal):
            normal = cross
    w = [normal[1] * u[2] - normal[2] * u[1], normal[2] * u[0] - normal[0] * u[2], normal[0] * u[1] - normal[1] * u[0]]
    angles = [math.atan2(sum(a * b for a, b in zip(v, w)), sum(a * b for a, b in zip(v, u))) for v in rel]
    return tuple(i for _, i in sorted(zip(angles, face)))


def greedy_colouring(count: int, edges: Sequence[tuple[int, int, int]] | Sequence[tuple[int, int]]) -> list[int]:
    """Colours (small integers) for the cones so that cones sharing a facet differ
    (Welsh-Powell: most neighbours first)."""
    neighbours: list[set[int]] = [set() for _ in range(count)]
    for edge in edges:
        a, b = edge[0], edge[1]
        neighbours[a].add(b)
        neighbours[b].add(a)
    colour = [-1] * count
    for v in sorted(range(count), key=lambda v: (-len(neighbours[v]), v)):
        used = {colour[u] for u in neighbours[v]}
        colour[v] = next(c for c in range(count + 1) if c not in used)
    return colour

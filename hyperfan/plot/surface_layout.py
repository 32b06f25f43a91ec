"""Where the pictures of a triangulated surface put its triangles (no plotting library here).

A *development* cuts the surface open into a disk: every triangle is placed exactly once,
glued to the ones placed before it along one edge (breadth first over the dual graph).  The
disk's corners are *copies* of punctures; its sides are glued in pairs to give the surface
back.  Two layouts of the same development are drawn:

* :func:`topological_positions` (thesis, figures 5, 7, 9, 11): the disk as a convex polygon
  with straight sides.  When some puncture has at most one corner in each triangle (the
  centre of a polygon coned to its centre, as the thesis draws the hexagonal torus), the
  development starts with all triangles around it, which then sits inside the disk; that
  is figure 9's hexagon.
* :func:`hyperbolic_development` (figures 2, 3): the decorated ideal triangles developed into
  the Poincaré disk from the Penner lengths, with their horocycles.  A decorated ideal point
  is a vector ``u`` on the future light cone of ``R^{2,1}`` (form ``-x0 y0 + x1 y1 + x2 y2``),
  its horocycle ``{p in H^2 : <p, u> = -1}``; the thesis' length ``l = exp(delta / 2)`` of
  the edge between ``u`` and ``v`` is ``sqrt(-<u, v> / 2)``.  Given an edge ``u, v`` and the
  lengths ``a = l(v, w)``, ``b = l(u, w)`` of the triangle on one side, the third vertex is
  ``w = (a^2 u + b^2 v) / c^2 +- (2ab / c) n`` with ``c = l(u, v)`` and ``n`` the unit normal
  of the plane of ``u, v``; the sign puts ``w`` on the other side from the triangle already
  there.  In the disk, ``u`` is the boundary point ``(u1, u2) / u0`` and its horocycle the
  circle tangent there with radius ``1 / (u0 + 1)``.

Floats are used throughout: this is for drawing.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

from ..surface.triangulation import DecoratedTriangulation

__all__ = [
    "Development",
    "PlacedFace",
    "develop",
    "topological_positions",
    "hyperbolic_development",
    "HyperbolicPicture",
    "minkowski",
    "penner_length",
    "geodesic_arc",
]


@dataclass(frozen=True)
class PlacedFace:
    face: int  # index into the triangulation's faces
    half_edges: tuple[int, int, int]  # counter-clockwise
    corners: tuple[int, int, int]  # the copy at the tail of each half-edge


@dataclass
class Development:
    triangulation: DecoratedTriangulation
    copies: list[int] = field(default_factory=list)  # the puncture of each copy
    faces: list[PlacedFace] = field(default_factory=list)
    inner: set[int] = field(default_factory=set)  # half-edges glued inside the disk
    centre: int | None = None  # the copy inside the disk, if any

    def ends(self, h: int) -> tuple[int, int]:
        """Tail and head copies of half-edge ``h`` (each half-edge is placed once)."""
        for pf in self.faces:
            if h in pf.half_edges:
                i = pf.half_edges.index(h)
                return pf.corners[i], pf.corners[(i + 1) % 3]
        raise KeyError(h)

    def boundary(self) -> list[int]:
        """The half-edges along the disk's boundary, counter-clockwise, starting at the one
        leaving copy 1 (copy 0 when it is the centre, else the first corner)."""
        leaving: dict[int, int] = {}
        for pf in self.faces:
            for i, h in enumerate(pf.half_edges):
                if h not in self.inner:
                    leaving[pf.corners[i]] = h
        if not leaving:
            return []
        start = 1 if self.centre == 0 and 1 in leaving else min(leaving)
        cycle = [leaving[start]]
        while True:
            head = self.ends(cycle[-1])[1]
            h = leaving[head]
            if h == cycle[0]:
                return cycle
            cycle.append(h)

    def edges(self) -> list[tuple[int, int, int]]:
        """Every segment of the picture: ``(half-edge, tail copy, head copy)``; an edge glued
        inside the disk appears once, a boundary edge once per side."""
        result = []
        for pf in self.faces:
            for i, h in enumerate(pf.half_edges):
                if h in self.inner and h < 0:
                    continue
                result.append((h, pf.corners[i], pf.corners[(i + 1) % 3]))
        return result


def _rotated(face: tuple[int, int, int], first: int) -> tuple[int, int, int]:
    i = face.index(first)
    return face[i:] + face[:i]  # type: ignore[return-value]


def star_centre(t: DecoratedTriangulation) -> int | None:
    """A puncture with at least three corners, at most one in each triangle, and the most
    corners among such, the last one on ties (the centre of a polygon coned to its centre
    is numbered last by the scanning rule); ``None`` if there is none."""
    best = None
    for v in range(t.num_punctures):
        corners = [h for h in t.half_edges if t.tail(h) == v]
        faces = {t.face(h) for h in corners}
        if len(corners) >= 3 and len(faces) == len(corners):
            if best is None or len(corners) >= best[0]:
                best = (len(corners), v)
    return None if best is None else best[1]


def dual_centre(t: DecoratedTriangulation) -> int:
    """The triangle from which breadth-first search reaches all others soonest."""
    best = (math.inf, 0)
    for root in range(t.num_faces):
        depth = {root: 0}
        queue = deque([root])
        while queue:
            f = queue.popleft()
            for h in t.faces[f]:
                g = t.face(~h)
                if g not in depth:
                    depth[g] = depth[f] + 1
                    queue.append(g)
        best = min(best, (max(depth.values()), root))
    return best[1]


def develop(t: DecoratedTriangulation, star: bool | int = True, root: int | None = None) -> Development:
    """Cut ``t`` open into a disk (see the module docstring).  ``star=True`` starts with the
    triangles around :func:`star_centre` when there is one (``star=v``: around puncture v,
    which must have at most one corner in each triangle); otherwise (or with ``star=False``)
    breadth first from ``root`` (default :func:`dual_centre`).

    Long because the star start and the breadth-first growth share the placement of a
    triangle against an already placed edge, which stays inline in the loop."""
    dev = Development(t)
    placed: set[int] = set()
    queue: deque[int] = deque()

    def new_copy(puncture: int) -> int:
        dev.copies.append(puncture)
        return len(dev.copies) - 1

    def place(face: int, first: int, tail: int, head: int, third: int | None = None) -> None:
        hs = _rotated(t.faces[face], first)
        if third is None:
            third = new_copy(t.tail(hs[2]))
        dev.faces.append(PlacedFace(face, hs, (tail, head, third)))
        placed.add(face)
        queue.extend(hs)

    if star is True:
        centre = star_centre(t)
    elif star is False or star is None:
        centre = None
    else:
        centre = int(star)
        corners = [h for h in t.half_edges if t.tail(h) == centre]
        if len(corners) < 3 or len({t.face(h) for h in corners}) < len(corners):
            raise ValueError(
                f"puncture {centre} cannot be the centre: it needs at least three corners, at most one in each triangle"
            )
    if centre is not None:
        h = first = next(g for face in t.faces for g in face if t.tail(g) == centre)
        c0 = new_copy(centre)
        dev.centre = c0
        first_head = new_copy(t.head(h))
        tail_copy, head_copy = c0, first_head
        while True:
            face = t.face(h)
            c = t.prev(h)
            closing = ~c == first
            place(face, h, tail_copy, head_copy, first_head if closing else None)
            third = dev.faces[-1].corners[2]
            dev.inner.update((c, ~c))
            if closing:
                break
            h, head_copy = ~c, third
    else:
        start = dual_centre(t) if root is None else root
        a, b, _ = t.faces[start]
        place(start, a, new_copy(t.tail(a)), new_copy(t.tail(b)))
    while queue:
        h = queue.popleft()
        face = t.face(~h)
        if face in placed:
            continue
        tail, head = dev.ends(h)
        place(face, ~h, head, tail)
        dev.inner.update((h, ~h))
    return dev


def topological_positions(dev: Development) -> list[tuple[float, float]]:
    """Corners of the disk on a circle, evenly, counter-clockwise from the top; the centre (if
    any) at the mean of its neighbours."""
    boundary = dev.boundary()
    positions: list[tuple[float, float]] = [(0.0, 0.0)] * len(dev.copies)
    m = len(boundary)
    for j, h in enumerate(boundary):
        angle = math.pi / 2 + 2 * math.pi * j / m
        positions[dev.ends(h)[0]] = (math.cos(angle), math.sin(angle))
    if dev.centre is not None:
        around = {pf.corners[1] for pf in dev.faces if pf.corners[0] == dev.centre}
        positions[dev.centre] = (
            sum(positions[c][0] for c in around) / len(around),
            sum(positions[c][1] for c in around) / len(around),
        )
    return positions


# -- the hyperbolic development -----------------------------------------------------------------

Vector = tuple[float, float, float]


def minkowski(u: Vector, v: Vector) -> float:
    return -u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def penner_length(u: Vector, v: Vector) -> float:
    """The thesis' length ``exp(delta / 2)`` between the horocycles of two light-cone vectors."""
    return math.sqrt(max(-minkowski(u, v), 0.0) / 2)


def _normal(u: Vector, v: Vector) -> Vector:
    cross = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    n = (-cross[0], cross[1], cross[2])  # Minkowski-orthogonal to u and v
    norm = math.sqrt(minkowski(n, n))
    return (n[0] / norm, n[1] / norm, n[2] / norm)


@dataclass
class HyperbolicPicture:
    """The development in the Poincaré disk: per copy its light-cone vector, its ideal point and
    its horocycle (centre, radius)."""

    development: Development
    vectors: list[Vector]

    def ideal_point(self, copy: int) -> tuple[float, float]:
        u = self.vectors[copy]
        return (u[1] / u[0], u[2] / u[0])

    def horocycle(self, copy: int) -> tuple[tuple[float, float], float]:
        u = self.vectors[copy]
        x, y = self.ideal_point(copy)
        k = u[0] / (u[0] + 1)
        return (k * x, k * y), 1 / (u[0] + 1)


def hyperbolic_development(t: DecoratedTriangulation, root: int | None = None) -> HyperbolicPicture:
    """Develop the decorated ideal triangles of ``t`` into the hyperbolic plane from its Penner
    lengths (breadth first, so the picture is a fundamental domain)."""
    dev = develop(t, star=False, root=root)
    length = [float(x) for x in t.lengths]
    vectors: list[Vector | None] = [None] * len(dev.copies)
    first = dev.faces[0]
    la, lb, lc = (length[t.edge(h)] for h in first.half_edges)  # sides A->B, B->C, C->A
    scales = (2 / math.sqrt(3) * la * lc / lb, 2 / math.sqrt(3) * la * lb / lc, 2 / math.sqrt(3) * lb * lc / la)
    for k, (copy, s) in enumerate(zip(first.corners, scales)):
        angle = math.pi / 2 + 2 * math.pi * k / 3
        vectors[copy] = (s, s * math.cos(angle), s * math.sin(angle))
    third_of: dict[int, int] = {}  # half-edge -> the copy opposite it in its placed face
    for pf in dev.faces:
        for i, h in enumerate(pf.half_edges):
            third_of[h] = pf.corners[(i + 2) % 3]
    for pf in dev.faces[1:]:
        h, x, y = pf.half_edges  # h = ~(the half-edge it is glued to), from Q to P
        q, p, w = pf.corners
        uq, up = vectors[q], vectors[p]
        assert uq is not None and up is not None
        c2 = -minkowski(up, uq) / 2
        lx, ly = length[t.edge(x)], length[t.edge(y)]  # x: P -> W, y: W -> Q
        alpha, beta = ly * ly / c2, lx * lx / c2  # coefficients of up and uq
        n = _normal(up, uq)
        gamma = 2 * lx * ly / math.sqrt(c2)
        z = vectors[third_of[~h]]
        assert z is not None
        if minkowski(n, z) > 0:
            gamma = -gamma
        vectors[w] = tuple(alpha * a + beta * b + gamma * c for a, b, c in zip(up, uq, n))  # type: ignore[assignment]
    return HyperbolicPicture(dev, vectors)  # type: ignore[arg-type]


def geodesic_arc(p: tuple[float, float], q: tuple[float, float], samples: int = 48) -> list[tuple[float, float]]:
    """Points along the hyperbolic geodesic between two ideal points of the Poincaré disk (an arc
    of the circle orthogonal to the boundary, or a diameter)."""
    dot = p[0] * q[0] + p[1] * q[1]
    if dot < -1 + 1e-12 or abs(p[0] * q[1] - p[1] * q[0]) < 1e-12:
        return [(p[0] + (q[0] - p[0]) * s / samples, p[1] + (q[1] - p[1]) * s / samples) for s in range(samples + 1)]
    cx, cy = (p[0] + q[0]) / (1 + dot), (p[1] + q[1]) / (1 + dot)
    radius = math.sqrt(max(cx * cx + cy * cy - 1, 0.0))
    a0 = math.atan2(p[1] - cy, p[0] - cx)
    a1 = math.atan2(q[1] - cy, q[0] - cx)
    sweep = (a1 - a0 + math.pi) % (2 * math.pi) - math.pi  # the short way round: inside the disk
    return [(cx + radius * math.cos(a0 + sweep * s / samples), cy + radius * math.sin(a0 + sweep * s / samples)) for s in range(samples + 1)]

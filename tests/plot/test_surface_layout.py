"""Where the surface pictures put triangles: the development, and the Poincaré disk geometry
checked against the Penner lengths and the pseudo-angles (thesis, formula (1))."""

from __future__ import annotations

import math

import pytest

from hyperfan.plot.surface_layout import (
    develop,
    geodesic_arc,
    hyperbolic_development,
    penner_length,
    star_centre,
    topological_positions,
)
from hyperfan.surface import library

SURFACES = {
    "pin-cushion": library.thrice_punctured_sphere(),
    "two cones": library.thrice_punctured_sphere().flip(0),
    "hexagonal torus": library.hexagonal_torus(),
    "tetrahedron": library.tetrahedron(["1", "2", "3", "4", "5", "6"]),
    "square torus": library.square_torus(),
    "random": library.random_surface(1, 3, seed=7),
    "random genus 2": library.random_surface(2, 2, seed=3),
}


@pytest.mark.parametrize("name", SURFACES)
def test_development_is_a_disk_of_all_triangles(name):
    t = SURFACES[name]
    for star in (True, False):
        dev = develop(t, star=star)
        assert sorted(pf.face for pf in dev.faces) == list(range(t.num_faces))
        boundary = dev.boundary()
        inner_edges = {t.edge(h) for h in dev.inner}
        # every edge is glued inside the disk, or appears twice on its boundary (as e and ~e)
        assert len(boundary) + len(dev.inner) == 2 * t.num_edges
        assert sorted(t.edge(h) for h in boundary) == sorted(
            e for e in range(t.num_edges) if e not in inner_edges for _ in range(2)
        )
        # boundary is a cycle through the corners, Euler characteristic of a disk is 1
        assert len(dev.copies) - (len(boundary) + len(dev.inner) // 2) + t.num_faces == 1
        for pf in dev.faces:
            assert [dev.copies[c] for c in pf.corners] == [t.tail(h) for h in pf.half_edges]
        positions = topological_positions(dev)
        assert len(positions) == len(dev.copies)


def test_hexagonal_torus_is_drawn_as_figure_9():
    t = library.hexagonal_torus()
    assert star_centre(t) == 2  # the centre of the hexagon
    dev = develop(t)
    assert len(dev.boundary()) == 6 and dev.copies[dev.centre] == 2
    positions = topological_positions(dev)
    top = max(range(len(positions)), key=lambda c: positions[c][1])
    spoke_to_top = [h for pf in dev.faces for i, h in enumerate(pf.half_edges)
                    if pf.corners[i] == dev.centre and pf.corners[(i + 1) % 3] == top]
    assert spoke_to_top == [3]  # the topmost vertical edge of figure 9 (notebook 5.2)


@pytest.mark.parametrize("name", SURFACES)
def test_developed_lengths_are_the_penner_lengths(name):
    t = SURFACES[name]
    picture = hyperbolic_development(t)
    for h, a, b in picture.development.edges():
        assert penner_length(picture.vectors[a], picture.vectors[b]) == pytest.approx(float(t.length(h)), rel=1e-9)
    for u in picture.vectors:
        assert -u[0] ** 2 + u[1] ** 2 + u[2] ** 2 == pytest.approx(0, abs=1e-9 * u[0] ** 2)  # on the light cone
        assert u[0] > 0


def _reflect(point, a, b):
    """Reflection of ``point`` in the line through ``a`` and ``b``."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    s = ((point[0] - a[0]) * dx + (point[1] - a[1]) * dy) / (dx * dx + dy * dy)
    fx, fy = a[0] + s * dx, a[1] + s * dy
    return (2 * fx - point[0], 2 * fy - point[1])


def _horocyclic_length(centre, radius, xi, p, q, steps=4000):
    """Hyperbolic length of the arc of the horocycle (a Euclidean circle) from p to q that does
    not pass through its base point xi, by the disk metric 2|dz| / (1 - |z|^2)."""
    angle = lambda z: math.atan2(z[1] - centre[1], z[0] - centre[0])
    a0, a1, ax = angle(p), angle(q), angle(xi)
    sweep = (a1 - a0) % (2 * math.pi)
    if (ax - a0) % (2 * math.pi) < sweep:  # the base point is on this arc: go the other way
        sweep -= 2 * math.pi
    total = 0.0
    for k in range(steps):
        theta = a0 + sweep * (k + 0.5) / steps
        z = (centre[0] + radius * math.cos(theta), centre[1] + radius * math.sin(theta))
        total += 2 * radius * abs(sweep) / steps / (1 - z[0] ** 2 - z[1] ** 2)
    return total


@pytest.mark.parametrize("name", ["pin-cushion", "tetrahedron", "random"])
def test_horocycles_cut_the_pseudo_angles(name):
    """Inside each ideal triangle, the horocycle at a corner has the length ``c = l(opposite) /
    (l(one side) l(other side))`` (formula (1)): measured on the drawn circles."""
    t = SURFACES[name]
    picture = hyperbolic_development(t)
    for pf in picture.development.faces[:3]:
        for i, h in enumerate(pf.half_edges):
            corner_copy = pf.corners[(i + 2) % 3]  # the corner opposite h
            a, b = pf.corners[i], pf.corners[(i + 1) % 3]
            xi = picture.ideal_point(corner_copy)
            centre, radius = picture.horocycle(corner_copy)
            cuts = []
            for other in (a, b):
                eta = picture.ideal_point(other)
                dot = xi[0] * eta[0] + xi[1] * eta[1]
                geodesic_centre = ((xi[0] + eta[0]) / (1 + dot), (xi[1] + eta[1]) / (1 + dot))
                cuts.append(_reflect(xi, centre, geodesic_centre))
            measured = _horocyclic_length(centre, radius, xi, *cuts)
            assert measured == pytest.approx(float(t.corner(h)), rel=1e-4)


def test_horocycles_of_length_one_touch():
    t = library.tetrahedron(["1", "2", "1/2", "1", "1", "1"])
    picture = hyperbolic_development(t)
    for h, a, b in picture.development.edges():
        (ca, ra), (cb, rb) = picture.horocycle(a), picture.horocycle(b)
        gap = math.dist(ca, cb) - (ra + rb)
        length = float(t.length(h))
        if length == 1:
            assert gap == pytest.approx(0, abs=1e-9)
        elif length > 1:
            assert gap > 1e-6
        else:
            assert gap < -1e-6


def test_geodesic_arcs_meet_the_circle_at_right_angles():
    p, q = (1.0, 0.0), (0.0, 1.0)
    arc = geodesic_arc(p, q)
    assert arc[0] == pytest.approx(p) and arc[-1] == pytest.approx(q)
    assert all(math.hypot(*z) <= 1 + 1e-12 for z in arc)
    assert math.hypot(*arc[len(arc) // 2]) == pytest.approx(math.sqrt(2) - 1)
    straight = geodesic_arc((1.0, 0.0), (-1.0, 0.0))
    assert all(abs(z[1]) < 1e-12 for z in straight)

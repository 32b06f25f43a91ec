"""Pictures of one decorated triangulation (matplotlib; ``pip install 'hyperfan[plot]'``).

Two panels (see :mod:`.surface_layout` for the geometry):

* **the triangulated surface** (thesis, figures 5, 7, 9, 11): the surface cut open into a
  polygon of triangles; every edge carries its label and an arrow in the direction of the
  half-edge ``e`` (from its tail to its head; ``~e`` runs against the arrow).  The polygon's
  sides are glued in pairs: the two sides of one edge have the same label and the same
  colour, and their arrows are glued onto each other.  Corners carry the puncture numbers.
* **the Poincaré disk** (figures 2, 3): the same triangles as decorated ideal triangles,
  developed from the Penner lengths, with the horocycle of each corner (one colour per
  puncture).  Horocycles of an edge of length 1 touch; longer edges keep them apart.

``highlight`` draws some edges dashed and thick (the interactive mode uses it for the edges
that must be flipped to cross a facet, as the thesis' figure 11 dashes them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from ..numbers import format_rational
from ..surface.triangulation import DecoratedTriangulation, half_edge_label
from .extras import detached, pyplot, save_figure
from .surface_layout import develop, geodesic_arc, hyperbolic_development, topological_positions

__all__ = ["SurfacePicture", "draw_surface", "PUNCTURE_COLOURS"]

PUNCTURE_COLOURS = ["#d95f02", "#1b9e77", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"]
GLUED_COLOURS = ["#1f78b4", "#33a02c", "#e31a1c", "#ff7f00", "#6a3d9a", "#b15928", "#a6cee3", "#b2df8a", "#fb9a99", "#fdbf6f"]


@dataclass
class SurfacePicture:
    """A drawn surface and what is on it (for tests and notebooks)."""

    figure: Any
    triangles: int = 0
    edge_labels: list[str] = field(default_factory=list)  # one per drawn segment, topological panel
    glued_pairs: int = 0
    vertex_labels: list[str] = field(default_factory=list)
    ideal_triangles: int = 0
    horocycles: list[tuple[tuple[float, float], float, int]] = field(default_factory=list)  # centre, radius, puncture

    def save(self, path: str | Path, dpi: int = 200) -> None:
        save_figure(self.figure, path, dpi)


def _arrow(ax, start, end, colour: str, size: float = 0.04) -> None:
    """A filled arrow head at the middle of the segment start -> end (``size`` in data units)."""
    plt = pyplot()
    mx, my = (start[0] + end[0]) / 2, (start[1] + end[1]) / 2
    dx, dy = end[0] - start[0], end[1] - start[1]
    norm = math.hypot(dx, dy) or 1.0
    ux, uy = dx / norm, dy / norm
    tip = (mx + size * ux, my + size * uy)
    back = (mx - size * ux, my - size * uy)
    left = (back[0] - 0.55 * size * uy, back[1] + 0.55 * size * ux)
    right = (back[0] + 0.55 * size * uy, back[1] - 0.55 * size * ux)
    ax.add_patch(plt.Polygon([tip, left, right], closed=True, fc=colour, ec="none", zorder=4))


def draw_surface(
    t: DecoratedTriangulation,
    output: str | Path | None = None,
    *,
    panels: Iterable[str] = ("surface", "disk"),
    highlight: Iterable[int] = (),
    centre: int | None = None,
    title: str | None = None,
) -> SurfacePicture:
    """Draw ``t`` (panels ``"surface"`` and/or ``"disk"``); write it to ``output`` if given.
    ``centre``: the puncture drawn inside the polygon (default: chosen as in
    :func:`~.surface_layout.star_centre`)."""
    plt = pyplot()
    panels = list(panels)
    if not panels or any(p not in ("surface", "disk") for p in panels):
        raise ValueError(f"panels must be among 'surface' and 'disk', got {panels}")
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 6.6), squeeze=False)
    picture = SurfacePicture(fig)
    marked = {t.edge(e) for e in highlight}
    for ax, panel in zip(axes[0], panels):
        if panel == "surface":
            _topological(ax, t, marked, picture, centre)
        else:
            _poincare(ax, t, marked, picture)
    lengths = " ".join(format_rational(x) for x in t.lengths)
    heading = title or (
        f"genus {t.genus}, {t.num_punctures} punctures, {t.num_edges} edges: {t.cycle_string()}\nlengths {lengths}"
    )
    fig.suptitle("\n".join(_wrap(line, 120) for line in heading.split("\n")), fontsize=8)
    if output is not None:
        picture.save(output)
    detached(picture.figure)
    return picture


def _wrap(text: str, width: int) -> str:
    return "\n".join(text[i : i + width] for i in range(0, len(text), width)) or text


def _topological(ax, t: DecoratedTriangulation, marked: set[int], picture: SurfacePicture, centre: int | None) -> None:
    plt = pyplot()
    dev = develop(t, True if centre is None else centre)
    pos = topological_positions(dev)
    for pf in dev.faces:
        ax.add_patch(plt.Polygon([pos[c] for c in pf.corners], closed=True, fc="#f3f3f3", ec="none", zorder=0))
    picture.triangles = len(dev.faces)
    boundary_edges = sorted({t.edge(h) for h, _, _ in dev.edges() if h not in dev.inner})
    colour_of = {e: GLUED_COLOURS[i % len(GLUED_COLOURS)] for i, e in enumerate(boundary_edges)}
    picture.glued_pairs = len(boundary_edges)
    scale = 1.0 / max(1.0, math.sqrt(len(dev.faces) / 6))
    for h, a, b in dev.edges():
        e = t.edge(h)
        start, end = (pos[a], pos[b]) if h >= 0 else (pos[b], pos[a])  # the arrow follows e
        inner = h in dev.inner
        colour = "#222222" if inner else colour_of[e]
        style = "--" if e in marked else "-"
        ax.plot([start[0], end[0]], [start[1], end[1]], color=colour, lw=2.4 if e in marked else (0.9 if inner else 1.8),
                ls=style, zorder=2)
        _arrow(ax, start, end, colour, size=0.035 * scale + 0.01)
        # the label, pushed into the triangle on the left of h
        mx, my = (pos[a][0] + pos[b][0]) / 2, (pos[a][1] + pos[b][1]) / 2
        dx, dy = pos[b][0] - pos[a][0], pos[b][1] - pos[a][1]
        norm = math.hypot(dx, dy) or 1.0
        push = 0.055 * scale
        ax.text(mx - push * dy / norm, my + push * dx / norm, str(e), fontsize=max(5.0, 9 * scale), ha="center",
                va="center", color=colour, zorder=5)
        picture.edge_labels.append(str(e))
    for copy, (x, y) in enumerate(pos):
        v = dev.copies[copy]
        r = math.hypot(x, y)
        ox, oy = (x / r * 0.07, y / r * 0.07) if r > 1e-9 and copy != dev.centre else (0.0, 0.0)
        ax.text(x + ox, y + oy, str(v), fontsize=max(6.0, 10 * scale), ha="center", va="center", color="white", zorder=6,
                bbox=dict(boxstyle="circle,pad=0.2", fc=PUNCTURE_COLOURS[v % len(PUNCTURE_COLOURS)], ec="none"))
        picture.vertex_labels.append(str(v))
    ax.set_title("the triangulated surface (sides with the same label are glued, arrows onto arrows)", fontsize=8)
    ax.set_xlim(-1.2, 1.2)
    ax.set_ylim(-1.2, 1.2)
    ax.set_aspect("equal")
    ax.axis("off")


def _poincare(ax, t: DecoratedTriangulation, marked: set[int], picture: SurfacePicture) -> None:
    plt = pyplot()
    hp = hyperbolic_development(t)
    dev = hp.development
    ax.add_patch(plt.Circle((0, 0), 1, fc="white", ec="#444444", lw=1.0, zorder=0))
    for pf in dev.faces:
        outline = []
        for i in range(3):
            outline += geodesic_arc(hp.ideal_point(pf.corners[i]), hp.ideal_point(pf.corners[(i + 1) % 3]))
        ax.add_patch(plt.Polygon(outline, closed=True, fc="#f3f3f3", ec="none", zorder=1))
    picture.ideal_triangles = len(dev.faces)
    for h, a, b in dev.edges():
        e = t.edge(h)
        arc = geodesic_arc(hp.ideal_point(a), hp.ideal_point(b))
        inner = h in dev.inner
        ax.plot([p[0] for p in arc], [p[1] for p in arc], color="#222222", lw=2.0 if e in marked else (0.7 if inner else 1.2),
                ls="--" if e in marked else "-", zorder=2)
        mid = arc[len(arc) // 2]
        if math.hypot(*mid) < 0.97:
            ax.text(mid[0], mid[1], half_edge_label(h) if not inner else str(e), fontsize=6, ha="center", va="center",
                    zorder=5, bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))
    for copy in range(len(dev.copies)):
        (cx, cy), radius = hp.horocycle(copy)
        v = dev.copies[copy]
        colour = PUNCTURE_COLOURS[v % len(PUNCTURE_COLOURS)]
        ax.add_patch(plt.Circle((cx, cy), radius, fill=False, ec=colour, lw=1.0, zorder=3))
        picture.horocycles.append(((cx, cy), radius, v))
        x, y = hp.ideal_point(copy)
        if radius > 0.004:
            ax.text(1.06 * x, 1.06 * y, str(v), fontsize=7, ha="center", va="center", color=colour)
    ax.set_title("decorated ideal triangulation in the Poincaré disk, with horocycles", fontsize=8)
    ax.set_xlim(-1.12, 1.12)
    ax.set_ylim(-1.12, 1.12)
    ax.set_aspect("equal")
    ax.axis("off")

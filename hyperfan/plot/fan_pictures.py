"""Static pictures of secondary fans (matplotlib; ``pip install 'hyperfan[plot]'``).

Which picture depends on the number ``n`` of punctures (the fan's ambient dimension):

``n = 3``
    The section by the simplex ``w_0 + w_1 + w_2 = 1``, drawn as the thesis draws it
    (figures 6, 10, 12, 14-16): an equilateral triangle with puncture 0 on top, 1 bottom left,
    2 bottom right, cut into one labelled polygon (A, B, ...) per maximal cone.  Every interior
    facet is marked with the number of flips it needs (edges weakly Delaunay on it); when the
    two sides disagree each side's number is written on its side; facets needing several flips
    are drawn thick and red.  ``triangulations=True`` adds the key "A: its triangulation".
``n = 4``
    The section is a partition of the 3-simplex into polytopes.  Static pictures are its
    *orthogonal projection onto a face* (figures 17-18): the regular tetrahedron is projected
    onto the face opposite puncture ``face`` along the altitude through that puncture, so the
    puncture lands on the face's centre.  Every edge of every polytope is drawn, darker the
    closer it is to the viewer (who sits at the projected puncture); the 2-dimensional faces
    needing several flips are filled red and marked with their number.  ``face="all"`` draws
    the four projections side by side.  The interactive 3D view is :mod:`.fan3d`.
``n >= 5``
    The dual graph of the maximal cones (:mod:`.graphs`, laid out by networkx, with a legend):
    nodes coloured by their number of rays, squares touching the orthant's boundary; only the
    facets needing several flips (red, numbered) and those whose flips do not commute (dashed)
    are marked.  ``graph="orbits"`` draws the cones modulo the symmetries instead, and a
    section by fixed coordinates (:func:`hyperfan.polyhedra.section.fan_section`) is drawn like
    a fan of four punctures.
``n <= 2``
    The section is a segment (n = 2, cut into intervals) or a point (n = 1).

Every function returns a :class:`FanPicture`: the matplotlib figure and a record of what was
drawn (polygons, labels, facet marks), which the tests check.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

from .extras import detached, pyplot, save_figure
from .fan_geometry import TRIANGLE, FanSection, face_projection, greedy_colouring, to_page

__all__ = ["FanPicture", "plot_fan", "PALETTE", "SEVERAL_FLIPS_COLOUR"]

# Light tints that stay apart in print and in grey; black outlines carry the structure.
PALETTE = ["#a6cee3", "#fdbf6f", "#b2df8a", "#fb9a99", "#cab2d6", "#ffff99", "#d9d9d9", "#80cdc1", "#f4cae4", "#e6f5c9"]
SEVERAL_FLIPS_COLOUR = "#b2182b"
LABEL_LIMIT = 300  # cones lettered on a projection at most (beyond, labels would be specks)
# the default title gives the f-vector of fans up to this many maximal cones: counting every face
# takes seconds for 10^4 cones (issue 17's 10 s per picture), and 'hyperfan fan' reports it
F_VECTOR_IN_TITLE_UP_TO = 2000
EDGE_COLOUR = "#222222"


@dataclass
class FanPicture:
    """A drawn fan picture and what is on it."""

    kind: str
    figure: Any
    polygons: list[tuple[str, list[tuple[float, ...]]]] = field(default_factory=list)
    cone_labels: list[str] = field(default_factory=list)
    facet_marks: list[str] = field(default_factory=list)
    segments: int = 0
    key: list[str] = field(default_factory=list)
    insets: int = 0  # magnified insets of places with tiny cones
    meta: dict = field(default_factory=dict)

    def save(self, path: str | Path, dpi: int = 200) -> None:
        """Write the picture (png, svg or pdf, by the suffix) atomically."""
        save_figure(self.figure, path, dpi)

    def __repr__(self) -> str:
        return (f"<FanPicture {self.kind}: {len(self.polygons) or len(self.cone_labels)} cones drawn, "
                f"{len(self.facet_marks)} facet marks>")

    def _repr_png_(self) -> bytes:
        """The picture in a notebook cell's output (Jupyter calls this)."""
        import io

        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png", dpi=100, bbox_inches="tight")
        return buffer.getvalue()


def _title(data: FanSection) -> str:
    text = f"{len(data.cones)} maximal cones"
    if len(data.cones) <= F_VECTOR_IN_TITLE_UP_TO and data.f_vector:
        text += ", f-vector " + " ".join(map(str, data.f_vector))
    if data.surface is not None:
        from ..surface.formats import to_data

        lengths = to_data(data.surface)["lengths"]
        shown = " ".join(lengths) if len(lengths) <= 12 else " ".join(lengths[:12]) + " ..."
        text += f"\nlengths {shown}"
    return text


def plot_fan(
    fan: Any,
    output: str | Path | None = None,
    *,
    flips: str = "all",
    labels: bool = True,
    triangulations: bool = False,
    face: int | str = 3,
    title: str | None = None,
    graph: str | None = None,
) -> FanPicture:
    """Draw the fan (a SurfaceFan, fan-file data or path) as described in the module docstring.

    ``flips``: which interior facets get their number of flips written (``"all"``,
    ``"several"`` for those needing more than one, ``"none"``).  ``labels``: letter the
    cones.  ``triangulations``: add the key of the cones' triangulations (n = 3 and the dual
    graph).  ``face``: the puncture whose opposite face the n = 4 picture projects onto, or
    ``"all"``.  ``graph``: ``"dual"`` or ``"orbits"`` draws that graph of the maximal cones
    (:mod:`.graphs`) whatever the dimension.  ``fan`` may also be a section by fixed coordinates
    (:func:`hyperfan.polyhedra.section.fan_section`), drawn like a fan of its free coordinates.
    ``output``: write the picture (png, svg or pdf, by the suffix).
    """
    if graph not in (None, "dual", "orbits"):
        raise ValueError(f"graph must be 'dual' or 'orbits', not {graph!r}")
    if flips not in ("all", "several", "none"):
        raise ValueError(f"flips must be 'all', 'several' or 'none', not {flips!r}")
    data = FanSection.coerce(fan)
    if data.surface is None and not data.planar:
        flips = "none"  # a plain fan in the orthant: its facets know no flips
    n = data.ambient_dim
    heading = _title(data) if title is None else title
    if where := data.section_text():
        heading += f"\nsection {where} of the fan in R^{data.cut.original.ambient_dim}: {len(data.cones)} cones meet it"
    if graph is not None:
        picture = _dual_graph(data, flips, labels, triangulations, heading, graph)
    elif data.fan.lineality:  # its cones live modulo the lineality space: no section by the simplex
        picture = _dual_graph(data, flips, labels, triangulations, heading)
    elif n == 3:
        picture = _section_triangle(data, flips, labels, triangulations, heading)
    elif n == 4:
        picture = _projections(data, flips, labels, face, heading)
    elif n >= 5:
        picture = _dual_graph(data, flips, labels, triangulations, heading)
    else:
        picture = _segment(data, labels, heading)
    if output is not None:
        picture.save(output)
    detached(picture.figure)
    return picture


# -- three punctures ------------------------------------------------------------------------


def _mark(ax, x: float, y: float, text: str, several: bool, size: float = 7.0) -> None:
    """A facet's number of flips in a small disc (white, or red when it is more than one)."""
    colour = SEVERAL_FLIPS_COLOUR if several else EDGE_COLOUR
    ax.text(
        x, y, text, ha="center", va="center", fontsize=size, color="white" if several else EDGE_COLOUR,
        bbox=dict(boxstyle="circle,pad=0.18", fc=colour if several else "white", ec=colour, lw=0.6), zorder=6,
        clip_on=True,
    )


def _section_triangle(data: FanSection, flips: str, labels: bool, triangulations: bool, heading: str,
                      zoom: bool = True) -> FanPicture:
    plt = pyplot()
    polygons = data.section_polygons()
    key_lines = []
    if triangulations:
        for p in polygons:
            wrapped = textwrap.wrap(data.triangulation_text(p.cone), 110) or ["?"]
            key_lines.append(f"{p.label}: " + wrapped[0])
            key_lines.extend("   " + line for line in wrapped[1:])
    height = 6.2 + 0.14 * len(key_lines)
    fig = plt.figure(figsize=(6.4, height))
    ax = fig.add_axes((0.03, 1 - 5.9 / height, 0.94, 5.6 / height))
    picture = FanPicture("section", fig, key=key_lines)
    colours = greedy_colouring(len(polygons), [(a, b) for a, b, _ in data.dual_graph()])
    _draw_section(ax, data, colours, flips, labels, picture, 1.0)
    picture.segments = len(data.section_edges())
    for v, (x, y) in enumerate(TRIANGLE):
        dx, dy = x - 0.5, y - math.sqrt(3) / 6
        ax.text(x + 0.06 * dx, y + 0.06 * dy, f"$w_{v}$", ha="center", va="center", fontsize=12)
    ax.set_xlim(-0.08, 1.08)
    ax.set_ylim(-0.08, math.sqrt(3) / 2 + 0.08)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(heading, fontsize=9)
    if zoom and len(polygons) <= 60:
        _zoom_insets(ax, data, colours, flips, labels, picture)
    if key_lines:
        fig.text(0.03, 1 - 6.05 / height, "\n".join(key_lines), va="top", ha="left", family="monospace", fontsize=5.5)
    return picture


def _draw_section(ax, data: FanSection, colours: list[int], flips: str, labels: bool, picture: FanPicture | None,
                  magnification: float) -> None:
    """The polygons, their letters and the facet marks; ``picture`` records what was drawn
    (``None`` in a zoomed inset, which repeats a part)."""
    plt = pyplot()
    m = magnification
    for p in data.section_polygons():
        pts = p.page_points()
        ax.add_patch(plt.Polygon(pts, closed=True, fc=PALETTE[colours[p.cone] % len(PALETTE)], ec=EDGE_COLOUR, lw=0.7, zorder=1))
        if picture is not None:
            picture.polygons.append((p.label, pts))
        if labels:
            x, y = p.centroid()
            size = max(4.5, min(13.0, 40 * m * math.sqrt(float(p.area))))
            ax.text(x, y, p.label, ha="center", va="center", fontsize=size, weight="bold", zorder=5, clip_on=True)
            if picture is not None:
                picture.cone_labels.append(p.label)
    page = [to_page(q, TRIANGLE) for q in data.section_points()]
    for rays, counts in data.facet_flip_counts().items():
        a, b = sorted(rays)
        several = max(counts) > 1
        (x0, y0), (x1, y1) = page[a], page[b]
        if several:
            ax.plot([x0, x1], [y0, y1], color=SEVERAL_FLIPS_COLOUR, lw=2.2, zorder=3, solid_capstyle="round")
        if flips == "none" or (flips == "several" and not several):
            continue
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        length = math.hypot(x1 - x0, y1 - y0)
        if len(set(counts)) == 1:
            _mark(ax, mx, my, str(counts[0]), several, max(3.5, min(7.0, 60 * m * length)))
            if picture is not None:
                picture.facet_marks.append(str(counts[0]))
        else:
            _marks_on_both_sides(ax, data, rays, (x0, y0), (x1, y1), picture, m)


def _marks_on_both_sides(ax, data: FanSection, rays, p0, p1, picture: FanPicture | None, magnification: float) -> None:
    """Two numbers, each on the side of the cone that needs it."""
    sides = data.interior_facets()[rays]
    polygons = {p.cone: p for p in data.section_polygons()}
    mx, my = (p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2
    length = math.hypot(p1[0] - p0[0], p1[1] - p0[1]) or 1.0
    for cone, facet in sides:
        cx, cy = polygons[cone].centroid()
        nx, ny = -(p1[1] - p0[1]) / length, (p1[0] - p0[0]) / length
        if (cx - mx) * nx + (cy - my) * ny < 0:
            nx, ny = -nx, -ny
        count = data.flips_across(facet)
        offset = min(0.028 / magnification, 0.25 * length)
        _mark(ax, mx + offset * nx, my + offset * ny, str(count), count > 1,
              size=max(3.5, min(6.0, 50 * magnification * length)))
        if picture is not None:
            picture.facet_marks.append(str(count))


def _zoom_insets(ax, data: FanSection, colours: list[int], flips: str, labels: bool, picture: FanPicture) -> None:
    """Magnified insets of the places where several cones are too small to read (at most
    three insets, in the empty corners of the page beside the triangle)."""
    small = [p for p in data.section_polygons() if p.area < Fraction(1, 150)]
    clusters: list[list] = []
    for p in sorted(small, key=lambda q: q.area):
        c = p.centroid()
        for cluster in clusters:
            if math.dist(c, cluster[0].centroid()) < 0.12:
                cluster.append(p)
                break
        else:
            clusters.append([p])
    clusters = [c for c in clusters if len(c) >= 2][:3]
    if not clusters:
        return
    slots = [(-0.02, 0.62), (0.74, 0.62), (0.74, 0.30)]  # axes fractions of the insets' lower-left corners
    for cluster, (sx, sy) in zip(sorted(clusters, key=lambda c: c[0].centroid()[0]), slots):
        xs = [x for p in cluster for x, _ in p.page_points()]
        ys = [y for p in cluster for _, y in p.page_points()]
        cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
        half = max(max(xs) - min(xs), max(ys) - min(ys)) / 2 * 1.35 + 1e-3
        inset = ax.inset_axes((sx, sy, 0.28, 0.28))
        _draw_section(inset, data, colours, flips, labels, None, 0.3 / half)
        inset.set_xlim(cx - half, cx + half)
        inset.set_ylim(cy - half, cy + half)
        inset.set_aspect("equal")
        inset.set_xticks([])
        inset.set_yticks([])
        inset.set_title(f"x{0.5 / half:.0f}", fontsize=6, pad=2)
        ax.indicate_inset_zoom(inset, edgecolor="#555555", lw=0.6)
        picture.insets += 1


# -- four punctures: projections onto a face --------------------------------------------------


def _projections(data: FanSection, flips: str, labels: bool, face: int | str, heading: str) -> FanPicture:
    plt = pyplot()
    faces = list(range(4)) if face == "all" else [int(face)]
    if any(not 0 <= f < 4 for f in faces):
        raise ValueError(f"face must be a puncture 0..3 or 'all', not {face!r}")
    rows, columns = (2, 2) if len(faces) == 4 else (1, 1)
    fig, axes = plt.subplots(rows, columns, figsize=(6.4 * columns, 6.4 * rows), squeeze=False)
    picture = FanPicture("projection", fig, meta={"legend_face": faces[0]})
    for ax, vertex in zip(axes.flat, faces):
        _projection(ax, data, vertex, flips, labels, picture)
    fig.suptitle(heading, fontsize=9)
    return picture


def _projection(ax, data: FanSection, vertex: int, flips: str, labels: bool, picture: FanPicture) -> None:
    plt = pyplot()
    points = data.section_points()
    others = [i for i in range(4) if i != vertex]

    def page(i: int) -> tuple[float, float]:
        return to_page(face_projection(points[i], vertex), TRIANGLE)  # type: ignore[return-value]

    polytopes = data.section_polytopes()
    # faces needing several flips: filled, outlined, and their numbers in white boxes
    counts = data.facet_flip_counts()
    several = 0
    for rays, sides in counts.items():
        if max(sides) <= 1:
            continue
        several += 1
        polytope = next(p for p in polytopes if rays <= set(p.rays))
        ordered = next(f for f in polytope.faces if set(f) == rays)
        pts = [page(i) for i in ordered]
        ax.add_patch(plt.Polygon(pts, closed=True, fc=SEVERAL_FLIPS_COLOUR, alpha=0.16, ec=SEVERAL_FLIPS_COLOUR,
                                 lw=0.6, zorder=1))
        picture.polygons.append(("facet", pts))
        if flips != "none":
            x = sum(p[0] for p in pts) / len(pts)
            y = sum(p[1] for p in pts) / len(pts)
            text = str(max(sides)) if len(set(sides)) == 1 else "/".join(map(str, sides))
            ax.text(x, y, text, fontsize=5.5, ha="center", va="center", color=SEVERAL_FLIPS_COLOUR, zorder=6,
                    bbox=dict(boxstyle="round,pad=0.12", fc="white", ec=SEVERAL_FLIPS_COLOUR, lw=0.4, alpha=0.9))
            picture.facet_marks.append(text)
    edges = data.section_edges()
    from matplotlib.collections import LineCollection

    depths = [float(points[a][vertex] + points[b][vertex]) / 2 for a, b in edges]  # 0 on the face, 1 at the viewer
    ax.add_collection(LineCollection([(page(a), page(b)) for a, b in edges], linewidths=[0.35 + 0.9 * d for d in depths],
                                     colors=[(0.133, 0.133, 0.133, 0.3 + 0.7 * d) for d in depths], zorder=2,
                                     label="edges"))
    picture.segments += len(edges)
    if labels and len(polytopes) > LABEL_LIMIT:
        labels = False
        ax.text(0.5, -0.05, f"{len(polytopes)} cones: too many to letter here; the 3D view (-o X.html) names each on hover",
                fontsize=6, ha="center", color="#555555")
    if labels:  # every cone, at its projected centre, moved aside (with a leader line) where labels would overlap
        anchors = []
        for poly in polytopes:
            centre = [sum(points[i][k] for i in poly.rays) / len(poly.rays) for k in range(4)]
            anchors.append((poly.label, to_page(face_projection(centre, vertex), TRIANGLE)))
        for label, (x, y), (lx, ly) in place_labels(anchors, 0.015, 0.02):
            if (lx, ly) != (x, y):
                ax.plot([x, lx], [y, ly], color="#777777", lw=0.3, zorder=4)
                ax.plot([x], [y], marker="o", ms=0.8, color="#555555", zorder=4)
            ax.text(lx, ly, label, fontsize=4.8, ha="center", va="center", color="#222222", zorder=7,
                    bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none", alpha=0.75))
            picture.cone_labels.append(label)
    if several and vertex == (picture.meta.get("legend_face", vertex)):
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch

        handles = [Patch(fc=SEVERAL_FLIPS_COLOUR, alpha=0.35, ec=SEVERAL_FLIPS_COLOUR,
                         label=f"faces needing several flips ({several}); a/b: flips from each side"),
                   Line2D([], [], color=EDGE_COLOUR, lw=1.2, label="edges: darker and thicker nearer the viewer"),
                   Line2D([], [], color="#777777", lw=0.5, marker="o", ms=2, label="leader line: label of a small cone")]
        ax.legend(handles=handles, loc="upper left", fontsize=6, frameon=False, bbox_to_anchor=(0.0, 0.0), ncols=2)
    for corner, v in zip(TRIANGLE, others):
        dx, dy = corner[0] - 0.5, corner[1] - math.sqrt(3) / 6
        ax.text(corner[0] + 0.06 * dx, corner[1] + 0.06 * dy, f"$w_{v}$", ha="center", va="center", fontsize=12)
    ax.text(0.5, math.sqrt(3) / 6, f"$w_{vertex}$", fontsize=9, ha="center", va="top", color="#777777")
    ax.set_title(f"orthogonal projection onto the face $w_{vertex} = 0$", fontsize=9)
    ax.set_xlim(-0.08, 1.08)
    ax.set_ylim(-0.08, math.sqrt(3) / 2 + 0.08)
    ax.set_aspect("equal")
    ax.axis("off")


def place_labels(anchors: list[tuple[str, tuple[float, ...]]], height: float, char_width: float
                 ) -> list[tuple[str, tuple[float, float], tuple[float, float]]]:
    """Positions for labels that do not overlap: each label (its box ``len * char_width`` by
    ``height``, page units) at its anchor if free, else at the nearest free place on rings
    around it (greedy, labels placed in order of their anchors from the left).  Returns
    ``(label, anchor, position)``."""
    placed: list[tuple[float, float, float, float]] = []

    def free(x: float, y: float, w: float) -> bool:
        return all(abs(x - px) * 2 >= w + pw or abs(y - py) * 2 >= height + ph for px, py, pw, ph in placed)

    out = []
    for label, anchor in sorted(anchors, key=lambda item: (item[1][0], item[1][1])):
        x, y = float(anchor[0]), float(anchor[1])
        w = char_width * max(len(label), 1) * 0.62 + 0.004
        spot = (x, y)
        if not free(x, y, w):
            for ring in range(1, 40):
                radius = ring * height * 0.9
                candidates = [(x + radius * math.cos(a * math.pi / 8), y + radius * math.sin(a * math.pi / 8)) for a in range(16)]
                good = [c for c in candidates if free(c[0], c[1], w)]
                if good:
                    spot = good[0]
                    break
        placed.append((spot[0], spot[1], w, height))
        out.append((label, (x, y), spot))
    return out


# -- five and more punctures: graphs of the cones ---------------------------------------------


def _dual_graph(data: FanSection, flips: str, labels: bool, triangulations: bool, heading: str,
                graph: str = "dual") -> FanPicture:
    from . import graphs

    where = f" ({data.ambient_dim} points)" if data.planar and data.cut is None else ""
    draw = graphs.orbit_graph if graph == "orbits" else graphs.dual_graph
    fig, record = draw(data, labels=labels, heading=heading + where)
    picture = FanPicture("orbit graph" if graph == "orbits" else "dual graph", fig)
    picture.segments = record["segments"]
    picture.facet_marks = record["marks"] if flips != "none" else []
    picture.cone_labels = record["labels"]
    if triangulations:
        picture.key = [f"{data.labels[i]}: {data.triangulation_text(i)}" for i in range(len(data.cones))]
    return picture


# -- one or two punctures --------------------------------------------------------------------


def _segment(data: FanSection, labels: bool, heading: str) -> FanPicture:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 1.6))
    picture = FanPicture("segment", fig)
    points = data.section_points()
    for index, cone in enumerate(data.cones):
        xs = sorted(float(points[i][-1]) for i in cone.ray_indices)
        lo, hi = xs[0], xs[-1]
        ax.add_patch(plt.Rectangle((lo, -0.1), max(hi - lo, 0.004), 0.2, fc=PALETTE[index % len(PALETTE)], ec=EDGE_COLOUR, lw=0.7))
        picture.polygons.append((data.labels[index], [(lo, 0.0), (hi, 0.0)]))
        if labels:
            ax.text((lo + hi) / 2, 0, data.labels[index], ha="center", va="center", fontsize=9, weight="bold")
            picture.cone_labels.append(data.labels[index])
    ax.set_xlim(-0.05, 1.05)
    ax.set_ylim(-0.5, 0.5)
    ax.axis("off")
    ax.set_title(heading + f"\nsection by the {data.ambient_dim - 1}-simplex", fontsize=8)
    return picture

"""Pictures of the secondary fan of a planar point set (matplotlib; ``pip install 'hyperfan[plot]'``).

``triangulation_gallery(fan)``
    every regular triangulation drawn, one small panel each, named like the fan's cones
    (A, B, ...): fine ones in blue, the others in orange with their unused points hollow;
    each panel's caption says how many flips lead to other regular triangulations.
``secondary_polytope_picture(fan)``
    the secondary polytope (the GKZ vectors of the regular triangulations, whose normal fan is
    the secondary fan) when it has dimension 2 or 3: a polygon, or a 3D view of the polytope
    with its 2-dimensional faces (one per ray of the fan: the triangulations whose cones
    contain the ray) filled.  Coordinates: the GKZ vectors restricted to the points outside the
    configuration's affine basis, an exact affine isomorphism onto the polytope's span
    (:attr:`~hyperfan.planar.points.PointConfiguration.free_indices`), drawn (floats) along
    their principal axes in 3D, another affine image, where the polytope looks round.
"""

from __future__ import annotations

import math
from typing import Any

from .extras import pyplot
from .fan_geometry import FanSection

__all__ = ["triangulation_gallery", "secondary_polytope_picture", "polytope_coordinates"]

FINE = "#4a90c2"
COARSE = "#f0a030"


def _planar(fan: Any) -> Any:
    from ..planar.fan import PlanarFan

    fan = fan.fan if isinstance(fan, FanSection) else fan
    if not isinstance(fan, PlanarFan):
        raise ValueError("this picture is of the secondary fan of a planar point set (hyperfan planar POINTS -o FAN.json)")
    return fan


def triangulation_gallery(fan: Any, columns: int | None = None, limit: int = 2000) -> tuple[Any, dict[str, Any]]:
    """The figure of the gallery and a record (``panels``: the cones drawn, ``fine``: how many
    are fine).  One set of axes holds every panel (a grid of copies of the point set), so that
    hundreds of triangulations draw in a second."""
    plt = pyplot()
    from matplotlib.collections import PolyCollection

    fan = _planar(fan)
    data = FanSection(fan)
    config = fan.config
    raw = [(float(x), float(y)) for x, y in config.points]
    xs, ys = [p[0] for p in raw], [p[1] for p in raw]
    width, height = (max(xs) - min(xs)) or 1.0, (max(ys) - min(ys)) or 1.0
    # each panel is the unit square; points spread very unevenly (a parabola) are stretched to
    # it, an affine map, which keeps the triangulations what they are
    if 1 / 3 <= width / height <= 3:
        width = height = max(width, height)
    unit = [((x - min(xs)) / width, (y - min(ys)) / height) for x, y in raw]
    count = min(len(fan.fan_cones), limit)
    columns = columns or max(3, min(20, math.ceil(math.sqrt(count * 1.4))))
    rows = math.ceil(count / columns)
    step_x, step_y = 1.45, 1.6
    fig, ax = plt.subplots(figsize=(1.3 * columns + 0.3, 1.45 * rows + 0.6))
    triangles, colours, used_xy, unused_xy = [], [], [], []
    fine = 0
    for k in range(count):
        t = fan.fan_cones[k].triangulation
        ox, oy = (k % columns) * step_x, -(k // columns) * step_y
        here = [(x + ox, y + oy) for x, y in unit]
        colour = FINE if t.is_fine else COARSE
        fine += t.is_fine
        for tri in t.triangles:
            triangles.append([here[i] for i in tri])
            colours.append(colour)
        used = t.used_points
        used_xy += [here[i] for i in used]
        unused_xy += [here[i] for i in range(config.num_points) if i not in used]
        flips = sum(1 for f in fan.fan_cones[k].facets if f.neighbour is not None)
        ax.text(ox + 0.5, oy + 1.06, f"{data.labels[k]} ({flips} flips)", ha="center", va="bottom",
                fontsize=6 if count <= 100 else 4.5)
    ax.add_collection(PolyCollection(triangles, facecolors=colours, alpha=0.35, edgecolors="#222222", linewidths=0.6))
    ax.scatter([p[0] for p in used_xy], [p[1] for p in used_xy], s=5, c="#222222", zorder=3)
    if unused_xy:
        ax.scatter([p[0] for p in unused_xy], [p[1] for p in unused_xy], s=12, facecolors="white", edgecolors=COARSE,
                   linewidths=0.9, zorder=3)
    ax.set_xlim(-0.2, (columns - 1) * step_x + 1.2)
    ax.set_ylim(-(rows - 1) * step_y - 0.2, 1.3)
    ax.set_aspect("equal")
    ax.axis("off")
    more = f" (the first {count} drawn)" if count < len(fan.fan_cones) else ""
    ax.set_title(f"the {len(fan.fan_cones)} regular triangulations of {config.num_points} points{more}: "
                 f"blue fine ({fine}), orange not fine (hollow: unused points); flips: to other regular ones",
                 fontsize=9)
    return fig, dict(panels=count, fine=fine)


def polytope_coordinates(fan: Any) -> list[tuple[Any, ...]]:
    """The vertices of the secondary polytope in the coordinates of the free points (exact)."""
    from ..planar.secondary_polytope import SecondaryPolytope

    fan = _planar(fan)
    free = fan.config.free_indices
    return [tuple(v[i] for i in free) for v in SecondaryPolytope(fan).vertices]


def _faces(fan: Any) -> list[list[int]]:
    """The 2-dimensional faces of a 3-dimensional secondary polytope: for each ray of the fan,
    the vertices (maximal cones) whose cones contain it."""
    faces: dict[int, list[int]] = {}
    for k, cone in enumerate(fan.fan_cones):
        for r in cone.ray_indices:
            faces.setdefault(r, []).append(k)
    return [v for v in faces.values() if len(v) >= 3]


def _cyclic(indices: list[int], xyz: list[tuple[float, float, float]]) -> list[int]:
    """The vertices of a planar convex polygon in space in cyclic order (floats: drawing only)."""
    pts = [xyz[i] for i in indices]
    c = [sum(p[k] for p in pts) / len(pts) for k in range(3)]
    rel = [[p[k] - c[k] for k in range(3)] for p in pts]
    u = max(rel, key=lambda v: sum(x * x for x in v))
    best = [0.0, 0.0, 0.0]
    for v in rel:
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        if sum(x * x for x in n) > sum(x * x for x in best):
            best = n
    w = [best[1] * u[2] - best[2] * u[1], best[2] * u[0] - best[0] * u[2], best[0] * u[1] - best[1] * u[0]]
    angle = [math.atan2(sum(a * b for a, b in zip(v, w)), sum(a * b for a, b in zip(v, u))) for v in rel]
    return [i for _, i in sorted(zip(angle, indices))]


def secondary_polytope_picture(fan: Any, labels: bool = True) -> tuple[Any, dict[str, Any]]:
    """The figure of the secondary polytope (dimension 2 or 3) and a record (``dim``,
    ``vertices``, ``edges``, ``faces``)."""
    plt = pyplot()
    from ..planar.secondary_polytope import SecondaryPolytope

    fan = _planar(fan)
    polytope = SecondaryPolytope(fan)
    dim = len(fan.config.free_indices)
    if dim not in (1, 2, 3):
        raise ValueError(f"the secondary polytope of {fan.config.num_points} points has dimension {dim}; "
                         "it is drawn for dimension at most 3 (6 points or fewer)")
    data = FanSection(fan)
    exact = polytope_coordinates(fan)
    coords = [tuple(float(x) for x in v) + (0.0,) * (3 - dim) for v in exact]
    if dim == 3:  # principal axes, each scaled to [0, 1]: an affine image of the polytope, round enough to read
        np = __import__("numpy")
        array = np.array(coords)
        array -= array.mean(axis=0)
        _, _, axes_t = np.linalg.svd(array, full_matrices=False)
        array = array @ axes_t.T
        array = (array - array.min(axis=0)) / np.maximum(np.ptp(array, axis=0), 1e-12)
        coords = [tuple(map(float, row)) for row in array]
    edges = polytope.edges()
    fine = [c.triangulation.is_fine for c in fan.fan_cones]
    colours = [FINE if f else COARSE for f in fine]
    record: dict[str, Any] = dict(dim=dim, vertices=len(coords), edges=len(edges), faces=0)
    title = (f"secondary polytope of {fan.config.num_points} points: {len(coords)} vertices (regular triangulations; "
             f"blue fine, orange not), {len(edges)} edges (flips)")
    if dim == 3:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        fig = plt.figure(figsize=(7.5, 7.0))
        ax = fig.add_subplot(projection="3d")
        faces = [_cyclic(f, coords) for f in _faces(fan)]
        ax.add_collection3d(Poly3DCollection([[coords[i] for i in f] for f in faces], facecolors="#a6cee3",
                                             edgecolors="none", alpha=0.35))
        record["faces"] = len(faces)
        title += f", {len(faces)} faces"
    else:
        fig, ax = plt.subplots(figsize=(6.5, 6.0))
    for a, b in edges:
        line = [coords[a], coords[b]]
        if dim == 3:
            ax.plot(*zip(*line), color="#333333", lw=0.9)
        else:
            ax.plot([p[0] for p in line], [p[1] for p in line], color="#333333", lw=0.9)
    if dim == 3:
        ax.scatter(*zip(*coords), c=colours, s=28, edgecolors="#222222", depthshade=False)
        if labels and len(coords) <= 120:
            for k, p in enumerate(coords):
                ax.text(*p, " " + data.labels[k], fontsize=6)
        ax.set_axis_off()
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_zlim(0, 1)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=22, azim=-58)
    else:
        ax.scatter([p[0] for p in coords], [p[1] for p in coords], c=colours, s=40, edgecolors="#222222", zorder=3)
        if labels and len(coords) <= 200:
            for k, p in enumerate(coords):
                ax.annotate(data.labels[k], p[:2], xytext=(4, 4), textcoords="offset points", fontsize=7)
        ax.axis("off")
    free = ", ".join(f"φ{i}" for i in fan.config.free_indices)
    where = "principal axes of" if dim == 3 else "coordinates"
    ax.set_title(title + f"\n{where} {free} of the GKZ vectors (an affine image of the polytope)", fontsize=8)
    return fig, record

"""Graphs of the maximal cones, laid out by networkx (``pip install 'hyperfan[plot]'``).

``dual_graph``
    a node per maximal cone, an edge per interior facet.  Nodes are coloured by their number
    of rays (the simplicial cones are the smallest number), drawn as squares when the cone
    touches the boundary of the orthant.  Only edges that carry information are marked: the
    facets needing several flips (red, thicker, with the number) and the facets whose flips do
    not commute (dashed); the others are thin grey lines.
``orbit_graph``
    the same graph modulo the symmetries of the fan (:meth:`.fan_geometry.FanSection.cone_orbits`):
    a node per orbit of maximal cones, its area proportional to the orbit's size, an edge
    between two orbits when some of their cones share a facet, marked as above when one of
    those facets is.

Every colour and mark has a legend entry.  Layout: networkx's spring layout (seeded, so the
same fan gives the same picture) up to :data:`SPRING_LIMIT` nodes; above, Brandes and Pich's
pivot MDS (:func:`pivot_mds`), written here over scipy's compiled breadth-first search because
networkx's layouts of large graphs are too slow for the issue's 10 s: its spring layout is
quadratic per iteration, and its spectral layout (ARPACK, smallest eigenvalues of the
Laplacian) took 9.2 s for the 10,493 cones of ``benchmarks/bench_plot.py``'s random torus,
pivot MDS a fraction of a second.  It keeps graph distances (cones a few flips apart stay close),
and is deterministic.
"""

from __future__ import annotations

import math
from collections import Counter
from typing import Any

from .extras import pyplot, require
from .fan_geometry import FanSection

__all__ = ["graph_layout", "pivot_mds", "dual_graph", "orbit_graph", "SPRING_LIMIT"]

SPRING_LIMIT = 500
SEVERAL = "#b2182b"
NONCOMMUTING = "#2c7fb8"
PLAIN_EDGE = "#9a9a9a"
RAYS_COLOURS = ["#fee8c8", "#fdbb84", "#ef6548", "#b30000", "#7f0000", "#49006a", "#000000"]


def graph_layout(count: int, edges: list[tuple[int, int]], spread: float = 1.0) -> list[tuple[float, float]]:
    """Positions of ``count`` nodes (floats, in [-1, 1]^2): networkx's spring layout, or
    :func:`pivot_mds` above :data:`SPRING_LIMIT` nodes."""
    if count == 1:
        return [(0.0, 0.0)]
    if count <= SPRING_LIMIT:
        nx = require("networkx")
        graph = nx.Graph()
        graph.add_nodes_from(range(count))
        graph.add_edges_from(edges)
        iterations = 200 if count <= 300 else 60
        pos = nx.spring_layout(graph, seed=17, iterations=iterations, k=spread / math.sqrt(count))
        xs = [float(pos[v][0]) for v in range(count)]
        ys = [float(pos[v][1]) for v in range(count)]
    else:
        xs, ys = pivot_mds(count, edges)
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    half = max(max(xs) - min(xs), max(ys) - min(ys), 1e-9) / 2
    return [((x - cx) / half, (y - cy) / half) for x, y in zip(xs, ys)]


def pivot_mds(count: int, edges: list[tuple[int, int]], pivots: int = 50) -> tuple[list[float], list[float]]:
    """Brandes and Pich's pivot MDS ("Eigensolver methods for progressive multidimensional
    scaling of large data", 2006): the graph distances from ``pivots`` nodes chosen farthest
    first (from node 0; breadth-first searches), squared and double-centred, and the two leading
    left singular vectors of that ``count x pivots`` matrix, scaled by their singular values, as
    the coordinates.  Nodes
    that no search reaches (another component) count as one step beyond the farthest."""
    np = require("numpy")
    sparse = require("scipy.sparse")
    csgraph = require("scipy.sparse.csgraph")
    ends = np.array(edges, dtype=np.int64).reshape(-1, 2)
    ones = np.ones(len(ends))
    adjacency = sparse.coo_matrix((np.concatenate([ones, ones]), (np.concatenate([ends[:, 0], ends[:, 1]]),
                                   np.concatenate([ends[:, 1], ends[:, 0]]))), shape=(count, count)).tocsr()
    pivots = min(pivots, count)
    distances = np.empty((count, pivots))
    nearest = np.full(count, np.inf)
    node = 0
    for j in range(pivots):
        distances[:, j] = csgraph.shortest_path(adjacency, unweighted=True, directed=True, indices=node)
        nearest = np.minimum(nearest, distances[:, j])
        node = int(np.argmax(nearest))  # the next pivot: the farthest from those chosen (unreached first)
    reached = np.isfinite(distances)
    distances[~reached] = distances[reached].max() + 1
    squared = distances ** 2
    centred = squared - squared.mean(axis=0) - squared.mean(axis=1)[:, None] + squared.mean()
    matrix = -0.5 * centred
    # the left singular vectors times the singular values are matrix @ (the right ones): those
    # are the eigenvectors of the small pivots x pivots matrix matrix^T matrix
    _, right = np.linalg.eigh(matrix.T @ matrix)
    coordinates = matrix @ right[:, ::-1][:, :2]
    if coordinates.shape[1] < 2:  # a single pivot: one coordinate
        coordinates = np.column_stack([coordinates[:, 0], np.zeros(count)])
    return [float(x) for x in coordinates[:, 0]], [float(y) for y in coordinates[:, 1]]


def _facet_kinds(data: FanSection) -> dict[tuple[int, int], tuple[int, bool]]:
    """For each pair of adjacent cones: (the largest number of flips across a facet between
    them, whether such a facet's flips do not commute)."""
    noncommuting = data.noncommuting_facets()
    kinds: dict[tuple[int, int], tuple[int, bool]] = {}
    for rays, sides in data.interior_facets().items():
        cones = sorted({c for c, _ in sides})
        if len(cones) != 2:
            continue
        flips = max(data.flips_across(f) for _, f in sides) if (data.surface is not None or data.planar) else 1
        kinds[(cones[0], cones[1])] = (flips, rays in noncommuting)
    return kinds


def _draw_edges(ax, pos, kinds: dict[tuple[int, int], tuple[int, bool]], width: float, label_several: bool) -> list[str]:
    """The edges, as one collection per style (plain ones first; fast for thousands: the
    24,274 cones of the 7-punctured sphere have 3,940 marked edges); returns the marks written
    on them."""
    from matplotlib.collections import LineCollection

    styles: dict[tuple[bool, bool], list[Any]] = {}
    for (a, b), (flips, nc) in kinds.items():
        styles.setdefault((flips > 1, nc), []).append((pos[a], pos[b]))
    for (several, nc), segments in sorted(styles.items()):
        if not several and not nc:
            ax.add_collection(LineCollection(segments, colors=PLAIN_EDGE, linewidths=0.5 * width, zorder=1))
            continue
        ax.add_collection(LineCollection(segments, colors=SEVERAL if several else NONCOMMUTING,
                                         linewidths=(1.9 if several else 1.3) * width, capstyle="round",
                                         linestyles=[(0, (3, 1.5))] if nc else "solid", zorder=2))
    marks = []
    for (a, b), (flips, nc) in kinds.items():
        (x0, y0), (x1, y1) = pos[a], pos[b]
        if flips > 1 and label_several:
            ax.text((x0 + x1) / 2, (y0 + y1) / 2, str(flips), fontsize=6, ha="center", va="center", color="white",
                    bbox=dict(boxstyle="circle,pad=0.15", fc=SEVERAL, ec="none"), zorder=5)
            marks.append(str(flips))
    return marks


def _legend(ax, entries: list[tuple[str, dict[str, Any]]], title: str) -> None:
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], label=text, **style) for text, style in entries]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, title=title,
              title_fontsize=7.5, frameon=False, borderaxespad=0.0)


def _edge_legend(kinds: dict[tuple[int, int], tuple[int, bool]], what: str) -> list[tuple[str, dict[str, Any]]]:
    counts = Counter(("several" if f > 1 else "one") + ("+nc" if nc else "") for f, nc in kinds.values())
    several = counts["several"] + counts["several+nc"]
    noncommuting = counts["one+nc"] + counts["several+nc"]
    entries = [(f"{what} crossed by one flip ({counts['one']})", dict(color=PLAIN_EDGE, lw=0.8))]
    if several:
        entries.append((f"{what} needing several flips ({several}; number on the edge)", dict(color=SEVERAL, lw=2)))
    if noncommuting:
        entries.append((f"dashed: {what} whose flips do not commute ({noncommuting})",
                        dict(color="#444444", lw=1.5, linestyle=(0, (3, 1.5)))))
    return entries


def dual_graph(data: FanSection, labels: bool = True, heading: str = "") -> Any:
    """The dual graph of the maximal cones (see the module docstring); returns
    ``(figure, record)`` where ``record`` has what was drawn (for :class:`.fan_pictures.FanPicture`)."""
    plt = pyplot()
    count = len(data.cones)
    kinds = _facet_kinds(data)
    pos = graph_layout(count, list(kinds))
    fig, ax = plt.subplots(figsize=(9.0, 7.2))
    width = 1.0 if count <= 400 else 0.5
    marks = _draw_edges(ax, pos, kinds, width, label_several=count <= 400)
    rays = [len(c.ray_indices) for c in data.cones]
    distinct = sorted(set(rays))
    if len(distinct) <= len(RAYS_COLOURS):
        shades = {k: RAYS_COLOURS[i] for i, k in enumerate(distinct)}
    else:  # many sizes: a sequential colour map, one colour each
        cmap = require("matplotlib").colormaps["magma_r"]
        shades = {k: cmap(0.08 + 0.9 * i / (len(distinct) - 1)) for i, k in enumerate(distinct)}
    boundary = [any(f.neighbour is None for f in c.facets) for c in data.cones]
    size = max(6.0, min(150.0, 9000.0 / (count + 10)))
    for shape, inside in (("o", False), ("s", True)):
        chosen = [i for i in range(count) if boundary[i] == inside]
        if chosen:
            ax.scatter([pos[i][0] for i in chosen], [pos[i][1] for i in chosen], s=size, marker=shape,
                       c=[shades[rays[i]] for i in chosen], edgecolors="#222222", linewidths=0.4, zorder=3)
    drawn_labels = []
    if labels and count <= 400:
        for i, (x, y) in enumerate(pos):
            ax.text(x, y, data.labels[i], fontsize=max(3.0, min(7.0, math.sqrt(size) * 0.55)), ha="center",
                    va="center", zorder=4)
            drawn_labels.append(data.labels[i])
    entries = [(f"{k} rays ({n} cones)", dict(marker="o", color="none", markerfacecolor=shades[k],
                                             markeredgecolor="#222222", markersize=7))
               for k, n in sorted(Counter(rays).items())]
    if any(boundary):
        entries.append((f"square: touches the orthant's boundary ({sum(boundary)})",
                        dict(marker="s", color="none", markerfacecolor="white", markeredgecolor="#222222", markersize=7)))
    entries += _edge_legend(kinds, "facets")
    _legend(ax, entries, "maximal cones (nodes), interior facets (edges)")
    _finish(ax, heading + f"\ndual graph of the {count} maximal cones")
    return fig, dict(segments=len(kinds), marks=marks, labels=drawn_labels)


def orbit_graph(data: FanSection, labels: bool = True, heading: str = "") -> Any:
    """The graph of the orbits of maximal cones under the symmetries (module docstring)."""
    plt = pyplot()
    orbit = data.cone_orbits()
    reps = sorted(set(orbit))
    number = {r: k for k, r in enumerate(reps)}
    sizes = Counter(number[o] for o in orbit)
    kinds: dict[tuple[int, int], tuple[int, bool]] = {}
    loops: dict[int, tuple[int, bool]] = {}
    for (a, b), (flips, nc) in _facet_kinds(data).items():
        u, v = sorted((number[orbit[a]], number[orbit[b]]))
        target = loops if u == v else kinds
        key: Any = u if u == v else (u, v)
        old = target.get(key, (0, False))
        target[key] = (max(old[0], flips), old[1] or nc)
    count = len(reps)
    pos = graph_layout(count, list(kinds), spread=2.5)
    fig, ax = plt.subplots(figsize=(9.0, 7.2))
    marks = _draw_edges(ax, pos, kinds, 1.0, label_several=count <= 400)
    biggest = max(sizes.values())
    area = [40.0 + 460.0 * sizes[k] / biggest for k in range(count)]
    if count > 200:
        area = [a / 4 for a in area]
    colours = ["#fee8c8" if sizes[k] == 1 else "#fdbb84" if sizes[k] < biggest else "#ef6548" for k in range(count)]
    ax.scatter([p[0] for p in pos], [p[1] for p in pos], s=area, c=colours, edgecolors="#222222", linewidths=0.5, zorder=3)
    inner = [k for k in range(count) if k in loops]
    if inner:  # orbits whose cones share facets among themselves: a ring
        ax.scatter([pos[k][0] for k in inner], [pos[k][1] for k in inner], s=[area[k] * 1.9 for k in inner],
                   facecolors="none", edgecolors=[SEVERAL if loops[k][0] > 1 else "#555555" for k in inner],
                   linewidths=0.9, zorder=2)
    drawn = []
    if labels and count <= 200:
        for k, (x, y) in enumerate(pos):
            ax.text(x, y, f"{data.labels[reps[k]]}\n×{sizes[k]}", fontsize=6, ha="center", va="center", zorder=4)
            drawn.append(data.labels[reps[k]])
    entries = [
        (f"an orbit of maximal cones (area: its size, 1 to {biggest}; label: first cone ×size)",
         dict(marker="o", color="none", markerfacecolor="#fdbb84", markeredgecolor="#222222", markersize=8)),
        ("fixed cones (orbit of size 1)", dict(marker="o", color="none", markerfacecolor="#fee8c8",
                                              markeredgecolor="#222222", markersize=7)),
        (f"largest orbits (size {biggest})", dict(marker="o", color="none", markerfacecolor="#ef6548",
                                                 markeredgecolor="#222222", markersize=9)),
    ]
    if inner:
        entries.append(("ring: cones of the orbit share facets (red: needing several flips)",
                        dict(marker="o", color="none", markerfacecolor="none", markeredgecolor="#555555", markersize=11)))
    entries += _edge_legend(kinds, "orbits of facets")
    _legend(ax, entries, "orbits (nodes), adjacent orbits (edges)")
    _finish(ax, heading + f"\n{count} orbits of the {len(orbit)} maximal cones under the fan's symmetries")
    return fig, dict(segments=len(kinds), marks=marks, labels=drawn, sizes=[sizes[k] for k in range(count)])


def _finish(ax, title: str) -> None:
    ax.set_xlim(-1.08, 1.08)
    ax.set_ylim(-1.08, 1.08)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(title.strip(), fontsize=8)

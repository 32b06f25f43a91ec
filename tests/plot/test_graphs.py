"""The graphs of maximal cones (networkx layouts) and their legends."""

from __future__ import annotations

from collections import Counter

import pytest

from hyperfan.plot.fan_pictures import SEVERAL_FLIPS_COLOUR, plot_fan

pytestmark = pytest.mark.usefixtures("matplotlib_available")


@pytest.fixture(autouse=True)
def _networkx():
    from optional_packages import require_module

    require_module("networkx", "pip install 'hyperfan[plot]' or bash scripts/setup")


def _legend_texts(picture):
    return [t.get_text() for ax in picture.figure.axes if ax.get_legend() for t in ax.get_legend().get_texts()]


def test_dual_graph_marks_only_what_carries_information(fans):
    data = fans["sphere5"]
    picture = plot_fan(data, flips="all")
    several = [c for c in data.facet_flip_counts().values() if max(c) > 1]
    assert picture.kind == "dual graph" and picture.segments == len(data.dual_graph())
    assert len(picture.facet_marks) == len(several) and set(picture.facet_marks) == {"2"}  # no "1" anywhere
    legend = " | ".join(_legend_texts(picture))
    rays = Counter(len(c.ray_indices) for c in data.cones)
    for k, n in rays.items():  # every node colour is explained, with its count
        assert f"{k} rays ({n} cones)" in legend
    assert f"needing several flips ({len(several)};" in legend
    assert f"do not commute ({len(data.noncommuting_facets())})" in legend
    from matplotlib.colors import to_rgba

    red = [segment for collection in picture.figure.axes[0].collections if hasattr(collection, "get_segments")
           and tuple(collection.get_colors()[0]) == to_rgba(SEVERAL_FLIPS_COLOUR) for segment in collection.get_segments()]
    assert len(red) == len(several)  # one red edge per facet needing several flips (one collection of them)


def test_orbit_graph_sizes_sum_to_the_cones(fans):
    for name in ("tetrahedron", "sphere5", "square_torus"):
        data = fans[name]
        picture = plot_fan(data, graph="orbits")
        orbits = data.cone_orbits()
        assert picture.kind == "orbit graph"
        assert len(set(orbits)) == len(picture.cone_labels) and len(orbits) == len(data.cones)
        assert "orbits" in " ".join(_legend_texts(picture))
    # the tetrahedron's 47 cones form 5 orbits (the orbit traversal's count)
    assert len(set(fans["tetrahedron"].cone_orbits())) == 5


def test_orbits_are_unions_of_images(fans):
    """Orbit members have the same number of rays and the same multiset of facet flip counts."""
    data = fans["sphere5"]
    orbit = data.cone_orbits()
    for k, cone in enumerate(data.cones):
        rep = data.cones[orbit[k]]
        assert len(rep.ray_indices) == len(cone.ray_indices)
        assert sorted(len(f.weakly_delaunay) for f in rep.facets) == sorted(len(f.weakly_delaunay) for f in cone.facets)


def test_bad_graph(fans):
    with pytest.raises(ValueError, match="graph must be"):
        plot_fan(fans["sphere5"], graph="tree")


# -- the layout of large graphs: pivot MDS (above SPRING_LIMIT nodes) -------------------------


def test_pivot_mds_lays_a_path_on_a_line():
    """A path's graph distances are those of points on a line, so multidimensional scaling puts
    its nodes on a line, in order (the second coordinate vanishes up to rounding)."""
    from hyperfan.plot.graphs import SPRING_LIMIT, pivot_mds

    count = SPRING_LIMIT + 400
    edges = [(i, i + 1) for i in range(count - 1)]
    xs, ys = pivot_mds(count, edges)
    steps = [b - a for a, b in zip(xs, xs[1:])]
    assert all(s > 0 for s in steps) or all(s < 0 for s in steps)
    assert max(abs(s) for s in steps) - min(abs(s) for s in steps) < 1e-6 * max(abs(s) for s in steps)
    assert max(abs(y) for y in ys) < 1e-6 * (max(xs) - min(xs))
    assert pivot_mds(count, edges) == (xs, ys)  # deterministic: the same fan, the same picture


def test_large_graphs_keep_neighbours_close():
    """A 30 x 30 grid (900 nodes, laid out by pivot MDS): edges are short against the distances
    between nodes far apart in the grid, and every position is finite and in [-1, 1]^2; a second
    component (an isolated edge) is placed too."""
    import math

    from hyperfan.plot.graphs import SPRING_LIMIT, graph_layout

    side = 30
    node = lambda i, j: i * side + j  # noqa: E731
    edges = [(node(i, j), node(i, j + 1)) for i in range(side) for j in range(side - 1)]
    edges += [(node(i, j), node(i + 1, j)) for i in range(side - 1) for j in range(side)]
    edges.append((side * side, side * side + 1))  # another component
    count = side * side + 2
    assert count > SPRING_LIMIT
    pos = graph_layout(count, edges)
    assert all(math.isfinite(c) and -1 - 1e-9 <= c <= 1 + 1e-9 for p in pos for c in p)

    def length(a: int, b: int) -> float:
        return math.dist(pos[a], pos[b])

    grid_edges = edges[:-1]
    mean_edge = sum(length(a, b) for a, b in grid_edges) / len(grid_edges)
    corners = length(node(0, 0), node(side - 1, side - 1)), length(node(0, side - 1), node(side - 1, 0))
    assert mean_edge < min(corners) / 20  # the grid is unfolded, not crumpled

"""What the pictures draw: polygons, labels, facet marks, traces (matplotlib and plotly)."""

from __future__ import annotations

import math
import re

import pytest

import hyperfan
from hyperfan.plot.fan_pictures import SEVERAL_FLIPS_COLOUR, plot_fan
from hyperfan.surface import library

pytestmark = pytest.mark.usefixtures("matplotlib_available")


def _texts(figure):
    return [t.get_text() for ax in figure.axes for t in ax.texts]


def _polygon_area(points):
    return abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]))) / 2


def test_sphere_section_is_figure_6(fans, tmp_path):
    picture = plot_fan(fans["sphere"], tmp_path / "fan.png", triangulations=True)
    assert picture.kind == "section" and len(picture.polygons) == 4
    assert picture.cone_labels == ["A", "B", "C", "D"] and picture.facet_marks == ["1", "1", "1"]
    texts = _texts(picture.figure)
    assert {"A", "B", "C", "D", "$w_0$", "$w_1$", "$w_2$"} <= set(texts)
    assert len(picture.key) == 4 and picture.key[0].startswith("A: (")
    patches = [p for p in picture.figure.axes[0].patches if p.get_xy().shape[0] > 3]
    assert len(patches) == 4  # one filled polygon per cone (the closed outline repeats the first point)
    assert (tmp_path / "fan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", ["sphere", "torus", "perturbed"])
def test_drawn_polygons_cover_the_triangle(fans, name):
    picture = plot_fan(fans[name])
    total = sum(_polygon_area(points) for _, points in picture.polygons)
    assert total == pytest.approx(math.sqrt(3) / 4, rel=1e-12)  # the simplex on the page
    assert picture.segments == fans[name].f_vector[1]


def test_facets_needing_several_flips_are_red_and_numbered(fans):
    torus = plot_fan(fans["torus"])
    assert torus.facet_marks == ["3", "3", "3"]  # thesis 5.2: each facet three flips
    red = [line for line in torus.figure.axes[0].lines if line.get_color() == SEVERAL_FLIPS_COLOUR]
    assert len(red) == 3
    perturbed = plot_fan(fans["perturbed"])
    assert len(perturbed.polygons) == 13
    assert perturbed.facet_marks.count("2") >= 7  # figure 10: facets needing two flips
    only_several = plot_fan(fans["perturbed"], flips="several")
    # a facet needing two flips from one side and one from the other shows both numbers
    assert "2" in only_several.facet_marks and len(only_several.facet_marks) < len(perturbed.facet_marks)
    assert plot_fan(fans["perturbed"], flips="none", labels=False).facet_marks == []


def test_formats(fans, tmp_path):
    plot_fan(fans["sphere"], tmp_path / "fan.svg")
    plot_fan(fans["sphere"], tmp_path / "fan.pdf")
    svg = (tmp_path / "fan.svg").read_text()
    assert svg.count("<path") >= 4 and (tmp_path / "fan.pdf").read_bytes()[:4] == b"%PDF"


def test_four_punctures_projection_is_figure_17(fans, tmp_path):
    picture = plot_fan(fans["tetrahedron"], tmp_path / "projection.png", face=3)
    assert picture.kind == "projection" and picture.segments == 132  # every edge of every polytope
    edges = [c for c in picture.figure.axes[0].collections if c.get_label() == "edges"]
    assert len(edges) == 1 and len(edges[0].get_segments()) == 132
    assert picture.facet_marks == []  # no facet needs more than one flip
    assert sorted(picture.cone_labels) == sorted(fans["tetrahedron"].labels)  # every cone is named


def test_projection_labels_do_not_overlap(fans):
    from hyperfan.plot.fan_pictures import place_labels

    picture = plot_fan(fans["tetrahedron"], face=3)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    figure = picture.figure
    canvas = FigureCanvasAgg(figure)
    canvas.draw()
    renderer = canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in figure.axes[0].texts if t.get_text() in picture.cone_labels]
    assert len(boxes) == len(fans["tetrahedron"].cones)
    overlaps = [(a, b) for i, a in enumerate(boxes) for b in boxes[:i] if a.overlaps(b)]
    assert overlaps == []
    # many labels at one anchor: all placed apart, the first one on its anchor
    spots = place_labels([(name, (0.5, 0.5)) for name in ("A", "B", "C", "AA", "AB")], 0.02, 0.02)
    assert spots[0][2] == (0.5, 0.5) and len({s for _, _, s in spots}) == 5
    assert "orthogonal projection onto the face $w_3 = 0$" in picture.figure.axes[0].get_title()
    four = plot_fan(fans["square_torus"], face="all")
    assert len([ax for ax in four.figure.axes if ax.collections]) == 4 and four.segments == 4 * 52
    assert len(four.facet_marks) == 4 * 25  # figure 18: 25 faces needing several flips, on each projection
    with pytest.raises(ValueError):
        plot_fan(fans["tetrahedron"], face=7)


def test_more_punctures_dual_graph(fans):
    data = fans["sphere5"]
    picture = plot_fan(data, flips="several", triangulations=True)
    assert picture.kind == "dual graph" and picture.segments == len(data.dual_graph())
    assert len(picture.cone_labels) == len(data.cones) and len(picture.key) == len(data.cones)


def test_two_punctures_segment(tmp_path):
    data = hyperfan.secondary_fan(library.random_surface(1, 2, seed=1))
    picture = plot_fan(data, tmp_path / "segment.png")
    assert picture.kind == "segment" and len(picture.polygons) == len(data.maximal_cones)
    assert sum(points[1][0] - points[0][0] for _, points in picture.polygons) == pytest.approx(1)


def test_3d_view_is_self_contained(fans, tmp_path, plotly_available):
    from hyperfan.plot.fan3d import fan_3d_figure, write_fan_html

    figure = write_fan_html(fans["tetrahedron"], tmp_path / "fan.html")
    meshes = [t for t in figure.data if t.type == "mesh3d"]
    assert [t.name for t in meshes] == fans["tetrahedron"].labels  # one per cone, no "several flips" trace
    html = (tmp_path / "fan.html").read_text()
    assert not re.search(r"<script[^>]+src=", html)  # plotly.js is inside the file
    assert "Plotly.newPlot" in html and len(html) > 1_000_000
    torus = fan_3d_figure(fans["square_torus"])
    several = [t for t in torus.data if t.type == "mesh3d" and t.name.startswith("faces needing")]
    assert len(several) == 1 and several[0].name.endswith("(25)")
    with pytest.raises(ValueError):
        fan_3d_figure(fans["sphere"])


@pytest.mark.parametrize("surface,triangles,pairs", [
    (library.thrice_punctured_sphere(), 2, 2),
    (library.hexagonal_torus(), 6, 3),
    (library.tetrahedron(), 4, 2),
    (library.genus_three_punctures(2), 10, 5),
])
def test_draw_surface(surface, triangles, pairs, tmp_path):
    from hyperfan.plot.surface_pictures import draw_surface

    picture = draw_surface(surface, tmp_path / "surface.svg", highlight=[0])
    assert picture.triangles == triangles == picture.ideal_triangles
    assert picture.glued_pairs == pairs
    counts = {label: picture.edge_labels.count(label) for label in set(picture.edge_labels)}
    assert set(counts) == {str(e) for e in range(surface.num_edges)}
    assert sum(1 for c in counts.values() if c == 2) == pairs  # glued sides labelled twice
    assert all(c in (1, 2) for c in counts.values())
    assert {int(v) for v in picture.vertex_labels} == set(range(surface.num_punctures))
    assert len(picture.horocycles) == triangles + 2  # one per ideal vertex of the fundamental domain
    svg = (tmp_path / "surface.svg").read_text()
    assert "<svg" in svg and "stroke-dasharray" in svg  # the highlighted edge is dashed

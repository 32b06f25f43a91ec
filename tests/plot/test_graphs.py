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

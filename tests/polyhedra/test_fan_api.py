"""The object API every fan has (issue 14): the same methods on a plain fan, a surface fan
and a planar fan, each checked against an independent computation."""

from __future__ import annotations

from fractions import Fraction

import pytest

import hyperfan
from hyperfan.errors import InputError
from hyperfan.planar.points import PointConfiguration
from hyperfan.polyhedra.cone import Cone
from hyperfan.polyhedra.fan import Fan, FanCone, FanFacet
from hyperfan.surface import library
from optional_packages import require_module

P2 = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])
WITH_LINEALITY = Fan([(1, 0, 0), (0, 1, 0), (-1, -1, 0)], [[0, 1], [1, 2], [2, 0]], lineality=[(0, 0, 1)])


@pytest.fixture(scope="module")
def fans():
    return {
        "plain": P2,
        "lineality": WITH_LINEALITY,
        "surface": hyperfan.secondary_fan(library.tetrahedron()),
        "planar": hyperfan.planar_fan(PointConfiguration([(0, 0), (2, 0), (0, 2), (1, 1), (2, 2)])),
    }


def test_every_fan_is_a_fan_with_one_cone_and_one_facet_type(fans):
    for fan in fans.values():
        assert isinstance(fan, Fan)
        assert all(isinstance(c, FanCone) and isinstance(c.cone, Cone) for c in fan.fan_cones)
        assert all(isinstance(f, FanFacet) for c in fan.fan_cones for f in c.facets)
        assert [c.cone for c in fan.fan_cones] == list(fan.maximal_cones)
        assert [frozenset(c.ray_indices) for c in fan.fan_cones] == list(fan.cone_rays)
        for c in fan.fan_cones:  # ray_indices follow the cone's own ray order
            assert [fan.rays[i] for i in c.ray_indices] == list(c.cone.rays)


def test_faces_and_f_vector_agree_with_the_face_lattice(fans):
    for fan in fans.values():
        lattice = fan.face_lattice
        expected = {f: d for f, d in zip(lattice.faces, lattice.dims) if d > fan.lineality_dim}
        assert fan.faces == expected
        assert fan.f_vector == lattice.f_vector[1:]
        for d in range(fan.lineality_dim, fan.dim + 1):
            assert set(fan.cones(d)) == {f for f, k in zip(lattice.faces, lattice.dims) if k == d}
        assert fan.cones(fan.dim + 1) == () and len(fan.cones(fan.lineality_dim)) == 1


def test_neighbours_across_facets_name_each_other(fans):
    for fan in fans.values():
        for k, c in enumerate(fan.fan_cones):
            for f in c.facets:
                assert f.rays < frozenset(c.ray_indices)
                if f.neighbour is not None:
                    other = fan.fan_cones[f.neighbour]
                    assert [g.neighbour for g in other.facets if g.rays == f.rays] == [k]
                    assert all(sum(a * b for a, b in zip(f.normal, fan.rays[i])) < 0 for i in set(other.ray_indices) - f.rays)


def test_repr_that_looks_like_a_constructor_evaluates_back(fans):
    namespace = {"Fan": Fan}
    for fan in (P2, WITH_LINEALITY, Fan([(1, 0), (2, 2)], [[0, 1]], ambient_dim=2)):
        assert eval(repr(fan), namespace) == fan
    for name in ("surface", "planar"):
        text = repr(fans[name])
        assert text.startswith("<") and f"{len(fans[name])} maximal cones" in text and str(fans[name].f_vector) in text


@pytest.mark.parametrize("fmt", ["hyperfan", "polymake", "gfan", "jsonl"])
def test_write_reads_back_the_same_fan_with_its_support(fans, fmt, tmp_path):
    for name, fan in fans.items():
        if fmt == "jsonl" and name != "surface":
            with pytest.raises(InputError, match="surface fans only"):
                fan.write(tmp_path / f"{name}.{fmt}", format=fmt)
            continue
        path = tmp_path / f"{name}.{fmt}"
        fan.write(path, format=fmt)
        back = hyperfan.read_fan(path)
        assert back == fan and back.rays == fan.rays and back.source_format == fmt
        assert back.support == fan.support
        if fmt in ("hyperfan", "jsonl") and name in ("surface", "planar"):
            assert type(back) is type(fan) and back.fan_cones == fan.fan_cones
    with pytest.raises(InputError, match="unknown fan format"):
        P2.write(tmp_path / "x", format="sage")


def test_verify_and_polytopality_use_the_fans_own_support(fans):
    assert fans["surface"].verify().support == "orthant" and fans["surface"].verify().is_valid
    assert not fans["surface"].verify("complete").is_valid
    assert fans["planar"].verify().is_valid and fans["planar"].verify().support == "complete"
    assert fans["surface"].polytopality().polytopal and fans["planar"].polytopality().polytopal
    assert hyperfan.verify(fans["surface"]).is_valid == fans["surface"].verify().is_valid
    assert hyperfan.polytopality(P2).polytopal


def test_plot_returns_a_picture_a_notebook_shows(fans, tmp_path):
    require_module("matplotlib")
    picture = fans["surface"].plot(tmp_path / "fan.png", flips="several")
    assert picture.kind == "projection" and (tmp_path / "fan.png").read_bytes()[:4] == b"\x89PNG"
    assert picture._repr_png_()[:4] == b"\x89PNG"
    sphere = hyperfan.secondary_fan(library.thrice_punctured_sphere())
    assert sphere.plot().cone_labels == ["A", "B", "C", "D"]
    require_module("matplotlib.pyplot").close("all")  # type: ignore[attr-defined]


def test_cone_containing_on_a_plain_fan():
    assert P2.cone_containing((1, 1)) == 0 and P2.cone_containing((-1, 5)) == 1 and P2.cone_containing((0, -1)) == 2
    assert P2.cone_containing((1, 0)) == 0  # a ray: the first cone containing it
    half = Fan([(1, 0), (0, 1)], [[0, 1]])
    assert half.cone_containing((-1, 0)) is None


def test_cone_containing_on_a_surface_fan_is_the_flip_algorithm_not_a_scan(fans, monkeypatch):
    fan = fans["surface"]
    points = [(1, 1, 1, 1), (1, 2, 3, 4), (Fraction(1, 3), 5, 1, 2), (7, 1, 1, 1), (1, 0, 0, 0), (3, 3, 0, 1)]
    expected = []
    for w in points:
        having = [k for k, c in enumerate(fan.maximal_cones) if c.contains(w)]
        expected.append(having)
    monkeypatch.setattr(Cone, "contains", lambda self, other: pytest.fail("cone_containing scanned the cones"))
    for w, having in zip(points, expected):
        k = fan.cone_containing(w)
        assert k in having  # a cone containing w (on a wall: the one the perturbation w + t e_1 + ... enters)
        if len(having) == 1:
            assert k == having[0]
    assert fan.cone_containing((-1, 1, 1, 1)) is None and fan.cone_containing((0, 0, 0, 0)) is None
    with pytest.raises(InputError, match="4 horocycle lengths"):
        fan.cone_containing((1, 1, 1))


def test_cone_containing_on_a_planar_fan_is_the_lower_hull(fans):
    fan = fans["planar"]
    for heights in [(0, 0, 0, -1, 0), (0, 0, 0, -1, 1), (5, 1, 2, 3, 4), (0, 0, 0, 1, 0), (0, 0, 0, 0, 0)]:
        k = fan.cone_containing(heights)
        assert fan.maximal_cones[k].contains(heights)
        having = [j for j, c in enumerate(fan.maximal_cones) if c.contains(heights)]
        if len(having) == 1:  # generic heights: the one cone, of their regular triangulation
            assert fan.fan_cones[k].triangulation == hyperfan.planar.regular_triangulation(fan.config, heights)
    with pytest.raises(InputError, match="5 numbers"):
        fan.cone_containing((0, 0, 0))

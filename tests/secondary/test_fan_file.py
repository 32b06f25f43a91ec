"""The fan file ``hyperfan-fan/1`` (docs/formats.md): its keys, and that what it says holds
when read back with nothing but the file: each cone's triangulation, read with its recorded
puncture numbering, has exactly that maximal cone; neighbours name each other; the recorded
flips lead across their facet."""

from __future__ import annotations

import json
from fractions import Fraction

import pytest

from hyperfan.errors import FormatError
from hyperfan.io import read_fan, write_fan
from hyperfan.io.fan_json import FORMAT, fan_to_data
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface import library
from hyperfan.surface.delaunay import edge_forms
from hyperfan.surface.formats import from_data
from hyperfan.surface.triangulation import parse_cycles

from .fan_checks import dot, rank

SURFACES = {
    "tetrahedron_1_to_6": lambda: library.tetrahedron([1, 2, 3, 4, 5, 6]),
    "perturbed_hexagonal_torus": lambda: library.hexagonal_torus([Fraction(6, 5)] + [1] * 8),
    "square_torus": library.square_torus,
    "random_genus2": lambda: library.random_surface(2, 2, seed=5),
}


@pytest.fixture(scope="module", params=list(SURFACES))
def written(request, tmp_path_factory):
    """(surface, fan, parsed fan file) for each surface, written to disk and read back."""
    surface = SURFACES[request.param]()
    fan = secondary_fan(surface)
    path = tmp_path_factory.mktemp("fans") / f"{request.param}.json"
    write_fan(fan, path, command="hyperfan fan test.json")
    assert [p.name for p in path.parent.iterdir()] == [path.name]  # no temporary file left
    return surface, fan, json.loads(path.read_text())


def walk(value):
    if isinstance(value, dict):
        for v in value.values():
            yield from walk(v)
    elif isinstance(value, list):
        for v in value:
            yield from walk(v)
    else:
        yield value


def test_required_keys_and_types(written):
    surface, _, data = written
    for key in ("format", "ambient_dim", "rays", "maximal_cones", "support", "f_vector", "surface",
                "boundary_facets", "command", "generator", "cones"):  # fmt: skip
        assert key in data, key
    assert data["format"] == FORMAT == "hyperfan-fan/1"
    assert data["support"] == "orthant"
    assert data["ambient_dim"] == surface.num_punctures
    assert data["generator"].startswith("hyperfan ")
    assert data["command"] == "hyperfan fan test.json"
    assert not any(isinstance(x, float) for x in walk(data)), "a fan file holds no floats"
    n = data["ambient_dim"]
    rays = [tuple(r) for r in data["rays"]]
    assert rays == sorted(set(rays))
    for r in rays:
        assert len(r) == n and all(type(x) is int and x >= 0 for x in r)
        assert _gcd_all(r) == 1, f"ray {r} is not primitive"
    assert len(data["cones"]) == len(data["maximal_cones"])
    for cone in data["maximal_cones"]:
        assert cone == sorted(set(cone)) and all(0 <= i < len(rays) for i in cone)
        assert rank([rays[i] for i in cone]) == n
    assert len(data["f_vector"]) == n
    assert data["f_vector"][0] == len(rays) and data["f_vector"][-1] == len(data["maximal_cones"])


def test_file_agrees_with_the_fan(written):
    _, fan, data = written
    assert data == json.loads(json.dumps(fan_to_data(fan, command="hyperfan fan test.json")))
    assert tuple(tuple(r) for r in data["rays"]) == fan.rays
    assert data["f_vector"] == list(fan.f_vector)
    assert {frozenset(tuple(data["rays"][i]) for i in c) for c in data["maximal_cones"]} == fan.cone_sets()


def test_surface_reads_back(written):
    surface, _, data = written
    back = from_data(data["surface"])
    assert back == surface
    assert back.punctures() == surface.punctures()


def test_each_cone_triangulation_reads_back_to_that_cone(written):
    surface, _, data = written
    rays = [tuple(r) for r in data["rays"]]
    for index, cone in enumerate(data["cones"]):
        assert cone["rays"] == data["maximal_cones"][index]
        t = from_data(cone["triangulation"])
        assert t.num_punctures == surface.num_punctures
        assert t.angle_sums() == surface.angle_sums()  # the same decorated surface (Penner)
        assert set(triangulation_cone(t).cone.rays) == {rays[i] for i in cone["rays"]}


def test_cone_triangulations_need_their_recorded_punctures(written):
    """Reading a cone's triangulation without its puncture numbering would renumber the
    punctures by the scanning rule; on these surfaces some cone's numbering differs from that,
    so the file must (and does) carry it."""
    _, _, data = written
    differs = 0
    for cone in data["cones"]:
        assert "punctures" in cone["triangulation"]
        plain = {k: v for k, v in cone["triangulation"].items() if k != "punctures"}
        differs += from_data(plain).punctures() != from_data(cone["triangulation"]).punctures()
    assert differs > 0


def test_neighbours_are_symmetric_and_boundary_facets_listed(written):
    _, _, data = written
    rays = [tuple(r) for r in data["rays"]]
    boundary = set()
    for index, cone in enumerate(data["cones"]):
        members = set(cone["rays"])
        for facet in cone["facets"]:
            on = set(facet["rays"])
            assert on < members and rank([rays[i] for i in on]) == data["ambient_dim"] - 1
            assert {i for i in members if dot(facet["normal"], rays[i]) == 0} == on
            assert all(dot(facet["normal"], rays[i]) > 0 for i in members - on)
            j = facet["neighbour"]
            if j is None:
                boundary.add(tuple(facet["rays"]))
                assert any(all(rays[i][v] == 0 for i in on) for v in range(data["ambient_dim"]))
                continue
            assert j != index
            back = [g for g in data["cones"][j]["facets"] if g["rays"] == facet["rays"]]
            assert len(back) == 1 and back[0]["neighbour"] == index
            assert back[0]["normal"] == [-x for x in facet["normal"]]
    assert {tuple(f) for f in data["boundary_facets"]} == boundary


def _leads_across(data, index, facet) -> bool:
    """Whether flipping the facet's recorded ``flips`` from cone ``index``'s triangulation, in
    order, gives a triangulation whose cone is the neighbouring maximal cone."""
    rays = [tuple(r) for r in data["rays"]]
    t = from_data(data["cones"][index]["triangulation"])
    after = triangulation_cone(t.flip_all(facet["flips"])).cone
    return set(after.rays) == {rays[i] for i in data["cones"][facet["neighbour"]]["rays"]}


def test_recorded_flips_cross_their_facet(written):
    """Where a facet was crossed (its flips recorded on one side at least), the flips of one
    side lead to the cone on the other side; at least ``N - 1`` facets were crossed (a
    spanning tree of the cones; facets between cones found otherwise need no crossing)."""
    _, _, data = written
    crossed = 0
    for index, cone in enumerate(data["cones"]):
        for facet in cone["facets"]:
            if facet["neighbour"] is None:
                assert facet["flips"] == []
                continue
            j = facet["neighbour"]
            (back,) = [g for g in data["cones"][j]["facets"] if g["rays"] == facet["rays"]]
            sides = [(index, facet), (j, back)]
            if facet["flips"] or back["flips"]:
                assert any(f["flips"] and _leads_across(data, i, f) for i, f in sides), f"facet {facet['rays']}"
                crossed += 1
    assert crossed // 2 >= len(data["cones"]) - 1


def test_recorded_flips_are_from_this_side():
    """docs/formats.md: ``flips`` are the edges flipped to cross the facet *from this cone*,
    empty if it was crossed from the other side.  On the perturbed hexagonal torus the flips
    at two facets do not commute, so the other side's sequence does not lead across."""
    data = fan_to_data(secondary_fan(SURFACES["perturbed_hexagonal_torus"]()))
    for index, cone in enumerate(data["cones"]):
        for facet in cone["facets"]:
            if facet["flips"]:
                assert _leads_across(data, index, facet), f"cone {index}, facet {facet['rays']}"


def test_weakly_delaunay_and_removed_edges(written):
    """``weakly_delaunay`` are the edges whose inequality vanishes on the whole facet (but not
    on the whole cone); ``removed_edges`` are those vanishing on the whole cone."""
    _, _, data = written
    rays = [tuple(r) for r in data["rays"]]
    for cone in data["cones"]:
        forms = edge_forms(from_data(cone["triangulation"]))
        removed = [e for e, f in enumerate(forms) if all(dot(f, rays[i]) == 0 for i in cone["rays"])]
        assert cone["removed_edges"] == removed
        for facet in cone["facets"]:
            weak = [e for e, f in enumerate(forms) if e not in removed and all(dot(f, rays[i]) == 0 for i in facet["rays"])]
            assert sorted(facet["weakly_delaunay"]) == weak
            if facet["neighbour"] is not None:
                assert weak, "an interior facet is where some edge stops being Delaunay"


def test_epstein_penner_cells_partition_the_half_edges(written):
    _, _, data = written
    for cone in data["cones"]:
        t = from_data(cone["triangulation"])
        removed = set(cone["removed_edges"])
        cells = [parse_cycles(cell)[0] for cell in cone["epstein_penner_cells"]]
        kept = sorted(h for h in t.half_edges if t.edge(h) not in removed)
        assert sorted(h for cell in cells for h in cell) == kept
        # each cell is a polygon with sum of (sides - 2) triangles: together all the faces
        assert sum(len(cell) - 2 for cell in cells) == t.num_faces
        if not removed:
            assert sorted(tuple(sorted(c)) for c in cells) == sorted(tuple(sorted(f)) for f in t.faces)


def test_a_removed_edge_is_recorded_somewhere():
    """The perturbed hexagonal torus has maximal cones with a trivial inequality (thesis 5.2):
    the file records it, and its cell is a quadrilateral."""
    fan = secondary_fan(SURFACES["perturbed_hexagonal_torus"]())
    data = fan_to_data(fan)
    with_removed = [c for c in data["cones"] if c["removed_edges"]]
    assert with_removed
    for c in with_removed:
        sizes = sorted(len(parse_cycles(cell)[0]) for cell in c["epstein_penner_cells"])
        assert sizes.count(4) == len(c["removed_edges"])


def test_read_fan_reads_back_the_same_fan_with_all_its_data(written, tmp_path):
    _, fan, data = written
    path = tmp_path / "again.json"
    path.write_text(json.dumps(data))
    back = read_fan(path)
    assert type(back) is type(fan) and back == fan and back.rays == fan.rays and back.support == "orthant"
    assert back.fan_cones == fan.fan_cones  # triangulations, removed edges, facets with flips
    assert back.f_vector == fan.f_vector


def test_read_fan_rejects_other_files(tmp_path):
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"format": "something-else/1"}))
    with pytest.raises(FormatError, match="not a hyperfan fan file"):
        read_fan(other)
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": ')
    with pytest.raises(FormatError, match="malformed JSON"):
        read_fan(broken)
    with pytest.raises(FormatError, match="cannot read"):
        read_fan(tmp_path / "missing.json")
    with pytest.raises(ValueError):  # FormatError is an input error, hence a ValueError
        read_fan(other)


def _gcd_all(values) -> int:
    g = 0
    for x in values:
        while x:
            g, x = x, g % x
    return abs(g)

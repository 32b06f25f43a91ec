"""The three surface formats round-trip exactly, punctures included."""

from __future__ import annotations

import json

from hypothesis import given
from hypothesis import strategies as st
from strategies import FEW, PROPERTY, flipped_surfaces

from hyperfan.cli.main import main
from hyperfan.surface.formats import FORMATS, detect_format, dumps, from_data, read_surface, to_data, write_surface
from hyperfan.surface.library import thrice_punctured_sphere
from hyperfan.surface.triangulation import DecoratedTriangulation


def same(a: DecoratedTriangulation, b: DecoratedTriangulation) -> bool:
    """Equal as labelled triangulations, lengths (exactly) and punctures of every half-edge."""
    return a == b and a.punctures() == b.punctures() and a.lengths == b.lengths


@PROPERTY
@given(flipped_surfaces(max_flips=6), st.sampled_from(FORMATS))
def test_every_format_round_trips_exactly(t, fmt):
    data = to_data(t, fmt)
    assert detect_format(data) == fmt
    assert same(from_data(data), t)
    assert same(from_data(json.loads(dumps(t, fmt))), t)  # through the text as well


@FEW
@given(flipped_surfaces(max_flips=6), st.sampled_from(FORMATS), st.sampled_from(FORMATS))
def test_round_trip_through_files_and_hyperfan_convert(tmp_path_factory, t, source, target):
    folder = tmp_path_factory.mktemp("convert")
    first, second = folder / "in.json", folder / "out.json"
    write_surface(t, first, source)
    assert same(read_surface(first), t)
    assert main(["convert", str(first), "--to", target, "-o", str(second)]) == 0
    assert detect_format(json.loads(second.read_text())) == target
    assert same(read_surface(second), t)


@PROPERTY
@given(flipped_surfaces(max_flips=6))
def test_puncture_numbering_survives_every_pair_of_formats(t):
    for a in FORMATS:
        for b in FORMATS:
            assert same(from_data(to_data(from_data(to_data(t, a)), b)), t)


def test_hyperfan_format_matches_the_issue_example():
    data = {"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": ["1", "3/2", "2"]}
    t = from_data(data)
    assert t.cycle_string() == data["triangulation"]
    assert [str(x) for x in t.lengths] == data["lengths"]
    assert to_data(t)["punctures"] == [[0, 1], [1, 2], [2, 0]]  # the scanning rule, written out


def test_polymake_dcel_rows_follow_polymakes_convention():
    """[head(2i), head(2i+1), next(2i), next(2i+1)] with half-edges 2i = i, 2i+1 = ~i; the
    pin-cushion's rows are the ones polymake prints (tests/data/surfaces/polymake.json)."""
    t = thrice_punctured_sphere(["1", "3/2", "2"])
    data = to_data(t, "polymake")
    assert data["_type"] == "topaz::HyperbolicSurface"
    assert data["DCEL"] == [[[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 3]]]
    assert data["PENNER_COORDINATES"] == ["1", "3/2", "2"]
    # polymake also writes matrix rows as strings, unwrapped, with a dimension record
    plain = {"DCEL": ["1 0 2 5", "2 1 4 1", "0 2 0 3", {"cols": 4}], "PENNER_COORDINATES": ["1", "3/2", "2"]}
    assert same(from_data(plain), t)


def test_polymake_vertex_labels_become_the_puncture_numbering():
    # the pin-cushion with polymake's vertex labels 0, 1, 2 renamed to 2, 0, 1
    rename = {0: 2, 1: 0, 2: 1}
    rows = [[rename[a], rename[b], c, d] for a, b, c, d in [[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 3]]]
    t = from_data({"DCEL": rows, "PENNER_COORDINATES": [1, 1, 1]})
    assert [t.head(e) for e in range(3)] == [row[0] for row in rows]
    assert [t.head(~e) for e in range(3)] == [row[1] for row in rows]
    assert not t.has_scan_numbering()
    assert same(from_data(to_data(t, "polymake")), t)


def test_halfedges_format_is_the_thesis_partner_successor_form():
    t = thrice_punctured_sphere(["1", "3/2", "2"])
    records = to_data(t, "halfedges")["half_edges"]
    assert len(records) == 6
    for i, r in enumerate(records):
        assert records[r["partner"]]["partner"] == i and r["partner"] != i
        s = r["successor"]
        assert records[records[s]["successor"]]["successor"] == i  # triangles
        assert r["length"] == records[r["partner"]]["length"]
        # the successor starts where this half-edge ends: its tail is the partner's tail
        assert records[s]["puncture"] == records[r["partner"]]["puncture"]
    # without the optional keys: punctures by the scanning rule, faces in order of first half-edge
    bare = {"half_edges": [{k: r[k] for k in ("partner", "successor", "length")} for r in records]}
    assert from_data(bare) == t  # the pin-cushion's numbering is the scanning rule's


def test_write_surface_is_atomic_and_leaves_no_temporary_file(tmp_path):
    t = thrice_punctured_sphere()
    target = tmp_path / "s.json"
    for fmt in FORMATS:
        write_surface(t, target, fmt)
        assert same(read_surface(target), t)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json"]


def test_examples_in_docs_formats_md_are_what_hyperfan_writes():
    """docs/formats.md shows the pin-cushion (lengths 1, 3/2, 2) and its flip at edge 0 in
    every format; they must stay verbatim what ``dumps`` writes, and read back."""
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "docs" / "formats.md").read_text()
    pin = thrice_punctured_sphere(["1", "3/2", "2"])
    for t in (pin, pin.flip(0)):
        for fmt in FORMATS:
            written = dumps(t, fmt).strip()
            assert written in text, f"docs/formats.md lacks the {fmt} form of {t!r}"
    blocks = text.split("```json\n")[1:]
    assert len(blocks) == 6
    for block in blocks:
        assert from_data(json.loads(block.split("```")[0])) in (pin, pin.flip(0))

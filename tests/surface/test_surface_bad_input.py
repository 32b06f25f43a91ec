"""One test per class of bad input: the error names the problem and where it is, and the CLI
exits with status 2 and the message on stderr, never a traceback."""

from __future__ import annotations

import copy
import json

import pytest

from hyperfan.cli.main import main
from hyperfan.errors import FormatError, InputError, LengthError, NumberError, TriangulationError
from hyperfan.surface import library
from hyperfan.surface.formats import from_data, to_data
from hyperfan.surface.triangulation import DecoratedTriangulation

PIN = "(0,1,2)(~0,~2,~1)"


def hyperfan_file(triangulation=PIN, lengths=("1", "1", "1"), **extra):
    return {"triangulation": triangulation, "lengths": list(lengths), **extra}


def halfedges(change=None):
    data = copy.deepcopy(to_data(library.thrice_punctured_sphere(), "halfedges"))
    if change:
        change(data["half_edges"])
    return data


def dcel(rows, lengths=(1, 1, 1)):
    return {"DCEL": rows, "PENNER_COORDINATES": list(lengths)}


PIN_ROWS = [[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 3]]


def assert_cli_refuses(tmp_path, capsys, text, message, command="cone"):
    path = tmp_path / "bad.json"
    path.write_text(text if isinstance(text, str) else json.dumps(text))
    assert main([command, str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert f"hyperfan {command}: error: {path}: " in captured.err
    assert message in captured.err
    assert "Traceback" not in captured.err


# (class, file content, exception type, words the message must contain)
CASES = {
    "unpaired half-edge label": (hyperfan_file("(0,1,2)(~0,~2,3)", [1, 1, 1, 1]), TriangulationError, "half-edge 1 has no twin: ~1 appears in no face"),
    "repeated half-edge label": (
        hyperfan_file("(0,1,2)(~0,~2,~1)(0,~3,3)", [1] * 4),
        TriangulationError,
        "half-edge 0 is repeated: it appears 2 times (face 0 and face 2)",
    ),
    "face not a triangle": (hyperfan_file("(0,1,2,3)(~0,~3,~2,~1)", [1] * 4), TriangulationError, "face 0 (0, 1, 2, 3) has 4 sides"),
    "face with two sides": (hyperfan_file("(0,1)(~0,~1)", [1] * 2), TriangulationError, "has 2 sides; every face must be a triangle"),
    "non-orientable gluing": (
        hyperfan_file("(0,1,2)(0,~2,~1)"),
        TriangulationError,
        "the gluing is not orientable: edge 0 glues two sides in the same direction",
    ),
    "disconnected gluing": (
        hyperfan_file(PIN + "(3,4,5)(~3,~5,~4)", [1] * 6),
        TriangulationError,
        "the gluing is disconnected: face 2 (3, 4, 5) cannot be reached from face 0",
    ),
    "empty triangulation": (hyperfan_file("", []), TriangulationError, "the triangulation is empty"),
    "edge labels with a gap": (hyperfan_file("(0,1,3)(~0,~3,~1)"), TriangulationError, "edge 2 is missing and edge 3 is used"),
    "not cycle notation": (hyperfan_file("(0,1,x)(~0,~x,~1)"), TriangulationError, "'x' is not a half-edge label"),
    "missing length": (hyperfan_file(lengths=["1", "1"]), LengthError, "edge 2 has no length"),
    "null length": (hyperfan_file(lengths=["1", None, "1"]), LengthError, "edge 1 has no length"),
    "zero length": (hyperfan_file(lengths=["1", "0", "1"]), LengthError, "length of edge 1 is 0; Penner lengths must be positive"),
    "negative length": (hyperfan_file(lengths=["-2/3", "1", "1"]), LengthError, "length of edge 0 is -2/3"),
    "non-rational length": (hyperfan_file(lengths=["1", "sqrt(2)", "1"]), LengthError, "cannot read 'sqrt(2)' as an exact rational"),
    "float length": (
        '{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": [1, 1.5, 1]}',
        LengthError,
        'length of edge 1: 1.5 is a float, which is not exact; write it as a fraction string such as "3/2"',
    ),
    "lengths key missing": (
        {"triangulation": PIN},
        FormatError,
        "hyperfan surface: the key 'lengths' is missing",
    ),
    "unknown format": ({"faces": []}, FormatError, "cannot tell the surface format"),
    "not an object": ([1, 2, 3], FormatError, "a surface file must hold a JSON object, not list"),
    "puncture numbering inconsistent": (
        hyperfan_file(punctures=[[0, 1], [1, 2], [0, 0]]),
        TriangulationError,
        "puncture numbering is inconsistent: half-edges ~1 and 2 start at the same puncture but are numbered 2 and 0",
    ),
    "puncture numbering out of range": (
        hyperfan_file(punctures=[[0, 1], [1, 3], [3, 0]]),
        TriangulationError,
        "puncture numbering must use each of 0..2 for exactly one of the 3 punctures, got [0, 1, 3]",
    ),
    "puncture numbering of the wrong shape": (
        hyperfan_file(punctures=[5, 5, 5]),
        TriangulationError,
        "for each of the 3 edges e, [tail of e, tail of ~e]; the entry of edge 0 is 5",
    ),
    "puncture numbering too short": (hyperfan_file(punctures=[[0, 1]]), TriangulationError, "got 1 entries"),
    "half-edges: partner not symmetric": (
        halfedges(lambda r: r[0].update(partner=3)),
        TriangulationError,
        "half-edge 0: partner 3 does not name 0 as its partner",
    ),
    "half-edges: own partner": (halfedges(lambda r: r[0].update(partner=0)), TriangulationError, "half-edge 0 is its own partner"),
    "half-edges: successor not closing a triangle": (
        halfedges(lambda r: r[0].update(successor=3)),
        TriangulationError,
        "half-edge 0: following successors from it does not return to it after three steps",
    ),
    "half-edges: successor a fixed point": (
        {"half_edges": [{"partner": 1, "successor": 0, "length": "1"}, {"partner": 0, "successor": 1, "length": "1"}]},
        TriangulationError,
        "half-edge 0: following successors from it returns to it after 1 step, so its face is not a triangle",
    ),
    "half-edges: successor out of range": (
        halfedges(lambda r: r[2].update(successor=6)),
        TriangulationError,
        "half-edge 2: successor 6 is not a half-edge number 0..5",
    ),
    "half-edges: partners of different lengths": (
        halfedges(lambda r: r[0].update(length="2")),
        TriangulationError,
        "half-edges 0 and 1 are partners but have lengths 2 and 1",
    ),
    "half-edges: float length": (
        halfedges(lambda r: [x.update(length=0.5) for x in r]),
        NumberError,
        'length of half-edge 0: 0.5 is a float, which is not exact; write it as a fraction string such as "1/2"',
    ),
    "half-edges: non-positive length": (
        halfedges(lambda r: [x.update(length="0") for x in r[:2]]),
        LengthError,
        "length of half-edge 0 is 0; Penner lengths must be positive",
    ),
    "half-edges: missing length": (halfedges(lambda r: r[3].pop("length")), TriangulationError, "half-edge 3 has no length"),
    "half-edges: odd count": (halfedges(lambda r: r.pop()), TriangulationError, "5 half-edges cannot be paired into edges"),
    "half-edges: puncture numbering incomplete": (
        halfedges(lambda r: r[1].pop("puncture")),
        TriangulationError,
        "give a 'puncture' for every half-edge or for none",
    ),
    "half-edges: puncture numbering inconsistent": (
        halfedges(lambda r: r[0].update(puncture=2)),
        TriangulationError,
        "puncture numbering is inconsistent: half-edges ~2 and 0 start at the same puncture but are numbered 0 and 2",
    ),
    "DCEL: heads not matching": (
        dcel([[2, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 3]]),
        TriangulationError,
        "inconsistent DCEL: half-edge 0 ends at vertex 2 but its next, 2, starts at vertex 1",
    ),
    "DCEL: next not a permutation": (
        dcel([[1, 0, 4, 5], [2, 1, 4, 1], [0, 2, 0, 3]]),
        TriangulationError,
        "inconsistent DCEL: two half-edges have the same next",
    ),
    "DCEL: next out of range": (dcel([[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 7]]), TriangulationError, "next of half-edge 5 is 7"),
    "DCEL: faces not triangles": (
        # next is the 6-cycle 0 -> 2 -> 4 -> 1 -> 3 -> 5 -> 0: one hexagon
        dcel([[1, 0, 2, 3], [2, 1, 4, 5], [0, 2, 1, 0]]),
        TriangulationError,
        "inconsistent DCEL: the face of half-edge 0 is not a triangle (following next from it does not return to it after three steps)",
    ),
    "DCEL: a next fixed point": (
        dcel([[1, 0, 0, 5], [2, 1, 4, 1], [0, 2, 2, 3]]),
        TriangulationError,
        "the face of half-edge 0 is not a triangle (following next from it returns to it after 1 step)",
    ),
    "DCEL: row not four integers": (dcel([[1, 0, 2], [2, 1, 4, 1], [0, 2, 0, 3]]), TriangulationError, "DCEL row 0 must be four integers"),
    "DCEL: vertex labels not 0..n-1": (
        dcel([[5, 0, 2, 5], [2, 5, 4, 1], [0, 2, 0, 3]]),
        TriangulationError,
        "must use each of 0..2 for exactly one of the 3 punctures, got [0, 2, 5]",
    ),
    "DCEL: float Penner coordinate": (dcel(PIN_ROWS, [1, 2.25, 1]), LengthError, 'such as "9/4"'),
    "DCEL: wrong polymake type": (
        {"_type": "fan::PolyhedralFan", **dcel(PIN_ROWS)},
        FormatError,
        "polymake object of type 'fan::PolyhedralFan', expected topaz::HyperbolicSurface",
    ),
    "DCEL: coordinates missing": ({"DCEL": PIN_ROWS}, FormatError, "the key 'PENNER_COORDINATES' is missing"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input_is_refused_with_a_message(name, tmp_path, capsys):
    content, error, message = CASES[name]
    data = json.loads(content) if isinstance(content, str) else content
    with pytest.raises(error) as caught:
        from_data(data)
    assert message in str(caught.value)
    assert isinstance(caught.value, InputError) and isinstance(caught.value, ValueError)
    assert_cli_refuses(tmp_path, capsys, content, message, "cone")
    assert_cli_refuses(tmp_path, capsys, content, message, "convert")


@pytest.mark.parametrize(
    "text, message",
    [
        ('{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": ["1", "1", "1"]', "malformed JSON at line 1, column"),
        ("", "malformed JSON at line 1, column 1"),
        ("{'triangulation': 1}", "malformed JSON"),
    ],
)
def test_malformed_json(tmp_path, capsys, text, message):
    assert_cli_refuses(tmp_path, capsys, text, message)


def test_binary_file(tmp_path, capsys):
    path = tmp_path / "bad.json"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\xff\xfe")
    assert main(["cone", str(path)]) == 2
    err = capsys.readouterr().err
    assert "not a text file" in err and "Traceback" not in err


def test_missing_file(tmp_path, capsys):
    assert main(["cone", str(tmp_path / "nowhere.json")]) == 2
    assert "cannot read" in capsys.readouterr().err


@pytest.mark.parametrize("punctures", [0, 1, 2])
def test_sphere_with_fewer_than_three_punctures_is_not_hyperbolic(punctures):
    with pytest.raises(InputError, match=f"a sphere with {punctures} punctures is not hyperbolic .* at least 3 punctures"):
        library.sphere(punctures)


def test_empty_triangulation_is_refused_by_the_constructor():
    with pytest.raises(TriangulationError, match="the triangulation is empty: it has no faces"):
        DecoratedTriangulation([], [])
    with pytest.raises(TriangulationError, match="the triangulation is empty"):
        DecoratedTriangulation.from_string("  ", [])


def test_every_triangulation_with_faces_is_hyperbolic():
    """chi = F - E = -E/3 < 0 for every non-empty triangulation, so the only non-hyperbolic
    inputs are the empty one and the library's explicit refusals above; e.g. the smallest
    triangulation, the once-punctured torus (0,1,2)(~0,~1,~2), is accepted."""
    t = DecoratedTriangulation.from_string("(0,1,2)(~0,~1,~2)", [1, 1, 1])
    assert (t.genus, t.num_punctures, t.euler_characteristic) == (1, 1, -1)


@pytest.mark.parametrize(
    "lengths, message",
    [
        ([1, 1.5, 1], 'length of edge 1: 1.5 is a float, which is not exact; write it as a fraction string such as "3/2"'),
        ([1, float("nan"), 1], "length of edge 1: nan is a float"),
        ([1, True, 1], "length of edge 1: True is a boolean"),
        ([1, [1], 1], "length of edge 1: [1] of type list is not a rational number"),
        ([1, "1e3", 1], "cannot read '1e3' as an exact rational"),
        ({0: 1, 1: 1}, "edge 2 has no length"),
        ([1, 1, 1, 1], "3 edges need 3 lengths, got 4"),
    ],
)
def test_bad_lengths_through_the_python_api(lengths, message):
    with pytest.raises(LengthError) as caught:
        DecoratedTriangulation.from_string(PIN, lengths)
    assert message in str(caught.value)


def test_bad_puncture_numbering_through_the_python_api():
    with pytest.raises(TriangulationError, match=r"the puncture numbering must give.*not 5"):
        DecoratedTriangulation.from_string(PIN, [1, 1, 1], 5)  # type: ignore[arg-type]
    with pytest.raises(TriangulationError, match="puncture numbering of edge 2: '1' is not an integer"):
        DecoratedTriangulation.from_string(PIN, [1, 1, 1], [[0, 1], [1, 2], [2, "1"]])

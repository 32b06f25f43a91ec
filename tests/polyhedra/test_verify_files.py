"""``verify`` on fan files: the streamed check (one cone at a time) against the in-memory one,
and files whose recorded facets are wrong, which must never pass (issue 15)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

import hyperfan.io
from hyperfan.cli.main import main
from hyperfan.io import read_fan, verify_file, write_fan
from hyperfan.io.fan_json import _Pieces, cones_of_file
from hyperfan.planar.fan import secondary_fan
from hyperfan.planar.points import PointConfiguration
from hyperfan.polyhedra.fan import Fan
from hyperfan.polyhedra.verify import FACETS, GAP, verify

from strategies import FEW

TAMPERINGS = ("negate", "drop", "replace")


@pytest.fixture(scope="module")
def tetrahedron_files(tetrahedron_fan_file, tmp_path_factory) -> dict[str, Path]:
    """The tetrahedron's surface fan (47 cones, most not simplicial) as .json and .jsonl."""
    stream = tmp_path_factory.mktemp("streams") / "tetrahedron.jsonl"
    write_fan(read_fan(tetrahedron_fan_file), stream, "jsonl")
    return {".json": tetrahedron_fan_file, ".jsonl": stream}


def _tampered(facets: list[dict], kind: str, index: int) -> None:
    """One wrong facet record: a normal negated, a facet dropped, or a normal replaced by a
    valid inequality that is not a facet (the sum of two facet normals)."""
    facet = facets[index]
    if kind == "negate":
        facet["normal"] = [-x for x in facet["normal"]]
    elif kind == "drop":
        del facets[index]
    else:
        other = facets[(index + 1) % len(facets)]
        facet["normal"] = [x + y for x, y in zip(facet["normal"], other["normal"])]


def tamper(source: Path, target: Path, kind: str, cone: int, boundary: bool) -> None:
    """Copy a fan file with one facet record of ``cone`` (one in the orthant's boundary or
    not) made wrong."""
    if source.suffix == ".json":
        data = json.loads(source.read_text())
        facets = data["cones"][cone]["facets"]
        index = next(i for i, f in enumerate(facets) if (f["neighbour"] is None) == boundary)
        _tampered(facets, kind, index)
        target.write_text(json.dumps(data))
        return
    lines = source.read_text().splitlines()
    record = json.loads(lines[1 + cone])
    index = next(i for i, f in enumerate(record["facets"]) if f["boundary"] == boundary)
    _tampered(record["facets"], kind, index)
    lines[1 + cone] = json.dumps(record)
    target.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("suffix", [".json", ".jsonl"])
@pytest.mark.parametrize("kind", TAMPERINGS)
@pytest.mark.parametrize("boundary", [True, False], ids=["boundary facet", "interior facet"])
def test_a_file_with_a_wrong_facet_is_not_valid(tetrahedron_files, tmp_path, capsys, suffix, kind, boundary):
    source = tetrahedron_files[suffix]
    bad = tmp_path / f"bad{suffix}"
    tamper(source, bad, kind, 3, boundary)
    assert main(["verify", str(bad)]) == 1
    out = capsys.readouterr().out
    assert "a valid fan" not in out and f"{FACETS}: cone " in out
    assert main(["verify", str(bad), "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert not report["valid"] and FACETS in {v["kind"] for v in report["violations"]}
    # the cone named is the tampered one: its rays are those of line/record 3
    named = next(v for v in report["violations"] if v["kind"] == FACETS)["cones"]
    fan = read_fan(source)
    rays = json.loads(source.read_text().splitlines()[4])["rays"] if suffix == ".jsonl" else [fan.rays[i] for i in json.loads(source.read_text())["cones"][3]["rays"]]
    assert [sorted(fan.rays[i] for i in fan.cone_rays[k]) for k in named] == [sorted(tuple(r) for r in rays)]


@FEW
@given(st.data())
def test_any_change_to_one_recorded_normal_is_caught(tetrahedron_files, tmp_path_factory, data):
    suffix = data.draw(st.sampled_from([".json", ".jsonl"]))
    source = tetrahedron_files[suffix]
    lines = source.read_text().splitlines()
    cones = json.loads(lines[0])["cones"] if suffix == ".json" else [json.loads(line) for line in lines[1:-1]]
    k = data.draw(st.integers(0, len(cones) - 1))
    facet = data.draw(st.integers(0, len(cones[k]["facets"]) - 1))
    normal = cones[k]["facets"][facet]["normal"]
    changed = data.draw(st.lists(st.integers(-3, 3), min_size=len(normal), max_size=len(normal)).filter(lambda v: v != normal))
    cones[k]["facets"][facet]["normal"] = changed
    bad = tmp_path_factory.mktemp("changed") / f"bad{suffix}"
    if suffix == ".json":
        document = json.loads(lines[0])
        document["cones"] = cones
        bad.write_text(json.dumps(document))
    else:
        bad.write_text("\n".join([lines[0], *map(json.dumps, cones), lines[-1]]) + "\n")
    report = verify_file(bad)
    assert not report.is_valid and FACETS in report.kinds


def test_streamed_and_in_memory_verdicts_agree(surface_fans, tmp_path, monkeypatch):
    for n, fan in enumerate(surface_fans):
        for suffix, fmt in ((".json", "hyperfan"), (".jsonl", "jsonl")):
            path = tmp_path / f"fan{n}{suffix}"
            write_fan(fan, path, fmt)
            expected = verify(read_fan(path), "orthant")
            with monkeypatch.context() as patch:  # a valid file is judged one cone at a time
                patch.setattr(hyperfan.io, "read_fan", lambda *_: pytest.fail("read whole"))
                streamed = verify_file(path)
            assert streamed.to_data() == expected.to_data() and streamed.is_valid
            assert not verify_file(path, support="complete").is_valid
    # a planar fan (lineality space of dimension 3, complete support) is read one cone at a time too
    planar = secondary_fan(PointConfiguration([(0, 0), (3, 0), (0, 3), (1, 1), (2, 1)]))
    path = tmp_path / "planar.json"
    write_fan(planar, path)
    with monkeypatch.context() as patch:
        patch.setattr(hyperfan.io, "read_fan", lambda *_: pytest.fail("read whole"))
        streamed = verify_file(path)
    assert streamed.to_data() == verify(read_fan(path), "complete").to_data() and streamed.is_valid
    # a cone missing: the whole fan is read, and the report is the in-memory one
    fan = surface_fans[0]
    smaller = Fan(fan.rays, [sorted(c) for c in fan.cone_rays[1:]])
    path = tmp_path / "smaller.json"
    write_fan(smaller, path, support="orthant")
    assert verify_file(path).to_data() == verify(smaller, "orthant").to_data()
    assert verify_file(path).kinds == {GAP}


@FEW
@given(st.integers(1, 40), st.integers(0, 3))
def test_the_piecewise_reader_sees_the_document_json_sees(tetrahedron_files, tmp_path_factory, piece, spaces):
    data = json.loads(tetrahedron_files[".json"].read_text())
    path = tmp_path_factory.mktemp("pieces") / "spaced.json"
    path.write_text(json.dumps(data, indent=spaces or None))
    saved, _Pieces.PIECE = _Pieces.PIECE, piece  # pieces of a few characters: every boundary is crossed
    try:
        head, cones = cones_of_file(path)
        assert list(cones) == [(c["rays"], [(f["normal"], f["rays"]) for f in c["facets"]]) for c in data["cones"]]
    finally:
        _Pieces.PIECE = saved
    counted = {"maximal_cones": len(data["maximal_cones"]), "boundary_facets": len(data["boundary_facets"])}  # repeat "cones"
    assert head == {k: counted.get(k, v) for k, v in data.items() if k != "cones"}


def test_a_file_cut_short_or_malformed_is_still_bad_input(tetrahedron_files, tmp_path, capsys):
    for suffix, source in tetrahedron_files.items():
        text = source.read_text()
        cut = tmp_path / f"cut{suffix}"
        cut.write_text(text[: len(text) * 2 // 3])
        assert main(["verify", str(cut)]) == 2
        err = capsys.readouterr().err
        assert str(cut) in err and "Traceback" not in err
    plain = tmp_path / "plain.json"  # a number cut in a piece boundary is not read short
    plain.write_text(json.dumps({"format": "hyperfan-fan/1", "ambient_dim": 2, "rays": [[1, 0], [0, 1], [-1, -1]],
                                 "maximal_cones": [[0, 1], [1, 2], [0, 2]], "support": "complete"}))
    assert main(["verify", str(plain)]) == 0


@pytest.mark.parametrize("suffix", [".json", ".jsonl"])
def test_a_cone_listed_twice_is_not_valid(tetrahedron_files, tmp_path, suffix):
    # the streamed check keeps no set of the cones: (b) and (c) catch the second copy
    lines = tetrahedron_files[suffix].read_text().splitlines()
    bad = tmp_path / f"twice{suffix}"
    if suffix == ".json":
        data = json.loads(lines[0])
        data["cones"].append(data["cones"][5])
        data["maximal_cones"].append(data["maximal_cones"][5])
        bad.write_text(json.dumps(data))
    else:
        end = json.loads(lines[-1])
        end["maximal_cones"] += 1
        bad.write_text("\n".join([*lines[:-1], lines[6], json.dumps(end)]) + "\n")
    assert verify_stream_refuses(bad)
    report = verify_file(bad)
    assert not report.is_valid and report.num_cones == 48


def verify_stream_refuses(path: Path) -> bool:
    """Whether the one-cone-at-a-time check hands the file over to the in-memory verifier."""
    from hyperfan.io import _cones_of
    from hyperfan.polyhedra.verify import verify_stream

    cones, rays, dim, support, lineality, total = _cones_of(path, None)
    return verify_stream(cones, rays, dim, support, lineality, total=total) is None

"""The scale options of ``hyperfan fan`` and ``hyperfan census`` (issue 8)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hyperfan.cli.main import main
from hyperfan.io import read_fan
from hyperfan.io.stream import fan_from_stream
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.formats import read_surface

ROOT = Path(__file__).resolve().parents[2]
TETRAHEDRON = str(ROOT / "examples" / "tetrahedron.json")


def _summary(text: str) -> dict[str, str]:
    return {k.strip(): v.strip() for k, _, v in (line.partition(":") for line in text.splitlines()) if v}


@pytest.mark.parametrize("command", ["fan", "census"])
def test_help(command, capsys):
    with pytest.raises(SystemExit) as exit_:
        main([command, "--help"])
    assert exit_.value.code == 0
    out = capsys.readouterr().out
    assert ("--jobs" in out and "--symmetry" in out and "--resume" in out) if command == "fan" else "SPEC" in out.upper()


@pytest.mark.parametrize(
    "options",
    [[], ["--reverse-search"], ["--jobs", "2"], ["--symmetry"], ["--checkpoint", "CK"], ["--jobs", "2", "--checkpoint", "CK"]],
)
def test_every_way_gives_the_same_summary(options, tmp_path, capsys):
    options = [str(tmp_path / "ck") if o == "CK" else o for o in options]
    assert main(["fan", TETRAHEDRON, "--quiet", "-o", str(tmp_path / "fan.json"), *options]) == 0
    summary = _summary(capsys.readouterr().out)
    assert summary["maximal cones"] == "47" and summary["f-vector"] == "42 132 138 47"
    data = json.loads((tmp_path / "fan.json").read_text())
    assert len(data["maximal_cones"]) == 47 and read_fan(tmp_path / "fan.json") == secondary_fan(read_surface(TETRAHEDRON))
    if "--symmetry" in options:
        assert summary["isometries"].startswith("24 (12 orientation-reversing)")


def test_streamed_output_and_resume(tmp_path, capsys):
    out = tmp_path / "fan.jsonl"
    assert main(["fan", TETRAHEDRON, "--quiet", "--checkpoint", str(tmp_path / "ck"), "-o", str(out)]) == 0
    summary = _summary(capsys.readouterr().out)
    assert summary["maximal cones"] == "47" and summary["f-vector"] == "42 132 138 47"
    assert fan_from_stream(out).cone_sets() == secondary_fan(read_surface(TETRAHEDRON)).cone_sets()
    assert main(["fan", TETRAHEDRON, "--quiet", "--checkpoint", str(tmp_path / "ck"), "--resume"]) == 0
    assert "resumed" in capsys.readouterr().out
    # a streamed file without a checkpoint is written from memory
    assert main(["fan", TETRAHEDRON, "--quiet", "--jobs", "2", "-o", str(tmp_path / "b.jsonl")]) == 0
    assert fan_from_stream(tmp_path / "b.jsonl").cone_sets() == fan_from_stream(out).cone_sets()


def test_verify_and_polytopal_read_streamed_fans(tmp_path, capsys):
    out = tmp_path / "fan.jsonl"
    assert main(["fan", TETRAHEDRON, "--quiet", "--jobs", "2", "-o", str(out)]) == 0
    capsys.readouterr()
    assert main(["verify", str(out)]) == 0
    assert "valid" in capsys.readouterr().out.lower()
    assert main(["polytopal", str(out)]) == 0
    # a stream with one cone dropped no longer covers the orthant
    lines = out.read_text().splitlines(keepends=True)
    broken = tmp_path / "broken.jsonl"
    broken.write_text(lines[0] + "".join(lines[2:-1]) + json.dumps({"end": True, "maximal_cones": len(lines) - 3}) + "\n")
    assert main(["verify", str(broken)]) == 1
    # and an incomplete stream is refused, not verified
    (tmp_path / "cut.jsonl").write_text("".join(lines[:-1]))
    assert main(["verify", str(tmp_path / "cut.jsonl")]) == 2
    assert "incomplete" in capsys.readouterr().err


def test_orbit_representatives(tmp_path, capsys):
    out = tmp_path / "orbits.json"
    assert main(["fan", TETRAHEDRON, "--quiet", "--symmetry", "--orbits", "-o", str(out)]) == 0
    data = json.loads(out.read_text())
    assert data["format"] == "hyperfan-fan-orbits/1" and len(data["representatives"]) == 5
    assert read_fan(out) == secondary_fan(read_surface(TETRAHEDRON))


@pytest.mark.parametrize(
    "options, message",
    [
        (["--orbits"], "--orbits needs --symmetry"),
        (["--resume"], "--resume needs --checkpoint"),
        (["--symmetry", "--jobs", "2"], "--symmetry runs its own"),
        (["--jobs", "0"], "at least 1"),
        (["--checkpoint", "NOPE", "--resume"], "no checkpoint"),
    ],
)
def test_bad_combinations_are_input_errors(options, message, tmp_path, capsys):
    options = [str(tmp_path / "nope") if o == "NOPE" else o for o in options]
    assert main(["fan", TETRAHEDRON, "--quiet", *options]) == 2
    assert message in capsys.readouterr().err


def test_census(tmp_path, capsys):
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({
        "jobs": 2,
        "polytopality_max_cones": 60,
        "surfaces": [
            {"genus": 0, "punctures": [3, 4], "decoration": "standard"},
            {"genus": 1, "punctures": 3, "decoration": "standard"},
            {"genus": 0, "punctures": 4, "decoration": "random", "seeds": [2]},
            {"file": str(ROOT / "examples" / "torus3_polymake.json"), "name": "polymake torus"},
        ],
    }))
    assert main(["census", str(spec), "-o", str(tmp_path / "rows.json")]) == 0
    table = capsys.readouterr().out
    assert table.count("\n") == 2 + 5
    rows = json.loads((tmp_path / "rows.json").read_text())["rows"]
    by_name = {r["surface"]: r for r in rows}
    assert by_name["g0 n3 standard"]["f_vector"] == "6 9 4"
    assert by_name["g0 n4 standard"]["maximal_cones"] == 47
    assert by_name["g1 n3 standard"]["several_flips"] == 3  # the hexagonal torus: 3 flips per facet
    assert by_name["polymake torus"]["f_vector"] == "14 26 13"
    assert by_name["g0 n4 random seed 2"]["lower_dimensional"] == "1 (1 empty)"
    assert all(r["polytopal"] == "yes, checked" for r in rows)


def test_census_spec_errors(tmp_path, capsys):
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"surfaces": [{"genus": 0, "punctures": 2}]}))
    assert main(["census", str(spec)]) == 2
    spec.write_text(json.dumps({"surfaces": []}))
    assert main(["census", str(spec)]) == 2
    spec.write_text(json.dumps({"surfaces": [{"genus": 0, "punctures": 4, "decoration": "odd"}]}))
    assert main(["census", str(spec)]) == 2
    assert "decoration" in capsys.readouterr().err
    spec.write_text(json.dumps({"surfaces": [{"genus": 0, "punctures": 4, "decoration": "random", "max_numerator": 0}]}))
    assert main(["census", str(spec)]) == 2
    assert "max_numerator" in capsys.readouterr().err


def test_census_random_lengths_of_a_given_size():
    from hyperfan.secondary.census import surfaces_of

    spec = {"surfaces": [{"genus": 0, "punctures": 4, "decoration": "random", "seeds": [1, 2],
                          "max_numerator": 1000, "max_denominator": 1000}]}
    rows = surfaces_of(spec)
    assert [name for name, _, _ in rows] == ["g0 n4 random seed 1", "g0 n4 random seed 2"]
    lengths = [x for _, _, s in rows for x in s.lengths]
    assert max(x.p for x in lengths) > 9 and max(x.q for x in lengths) > 4  # beyond the small defaults
    assert all(1 <= x.p <= 1000 and 1 <= x.q <= 1000 for x in lengths)

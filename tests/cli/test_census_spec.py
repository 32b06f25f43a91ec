"""``docs/census.md``: every JSON example in it goes through the spec parser, and the complete
spec runs as a census (issue 13: the format was documented only as "see
hyperfan.secondary.census")."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from hyperfan.cli.main import main
from hyperfan.secondary.census import read_spec, surfaces_of
from hyperfan.surface import library

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "census.md"


def json_examples() -> list[object]:
    blocks = re.findall(r"```json\n(.*?)```", DOC.read_text(), re.S)
    assert blocks, "docs/census.md has no JSON examples"
    return [json.loads(block) for block in blocks]


def spec_of(example) -> dict:
    """A complete spec as it stands, an entry as the one entry of a spec."""
    return example if "surfaces" in example else {"surfaces": [example]}


def rows_expected(entry: dict) -> int:
    if "file" in entry:
        return 1
    punctures = entry["punctures"] if isinstance(entry["punctures"], list) else [entry["punctures"]]
    seeds = entry.get("seeds", [1]) if entry.get("decoration") == "random" else [None]
    return len(punctures) * len(seeds)


@pytest.mark.parametrize("index", range(len(json_examples())))
def test_every_example_is_a_spec_the_parser_reads(index, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)  # the examples' files are named from the repository root
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(spec_of(json_examples()[index])))
    spec = read_spec(spec_file)
    rows = surfaces_of(spec)
    assert len(rows) == sum(rows_expected(e) for e in spec["surfaces"])
    for entry in spec["surfaces"]:
        if "genus" in entry:
            made = [t for _, _, t in rows if t.genus == entry["genus"]]
            assert made, entry
    for name, decoration, surface in rows:
        assert surface.num_edges == 3 * (2 * surface.genus - 2 + surface.num_punctures)
        if decoration == "standard":
            assert surface == library.standard_surface(surface.genus, surface.num_punctures)


def test_the_doc_shows_each_kind_of_entry():
    entries = [e for example in json_examples() for e in spec_of(example)["surfaces"]]
    kinds = {"file" if "file" in e else e.get("decoration", "standard") for e in entries}
    assert kinds == {"standard", "random", "file"}
    assert any("max_numerator" in e for e in entries) and any("name" in e for e in entries)
    keys = {key for example in json_examples() if "surfaces" in example for key in example}
    assert keys == {"jobs", "polytopality_max_cones", "surfaces"}


def test_random_entries_are_the_surfaces_hyperfan_surface_writes(tmp_path, capsys):
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps({"surfaces": [{"genus": 1, "punctures": 2, "decoration": "random", "seeds": [2]}]}))
    [(_, _, surface)] = surfaces_of(read_spec(spec_file))
    assert main(["surface", "random", "1", "2", "--seed", "2", "-o", str(tmp_path / "s.json")]) == 0
    from hyperfan.surface.formats import read_surface

    assert read_surface(tmp_path / "s.json") == surface


def test_the_complete_example_runs_as_a_census(tmp_path):
    complete = next(example for example in json_examples() if "surfaces" in example)
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(complete))
    done = subprocess.run([sys.executable, "-m", "hyperfan", "census", str(spec_file), "-o", str(tmp_path / "rows.json")],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)  # fmt: skip
    assert done.returncode == 0, done.stderr
    rows = json.loads((tmp_path / "rows.json").read_text())["rows"]
    assert len(rows) == 6 and "six rows" in DOC.read_text()
    by_name = {r["surface"]: r for r in rows}
    assert by_name["g0 n4 standard"]["maximal_cones"] == 47  # the tetrahedron's fan
    assert by_name["pin-cushion (file)"]["f_vector"] == "6 9 4" == by_name["g0 n3 standard"]["f_vector"]
    assert by_name["once-punctured torus"]["genus"] == 1 and by_name["once-punctured torus"]["punctures"] == 1


def test_the_census_help_and_the_readme_point_at_the_doc(capsys):
    with pytest.raises(SystemExit):
        main(["census", "--help"])
    assert "docs/census.md" in capsys.readouterr().out
    assert "docs/census.md" in (ROOT / "README.md").read_text()
    assert len(surfaces_of(read_spec(ROOT / "examples" / "census_small.json"))) == 12  # as the doc says
    assert "census_small.json` (12 surfaces" in DOC.read_text()

"""``hyperfan bench --quick``: one table of backend ratios, written as JSON and CSV (issue 7)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from optional_packages import require_module

from hyperfan.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
BACKENDS = ["flint", "fraction", "gmpy2", "sympy"]
BACKENDS_EXTRA = "bash scripts/setup, the extra 'backends'"


@pytest.fixture(autouse=True)
def optional_libraries_installed():
    for module in ("gmpy2", "sympy"):
        require_module(module, BACKENDS_EXTRA)


def test_bench_quick_writes_one_table_as_json_and_csv(tmp_path, capsys):
    surface = str(ROOT / "examples" / "thrice_punctured_sphere.json")
    status = main(["bench", "--quick", "--surface", surface, "--flips", "30", "--series-flips", "40", "--output-dir", str(tmp_path)])
    assert status == 0
    printed = capsys.readouterr().out
    report = json.loads((tmp_path / "backends.json").read_text())
    assert report["backends"] == BACKENDS
    assert report["command"].startswith("hyperfan bench")
    assert {"cpu", "cores", "python", "python-flint", "gmpy2", "sympy", "pycddlib", "load_average_start"} <= set(report["machine"])
    kinds = [row["kind"] for row in report["rows"]]
    assert kinds == ["fan", "ptolemy", "edge inequalities", "flip algorithm", "cone conversions (pycddlib)", "cone conversions (hyperfan)"]
    for row in report["rows"]:
        assert row["same_answer_on_every_backend"]
        assert row["ratios"]["flint"] == 1.0 and set(row["ratios"]) == set(BACKENDS)
        assert all(s > 0 for s in row["seconds"].values())
        assert row["measures"]
        assert row["name"] in printed
    fan_row = report["rows"][0]
    assert fan_row["details"]["maximal_cones"] == 4
    assert set(fan_row["shares"]["flint"]) == {"flips", "edge forms", "cones", "pycddlib"}
    assert report["rows"][1]["details"]["bits"] > 500
    series = report["flip_bits"]["series"]
    assert set(series) == set(BACKENDS)
    assert all(points[-1][0] == 40 and points[-1][1] > points[0][1] for points in series.values())
    with (tmp_path / "backends.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert [r["workload"] for r in rows] == [r["name"] for r in report["rows"]]
    assert all(r["flint_ratio"] == "1.0000" and r["command"] == report["command"] for r in rows)

    assert main(["bench", "--table", str(tmp_path / "backends.json"), "--markdown"]) == 0
    markdown = capsys.readouterr().out
    assert markdown.count("\n| ") == len(report["rows"]) + 2 and "| workload | size |" in markdown
    assert report["command"] in markdown


def tracked_results() -> dict[str, bytes]:
    return {name: (ROOT / "benchmarks" / "results" / name).read_bytes() for name in ("backends.json", "backends.csv")}


def test_bench_writes_only_where_it_is_told(tmp_path, monkeypatch, capsys):
    """Issue 13: 'hyperfan bench --quick' overwrote the tracked benchmarks/results/backends.* and
    failed outside the repository root.  Now it runs from any folder, prints the table and writes
    nothing unless --json, --csv or --output-dir names where."""
    before = tracked_results()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    quick = ["bench", "--quick", "--flips", "20", "--series-flips", "20", "--backends", "flint,fraction"]
    assert main(quick) == 0
    printed = capsys.readouterr().out
    assert "fan thrice_punctured_sphere" in printed and "fan tetrahedron" in printed and "written" not in printed
    assert list(elsewhere.iterdir()) == []
    assert main([*quick, "--json", "run.json", "--csv", str(tmp_path / "run.csv")]) == 0
    assert capsys.readouterr().out.endswith(f"written: run.json\nwritten: {tmp_path / 'run.csv'}\n")
    assert [p.name for p in elsewhere.iterdir()] == ["run.json"]
    report = json.loads((elsewhere / "run.json").read_text())
    assert report["command"] == "hyperfan " + " ".join([*quick, "--json", "run.json", "--csv", str(tmp_path / "run.csv")])
    with (tmp_path / "run.csv").open() as handle:
        assert [r["workload"] for r in csv.DictReader(handle)] == [r["name"] for r in report["rows"]]
    assert tracked_results() == before
    assert main([*quick, "--json", str(tmp_path / "no folder" / "run.json")]) == 2
    assert "no folder" in capsys.readouterr().err
    assert main([*quick, "--output-dir", str(tmp_path / "no folder")]) == 2
    assert "no such folder" in capsys.readouterr().err


def test_bench_refuses_an_unknown_backend_and_a_missing_surface(tmp_path, capsys):
    assert main(["bench", "--quick", "--backends", "flint,float", "--no-write"]) == 2
    assert "unknown backend float" in capsys.readouterr().err
    assert main(["bench", "--quick", "--surface", str(tmp_path / "nowhere.json"), "--no-write"]) == 2
    assert "not found" in capsys.readouterr().err


def test_bench_help():
    with pytest.raises(SystemExit) as stop:
        main(["bench", "--help"])
    assert stop.value.code == 0

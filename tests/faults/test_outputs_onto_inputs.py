"""Issue 16: no command overwrites its own input; the check comes before any computation."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from hyperfan.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def _points(folder: Path) -> Path:
    path = folder / "points.txt"
    path.write_text("0 0\n1 0\n0 1\n1 1\n")
    return path


def _fan_file(folder: Path) -> Path:
    path = folder / "fan.json"
    assert main(["fan", str(EXAMPLES / "tetrahedron.json"), "-o", str(path), "--quiet"]) == 0
    return path


def _census_spec(folder: Path) -> Path:
    path = folder / "spec.json"
    shutil.copy(EXAMPLES / "census_small.json", path)
    return path


def _surface(folder: Path) -> Path:
    path = folder / "surface.json"
    shutil.copy(EXAMPLES / "tetrahedron.json", path)
    return path


@pytest.mark.parametrize(
    "command, make, option",
    [
        ("fan", _surface, "-o"),
        ("convert", _surface, "-o"),
        ("planar", _points, "-o"),
        ("polytopal", _fan_file, "--certificate"),
        ("census", _census_spec, "-o"),
        ("census", _census_spec, "--markdown"),
        ("plot", _fan_file, "-o"),
        ("draw", _surface, "-o"),
    ],
)
def test_no_command_overwrites_its_input(tmp_path, capsys, command, make, option):
    source = make(tmp_path)
    capsys.readouterr()
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    status = main([command, str(source), option, str(tmp_path / "." / source.name), "--quiet"]
                  if command not in ("convert", "draw", "plot") else [command, str(source), option, str(source)])
    err = capsys.readouterr().err
    assert status == 2
    assert "does not overwrite its input" in err and source.name in err
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_census_and_bench_do_not_overwrite_the_surfaces_they_read(tmp_path, capsys):
    surface = _surface(tmp_path)
    spec = tmp_path / "spec.json"
    spec.write_text('{"surfaces": [{"file": "surface.json"}]}')
    before = surface.read_bytes()
    assert main(["census", str(spec), "-o", str(surface), "--quiet"]) == 2
    assert "does not overwrite its input" in capsys.readouterr().err
    assert main(["bench", "--quick", "--surface", str(surface), "--json", str(surface)]) == 2
    assert "does not overwrite its input" in capsys.readouterr().err
    assert surface.read_bytes() == before

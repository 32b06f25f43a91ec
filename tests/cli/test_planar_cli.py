"""``hyperfan planar``: summary, the three fan formats, errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from hyperfan.cli.main import main
from hyperfan.io import read_fan

HEXAGON = "0 0\n1 1\n2 4\n3 9\n4 16\n5 25\n"


@pytest.fixture
def hexagon(tmp_path):
    path = tmp_path / "hexagon.txt"
    path.write_text("# a convex hexagon\n" + HEXAGON)
    return path


def test_summary(hexagon, capsys):
    assert main(["planar", str(hexagon), "--check"]) == 0
    out = capsys.readouterr().out
    assert "regular triangulations:          14" in out
    assert "fine regular triangulations:     14" in out
    assert "rays (modulo lineality):         9" in out
    assert "maximal cones:                   14" in out
    assert "normal fan of the secondary polytope: yes" in out
    assert "time:" in out


def test_hyperfan_fan_file(hexagon, tmp_path, capsys):
    out = tmp_path / "fan.json"
    assert main(["planar", str(hexagon), "-o", str(out)]) == 0
    data = json.loads(out.read_text())
    assert data["format"] == "hyperfan-fan/1" and data["support"] == "complete"
    assert data["ambient_dim"] == 6 and len(data["lineality"]) == 3
    assert len(data["rays"]) == 9 and len(data["maximal_cones"]) == 14 == len(data["cones"])
    assert data["points"][2] == ["2", "4"]
    cone = data["cones"][0]
    assert cone["rays"] == data["maximal_cones"][0] and len(cone["triangulation"]) == 4 and cone["fine"]
    assert sum(int(x) for x in cone["gkz"]) == 3 * 40  # 3 x the normalised volume (2 x area 20) of the hexagon
    assert all(f["neighbour"] != 0 for f in cone["facets"])


def test_gfan_and_polymake_formats(hexagon, tmp_path):
    gfan_file, polymake_file = tmp_path / "fan.gfan", tmp_path / "fan.poly"
    assert main(["planar", str(hexagon), "-o", str(gfan_file), "--format", "gfan"]) == 0
    fan = read_fan(gfan_file)
    assert len(fan.rays) == 9 and len(fan.lineality) == 3 and len(fan) == 14 and fan.support == "complete"
    assert main(["planar", str(hexagon), "-o", str(polymake_file), "--format", "polymake"]) == 0
    data = json.loads(polymake_file.read_text())
    assert data["_type"] == "fan::PolyhedralFan<Rational>" and data["_ns"]["polymake"][0] == "https://polymake.org"
    assert data["N_MAXIMAL_CONES"] == 14 and data["MAXIMAL_CONES"][-1] == {"cols": 9}


def test_json_points(tmp_path, capsys):
    path = tmp_path / "square.json"
    path.write_text(json.dumps({"points": [["0", "0"], ["1/2", "0"], ["0", "1/2"], ["1/2", "1/2"]]}))
    assert main(["planar", str(path)]) == 0
    assert "regular triangulations:          2" in capsys.readouterr().out


@pytest.mark.parametrize(
    "text, message",
    [
        ("0 0\n1 0\n0 0\n", "points 0 and 2 are the same point"),
        ("0 0\n1 1\n2 2\n", "lie on one line"),
        ("0 0\n1 x\n0 1\n", "line 2"),
        ('{"points": [[0, 0], [1.5, 0], [0, 1]]}', "float"),
    ],
)
def test_bad_input_exits_2(tmp_path, capsys, text, message):
    path = tmp_path / "bad.txt"
    path.write_text(text)
    assert main(["planar", str(path)]) == 2
    assert message in capsys.readouterr().err


def test_help_and_module_entry_point(hexagon):
    result = subprocess.run([sys.executable, "-m", "hyperfan", "planar", "--help"], capture_output=True, text=True)
    assert result.returncode == 0 and "--format" in result.stdout
    result = subprocess.run([sys.executable, "-m", "hyperfan", "planar", str(hexagon)], capture_output=True, text=True)
    assert result.returncode == 0 and "maximal cones:                   14" in result.stdout

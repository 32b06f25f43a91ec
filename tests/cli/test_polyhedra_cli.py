"""``hyperfan verify`` and ``hyperfan polytopal``: exit statuses, reports, certificates, all
three formats; in-process (fast) and once as a real process."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from hyperfan.cli.main import main
from hyperfan.polyhedra.examples import mother_of_all_examples as mother
from hyperfan.polyhedra.fan import Fan
from hyperfan.io import write_fan
from hyperfan.polyhedra.polytopal import check_certificate

PEERS = Path(__file__).resolve().parents[1] / "data" / "planar"
SQUARE = [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1)]




@pytest.fixture
def files(tmp_path):
    made = {}
    for name, fan, support in [
        ("square", Fan(SQUARE, [[0, 1], [1, 2], [2, 3], [3, 0]]), "complete"),
        ("overlap", Fan(SQUARE, [[0, 1], [1, 2], [2, 3], [3, 0], [4, 2]]), "complete"),
        ("three_quadrants", Fan(SQUARE, [[0, 1], [1, 2], [2, 3]]), "complete"),
        ("mother0", mother(0), "complete"),
        ("mother_half", mother(Fraction(1, 2)), None),
    ]:
        for fmt, suffix in (("hyperfan", "json"), ("polymake", "poly"), ("gfan", "gfan")):
            path = tmp_path / f"{name}.{suffix}"
            if fmt == "gfan" and name == "overlap":
                continue  # gfan's format lists all cones, which needs a valid fan
            write_fan(fan, path, fmt, support=support) if fmt == "hyperfan" else write_fan(fan, path, fmt)
            made[name, fmt] = path
    return made


@pytest.mark.parametrize("fmt", ["hyperfan", "polymake", "gfan"])
def test_verify_exit_statuses(files, fmt, capsys):
    assert main(["verify", str(files["square", fmt]), "--support", "complete"]) == 0
    assert "a valid fan" in capsys.readouterr().out
    assert main(["verify", str(files["three_quadrants", fmt]), "--support", "complete"]) == 1
    out = capsys.readouterr().out
    assert "gap" in out and "no cone covers" in out
    assert main(["verify", str(files["three_quadrants", fmt]), "--support", "none"]) == 0


def test_verify_uses_the_files_support_and_reports_overlaps(files, capsys):
    assert main(["verify", str(files["three_quadrants", "hyperfan"])]) == 1  # the file claims "complete"
    capsys.readouterr()
    assert main(["verify", str(files["overlap", "polymake"]), "--support", "none", "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["valid"] is False and report["violations"][0]["kind"] == "overlapping cones"
    assert report["violations"][0]["point"] is not None


def test_verify_the_orthant_fan(tmp_path, capsys):
    path = tmp_path / "fan.json"
    assert main(["fan", str(Path(__file__).resolve().parents[2] / "examples" / "thrice_punctured_sphere.json"), "-o", str(path), "--quiet"]) == 0
    assert main(["verify", str(path)]) == 0
    assert main(["verify", str(path), "--support", "complete"]) == 1
    assert main(["polytopal", str(path)]) == 0


@pytest.mark.parametrize("fmt", ["hyperfan", "polymake", "gfan"])
def test_polytopal_with_certificates(files, fmt, tmp_path, capsys):
    cert = tmp_path / f"half-{fmt}.json"
    assert main(["polytopal", str(files["mother_half", fmt]), "--certificate", str(cert)]) == 0
    data = json.loads(cert.read_text())
    assert data["polytopal"] is True and check_certificate(mother(Fraction(1, 2)), data).startswith("polytopal")
    assert main(["polytopal", str(files["mother_half", fmt]), "--check", str(cert)]) == 0
    farkas = tmp_path / f"zero-{fmt}.json"
    assert main(["polytopal", str(files["mother0", fmt]), "--certificate", str(farkas)]) == 1
    assert json.loads(farkas.read_text())["walls"]
    assert main(["polytopal", str(files["mother0", fmt]), "--check", str(farkas)]) == 1
    assert "Farkas certificate checked" in capsys.readouterr().out
    # a certificate for another fan proves nothing: exit 2
    assert main(["polytopal", str(files["mother0", fmt]), "--check", str(cert)]) == 2


def test_polytopal_non_convex_support(files, capsys):
    assert main(["polytopal", str(files["three_quadrants", "gfan"])]) == 1
    assert "non-convex support" in capsys.readouterr().out
    assert main(["polytopal", str(files["overlap", "hyperfan"])]) == 1
    assert "not a fan" in capsys.readouterr().out


def test_unreadable_input_is_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "hyperfan-fan/1", "ambient_dim": 2}')
    assert main(["verify", str(bad)]) == 2
    assert main(["polytopal", str(bad)]) == 2
    assert main(["verify", str(tmp_path / "missing.json")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_real_process_and_help():
    ngon = str(PEERS / "ngon6.gfan.txt")
    done = subprocess.run([sys.executable, "-m", "hyperfan", "verify", ngon, "--support", "complete"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and "14 maximal cones" in done.stdout
    done = subprocess.run([sys.executable, "-m", "hyperfan", "polytopal", ngon], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.startswith("polytopal")
    for command in ("verify", "polytopal"):
        done = subprocess.run([sys.executable, "-m", "hyperfan", command, "--help"], capture_output=True, text=True, timeout=60)
        assert done.returncode == 0 and "Exit 0" in done.stdout

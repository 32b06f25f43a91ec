"""``hyperfan fan SURFACE [-o FAN.json]``: the summary, exit statuses, the fan file.

In-process through ``hyperfan.cli.main.main`` (fast), and a few runs of ``python -m
hyperfan`` as a real process (the entry point, exit statuses, no progress off a terminal).
Expected numbers come from the thesis and polymake (tests/data/surfaces/polymake.json).
"""

from __future__ import annotations

import json
import os
import pty
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hyperfan.cli.main import main
from hyperfan.io import read_fan
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.formats import read_surface, to_data
from hyperfan.surface.library import tetrahedron

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hyperfan", *args], capture_output=True, text=True, timeout=120)


def summary(text: str) -> dict[str, str]:
    """The ``key: value`` lines of the summary."""
    fields = {}
    for line in text.splitlines():
        key, sep, value = line.partition(":")
        if sep:
            fields[key.strip()] = value.strip()
    return fields


@pytest.mark.parametrize(
    "example, expected",
    [
        ("thrice_punctured_sphere.json", {"punctures": "3", "genus": "0", "edges": "3", "maximal cones": "4", "rays": "6", "f-vector": "6 9 4"}),
        ("tetrahedron.json", {"punctures": "4", "genus": "0", "edges": "6", "maximal cones": "47", "rays": "42",
                              "f-vector": "42 132 138 47", "facets needing several flips": "0"}),
        ("tetrahedron_generic.json", {"maximal cones": "53", "rays": "60", "f-vector": "60 168 162 53"}),
        ("torus3_polymake.json", {"punctures": "3", "genus": "1", "edges": "9", "maximal cones": "13", "f-vector": "14 26 13"}),
        ("hexagonal_torus.json", {"maximal cones": "4", "f-vector": "6 9 4", "facets needing several flips": "3"}),
        ("tetrahedron_halfedges.json", {"maximal cones": "47", "f-vector": "42 132 138 47"}),
    ],  # fmt: skip
)
def test_summary(example, expected, capsys):
    assert main(["fan", str(EXAMPLES / example), "--quiet"]) == 0
    out = capsys.readouterr().out
    fields = summary(out)
    for key in ("punctures", "genus", "edges", "maximal cones", "rays", "f-vector",
                "facets needing several flips", "facets with non-commuting flips", "time"):  # fmt: skip
        assert key in fields, f"the summary has no {key!r} line:\n{out}"
    for key, value in expected.items():
        assert fields[key] == value, key
    assert fields["time"].endswith(" s") and float(fields["time"][:-2]) >= 0


def test_summary_reports_noncommuting_flips(capsys):
    """polymake's 13-cone torus has facets whose weakly Delaunay edges share a triangle."""
    assert main(["fan", str(EXAMPLES / "torus3_polymake.json"), "--quiet"]) == 0
    fields = summary(capsys.readouterr().out)
    assert int(fields["facets with non-commuting flips"]) > 0
    assert int(fields["facets needing several flips"]) >= int(fields["facets with non-commuting flips"])


def test_polymake_format_input(tmp_path, capsys):
    path = tmp_path / "tetrahedron_polymake.json"
    path.write_text(json.dumps(to_data(tetrahedron([1, 2, 3, 4, 5, 6]), "polymake")))
    assert main(["fan", str(path), "--quiet"]) == 0
    assert summary(capsys.readouterr().out)["f-vector"] == "60 168 162 53"


def test_check_gives_the_same_summary(capsys):
    path = str(EXAMPLES / "torus3_polymake.json")
    assert main(["fan", path, "--quiet"]) == 0
    plain = summary(capsys.readouterr().out)
    assert main(["fan", path, "--quiet", "--check"]) == 0
    checked = summary(capsys.readouterr().out)
    for key in ("time", "time by phase"):
        plain.pop(key), checked.pop(key)
    report = checked.pop("check")
    assert checked == plain
    # what --check checked and found (issue 13: it said nothing): every interior facet, from both sides
    fan = secondary_fan(read_surface(path), cross_every_facet=True)
    interior = len(fan.interior_facets())
    assert report.startswith("passed: ")
    assert f"each of the {interior} interior facets crossed from both of its cones ({2 * interior} crossings" in report
    assert f"{len(fan.boundary_facets())} facets in the orthant's boundary" in report
    assert fan.crossings == 2 * interior
    assert secondary_fan(read_surface(path)).crossings == len(fan.maximal_cones) - 1  # N - 1 without --check


def test_time_by_phase_adds_up_to_the_wall_time(tmp_path):
    """Issue 13: the summary's time left out the f-vector and the writing.  Now the total is the
    process's wall time (less the interpreter's start) and the phases add up to it."""
    started = time.perf_counter()
    done = run("fan", str(EXAMPLES / "sphere5.json"), "-o", str(tmp_path / "fan.json"))
    wall = time.perf_counter() - started
    assert done.returncode == 0, done.stderr
    fields = summary(done.stdout)
    total = float(fields["time"].removesuffix(" s"))
    phases = dict(part.rsplit(" ", 2)[:2] for part in fields["time by phase"].split(", "))
    assert list(phases) == ["start-up", "reading", "traversal", "f-vector", "summary", "writing"]
    assert abs(sum(map(float, phases.values())) - total) <= 0.01 * len(phases)  # rounding to 0.01 s each
    interpreter = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import hyperfan"], check=True, timeout=60)
    interpreter = time.perf_counter() - interpreter
    assert total <= wall
    assert wall - total <= 2 * interpreter + 0.5, (wall, total, interpreter)


def test_output_file(tmp_path, capsys):
    out = tmp_path / "fan.json"
    assert main(["fan", str(EXAMPLES / "tetrahedron.json"), "--quiet", "-o", str(out)]) == 0
    fields = summary(capsys.readouterr().out)
    assert fields["written"] == str(out)
    data = json.loads(out.read_text())
    assert data["format"] == "hyperfan-fan/1"
    assert len(data["maximal_cones"]) == 47 and data["f_vector"] == [42, 132, 138, 47]
    fan = read_fan(out)
    assert fan.surface == read_surface(EXAMPLES / "tetrahedron.json") and len(fan) == 47
    assert [p.name for p in tmp_path.iterdir()] == ["fan.json"]  # no temporary file left


def test_output_file_records_the_command(tmp_path):
    out = tmp_path / "fan.json"
    done = run("fan", str(EXAMPLES / "thrice_punctured_sphere.json"), "-o", str(out))
    assert done.returncode == 0, done.stderr
    data = json.loads(out.read_text())
    assert data["command"].startswith("hyperfan fan ")
    assert str(out) in data["command"]


def test_real_process_is_quiet_off_a_terminal():
    done = run("fan", str(EXAMPLES / "tetrahedron.json"))
    assert done.returncode == 0
    assert done.stderr == ""  # no progress display when stderr is not a terminal
    assert summary(done.stdout)["maximal cones"] == "47"


BAD_INPUT = {
    "missing_file": None,
    "malformed_json": '{"triangulation": ',
    "not_an_object": "[1, 2]",
    "unknown_format": '{"faces": []}',
    "float_length": '{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": [1.5, 1, 1]}',
    "negative_length": '{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": ["1", "-1", "1"]}',
    "too_few_lengths": '{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": ["1", "1"]}',
    "no_twin": '{"triangulation": "(0,1,2)(~0,~2,3)", "lengths": ["1", "1", "1", "1"]}',
    "two_sides": '{"triangulation": "(0,1,2)(~0,~2)", "lengths": ["1", "1", "1"]}',
    "bad_punctures": '{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": ["1", "1", "1"], "punctures": [[0, 0], [0, 0], [0, 0]]}',
    "bad_dcel": '{"DCEL": [[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 0]], "PENNER_COORDINATES": [1, 1, 1]}',
}


@pytest.mark.parametrize("name", BAD_INPUT)
def test_bad_input_exits_2(name, tmp_path, capsys):
    path = tmp_path / f"{name}.json"
    if BAD_INPUT[name] is not None:
        path.write_text(BAD_INPUT[name])
    assert main(["fan", str(path), "--quiet"]) == 2
    captured = capsys.readouterr()
    assert captured.err.startswith("hyperfan fan: error: ")
    assert "Traceback" not in captured.err
    assert "maximal cones" not in captured.out


def test_bad_input_exits_2_in_a_real_process(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(BAD_INPUT["float_length"])
    done = run("fan", str(path))
    assert done.returncode == 2
    assert "float" in done.stderr and "Traceback" not in done.stderr


def test_usage_errors_exit_2():
    assert run("fan").returncode == 2  # no surface
    assert run("fan", str(EXAMPLES / "tetrahedron.json"), "--no-such-option").returncode == 2


def test_unwritable_output_exits_2(tmp_path):
    done = run("fan", str(EXAMPLES / "thrice_punctured_sphere.json"), "-o", str(tmp_path / "missing" / "fan.json"))
    assert done.returncode == 2
    assert "Traceback" not in done.stderr


def test_help():
    done = run("fan", "--help")
    assert done.returncode == 0
    assert "-o" in done.stdout and "hyperfan-fan/1" in done.stdout


def stderr_on_a_terminal(*args: str, delay: str = "0") -> tuple[int, str]:
    """Run ``python -m hyperfan ARGS`` with standard error a terminal (a pty); its status and
    what the terminal got.  ``delay``: HYPERFAN_PROGRESS_DELAY (0: show every phase)."""
    master, slave = pty.openpty()
    try:
        done = subprocess.run(
            [sys.executable, "-m", "hyperfan", *args],
            stdout=subprocess.PIPE, stderr=slave, timeout=120, env={**os.environ, "HYPERFAN_PROGRESS_DELAY": delay},
        )  # fmt: skip
        os.close(slave)
        chunks = []
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # the terminal is closed once everything was read
                break
            if not chunk:
                break
            chunks.append(chunk)
        return done.returncode, b"".join(chunks).decode()
    finally:
        os.close(master)


def test_progress_on_a_terminal(tmp_path):
    """On a terminal every phase shows a progress line with a rate and the time left (here from
    the start: HYPERFAN_PROGRESS_DELAY=0), cleared at the end; --quiet silences it; the default
    delay of 2 s keeps a quick run silent."""
    fan = str(tmp_path / "fan.json")
    status, text = stderr_on_a_terminal("fan", str(EXAMPLES / "sphere5.json"), "-o", fan)
    assert status == 0
    lines = [line.strip() for line in text.split("\r") if line.strip()]
    assert any(re.fullmatch(r"traversal: \d+ of \d+ cones found so far, [\d.]+ cones/s(, at least .+ left)?", line)
               for line in lines), lines  # fmt: skip
    assert any(re.fullmatch(r"writing: \d+/\d+ cones, [\d.]+ cones/s(, about .+ left)?", line) for line in lines), lines
    assert text.endswith("\r"), "the last progress line is cleared"
    status, text = stderr_on_a_terminal("verify", fan)
    assert status == 0 and "verify: 286/286 cones" in text  # verify reads the cones one at a time
    status, text = stderr_on_a_terminal("fan", str(EXAMPLES / "sphere5.json"), "--quiet")
    assert status == 0 and text == ""
    status, text = stderr_on_a_terminal("fan", str(EXAMPLES / "tetrahedron.json"), delay="2")
    assert status == 0 and text == ""

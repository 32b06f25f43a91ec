"""The bad-input suite (issue 16): every command and file format, generated from the tables of
:mod:`bad_input_cases`.  Each case runs the command line in-process
(:func:`hyperfan.cli.main.main`) in a folder of its own and asserts

- exit status 2,
- an error message that names the problem (a substring of the table's),
- no traceback,
- no file in the folder created, changed or removed (the inputs included); the command runs
  with that folder as its working folder, so that a stray relative write would show.

A few cases run through a real process too (``python -m hyperfan``)."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bad_input_cases import (
    BAD_ARGUMENTS,
    BAD_FANS,
    BAD_PLACES,
    BAD_POINTS,
    BAD_SPECS,
    BAD_SURFACES,
    FAN_COMMANDS,
    OUTPUT_OPTIONS,
    SURFACE_COMMANDS,
)
from hyperfan.cli.main import main
from hyperfan.limits import LIMITS

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def good(tmp_path_factory) -> dict[str, str]:
    """The good files the tables mutate and the commands take: surfaces in each format, the
    tetrahedron's fan in each fan format, a point set, a census spec."""
    folder = tmp_path_factory.mktemp("good")
    tetrahedron = str(EXAMPLES / "tetrahedron.json")
    files = {
        "surface": (EXAMPLES / "tetrahedron.json").read_text(),
        "halfedges": (EXAMPLES / "tetrahedron_halfedges.json").read_text(),
        "polymake": (EXAMPLES / "torus3_polymake.json").read_text(),
        "points": (ROOT / "tests" / "data" / "planar" / "grid2x3.points").read_text(),
        "spec": json.dumps({"surfaces": [{"genus": 0, "punctures": 4}]}),
        "big_surface": None,
        "long_surface": json.dumps({"triangulation": "(0,1,2)(~0,~1,~2)", "lengths": ["1234567890", "1", "1"]}),
        "broken": '{"polytopal": tr',
        "array": "[1, 2]",
        "bad": '{"triangulation": 3}',
    }
    for name, argv in {
        "fan": ["-o", "fan.json"],
        "stream": ["-o", "fan.jsonl"],
        "orbits": ["--symmetry", "--orbits", "-o", "fan.orbits"],
        "polymake_fan": ["--format", "polymake", "-o", "fan.pm"],
        "gfan": ["--format", "gfan", "-o", "fan.gfan"],
    }.items():
        argv = [str(folder / a) if a.startswith("fan.") else a for a in argv]
        assert main(["fan", tetrahedron, "--quiet", *argv]) == 0
        files[name] = Path(argv[-1]).read_text()
    assert main(["surface", "sphere", "20", "-o", str(folder / "big.json")]) == 0
    files["big_surface"] = (folder / "big.json").read_text()
    return files


FAN_FORMATS = {"polymake": "polymake_fan"}  # the table's name of a good fan file -> the fixture's


def snapshot(folder: Path) -> dict[str, str]:
    """Every file and folder under ``folder``: its content's hash (``"folder"`` for folders)."""
    result = {}
    for path in sorted(folder.rglob("*")):
        key = str(path.relative_to(folder))
        result[key] = "folder" if path.is_dir() else hashlib.sha256(path.read_bytes()).hexdigest()
    return result


def prepare(folder: Path, good: dict[str, str], files: dict, fan_names: bool = False) -> dict[str, str]:
    """Write the standard files and the case's ``files`` into ``folder``; the placeholders."""
    places = {"dir": str(folder)}
    standard = {"surface": "surface.json", "fan": "fan.json", "points": "grid.points", "spec": "spec.json",
                "big_surface": "big.json", "long_surface": "long.json", "broken": "broken.json", "array": "array.json",
                "bad": "bad.json"}
    for key, name in standard.items():
        (folder / name).write_text(good[key])
        places[key] = str(folder / name)
    for name, content in files.items():
        if callable(content):
            view = dict(good, **{k: good[v] for k, v in FAN_FORMATS.items()}) if fan_names else good
            content = content(view)
        path = folder / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)
        places[name.split(".")[0]] = str(path)
    return places


def run(argv: list[str], folder: Path, capsys, monkeypatch) -> tuple[int, str]:
    monkeypatch.chdir(folder)
    try:
        status = main(argv)
    except SystemExit as stop:  # argparse's usage errors
        status = stop.code
    _, err = capsys.readouterr()
    return status, err


def check(argv: list[str], files: dict, message: str, good, tmp_path, capsys, monkeypatch, fan_names: bool = False,
          make=None) -> str:
    folder = tmp_path / "run"
    folder.mkdir()
    places = prepare(folder, good, files, fan_names)
    if make is not None:
        make(folder)
    argv = [a.format(**places) for a in argv]
    before = snapshot(folder)
    status, err = run(argv, folder, capsys, monkeypatch)
    assert status == 2, f"{argv}: status {status}\n{err}"
    assert message.lower() in err.lower(), f"{argv}: {message!r} not in\n{err}"
    assert "Traceback" not in err, err
    own = [line for line in err.splitlines() if line.strip() and not line.startswith(("usage:", " "))]
    assert len(own) <= 2, err  # a message (after argparse's usage), not a dump
    assert snapshot(folder) == before, "a file in the run's folder changed"
    assert (LIMITS.digits, LIMITS.dimension, LIMITS.cones) == (200_000, 100, 2_000_000)  # reset after the run
    return err


def table(rows, commands):
    return [pytest.param(cmd, content, message, id=f"{cmd_id}-{row_id}")
            for row_id, content, message in rows for cmd_id, cmd in commands]


@pytest.mark.parametrize("command, content, message", table(BAD_SURFACES, SURFACE_COMMANDS))
def test_bad_surface_file(command, content, message, good, tmp_path, capsys, monkeypatch):
    check(command, {"in.json": content}, message, good, tmp_path, capsys, monkeypatch)


@pytest.mark.parametrize("command, content, message", table(BAD_FANS, FAN_COMMANDS))
def test_bad_fan_file(command, content, message, good, tmp_path, capsys, monkeypatch):
    check(command, {"in.fan": content}, message, good, tmp_path, capsys, monkeypatch, fan_names=True)


@pytest.mark.parametrize("command, content, message", table(BAD_POINTS, [("planar", ["planar", "{in}"])]))
def test_bad_points_file(command, content, message, good, tmp_path, capsys, monkeypatch):
    check(command, {"in.points": content}, message, good, tmp_path, capsys, monkeypatch)


@pytest.mark.parametrize("command, content, message", table(BAD_SPECS, [("census", ["census", "{in}", "--quiet"])]))
def test_bad_census_spec(command, content, message, good, tmp_path, capsys, monkeypatch):
    check(command, {"in.json": content}, message, good, tmp_path, capsys, monkeypatch)


def _output_cases():
    for option_id, argv in OUTPUT_OPTIONS:
        for place_id, place, message in BAD_PLACES:
            yield pytest.param(argv, place, message, id=f"{option_id}-{place_id}")


@pytest.mark.parametrize("argv, place, message", list(_output_cases()))
def test_bad_output_path_refused_before_the_work(argv, place, message, good, tmp_path, capsys, monkeypatch):
    """Every output option, into a missing folder, onto a folder, under a file: exit 2 at once
    (the commands would compute for a while first: the tetrahedron's fan, a census row, a
    benchmark, the polytopality LP)."""
    suffixes = [a[3:] for a in argv if a.startswith("OUT")]
    target = place.replace("/out", "/out" + suffixes[0]) if place != "{dir}" else "{dir}/out" + suffixes[0]
    make = None
    if place == "{dir}":  # a folder where the file would go
        make = lambda folder: (folder / ("out" + suffixes[0])).mkdir()  # noqa: E731
    argv = [target if a.startswith("OUT") else a for a in argv]
    started = time.perf_counter()
    check(argv, {}, message, good, tmp_path, capsys, monkeypatch, make=make)
    assert time.perf_counter() - started < 5


@pytest.mark.parametrize("argv, message", [pytest.param(a, m, id=i) for i, a, m in BAD_ARGUMENTS])
def test_bad_arguments(argv, message, good, tmp_path, capsys, monkeypatch):
    check(argv, {}, message, good, tmp_path, capsys, monkeypatch)


def test_the_suite_has_at_least_250_cases():
    count = (len(BAD_SURFACES) * len(SURFACE_COMMANDS) + len(BAD_FANS) * len(FAN_COMMANDS) + len(BAD_POINTS)
             + len(BAD_SPECS) + len(OUTPUT_OPTIONS) * len(BAD_PLACES) + len(BAD_ARGUMENTS))
    assert count >= 250


def test_the_tiny_huge_fan_is_refused_at_once(tmp_path, capsys, monkeypatch):
    """The 100-byte fan of ambient dimension 10^8 (7.6 GB in verify before): refused in well
    under a second, naming the dimension and the option; with the option it is read."""
    path = tmp_path / "huge.json"
    path.write_text('{"format":"hyperfan-fan/1","ambient_dim":100000000,"rays":[],"maximal_cones":[[]]}')
    started = time.perf_counter()
    status, err = run(["verify", str(path)], tmp_path, capsys, monkeypatch)
    assert status == 2 and "100,000,000" in err and "--max-dim" in err
    assert time.perf_counter() - started < 1
    small = tmp_path / "small.json"
    small.write_text('{"format":"hyperfan-fan/1","ambient_dim":20,"rays":[],"maximal_cones":[[]]}')
    assert run(["verify", str(small), "--max-dim", "30"], tmp_path, capsys, monkeypatch)[0] in (0, 1)
    assert run(["verify", str(small), "--max-dim", "19"], tmp_path, capsys, monkeypatch)[0] == 2


def test_a_long_number_within_a_raised_limit_is_read(tmp_path, capsys, monkeypatch):
    """--max-digits lifts the limit: the same surface file is refused and then read."""
    path = tmp_path / "long.json"
    path.write_text(json.dumps({"triangulation": "(0,1,2)(~0,~1,~2)", "lengths": ["1" * 50, "1", "1"]}))
    status, err = run(["cone", str(path), "--max-digits", "49"], tmp_path, capsys, monkeypatch)
    assert status == 2 and "50 digits" in err
    assert run(["cone", str(path), "--max-digits", "50"], tmp_path, capsys, monkeypatch)[0] == 0


SUBPROCESS_CASES = [
    (["verify", "{dir}/deep.json"], '{"rays": ' + "[" * 100_000, "nested"),
    (["fan", "{dir}/deep.json"], '{"triangulation": "(0,1,2)(~0,~1,~2)", "lengths": [' + "9" * 3_000_000 + "]}", "--max-digits"),
    (["census", "{dir}/deep.json", "--jobs", "0"], "{}", "--jobs"),
    (["fan", "{dir}/deep.json", "-o", "{dir}/no/such/fan.jsonl"], "{}", "does not exist"),
]


@pytest.mark.parametrize("argv, content, message", SUBPROCESS_CASES, ids=[" ".join(a[:1] + a[2:]) for a, _, _ in SUBPROCESS_CASES])
def test_bad_input_in_a_real_process(argv, content, message, tmp_path):
    (tmp_path / "deep.json").write_text(content)
    before = snapshot(tmp_path)
    environment = dict(os.environ, PYTHONPATH=str(ROOT))
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "hyperfan", *[a.format(dir=tmp_path) for a in argv]], capture_output=True,
                          text=True, cwd=tmp_path, env=environment, timeout=60)
    assert done.returncode == 2, done.stderr
    assert message in done.stderr and "Traceback" not in done.stderr
    assert snapshot(tmp_path) == before
    assert time.perf_counter() - started < 20


def test_an_internal_error_has_its_own_status(monkeypatch, capsys, tmp_path):
    """A bug (any exception hyperfan did not mean) exits 3 with one line asking for a report,
    never 1 (a verdict) and never a traceback."""
    from hyperfan.cli import surface_commands

    def broken(*args, **kwargs):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(surface_commands, "read_surface", broken)
    status, err = run(["cone", str(EXAMPLES / "tetrahedron.json")], tmp_path, capsys, monkeypatch)
    assert status == 3
    assert "internal error" in err and "report" in err and "ZeroDivisionError" in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_unused_good_files_are_good(good, tmp_path, capsys, monkeypatch):
    """The good files the tables mutate are good: each command accepts them (so a case fails
    for its mutation, not for a bad original)."""
    folder = tmp_path
    names = {"surface.json": "surface", "h.json": "halfedges", "p.json": "polymake", "fan.json": "fan",
             "fan.jsonl": "stream", "fan.orbits": "orbits", "fan.pm": "polymake_fan", "fan.gfan": "gfan",
             "grid.points": "points", "spec.json": "spec"}
    for name, key in names.items():
        (folder / name).write_text(good[key])
    for argv in (["cone", "surface.json"], ["cone", "h.json"], ["cone", "p.json"], ["planar", "grid.points"],
                 *[["verify", name] for name in ("fan.json", "fan.jsonl", "fan.orbits", "fan.pm", "fan.gfan")]):
        status, err = run(argv, folder, capsys, monkeypatch)
        assert status == 0, (argv, err)
    shutil.rmtree(folder / "__pycache__", ignore_errors=True)

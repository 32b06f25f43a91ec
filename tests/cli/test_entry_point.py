"""The entry point ``python -m hyperfan`` as a real process: what every command shares.

Output into a closed pipe (``hyperfan fan X | head -3``) ends quietly, for every command
(issue 13): no traceback, status 141 as for a tool stopped by SIGPIPE, and the files the
command writes are complete.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def run_into_closed_pipe(*args: str) -> subprocess.CompletedProcess:
    """Run ``python -m hyperfan ARGS`` with standard output a pipe whose reader has gone."""
    reader, writer = os.pipe()
    os.close(reader)
    try:
        return subprocess.run([sys.executable, "-m", "hyperfan", *args], stdout=writer, stderr=subprocess.PIPE,
                              text=True, timeout=300, cwd=ROOT)  # fmt: skip
    finally:
        os.close(writer)


@pytest.fixture(scope="module")
def fan_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("pipe") / "fan.json"
    done = subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(EXAMPLES / "tetrahedron.json"), "-o", str(path)],
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return path


@pytest.mark.parametrize("command, status", [
    (["fan", "examples/tetrahedron.json"], 141),
    (["fan", "examples/tetrahedron.json", "--check"], 141),
    (["verify", "FAN"], 141),
    (["polytopal", "FAN"], 141),
    (["planar", "examples/no such points.txt"], 2),  # bad input still says what is wrong, on standard error
    (["cone", "examples/sphere5.json"], 141),
    (["convert", "examples/sphere6.json", "--to", "polymake"], 141),
    (["fan", "--help"], 141),  # argparse's help too, whichever Python runs it
    (["bench", "--table", "benchmarks/results/backends.json"], 141),
])  # fmt: skip
def test_closed_pipe_ends_quietly(fan_file, command, status):
    command = [str(fan_file) if a == "FAN" else a for a in command]
    done = run_into_closed_pipe(*command)
    assert "Traceback" not in done.stderr and "BrokenPipe" not in done.stderr, done.stderr
    assert done.returncode == status, done.stderr
    if status == 2:
        assert "error:" in done.stderr and "no such points" in done.stderr
    else:
        assert done.stderr == ""


def test_closed_pipe_keeps_the_written_file(tmp_path):
    out = tmp_path / "fan.json"
    done = run_into_closed_pipe("fan", "examples/tetrahedron.json", "-o", str(out))
    assert done.returncode == 141 and done.stderr == ""
    assert json.loads(out.read_text())["f_vector"] == [42, 132, 138, 47]


def test_a_pipe_closed_half_way(tmp_path):
    """The shell's ``| head -3``: the reader takes three lines and leaves."""
    done = subprocess.run(f"{sys.executable} -m hyperfan cone examples/sphere6.json | head -3",
                          shell=True, capture_output=True, text=True, timeout=120, cwd=ROOT)  # fmt: skip
    assert done.returncode == 0 and done.stderr == ""
    assert len(done.stdout.splitlines()) == 3

"""Checkpoints: a run killed (SIGKILL, a real process) and resumed gives exactly the fan of an
uninterrupted run; the streamed fan file (issue 8)."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hyperfan.errors import FormatError, InputError
from hyperfan.secondary.checkpoint import read_state, stream_path_of
from hyperfan.io.stream import fan_from_stream, read_stream, stream_summary
from hyperfan.secondary.parallel import run_reverse_search
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from hyperfan.surface.formats import read_surface

ROOT = Path(__file__).resolve().parents[2]


def _same(fan, other):
    assert fan.cone_sets() == other.cone_sets()
    assert fan.f_vector == other.f_vector


def _command(surface_file, checkpoint, *extra):
    return [sys.executable, "-m", "hyperfan", "fan", str(surface_file), "--checkpoint", str(checkpoint),
            "--checkpoint-interval", "0", "--quiet", *extra]


@pytest.mark.parametrize("seed, jobs", [(1, 1), (2, 2)])
def test_a_run_killed_at_a_random_moment_resumes_to_the_same_fan(tmp_path, seed, jobs):
    # the 6-punctured sphere: its run (3-5 s) is long enough to be killed in the middle; the
    # 5-punctured sphere's often finished before the random moment came
    surface_file = ROOT / "examples" / "sphere6.json"
    checkpoint = tmp_path / "run.ckpt"
    rng = random.Random(seed)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    killed_mid_run = False
    for attempt in range(4):
        process = subprocess.Popen(_command(surface_file, checkpoint, "--jobs", str(jobs)), cwd=ROOT, env=env,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        # wait until the run has really started (its first checkpoint exists), then a random moment
        deadline = time.monotonic() + 60
        while not checkpoint.exists() and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        time.sleep(rng.uniform(0.05, 1.0) * (attempt + 1) / 2)
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)  # the run and its workers, no chance to clean up
            process.wait()
            state = read_state(checkpoint)
            if not state.complete:
                killed_mid_run = True
                break
        process.wait()
        checkpoint.unlink(missing_ok=True)
    assert killed_mid_run, "the run always finished before it could be killed"
    before = read_state(checkpoint)
    assert before.pending and not before.complete
    done = subprocess.run(_command(surface_file, checkpoint, "--resume", "-o", str(tmp_path / "fan.json")),
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "resumed" in done.stdout
    resumed = fan_from_stream(stream_path_of(checkpoint))
    _same(resumed, secondary_fan(read_surface(surface_file)))
    data = json.loads((tmp_path / "fan.json").read_text())
    assert len(data["maximal_cones"]) == 1494


class _Stop(Exception):
    pass


def test_lines_past_the_checkpoint_are_cut_off_and_redone(tmp_path):
    """Stop a run right after a task's cones reached the stream but before the state covering
    them was written, tear the last line, and resume."""
    surface = library.sphere(5)
    checkpoint = tmp_path / "c"
    calls = []

    def stop_at_the_fourth_task(done, known):
        calls.append(done)
        if len(calls) == 4:
            raise _Stop

    with pytest.raises(_Stop):
        run_reverse_search(surface, checkpoint=checkpoint, interval=0, budget=20, progress=stop_at_the_fourth_task)
    state = read_state(checkpoint)
    stream = stream_path_of(checkpoint)
    assert stream.stat().st_size > state.stream_bytes  # cones past the state
    assert state.cones == calls[2] and state.pending
    with stream.open("a") as handle:
        handle.write('{"rays": [[1, 0')  # and a torn line
    run = run_reverse_search(checkpoint=checkpoint, resume=True)
    assert run.resumed
    _same(run.fan, secondary_fan(surface))
    assert len(list(read_stream(stream)[1])) == 286


def test_resuming_needs_a_checkpoint_of_the_same_surface(tmp_path):
    with pytest.raises(InputError, match="no checkpoint"):
        run_reverse_search(checkpoint=tmp_path / "none", resume=True)
    run_reverse_search(library.tetrahedron(), checkpoint=tmp_path / "c", interval=0)
    with pytest.raises(InputError, match="another surface"):
        run_reverse_search(library.square_torus(), checkpoint=tmp_path / "c", resume=True)
    again = run_reverse_search(checkpoint=tmp_path / "c", resume=True)  # a finished run: nothing to do
    assert again.tasks == 0 and len(again.fan.fan_cones) == 47


def test_stream_file_reads_back_and_detects_an_incomplete_file(tmp_path):
    surface = library.tetrahedron()
    checkpoint = tmp_path / "c"
    stream = tmp_path / "fan.jsonl"
    run = run_reverse_search(surface, checkpoint=checkpoint, stream=stream, assemble=False, interval=0, budget=5)
    assert run.fan is None and run.stream == stream
    summary = stream_summary(stream)
    plain = secondary_fan(surface)
    assert summary == {"maximal cones": 47, "rays": 42, "f_vector": plain.f_vector}
    _same(fan_from_stream(stream), plain)
    lines = stream.read_text().splitlines(keepends=True)
    (tmp_path / "cut.jsonl").write_text("".join(lines[:-1]))
    with pytest.raises(FormatError, match="incomplete"):
        list(read_stream(tmp_path / "cut.jsonl")[1])
    (tmp_path / "torn.jsonl").write_text("".join(lines[:-1]) + lines[-1][:5])
    with pytest.raises(FormatError, match="cut off"):
        list(read_stream(tmp_path / "torn.jsonl")[1])
    assert len(list(read_stream(tmp_path / "cut.jsonl", require_end=False)[1])) == 47

"""Issue 16, faults: checkpoints as untrusted input, the safe writer under kills and concurrent
runs, workers that die with their master, Ctrl-C.  Real ``hyperfan`` processes where a signal
is the point, the CLI's :func:`main` in this process otherwise."""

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

from hyperfan.cli.main import main
from hyperfan.io import read_fan
from hyperfan.io.stream import fan_from_stream
from hyperfan.secondary.checkpoint import read_state, stream_path_of
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.formats import read_surface

ROOT = Path(__file__).resolve().parents[2]
TETRAHEDRON = ROOT / "examples" / "tetrahedron.json"
THRICE = ROOT / "examples" / "thrice_punctured_sphere.json"
SPHERE6 = ROOT / "examples" / "sphere6.json"  # 1494 cones, a few seconds: long enough to be hit
ENV = dict(os.environ, PYTHONPATH=str(ROOT))


def _fan(capsys, *argv):
    status = main(["fan", *map(str, argv), "--quiet"])
    out, err = capsys.readouterr()
    return status, out, err


def _popen(*argv, **kwargs):
    return subprocess.Popen([sys.executable, "-m", "hyperfan", "fan", *map(str, argv), "--quiet"], cwd=ROOT, env=ENV,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def _wait_for(path: Path, process, seconds: float = 60) -> None:
    deadline = time.monotonic() + seconds
    while not path.exists() and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


@pytest.fixture
def finished(tmp_path, capsys):
    """A finished checkpointed run of the tetrahedron in tmp_path/run/t.ck."""
    folder = tmp_path / "run"
    folder.mkdir()
    checkpoint = folder / "t.ck"
    status, _, err = _fan(capsys, TETRAHEDRON, "--checkpoint", checkpoint, "--checkpoint-interval", "0")
    assert status == 0, err
    return checkpoint


# --- the wrong fan with success, and checkpoints as untrusted input


def test_resuming_another_surfaces_checkpoint_is_refused_naming_both(finished, capsys):
    status, out, err = _fan(capsys, THRICE, "--checkpoint", finished, "--resume")
    assert status == 2 and out == ""
    assert str(finished) in err and "another surface" in err
    assert "3 punctures" in err and "4 punctures" in err  # the given surface and the checkpoint's
    status, out, err = _fan(capsys, TETRAHEDRON, "--checkpoint", finished, "--resume")
    assert status == 0 and "f-vector:" in out and "42 132 138 47" in out


def _edit(checkpoint: Path, change) -> None:
    data = json.loads(checkpoint.read_text())
    change(data)
    checkpoint.write_text(json.dumps(data))


@pytest.mark.parametrize(
    "change, named",
    [
        (lambda d: d.pop("pending"), '"pending" is missing'),
        (lambda d: d.pop("surface_sha256"), '"surface_sha256" is missing'),
        (lambda d: d.update(elapsed="soon"), '"elapsed" must be'),
        (lambda d: d.update(stream_bytes=-5), '"stream_bytes" must be'),
        (lambda d: d.update(cones=1.5), '"cones" must be'),
        (lambda d: d.update(complete="yes"), '"complete" must be'),
        (lambda d: d.update(root_point=[1, "x"]), '"root_point" must be'),
        (lambda d: d.update(pending={"a": 1}), '"pending" must be'),
        (lambda d: d.update(stream_sha256="00"), '"stream_sha256" must be'),
        (lambda d: d["surface"].update(lengths=["1", "1", "1", "2"]), "does not match its surface_sha256"),
        (lambda d: d.update(format="hyperfan-checkpoint/1"), "older hyperfan"),
        (lambda d: d.update(format="nonsense"), "not a hyperfan checkpoint"),
    ],
)
def test_bad_checkpoint_keys_are_named_without_a_traceback(finished, capsys, change, named):
    _edit(finished, change)
    before = _snapshot(finished.parent)
    status, out, err = _fan(capsys, TETRAHEDRON, "--checkpoint", finished, "--resume")
    assert status == 2, err
    assert named in err and "Traceback" not in err
    assert _snapshot(finished.parent) == before


@pytest.mark.parametrize("where", ["absolute", "dotdot", "symlink"])
def test_a_stream_path_leaving_the_checkpoints_folder_is_refused(finished, tmp_path, capsys, where):
    victim = tmp_path / "victim.txt"
    victim.write_text("an unrelated file\n")
    if where == "symlink":
        (finished.parent / "link.jsonl").symlink_to(victim)
        target = "link.jsonl"
    else:
        target = str(victim) if where == "absolute" else "../victim.txt"
    _edit(finished, lambda d: d.update(stream=target, complete=False, stream_bytes=3))
    status, _, err = _fan(capsys, TETRAHEDRON, "--checkpoint", finished, "--resume")
    assert status == 2 and "Traceback" not in err
    assert "folder" in err
    assert victim.read_text() == "an unrelated file\n"


def test_a_damaged_stream_is_refused_on_resume(tmp_path, capsys):
    """One digit flipped inside the covered part of the stream: refused, not a wrong f-vector."""
    checkpoint = tmp_path / "t.ck"
    main(["fan", str(SPHERE6), "--checkpoint", str(checkpoint), "--checkpoint-interval", "0", "--quiet"])
    capsys.readouterr()
    state = read_state(checkpoint)
    stream = stream_path_of(checkpoint)
    data = bytearray(stream.read_bytes())
    rng = random.Random(16)
    while True:
        at = rng.randrange(len(data) // 2, state.stream_bytes)
        if chr(data[at]).isdigit():
            break
    data[at] = ord("1") if data[at] != ord("1") else ord("2")
    stream.write_bytes(bytes(data))
    status, out, err = _fan(capsys, SPHERE6, "--checkpoint", checkpoint, "--resume")
    assert status == 2 and out == ""
    assert "damaged" in err and str(checkpoint) in err
    stream.write_bytes(bytes(data[: state.stream_bytes // 2]))  # and a cut one
    status, _, err = _fan(capsys, SPHERE6, "--checkpoint", checkpoint, "--resume")
    assert status == 2 and "shorter" in err


# --- outputs that destroy inputs, checkpoints replaced


def test_an_output_onto_the_input_or_another_output_is_refused_before_computing(tmp_path, capsys):
    same = tmp_path / "same.json"
    same.write_text(TETRAHEDRON.read_text())
    status, out, err = _fan(capsys, same, "-o", same)
    assert status == 2 and "does not overwrite its input" in err and out == ""
    assert same.read_text() == TETRAHEDRON.read_text()
    (tmp_path / "link.json").symlink_to(same)
    status, _, err = _fan(capsys, tmp_path / "link.json", "-o", same)
    assert status == 2 and "does not overwrite its input" in err
    status, _, err = _fan(capsys, TETRAHEDRON, "--checkpoint", tmp_path / "X.jsonl", "-o", tmp_path / "X.jsonl")
    assert status == 2 and "are one file" in err
    status, _, err = _fan(capsys, TETRAHEDRON, "--checkpoint", tmp_path / "c", "-o", tmp_path / "c.cones.jsonl", "--format", "hyperfan")
    assert status == 2 and "are one file" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.json", "same.json"]


def test_a_fresh_run_replaces_a_checkpoint_only_with_force(finished, capsys):
    before = _snapshot(finished.parent)
    status, _, err = _fan(capsys, THRICE, "--checkpoint", finished)
    assert status == 2 and "--force" in err and "--resume" in err
    assert _snapshot(finished.parent) == before
    status, out, err = _fan(capsys, THRICE, "--checkpoint", finished, "--force")
    assert status == 0, err
    assert read_state(finished).complete
    assert len(fan_from_stream(stream_path_of(finished)).fan_cones) == len(secondary_fan(read_surface(THRICE)).fan_cones)


def test_jobs_beyond_the_cores_are_refused_unless_oversubscribed(capsys):
    from hyperfan.secondary.parallel import available_cores

    many = available_cores() + 1
    status, _, err = _fan(capsys, TETRAHEDRON, "--jobs", many)
    assert status == 2 and f"{available_cores()} cores" in err and "--oversubscribe" in err
    status, out, _ = _fan(capsys, TETRAHEDRON, "--jobs", many, "--oversubscribe")
    assert status == 0 and f"{many} processes" in out


# --- concurrent runs


def test_a_second_run_on_one_checkpoint_is_refused(tmp_path):
    checkpoint = tmp_path / "c"
    first = _popen(SPHERE6, "--checkpoint", checkpoint, "--checkpoint-interval", "0")
    try:
        _wait_for(checkpoint, first)
        assert first.poll() is None, "the first run ended too soon"
        second = subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(SPHERE6), "--checkpoint", str(checkpoint),
                                 "--resume", "--quiet"], cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=60)
        assert second.returncode == 2 and "another run" in second.stderr, second.stderr
    finally:
        out, err = first.communicate(timeout=120)
    assert first.returncode == 0, err
    assert len(fan_from_stream(stream_path_of(checkpoint)).fan_cones) == 1494


def test_concurrent_runs_on_one_output_each_write_a_whole_fan(tmp_path):
    """Runs of two surfaces onto one -o path at once: every one reports "written" and exits 0,
    the file holds the whole fan of one of them (the last rename), and no temporary is left."""
    output = tmp_path / "fan.json"
    expected = {len(secondary_fan(read_surface(s)).fan_cones) for s in (TETRAHEDRON, THRICE)}
    for _ in range(2):
        runs = [_popen(s, "-o", output) for s in (TETRAHEDRON, THRICE, TETRAHEDRON, THRICE)]
        for run in runs:
            out, err = run.communicate(timeout=120)
            assert run.returncode == 0, err
            assert f"written: {output}".replace(" ", "") in out.replace(" ", "")
        assert len(read_fan(output).fan_cones) in expected
        assert os.listdir(tmp_path) == ["fan.json"]


# --- kills


def test_a_kill_while_writing_leaves_the_old_file_or_the_new_one_and_no_temporaries(tmp_path):
    output = tmp_path / "fan.json"
    output.write_text("old\n")
    rng = random.Random(7)
    for _ in range(3):
        run = _popen(SPHERE6, "-o", output)
        time.sleep(rng.uniform(1.0, 4.0))
        run.kill()
        run.communicate()
        text = output.read_text()
        if text != "old\n":
            assert len(json.loads(text)["maximal_cones"]) == 1494
    done = _popen(TETRAHEDRON, "-o", output)  # the next write sweeps the killed runs' temporaries
    assert done.wait(timeout=120) == 0
    assert os.listdir(tmp_path) == ["fan.json"]


def test_a_checkpointed_run_killed_at_random_moments_resumes_to_the_right_fan(tmp_path):
    checkpoint = tmp_path / "c"
    rng = random.Random(3)
    run = _popen(SPHERE6, "--checkpoint", checkpoint, "--checkpoint-interval", "0", start_new_session=True)
    for attempt in range(3):
        _wait_for(checkpoint, run)
        time.sleep(rng.uniform(0.1, 1.0))
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
        run.communicate()
        run = _popen(SPHERE6, "--checkpoint", checkpoint, "--checkpoint-interval", "0", "--resume",
                     start_new_session=True)
    out, err = run.communicate(timeout=120)
    assert run.returncode == 0, err
    assert "1494" in out
    resumed = fan_from_stream(stream_path_of(checkpoint))
    assert resumed.cone_sets() == secondary_fan(read_surface(SPHERE6)).cone_sets()
    assert sorted(os.listdir(tmp_path)) == ["c", "c.cones.jsonl"]


def _children(pid: int) -> set[int]:
    found = set()
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.add(int(entry))
    return found


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG and /proc are Linux's")
@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_workers_die_with_their_master(tmp_path, how):
    run = _popen(SPHERE6, "--jobs", "2", "--checkpoint", tmp_path / "c", "--checkpoint-interval", "0")
    workers: set[int] = set()
    deadline = time.monotonic() + 30
    while len(workers) < 2 and time.monotonic() < deadline and run.poll() is None:
        workers = _children(run.pid)
        time.sleep(0.05)
    assert len(workers) >= 2, "the workers did not start"
    run.send_signal(how)  # the master only, as the OOM killer or kill would
    run.communicate()
    deadline = time.monotonic() + 5
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(w) for w in workers)


def test_ctrl_c_ends_a_run_with_one_line_and_a_saved_state(tmp_path):
    checkpoint = tmp_path / "c"
    run = _popen(SPHERE6, "--jobs", "2", "--checkpoint", checkpoint, "--checkpoint-interval", "1000")
    _wait_for(checkpoint, run)
    time.sleep(0.3)  # the traversal takes a second or two: interrupt it in the middle
    first = read_state(checkpoint)
    run.send_signal(signal.SIGINT)
    out, err = run.communicate(timeout=60)
    assert run.returncode == 130, err
    assert err.count("\n") == 1 and "interrupted" in err and "--resume" in err and "Traceback" not in err
    state = read_state(checkpoint)
    assert state.cones > first.cones and not state.complete  # saved at the interrupt, not the run's start
    resumed = subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(SPHERE6), "--checkpoint", str(checkpoint),
                              "--resume", "--quiet"], cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=120)
    assert resumed.returncode == 0, resumed.stderr
    assert fan_from_stream(stream_path_of(checkpoint)).cone_sets() == secondary_fan(read_surface(SPHERE6)).cone_sets()


def test_a_fresh_run_keeps_its_stream_in_the_checkpoints_folder(tmp_path, capsys):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    status, _, err = _fan(capsys, TETRAHEDRON, "--checkpoint", tmp_path / "a" / "ck", "-o", tmp_path / "b" / "fan.jsonl")
    assert status == 2 and "one folder" in err
    assert not any((tmp_path / "a").iterdir()) and not any((tmp_path / "b").iterdir())
    status, _, err = _fan(capsys, TETRAHEDRON, "--checkpoint", tmp_path / "a" / "ck", "-o", tmp_path / "a" / "fan.jsonl")
    assert status == 0, err
    assert read_state(tmp_path / "a" / "ck").stream == "fan.jsonl"

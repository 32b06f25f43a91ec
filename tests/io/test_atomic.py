"""The one atomic writer: the target is replaced whole or not at all, nothing is left behind."""

from __future__ import annotations

import os

import pytest

from hyperfan.errors import FormatError
from hyperfan.io.atomic import atomic_write, atomic_writer


def test_replaces_the_target_and_leaves_no_temporary_file(tmp_path):
    target = tmp_path / "fan.json"
    target.write_text("old\n")
    atomic_write(target, "new\n")
    assert target.read_text() == "new\n" and os.listdir(tmp_path) == ["fan.json"]
    atomic_write(target, b"\x89PNG")
    assert target.read_bytes() == b"\x89PNG"


def test_an_exception_while_writing_keeps_the_old_file(tmp_path):
    target = tmp_path / "fan.json"
    target.write_text("old\n")
    with pytest.raises(RuntimeError):
        with atomic_writer(target) as handle:
            handle.write("half a fan")
            raise RuntimeError("the computation failed")
    assert target.read_text() == "old\n" and os.listdir(tmp_path) == ["fan.json"]


def test_an_unwritable_place_is_a_format_error_naming_the_path(tmp_path):
    with pytest.raises(FormatError, match="cannot write .*missing"):
        atomic_write(tmp_path / "missing" / "fan.json", "x")
    assert os.listdir(tmp_path) == []


def test_temporary_names_are_unique_and_created_exclusively(tmp_path, monkeypatch):
    """A temporary file of the same name (another writer's) is never opened: the writer
    picks another name."""
    from hyperfan.io import atomic

    names = iter(["aaaaaaaaaaaa", "aaaaaaaaaaaa", "bbbbbbbbbbbb"])
    monkeypatch.setattr(atomic, "_random_tag", lambda: next(names))
    other = tmp_path / f".fan.json.{os.getpid()}.aaaaaaaaaaaa.tmp"
    with atomic_writer(tmp_path / "fan.json") as handle:
        handle.write("mine")
        assert other.exists()  # ours, the first name
        with atomic_writer(tmp_path / "fan.json") as second:  # a second writer at the same time
            second.write("theirs")
            assert (tmp_path / f".fan.json.{os.getpid()}.bbbbbbbbbbbb.tmp").exists()
    assert (tmp_path / "fan.json").read_text() == "mine"
    assert sorted(os.listdir(tmp_path)) == ["fan.json"]


def test_temporaries_of_killed_writers_are_swept_and_live_ones_kept(tmp_path):
    """Issue 16: a writer killed outright leaves its temporary file; the next write of the
    same path removes it (its process is gone), not that of a writer still running."""
    import subprocess
    import sys

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    stale = tmp_path / f".fan.json.{int(dead.stdout)}.cccccccccccc.tmp"
    live = tmp_path / f".fan.json.{os.getppid()}.dddddddddddd.tmp"
    stale.write_text("torn")
    live.write_text("busy")
    atomic_write(tmp_path / "fan.json", "whole")
    assert sorted(os.listdir(tmp_path)) == sorted(["fan.json", live.name])


def test_a_link_planted_at_a_temporary_name_is_not_followed(tmp_path, monkeypatch):
    """Issue 16: the writer never opens an existing name, so a symbolic link planted where its
    temporary file would go cannot redirect the write."""
    import secrets

    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    names = iter(["eeeeeeeeeeee", "ffffffffffff"])
    monkeypatch.setattr(secrets, "token_hex", lambda n: next(names))
    (tmp_path / f".fan.json.{os.getpid()}.eeeeeeeeeeee.tmp").symlink_to(victim)
    atomic_write(tmp_path / "fan.json", "fan")
    assert victim.read_text() == "precious" and (tmp_path / "fan.json").read_text() == "fan"

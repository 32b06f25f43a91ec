"""The one atomic writer: every file hyperfan writes goes through :func:`atomic_write`.

A reader never sees a torn file and a failed write never harms the old one: the text goes
to a temporary file with a unique name, created exclusively (``O_EXCL``) in the target's
folder (so the rename stays on one file system), is flushed and ``fsync``-ed, renamed over
the target (atomic on POSIX file systems), and the folder is ``fsync``-ed so that the rename
survives a power loss.  On any failure or exception the temporary file is removed and the
target is as it was.  The temporary name, ``.NAME.PID.RANDOM.tmp``, is new for every write
and opened without following symbolic links, so concurrent writers of one path never share
one (the last rename wins, and each wrote a whole file), and a planted link is refused; the
temporary files of writers killed outright (their process gone) are removed by the next
write of the same path.

Every file hyperfan writes goes through this writer, with one exception: the cone stream of
a checkpoint (:mod:`hyperfan.secondary.checkpoint`) is appended to while the run goes on and
``fsync``-ed before every state that covers it, and its covered part is guarded by a hash.
:func:`check_paths` refuses, before a command computes anything, an output it could not
write, or that is an input or another output.

>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> atomic_write(folder / "a.txt", "one\\n")
>>> with atomic_writer(folder / "a.txt") as handle:
...     _ = handle.write("two\\n")
>>> (folder / "a.txt").read_text(), sorted(p.name for p in folder.iterdir())
('two\\n', ['a.txt'])
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path
from typing import IO, Iterator

from ..errors import FormatError, InputError

__all__ = ["atomic_write", "atomic_writer", "fsync_folder", "check_paths", "check_writable"]


def fsync_folder(folder: str | Path) -> None:
    """``fsync`` a folder (where the file system allows it), so that a rename in it is durable."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _remove_stale(folder: Path, name: str) -> None:
    """Remove the temporary files of ``name`` left by writers that were killed (SIGKILL, power
    loss): those whose process (the number in the name) no longer runs on this machine.  A
    temporary file of a live writer is left alone."""
    prefix = f".{name}."
    try:
        entries = [entry for entry in os.listdir(folder) if entry.startswith(prefix) and entry.endswith(".tmp")]
    except OSError:
        return
    for entry in entries:
        pid = entry[len(prefix):-len(".tmp")].split(".")[0]
        if not pid.isdigit() or _alive(int(pid)):
            continue
        with contextlib.suppress(OSError):
            os.unlink(folder / entry)


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # it exists, but belongs to someone else
        return True
    return True


def _random_tag() -> str:
    """Twelve random hex digits for a temporary name (``os.urandom``: the ``secrets`` module
    would cost every command's start-up its imports of ``hmac``, ``hashlib`` and ``base64``)."""
    return os.urandom(6).hex()


@contextlib.contextmanager
def atomic_writer(path: str | Path, binary: bool = False) -> Iterator[IO]:
    """A text (UTF-8) or ``binary`` handle whose content replaces ``path`` atomically when the
    block ends without an exception (see the module docstring); an unwritable place is a
    :class:`FormatError`."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    _remove_stale(folder, path.name)
    try:
        while True:
            tmp = folder / f".{path.name}.{os.getpid()}.{_random_tag()}.tmp"
            try:
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o666)
                break
            except FileExistsError:
                continue
    except OSError as error:
        raise FormatError(f"cannot write {path}: {error.strerror}") from None
    try:
        with (os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", encoding="utf-8")) as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException as error:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(error, OSError):
            raise FormatError(f"cannot write {path}: {error.strerror}") from None
        raise
    fsync_folder(folder)


def atomic_write(path: str | Path, content: str | bytes) -> None:
    """Replace ``path`` by ``content`` (text or bytes) atomically (see the module docstring)."""
    with atomic_writer(path, binary=isinstance(content, bytes)) as handle:
        handle.write(content)


def _same_file(one: str | Path, other: str | Path) -> bool:
    try:
        return os.path.samefile(one, other)
    except OSError:  # one of them does not exist (yet): compare where they would be
        return os.path.realpath(one) == os.path.realpath(other)


def check_writable(path: str | Path, name: str = "-o") -> None:
    """Refuse (:class:`InputError`) an output path that could not be written: a folder, a path
    in a missing folder or in a folder without write permission."""
    target = Path(path)
    if str(path) == "" or target.is_dir():
        raise InputError(f"cannot write {path} ({name}): it is a folder, not a file")
    folder = target.absolute().parent
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist"
        raise InputError(f"cannot write {path} ({name}): the folder {folder} {what}")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"cannot write {path} ({name}): the folder {folder} is not writable")


def check_paths(inputs: dict[str, str | Path | None], outputs: dict[str, str | Path | None]) -> None:
    """Refuse, before any computation, an output that could not be written
    (:func:`check_writable`), or that is one of the inputs or another output
    (:class:`InputError` naming both): ``inputs`` and ``outputs`` map what the command line
    calls a file (``"-o"``, ``"--checkpoint"``, ``"the surface"``) to its path, or ``None``.
    The command line runs it once for every command (``hyperfan.cli.output_paths``).

    >>> check_paths({"the surface": "a.json"}, {"-o": "./a.json"})
    Traceback (most recent call last):
    hyperfan.errors.InputError: -o ./a.json is the surface a.json: hyperfan does not overwrite its input; choose another output
    """
    given_outputs = [(name, path) for name, path in outputs.items() if path is not None]
    for index, (name, path) in enumerate(given_outputs):
        check_writable(path, name)
        for source, input_path in inputs.items():
            if input_path is not None and _same_file(path, input_path):
                raise InputError(f"{name} {path} is {source} {input_path}: hyperfan does not overwrite its input; choose another output")
        for other, other_path in given_outputs[:index]:
            if _same_file(path, other_path):
                raise InputError(f"{name} {path} and {other} {other_path} are one file: give them different paths")

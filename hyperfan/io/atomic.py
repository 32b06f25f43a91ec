"""The one atomic writer: every file hyperfan writes goes through :func:`atomic_write`.

A reader never sees a torn file and a failed write never harms the old one: the text goes
to a temporary file with a unique name, created exclusively (``O_EXCL``) in the target's
folder (so the rename stays on one file system), is flushed and ``fsync``-ed, renamed over
the target (atomic on POSIX file systems), and the folder is ``fsync``-ed so that the rename
survives a power loss.  On any failure or exception the temporary file is removed and the
target is as it was.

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
import secrets
from pathlib import Path
from typing import IO, Iterator

from ..errors import FormatError

__all__ = ["atomic_write", "atomic_writer", "fsync_folder"]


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


@contextlib.contextmanager
def atomic_writer(path: str | Path, binary: bool = False) -> Iterator[IO]:
    """A text (UTF-8) or ``binary`` handle whose content replaces ``path`` atomically when the
    block ends without an exception (see the module docstring); an unwritable place is a
    :class:`FormatError`."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        while True:
            tmp = folder / f".{path.name}.{secrets.token_hex(6)}.tmp"
            try:
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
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

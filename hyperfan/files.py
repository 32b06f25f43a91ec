"""Writing a user's file: atomically, and with errors that name the user's file.

>>> import tempfile, os
>>> folder = tempfile.mkdtemp()
>>> with written(os.path.join(folder, "out.txt")) as handle:
...     _ = handle.write("hello")
>>> sorted(os.listdir(folder))
['out.txt']
>>> with written(os.path.join(folder, "no such folder", "out.txt")) as handle:
...     pass  # doctest: +ELLIPSIS
Traceback (most recent call last):
hyperfan.errors.FormatError: cannot write .../no such folder/out.txt: No such file or directory
"""

from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Iterator

from .errors import FormatError

__all__ = ["written"]


@contextmanager
def written(path: str | Path) -> Iterator[IO[str]]:
    """A text handle whose contents replace ``path`` when the block ends without an error.

    The text goes to ``path`` + ``.tmp`` first, renamed into place at the end, so that a
    failed or interrupted write leaves the old file (if any) as it was; the temporary file is
    removed on failure.  An :class:`OSError` becomes a :class:`~hyperfan.errors.FormatError`
    that names ``path``, the user's file, never the temporary one.
    """
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        with tmp.open("w") as handle:
            yield handle
        tmp.replace(path)
    except OSError as error:
        raise FormatError(f"cannot write {path}: {error.strerror or error}") from None
    finally:
        if tmp.exists():
            try:
                os.unlink(tmp)
            except OSError:
                pass

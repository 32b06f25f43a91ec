"""Writing a user's file: the one atomic writer (:mod:`hyperfan.io.atomic`) under the name the
command line uses.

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

from .io.atomic import atomic_writer as written

__all__ = ["written"]

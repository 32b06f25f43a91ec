"""Progress reports from long computations: one convention for the whole library.

A long computation takes an optional ``progress`` callback and calls ``progress(done,
total)`` now and then: ``done`` items finished out of ``total``.  For a search whose size is
not known in advance (the traversal counts the maximal cones *found so far*, reverse search
its open subtrees) ``total`` is what is known at the time and grows; the caller is told so by
the phase it renders (see :class:`hyperfan.cli.progress.Phases`).  The library only reports;
drawing a progress line on a terminal, or a bar in a notebook, is the caller's business, and a
callback that is ``None`` costs nothing.

>>> seen = []
>>> tick = every(lambda done, total: seen.append((done, total)), 3)
>>> for k in range(1, 8):
...     tick(k, 7)
>>> seen
[(3, 7), (6, 7), (7, 7)]
"""

from __future__ import annotations

from typing import Callable, Optional

__all__ = ["ProgressCallback", "every", "no_progress"]

ProgressCallback = Callable[[int, int], None]


def no_progress(done: int, total: int) -> None:
    """The callback that reports nothing (``progress or no_progress``)."""


def every(progress: Optional[ProgressCallback], step: int) -> Optional[ProgressCallback]:
    """``progress`` called only when ``done`` is a multiple of ``step`` or reaches ``total``
    (for loops over millions of small items); ``None`` stays ``None``."""
    if progress is None or step <= 1:
        return progress

    def thinned(done: int, total: int) -> None:
        if done % step == 0 or done >= total:
            progress(done, total)

    return thinned

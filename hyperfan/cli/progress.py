"""The CLI's one progress facility: wall time by phase, and a progress line on a terminal.

A command runs in phases (reading, traversal, f-vector, writing, verify, ...).  Each phase is
timed; the fan summary prints the times, and their total is the command's wall time since
the entry point started.  On a terminal (standard error is a tty, no ``--quiet``) a phase
that has run longer than ``delay`` (2 s) shows one line on standard error, redrawn at most
every ``interval`` seconds from the library's ``progress(done, total)`` callbacks
(:mod:`hyperfan.progress`), and cleared when the phase ends::

    traversal: 1200 of 3400 cones found so far, 85.2 cones/s, at least 26 s left
    writing: 2100/3400 cones, 310 cones/s, about 4 s left

Off a terminal nothing is drawn (the times are still kept).  The clock and the stream are
parameters, so that the drawing is tested with a fake clock and a fake terminal.

>>> import io
>>> class Terminal(io.StringIO):
...     def isatty(self):
...         return True
>>> now = [0.0]
>>> phases = Phases(Terminal(), clock=lambda: now[0])
>>> with phases.phase("writing", "cones") as progress:
...     now[0] = 3.0
...     progress(300, 1000)
>>> phases.stream.getvalue().split("\\r")[1].rstrip()
'writing: 300/1000 cones, 100 cones/s, about 7 s left'
>>> phases.times
{'writing': 3.0}
"""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager
from typing import Callable, Iterator, Optional, TextIO

__all__ = ["Phases", "PhaseProgress", "format_seconds", "format_rate", "add_quiet_argument"]


def add_quiet_argument(parser) -> None:
    """``--quiet``: no progress line, even on a terminal (the phases are still timed)."""
    parser.add_argument("--quiet", action="store_true", help="no progress display")


def format_seconds(seconds: float) -> str:
    """``"7 s"``, ``"3 min 05 s"``, ``"2 h 04 min"``: a time left, to the precision it deserves."""
    seconds = max(0, round(seconds))
    if seconds < 60:
        return f"{seconds} s"
    minutes, seconds = divmod(seconds, 60)
    if minutes < 60:
        return f"{minutes} min {seconds:02d} s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes:02d} min"


def format_rate(rate: float) -> str:
    """Three significant figures at most: ``"85.2"``, ``"310"``, ``"0.0412"``."""
    if rate >= 100:
        return f"{rate:.0f}"
    return f"{rate:.3g}"


class PhaseProgress:
    """The ``progress(done, total)`` callback of one phase (see :class:`Phases`)."""

    def __init__(self, phases: "Phases", name: str, unit: str, open_ended: bool):
        self.phases = phases
        self.name = name
        self.unit = unit
        self.open_ended = open_ended
        self.started = phases.clock()
        self.shown_at: Optional[float] = None  # when the line was last drawn
        self.width = 0  # of the line drawn, to clear it

    def __call__(self, done: int, total: int) -> None:
        phases = self.phases
        if not phases.enabled:
            return
        now = phases.clock()
        elapsed = now - self.started
        if elapsed < phases.delay:
            return
        if self.shown_at is not None and now - self.shown_at < phases.interval and done < total:
            return
        self.shown_at = now
        self.draw(self.line(done, total, elapsed))

    def line(self, done: int, total: int, elapsed: float) -> str:
        rate = done / elapsed if elapsed > 0 else 0.0
        if self.open_ended:
            text = f"{self.name}: {done} of {total} {self.unit} found so far"
        else:
            text = f"{self.name}: {done}/{total} {self.unit}"
        text += f", {format_rate(rate)} {self.unit}/s"
        if rate > 0 and done < total:
            left = format_seconds((total - done) / rate)
            text += f", at least {left} left" if self.open_ended else f", about {left} left"
        return text

    def draw(self, text: str) -> None:
        stream = self.phases.stream
        stream.write("\r" + text.ljust(self.width))
        stream.flush()
        self.width = len(text)

    def clear(self) -> None:
        if self.width:
            stream = self.phases.stream
            stream.write("\r" + " " * self.width + "\r")
            stream.flush()
            self.width = 0


class Phases:
    """The phases of one command: their wall times, and their progress lines on a terminal.

    ``with phases.phase("f-vector", "faces") as progress: ...`` times the block under that
    name (a name used twice adds up) and gives the callback to hand to the library.
    ``open_ended=True`` says that ``total`` is only what is known so far (a search): the
    line then says "found so far" and "at least".  ``enabled`` defaults to ``stream.isatty()``.
    ``started`` is when the command's clock started (the entry point's start, so that the
    total is the wall time; the time before the first phase is listed as ``start-up``).
    """

    def __init__(
        self,
        stream: Optional[TextIO] = None,
        enabled: Optional[bool] = None,
        clock: Callable[[], float] = time.perf_counter,
        started: Optional[float] = None,
        delay: float = 2.0,
        interval: float = 0.25,
    ):
        self.stream = sys.stderr if stream is None else stream
        self.enabled = _isatty(self.stream) if enabled is None else enabled
        self.clock = clock
        self.delay = delay
        self.interval = interval
        now = clock()
        self.started = now if started is None else started
        self.times: dict[str, float] = {}
        if now > self.started:
            self.times["start-up"] = now - self.started

    @contextmanager
    def phase(self, name: str, unit: str = "steps", open_ended: bool = False) -> Iterator[PhaseProgress]:
        progress = PhaseProgress(self, name, unit, open_ended)
        try:
            yield progress
        finally:
            progress.clear()
            self.times[name] = self.times.get(name, 0.0) + (self.clock() - progress.started)

    def total(self) -> float:
        """Wall time since the command started."""
        return self.clock() - self.started

    def summary(self) -> dict[str, str]:
        """The summary's lines: ``time`` (the wall time so far) and ``time by phase``."""
        return {
            "time": f"{self.total():.2f} s",
            "time by phase": ", ".join(f"{name} {seconds:.2f} s" for name, seconds in self.times.items()),
        }


def _isatty(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False

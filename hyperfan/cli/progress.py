"""The CLI's one progress facility: wall time by phase, and a progress line on a terminal.

A command runs in phases (reading, traversal, f-vector, writing, verify, ...).  Each phase is
timed; the fan summary prints the times, and their total is the command's wall time since
the entry point started.  On a terminal (standard error is a tty, no ``--quiet``) a phase
that has run longer than ``delay`` (2 s) shows one line on standard error, redrawn at most
every ``interval`` seconds from the library's ``progress(done, total)`` callbacks
(:mod:`hyperfan.progress`), and cleared when the phase ends::

    traversal: 1200 of 3400 cones found so far, 85.2 cones/s, at least 26 s left
    writing: 2100/3400 cones, 310 cones/s, about 4 s left
    verify: 1/4 checks, 0.0833 checks/s, about 36 s left

A ticker thread redraws the line every ``tick`` seconds (1 s) between the library's reports,
so that a phase whose reports are far apart (verify's few steps, one long library call) still
shows that it runs, with the rate and time left recomputed from the last report (or, before
the first, the time so far).

Off a terminal nothing is drawn (the times are still kept).  The clock and the stream are
parameters, so that the drawing is tested with a fake clock and a fake terminal.

>>> import io
>>> class Terminal(io.StringIO):
...     def isatty(self):
...         return True
>>> now = [0.0]
>>> phases = Phases(Terminal(), clock=lambda: now[0], tick=None)
>>> with phases.phase("writing", "cones") as progress:
...     now[0] = 3.0
...     progress(300, 1000)
>>> phases.stream.getvalue().split("\\r")[1].rstrip()
'writing: 300/1000 cones, 100 cones/s, about 7 s left'
>>> phases.times
{'writing': 3.0}
"""

from __future__ import annotations

import os
import sys
import threading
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


_ticking: set["PhaseProgress"] = set()  # phases whose ticker runs
_held: list["PhaseProgress"] = []


def _before_fork() -> None:
    """No ticker writes while the process forks (a worker pool starting in a phase): a child
    must not inherit the standard error stream locked by the ticker thread."""
    _held[:] = list(_ticking)
    for progress in _held:
        progress.lock.acquire()


def _after_fork() -> None:
    for progress in _held:
        progress.lock.release()
    _held.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(before=_before_fork, after_in_parent=_after_fork, after_in_child=_after_fork)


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
        self.last: Optional[tuple[int, int]] = None  # the latest report
        self.lock = threading.Lock()  # the ticker and the reports draw in turn

    def __call__(self, done: int, total: int) -> None:
        self.last = (done, total)
        phases = self.phases
        if not phases.enabled:
            return
        now = phases.clock()
        elapsed = now - self.started
        if elapsed < phases.delay:
            return
        if self.shown_at is not None and now - self.shown_at < phases.interval and done < total:
            return
        with self.lock:
            self.shown_at = now
            self.draw(self.line(done, total, elapsed))

    def tick(self) -> None:
        """Redraw the line from the latest report (the ticker calls this between reports)."""
        phases = self.phases
        now = phases.clock()
        elapsed = now - self.started
        if not phases.enabled or elapsed < phases.delay:
            return
        if self.shown_at is not None and phases.tick is not None and now - self.shown_at < phases.tick:
            return
        with self.lock:
            self.shown_at = now
            if self.last is None:
                self.draw(f"{self.name}: {format_seconds(elapsed)} so far")
            else:
                self.draw(self.line(*self.last, elapsed))

    def line(self, done: int, total: int, elapsed: float) -> str:
        rate = done / elapsed if elapsed > 0 else 0.0
        if self.open_ended:
            text = f"{self.name}: {done} of {total} {self.unit} found so far"
        else:
            text = f"{self.name}: {done}/{total} {self.unit}"
        text += f", {format_rate(rate)} {self.unit}/s"
        if rate > 0 and done < total and (total - done) / rate >= 0.5:  # "0 s left" says nothing
            left = format_seconds((total - done) / rate)
            text += f", at least {left} left" if self.open_ended else f", about {left} left"
        return text

    def draw(self, text: str) -> None:
        stream = self.phases.stream
        stream.write("\r" + text.ljust(self.width))
        stream.flush()
        self.width = len(text)

    def clear(self) -> None:
        with self.lock:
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
    line then says "found so far" and "at least".  ``enabled`` defaults to ``stream.isatty()``;
    ``tick``: seconds between the ticker's redraws (``None``: no ticker thread).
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
        tick: Optional[float] = 1.0,
    ):
        self.stream = sys.stderr if stream is None else stream
        self.enabled = _isatty(self.stream) if enabled is None else enabled
        self.clock = clock
        self.delay = delay
        self.interval = interval
        self.tick = tick
        now = clock()
        self.started = now if started is None else started
        self.times: dict[str, float] = {}
        if now > self.started:
            self.times["start-up"] = now - self.started

    @contextmanager
    def phase(self, name: str, unit: str = "steps", open_ended: bool = False) -> Iterator[PhaseProgress]:
        progress = PhaseProgress(self, name, unit, open_ended)
        stop = threading.Event()
        ticker = None
        if self.enabled and self.tick is not None:
            interval = self.tick

            def run() -> None:
                while not stop.wait(interval):
                    progress.tick()

            ticker = threading.Thread(target=run, name=f"progress of {name}", daemon=True)
            _ticking.add(progress)
            ticker.start()
        try:
            yield progress
        finally:
            stop.set()
            if ticker is not None:
                ticker.join()
                _ticking.discard(progress)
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

"""The CLI's progress facility (:mod:`hyperfan.cli.progress`) with a fake terminal and a fake clock."""

from __future__ import annotations

import io

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hyperfan.cli.progress import Phases, format_seconds
from hyperfan.progress import every


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def drawn(stream: io.StringIO) -> list[str]:
    """The lines drawn, in order (each begins with a carriage return); blanks are clearings."""
    return [part.rstrip() for part in stream.getvalue().split("\r")[1:]]


def test_a_quick_phase_shows_nothing_and_a_slow_one_a_rate_and_the_time_left():
    clock, terminal = Clock(), Terminal()
    phases = Phases(terminal, clock=clock, tick=None)
    with phases.phase("f-vector", "faces") as progress:
        clock.now += 1.5
        progress(150, 1000)  # before 2 s: nothing
        assert terminal.getvalue() == ""
        clock.now += 0.5
        progress(200, 1000)  # 2 s, 100 faces/s, 800 left
        clock.now += 0.1
        progress(210, 1000)  # within the redraw interval: skipped
        clock.now += 0.4
        progress(250, 1000)
    assert drawn(terminal)[:2] == [
        "f-vector: 200/1000 faces, 100 faces/s, about 8 s left",
        "f-vector: 250/1000 faces, 100 faces/s, about 8 s left",
    ]
    assert drawn(terminal)[2] == "" and terminal.getvalue().endswith("\r"), "cleared at the end of the phase"
    assert phases.times == {"f-vector": pytest.approx(2.5)}


def test_an_open_ended_phase_says_so():
    clock, terminal = Clock(), Terminal()
    phases = Phases(terminal, clock=clock, tick=None)
    with phases.phase("traversal", "cones", open_ended=True) as progress:
        clock.now += 4
        progress(10, 30)
    assert drawn(terminal)[0] == "traversal: 10 of 30 cones found so far, 2.5 cones/s, at least 8 s left"


def test_a_shorter_line_overwrites_a_longer_one():
    clock, terminal = Clock(), Terminal()
    with Phases(terminal, clock=clock, tick=None).phase("census", "surfaces") as progress:
        clock.now += 1000
        progress(1, 100000)
        clock.now += 1
        progress(100000, 100000)
    first, second = terminal.getvalue().split("\r")[1:3]
    assert len(second) >= len(first) and second.rstrip() == "census: 100000/100000 surfaces, 99.9 surfaces/s"


def test_off_a_terminal_nothing_is_drawn_but_the_phases_are_timed():
    clock, stream = Clock(), io.StringIO()
    phases = Phases(stream, clock=clock, started=90.0, tick=None)
    for name, seconds in (("reading", 1), ("traversal", 5), ("writing", 3), ("traversal", 2)):
        with phases.phase(name) as progress:
            clock.now += seconds
            progress(1, 2)
    assert stream.getvalue() == ""
    assert phases.times == {"start-up": 10.0, "reading": 1.0, "traversal": 7.0, "writing": 3.0}
    assert phases.summary() == {
        "time": "21.00 s",
        "time by phase": "start-up 10.00 s, reading 1.00 s, traversal 7.00 s, writing 3.00 s",
    }


def test_a_failing_phase_is_timed_and_its_line_cleared():
    clock, terminal = Clock(), Terminal()
    phases = Phases(terminal, clock=clock, tick=None)
    with pytest.raises(KeyboardInterrupt):
        with phases.phase("verify", "checks") as progress:
            clock.now += 3
            progress(1, 4)
            raise KeyboardInterrupt
    assert terminal.getvalue().endswith("\r") and drawn(terminal)[-1] == ""
    assert phases.times == {"verify": 3.0}


@given(st.floats(min_value=0, max_value=10**7))
def test_format_seconds_reads_back(seconds):
    text = format_seconds(seconds)
    units = {"h": 3600, "min": 60, "s": 1}
    words = text.split()
    value = sum(int(number) * units[unit] for number, unit in zip(words[::2], words[1::2]))
    assert abs(value - seconds) <= (60 if "h" in words else 1)


@given(st.integers(1, 50), st.integers(1, 200))
def test_every_reports_the_multiples_and_the_end(step, total):
    seen = []
    thinned = every(lambda done, known: seen.append(done), step)
    for done in range(1, total + 1):
        thinned(done, total)
    assert seen == sorted({d for d in range(1, total + 1) if d % step == 0} | {total})


def test_the_ticker_shows_a_phase_whose_reports_are_far_apart():
    """Between reports the line is redrawn from the last one, its rate and time left
    recomputed; before the first report it shows the time so far."""
    clock, terminal = Clock(), Terminal()
    phases = Phases(terminal, clock=clock, tick=None)
    with phases.phase("verify", "checks") as progress:
        clock.now += 1
        progress.tick()  # before the delay: nothing
        assert terminal.getvalue() == ""
        clock.now += 2
        progress.tick()
        progress(1, 4)  # within the interval of the tick's drawing: skipped
        clock.now += 3
        progress.tick()
    assert drawn(terminal)[:2] == ["verify: 3 s so far", "verify: 1/4 checks, 0.167 checks/s, about 18 s left"]


def test_the_ticker_thread_draws_without_reports_and_stops_with_the_phase():
    import threading
    import time

    terminal = Terminal()
    phases = Phases(terminal, delay=0.0, tick=0.01)
    with phases.phase("plot"):
        time.sleep(0.2)
        assert any(t.name == "progress of plot" for t in threading.enumerate())
    assert "plot: 0 s so far" in terminal.getvalue() and terminal.getvalue().endswith("\r")
    assert not any(t.name == "progress of plot" for t in threading.enumerate())
    quiet = Phases(io.StringIO(), delay=0.0, tick=0.01)
    with quiet.phase("plot"):
        assert not any(t.name == "progress of plot" for t in threading.enumerate())  # off a terminal: no thread


def test_a_fork_during_a_phase_leaves_the_child_the_ticker_lock_free():
    """A worker pool forked during a phase: the fork waits for the ticker's drawing to end, so
    that the child never inherits the line's lock (or the stream's) taken."""
    import os
    import time

    phases = Phases(Terminal(), delay=0.0, tick=0.0005)
    with phases.phase("census", "surfaces") as progress:
        statuses = []
        for _ in range(20):
            time.sleep(0.005)
            pid = os.fork()
            if pid == 0:  # the child
                os._exit(0 if progress.lock.acquire(timeout=2) else 1)
            statuses.append(os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]))
    assert statuses == [0] * 20

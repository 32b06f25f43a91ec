"""Types of command-line values that argparse checks (a bad value: exit status 2, named)."""

from __future__ import annotations

import argparse
import math

__all__ = ["positive_int", "seconds", "check_jobs"]


def positive_int(text: str) -> int:
    """A whole number at least 1 (``--jobs``, ``--max-digits``, ...)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not at least 1")
    return value


def seconds(text: str) -> float:
    """A finite number of seconds, at least 0 (``--checkpoint-interval``; 0: every time)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number of seconds, at least 0")
    return value


def check_jobs(jobs: int, oversubscribe: bool, option: str = "--jobs") -> None:
    """Refuse more worker processes than the cores this process may use (``fan --jobs`` and
    ``census --jobs``), unless ``--oversubscribe``: 40 workers on 2 cores only fight."""
    from ..errors import InputError
    from ..secondary.parallel import available_cores

    if jobs > available_cores() and not oversubscribe:
        raise InputError(
            f"{option} {jobs} is more than the {available_cores()} cores this process may use; "
            "pass --oversubscribe to run that many workers anyway"
        )

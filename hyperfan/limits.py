"""The resource limits of hyperfan's readers and computations, in one place (``docs/limits.md``).

A few bytes of input can ask for more than a machine has: a 3 MB integer (Python reads a
decimal integer in time quadratic in its digits), a JSON array nested 100,000 deep, a fan of
ambient dimension 10^8, a surface or point set whose secondary fan has more cones than
memory can hold.  Past a limit, hyperfan refuses with an :class:`~hyperfan.errors.InputError`
that gives the figure and the command-line option lifting the limit:

==============  ==============  =============================================  ===============
limit           default         what                                           option
==============  ==============  =============================================  ===============
``digits``      200,000         digits of one number in a file                 ``--max-digits``
``depth``       about 1,000     nesting of ``[`` and ``{`` in a JSON file      (Python's)
``dimension``   100             ambient dimension of a fan, punctures          ``--max-dim``
``cones``       2,000,000       estimated maximal cones of a computation       ``--max-cones``
==============  ==============  =============================================  ===============

The numbers hyperfan writes stay far inside these (its files nest six deep; the longest
numbers, in polytopality certificates, have tens of thousands of digits).  The CLI sets
:data:`LIMITS` from its options; a library caller may set the attributes directly.

>>> load_json('{"a": [1, "2/3"]}', "x.json")
{'a': [1, '2/3']}
>>> load_json("[" * 100_000, "deep.json")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
hyperfan.errors.FormatError: deep.json: JSON nested more than ... levels deep (hyperfan's files nest at most 6)
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path
from typing import Any

from .errors import FormatError, InputError

__all__ = [
    "Limits",
    "LIMITS",
    "load_json",
    "read_json",
    "WorkTooLargeError",
    "available_memory",
    "check_memory",
    "check_digits",
    "check_dimension",
    "check_cones",
    "check_surface",
    "check_points",
    "estimate_surface_cones",
    "estimate_planar_cones",
]


class Limits:
    """The limits in force (see the module docstring).  A plain class, not a dataclass: this
    module is on every command's start-up path, and ``dataclasses`` costs ~8 ms to import."""

    __slots__ = ("digits", "dimension", "cones")

    def __init__(self, digits: int = 200_000, dimension: int = 100, cones: int = 2_000_000):
        self.digits, self.dimension, self.cones = digits, dimension, cones

    def __repr__(self) -> str:
        return f"Limits(digits={self.digits}, dimension={self.dimension}, cones={self.cones})"


LIMITS = Limits()
_LONG_NUMBER: dict[int, re.Pattern[str]] = {}


def check_digits(text: str, where: str) -> None:
    """Refuse a text with a run of more than ``LIMITS.digits`` decimal digits (linear time:
    every run is scanned once, from its first digit)."""
    limit = LIMITS.digits
    if len(text) <= limit:
        return
    pattern = _LONG_NUMBER.get(limit)
    if pattern is None:
        pattern = _LONG_NUMBER[limit] = re.compile(r"(?<![0-9])[0-9]{%d}" % (limit + 1))
    found = pattern.search(text)
    if found is not None:
        end = re.compile(r"[0-9]*").match(text, found.end()).end()
        line = text.count("\n", 0, found.start()) + 1
        raise FormatError(
            f"{where}: line {line}: a number of {end - found.start():,} digits, more than the limit of {limit:,} "
            f"(--max-digits N lifts it)"
        )


def load_json(text: str | bytes, where: str) -> Any:
    """The JSON value of ``text``, with the limits on digits and nesting, and a
    :class:`FormatError` naming the place of malformed JSON."""
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as error:
            raise FormatError(f"{where}: not a text file (byte {error.start} is not UTF-8)") from None
    from .numbers.text import json_loads  # long integers through FLINT, not quadratic

    check_digits(text, where)
    try:
        return json_loads(text)
    except json.JSONDecodeError as error:
        raise FormatError(f"{where}: malformed JSON at line {error.lineno}, column {error.colno}: {error.msg}") from None
    except RecursionError:  # Python's JSON decoder counts its nesting against the recursion limit
        raise FormatError(f"{where}: JSON nested more than {sys.getrecursionlimit():,} levels deep (hyperfan's files nest at most 6)") from None


def read_json(path: str | Path, missing: str | None = None) -> Any:
    """A JSON file's content, through :func:`load_json`; unreadable or malformed files are a
    :class:`FormatError` (a missing one an :class:`InputError` with the message ``missing``, if
    given)."""
    try:
        return load_json(Path(path).read_bytes(), str(path))
    except FileNotFoundError:
        if missing is None:
            raise FormatError(f"cannot read {path}: no such file") from None
        raise InputError(missing) from None
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None


class WorkTooLargeError(InputError):
    """The work would not fit in memory: raised before it starts, with what it would need."""


def available_memory() -> int | None:
    """Bytes of memory available now (Linux's MemAvailable), None where unknown."""
    try:
        with open("/proc/meminfo") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


def check_memory(what: str, needed: float) -> None:
    """Refuse (:class:`WorkTooLargeError`, exit status 2) before it starts work that would
    need more than the memory available now: being killed by the kernel an hour in is worse."""
    available = available_memory()
    if available is not None and needed > available:
        raise WorkTooLargeError(f"{what} would need about {needed / 2**30:.1f} GiB of memory, {available / 2**30:.1f} GiB are available; not started")


def check_dimension(dim: int, where: str, what: str = "ambient dimension") -> None:
    """Refuse a dimension (of a fan, or number of edges of a surface) above ``LIMITS.dimension``."""
    if dim > LIMITS.dimension:
        raise InputError(f"{where}: {what} {dim:,} is more than the limit of {LIMITS.dimension:,} (--max-dim N lifts it)")


def check_cones(estimate: int, what: str) -> None:
    """Refuse a computation whose estimated number of maximal cones is above ``LIMITS.cones``
    (``what`` says what the estimate is and where it comes from)."""
    if estimate > LIMITS.cones:
        figure = f"{estimate:,}" if estimate < 10**15 else f"10^{len(str(estimate)) - 1}"
        raise InputError(
            f"{what}: an estimated {figure} maximal cones, more than the limit of {LIMITS.cones:,} "
            f"(--max-cones N lifts it)"
        )


# the estimates of cones, from known growth (docs/limits.md)

SPHERE_CONES = {4: 47, 5: 286, 7: 24_274, 8: 148_700}  # spheres with n punctures, lengths 1 (README, docs/scale.md)


def estimate_surface_cones(punctures: int) -> int:
    """An estimate of the maximal cones of the secondary fan of a surface with ``punctures``
    punctures: the spheres' growth, 47 cones at 4 punctures and about 7.5 times as many per
    puncture more (286 at 5, 24,274 at 7, 148,700 at 8)."""
    if punctures < 4:
        return 47
    punctures = min(punctures, 10_000)  # past any limit already
    return SPHERE_CONES.get(punctures) or 47 * 15 ** (punctures - 4) // 2 ** (punctures - 4)


def estimate_planar_cones(points: int) -> int:
    """An estimate of the maximal cones of the secondary fan of ``points`` points in the
    plane: the regular triangulations of a convex ``points``-gon, the Catalan number
    ``C(points - 2)`` (the 3x3 grid has 387 regular triangulations, ``C(7) = 429``)."""
    from math import comb

    n = min(max(points - 2, 0), 10_000)  # past any limit already
    return comb(2 * n, n) // (n + 1)


def check_surface(surface: Any, where: str) -> None:
    """Refuse a surface whose fan would be too large: of dimension (its punctures) above
    ``LIMITS.dimension``, or with more estimated maximal cones than ``LIMITS.cones``
    (:func:`estimate_surface_cones`)."""
    n = surface.num_punctures
    check_dimension(n, where, "number of punctures (the dimension of its fan)")
    check_cones(estimate_surface_cones(n), f"{where}: a surface with {n} punctures")


def check_points(points: int, where: str) -> None:
    """Refuse a planar point set whose fan would be too large (:func:`estimate_planar_cones`)."""
    check_cones(estimate_planar_cones(points), f"{where}: {points} points")

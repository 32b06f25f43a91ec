"""Planar files: point configurations in, secondary fans out (hyperfan, polymake, gfan),
and readers for the peers' answers (gfan, polymake, TOPCOM) used to cross-check.

POINTS files: one point per line, ``x y`` (integers, fractions ``7/5`` or exact decimals,
separated by spaces or a comma), ``#`` starts a comment; or JSON ``{"points": [["0", "0"],
...]}``.

>>> config = points_from_text("# a square\\n0 0\\n1 0\\n0 1\\n1/1 1  # the last corner\\n")
>>> config.num_points, config.to_data()[3]
(4, ['1', '1'])
>>> points_from_text("0 0\\n1\\n", "square.txt")
Traceback (most recent call last):
...
hyperfan.errors.FormatError: square.txt, line 2: expected two coordinates "x y", found 1

Fan files are written and read by :mod:`hyperfan.io` (``fan.write(path, format=...)``,
``hyperfan.read_fan``), like every other fan; TOPCOM's triangulations are read here.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from ..errors import FormatError, NumberError, PointConfigurationError
from ..limits import check_digits, load_json
from .points import PointConfiguration

__all__ = [
    "read_points",
    "points_from_text",
    "points_from_data",
    "read_topcom_triangulations",
]


# -- points in ---------------------------------------------------------------------------------


def points_from_text(text: str, source: str = "points") -> PointConfiguration:
    points = []
    for number, line in enumerate(text.splitlines(), start=1):
        content = line.split("#", 1)[0].replace(",", " ").split()
        if not content:
            continue
        if len(content) != 2:
            raise FormatError(f'{source}, line {number}: expected two coordinates "x y", found {len(content)}')
        points.append(content)
        for token in content:
            if not re.fullmatch(r"[-+]?(\d+(/\d+)?|\d*\.\d+|\d+\.)", token):
                raise FormatError(f"{source}, line {number}: {token!r} is not an exact number (integer, fraction or decimal)")
    return _configuration(points, source)


def points_from_data(data: Any, source: str = "points") -> PointConfiguration:
    if not isinstance(data, dict) or "points" not in data:
        raise FormatError(f'{source}: expected a JSON object with the key "points"')
    points = data["points"]
    if not isinstance(points, list):
        raise FormatError(f'{source}: "points" must be a list of [x, y] pairs')
    return _configuration(points, source)


def _configuration(points: list, source: str) -> PointConfiguration:
    try:
        return PointConfiguration(points)
    except (PointConfigurationError, NumberError) as error:
        raise type(error)(f"{source}: {error}") from None


def read_points(path: str | Path) -> PointConfiguration:
    """A point configuration from a POINTS file (text or JSON, told apart by the first
    character)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    except UnicodeDecodeError as error:
        raise FormatError(f"{path}: not a text file (byte {error.start} is not UTF-8)") from None
    if text.lstrip().startswith("{"):
        return points_from_data(load_json(text, str(path)), str(path))
    check_digits(text, str(path))
    return points_from_text(text, str(path))


# -- the peers' answers in ---------------------------------------------------------------------


def read_topcom_triangulations(text: str) -> list[tuple[tuple[int, int, int], ...]]:
    """The triangulations ``T[i] := {{0,1,2},...};`` of TOPCOM's output, canonical."""
    result = []
    for line in text.splitlines():
        if ":=" not in line:
            continue
        body = line.split(":=", 1)[1]
        triangles = re.findall(r"\{(\d+),(\d+),(\d+)\}", body.replace(" ", ""))
        result.append(tuple(sorted(tuple(sorted(int(x) for x in t)) for t in triangles)))
    return result

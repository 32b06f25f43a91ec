"""Integers as decimal text, of any length, and JSON made of them.

Exact numbers get long: rays of generic surfaces have thousands of bits, and the exact LPs of
polytopality reach tens of thousands of digits.  Python refuses by default to convert
integers of more than 4300 digits to or from decimal strings (``sys.get_int_max_str_digits``,
a guard for parsers of untrusted input; the conversion is quadratic).  hyperfan leaves that
guard as it is and converts long integers through FLINT's ``fmpz`` instead, which is
sub-quadratic and has no limit: :func:`format_integer` and :func:`parse_integer` are the one
pair of conversions, and :func:`json_dumps` / :func:`json_loads` the JSON of hyperfan's files
on them.
Short integers (almost all) take Python's own conversions, so nothing gets slower.

>>> huge = 7 ** 6000                       # 5071 digits
>>> parse_integer(format_integer(huge)) == huge
True
>>> json_loads(json_dumps({"ray": [huge, -1]}))["ray"] == [huge, -1]
True
"""

from __future__ import annotations

import json
import re
from typing import Any

import flint

__all__ = ["format_integer", "parse_integer", "format_vectors", "json_dumps", "json_loads"]

# Below this many bits an integer has fewer than 4300 decimal digits (4300 * log2(10) > 14284):
# Python's own conversion is allowed and quickest.
_SHORT_BITS = 14000
_SHORT_DIGITS = 4000
# patterns of the rare long paths, compiled when first used (re caches them), not at import
_INTEGER = r"\s*[+-]?[0-9]+\s*\Z"
_PLACEHOLDER = r'"\\u0000hyperfan-integer-([0-9]+)\\u0000"'


def format_integer(value: int) -> str:
    """The decimal text of an integer, however long."""
    if -(1 << _SHORT_BITS) < value < 1 << _SHORT_BITS:
        return str(int(value))
    return str(flint.fmpz(value))


def parse_integer(text: str) -> int:
    """The integer written in decimal in ``text`` (surrounding blanks and a sign allowed, as
    for ``int``), however long; :class:`ValueError` if it is not one."""
    if len(text) <= _SHORT_DIGITS:
        return int(text)
    if not re.match(_INTEGER, text):
        raise ValueError(f"invalid literal for an integer: {text[:40]!r}...")
    text = text.strip()
    return int(flint.fmpz(text[1:] if text[0] == "+" else text))


def format_vectors(vectors: Any) -> str:
    """``repr([list(v) for v in vectors])`` for integer vectors, however long the integers
    (what a ``repr`` that pastes back writes).

    >>> format_vectors([(1, -2), (3, 4)])
    '[[1, -2], [3, 4]]'
    """
    return "[" + ", ".join("[" + ", ".join(map(format_integer, v)) + "]" for v in vectors) + "]"


def json_dumps(data: Any, **options: Any) -> str:
    """``json.dumps(data, **options)``, also for integers of more than 4300 digits (written in
    full, through :func:`format_integer`)."""
    try:
        return json.dumps(data, **options)
    except ValueError:
        if not _has_long_integer(data):
            raise
    # Rare: replace each long integer by a unique string, then that string's JSON by the digits.
    found: list[str] = []
    text = json.dumps(_with_placeholders(data, found), **options)
    return re.sub(_PLACEHOLDER, lambda m: found[int(m.group(1))], text)


def json_loads(text: str | bytes) -> Any:
    """``json.loads(text)``, also for integers of more than 4300 digits (read through
    :func:`parse_integer`)."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        raise
    except ValueError:  # the digit limit: parse the numbers without it
        return json.loads(text, parse_int=parse_integer)


def _is_long(value: Any) -> bool:
    return type(value) is int and not -(1 << _SHORT_BITS) < value < 1 << _SHORT_BITS


def _has_long_integer(data: Any) -> bool:
    if isinstance(data, dict):
        return any(_has_long_integer(v) for v in data.values())
    if isinstance(data, (list, tuple)):
        return any(_has_long_integer(v) for v in data)
    return _is_long(data)


def _with_placeholders(data: Any, found: list[str]) -> Any:
    if isinstance(data, dict):
        return {k: _with_placeholders(v, found) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [_with_placeholders(v, found) for v in data]
    if _is_long(data):
        found.append(format_integer(data))
        return f"\x00hyperfan-integer-{len(found) - 1}\x00"
    return data

"""The number layer: every exact rational in hyperfan is made here.

The core never writes a literal rational type.  It asks a :class:`Backend` for numbers
(``backend.rational(7, 5)``, ``backend.parse("7/5")``) and then uses only the field
operations ``+ - * /``, comparisons and ``==``, which every exact backend provides.  So a
triangulation built with one backend computes with that backend's numbers all the way
through flips, edge inequalities and cones, and a new backend is one small class here.

python-flint's ``fmpq`` is the default; Python's :class:`fractions.Fraction` is always
available; gmpy2's ``mpq`` and sympy's ``Rational`` come with the extra ``backends``
(:mod:`.optional_backends`).  Floats are refused, because a float is not the number its user meant:

>>> parse_rational("7/5")
7/5
>>> parse_rational("1.2")          # a decimal *string* is read exactly
6/5
>>> parse_rational(1.2)
Traceback (most recent call last):
...
hyperfan.errors.NumberError: number: 1.2 is a float, which is not exact; write it as a fraction string such as "6/5"

Exact numbers get long (rays of thousands of bits, LPs of tens of thousands of digits).
Python's guard on decimal conversions of integers of more than 4300 digits stays as the host
process has it; hyperfan reads and writes long integers through FLINT instead
(:mod:`.text`: :func:`format_integer`, :func:`parse_integer`, and JSON on them):

>>> huge = 7 ** 6000                       # 5071 digits, beyond Python's default limit
>>> parse_rational(format_rational(parse_rational(format_integer(huge) + "/3"))) * 3 == huge
True
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from numbers import Rational
from operator import mul
from typing import Any, Callable, Iterable, Sequence

import flint

from ..errors import NumberError
from .text import format_integer, parse_integer

__all__ = [
    "Backend",
    "available_backends",
    "get_backend",
    "register_backend",
    "register_number_type",
    "parse_rational",
    "to_fraction",
    "format_rational",
    "format_integer",
    "parse_integer",
    "primitive_integer_vector",
]


class Backend:
    """An exact field of rationals: how to make its numbers and how to read them back.

    Subclasses set ``name`` and ``number_type`` and implement :meth:`rational`; everything
    else is derived.  ``rational(p, q)`` receives Python integers with ``q > 0``.
    """

    name: str = ""
    number_type: type = object

    def rational(self, numerator: int, denominator: int = 1) -> Any:
        raise NotImplementedError

    @property
    def zero(self) -> Any:
        return self.rational(0)

    @property
    def one(self) -> Any:
        return self.rational(1)

    def convert(self, value: Any) -> Any:
        """This backend's number equal to an exact ``value`` (int, any backend's rational)."""
        if isinstance(value, self.number_type) and not isinstance(value, bool):
            return value
        frac = to_fraction(value)
        return self.rational(frac.numerator, frac.denominator)

    def parse(self, value: Any, what: str = "number") -> Any:
        """Read ``value`` (int, exact rational, or a string like ``"7/5"`` or ``"1.25"``)."""
        if type(value) is int:
            return self.rational(value, 1)
        frac = _parse_fraction(value, what)
        return self.rational(frac.numerator, frac.denominator)

    def holds(self, value: Any) -> bool:
        """Whether ``value`` is one of this backend's own numbers."""
        return isinstance(value, self.number_type)

    def __repr__(self) -> str:
        return f"<hyperfan number backend {self.name!r}>"


class FlintBackend(Backend):
    """python-flint's ``fmpq`` (FLINT, arbitrary precision): the default."""

    name = "flint"
    number_type = flint.fmpq

    def rational(self, numerator: int, denominator: int = 1) -> Any:
        return flint.fmpq(numerator, denominator)


class FractionBackend(Backend):
    """Python's :class:`fractions.Fraction`: pure Python, always available."""

    name = "fraction"
    number_type = Fraction

    def rational(self, numerator: int, denominator: int = 1) -> Any:
        return Fraction(numerator, denominator)


_BACKENDS: dict[str, Callable[[], Backend]] = {
    "flint": FlintBackend,
    "fraction": FractionBackend,
}
_INSTANCES: dict[str, Backend] = {}
DEFAULT_BACKEND = "flint"


def register_backend(name: str, factory: Callable[[], Backend]) -> None:
    """Make a backend available under ``name`` (created lazily on first use)."""
    _BACKENDS[name] = factory


def available_backends() -> list[str]:
    """Names of the registered backends (whether or not their library is installed)."""
    return sorted(_BACKENDS)


def get_backend(backend: str | Backend | None = None) -> Backend:
    """The backend called ``backend`` (default: ``"flint"``); a Backend is returned as is."""
    if isinstance(backend, Backend):
        return backend
    name = DEFAULT_BACKEND if backend is None else backend
    if name not in _INSTANCES:
        if name not in _BACKENDS:
            raise NumberError(
                f"unknown arithmetic backend {name!r}; choose one of {', '.join(available_backends())}"
            )
        _INSTANCES[name] = _BACKENDS[name]()
    return _INSTANCES[name]


def _parse_fraction(value: Any, what: str) -> Fraction:
    if isinstance(value, bool):
        raise NumberError(f"{what}: {value!r} is a boolean, not a number")
    if isinstance(value, float):
        suggestion = Fraction(repr(value)) if math.isfinite(value) else None
        hint = f' such as "{suggestion}"' if suggestion is not None else ""
        raise NumberError(
            f"{what}: {value!r} is a float, which is not exact; write it as a fraction string{hint}"
        )
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, str):
        text = value.strip()
        try:
            if not text or any(c in text.lower() for c in "ejn_"):
                # 'e' (exponent), 'inf', 'nan' and '_' are accepted by Fraction but are not
                # what anybody means by an exact length.
                raise ValueError
            return Fraction(text) if len(text) <= _SHORT_TEXT else _long_fraction(text)
        except (ValueError, ZeroDivisionError):
            raise NumberError(
                f'{what}: cannot read {value!r} as an exact rational (write e.g. "7/5" or "1.25")'
            ) from None
    try:
        return to_fraction(value)
    except TypeError:
        raise NumberError(f"{what}: {value!r} of type {type(value).__name__} is not a rational number") from None


_SHORT_TEXT = 4000  # decimal strings this short are within Python's conversion limit
_LONG_RATIONAL = r"([+-]?)([0-9]*)(?:\.([0-9]*))?(?:/([0-9]+))?\Z"  # compiled when first used


def _long_fraction(text: str) -> Fraction:
    """``Fraction(text)`` for the forms hyperfan reads (``"-p/q"``, ``"p"``, ``"1.25"``), with
    the long integers read by :func:`parse_integer` (no digit limit)."""
    match = re.match(_LONG_RATIONAL, text)
    if match is None or not (match.group(2) or match.group(3)) or (match.group(3) is not None and match.group(4)):
        raise ValueError(text)
    sign, whole, decimals, denominator = match.groups()
    decimals = decimals or ""
    numerator = parse_integer(whole + decimals or "0")
    scale = 10 ** len(decimals) * (parse_integer(denominator) if denominator else 1)
    return Fraction(-numerator if sign == "-" else numerator, scale)


def parse_rational(value: Any, backend: str | Backend | None = None, what: str = "number") -> Any:
    """Read ``value`` exactly into ``backend``'s numbers; see the module docstring."""
    return get_backend(backend).parse(value, what)


# type -> exact (numerator, denominator) as Python ints: fast paths of to_fraction and
# primitive_integer_vector for the optional backends' types (and their subclasses)
_PAIRS: dict[type, Callable[[Any], tuple[int, int]]] = {}
_PAIR_OF_SUBCLASS: dict[type, Any] = {}


def register_number_type(kind: type, numerator_denominator: Callable[[Any], tuple[int, int]]) -> None:
    """Let :func:`to_fraction` read numbers of ``kind`` (and its subclasses) directly:
    ``numerator_denominator(x)`` gives Python ints ``(p, q)``, ``q > 0``, with ``x == p/q``."""
    _PAIRS[kind] = numerator_denominator
    _PAIR_OF_SUBCLASS.clear()


def _pair_function(kind: type) -> Any:
    found = _PAIR_OF_SUBCLASS.get(kind, _PAIR_OF_SUBCLASS)
    if found is _PAIR_OF_SUBCLASS:
        found = next((_PAIRS[base] for base in kind.__mro__ if base in _PAIRS), None)
        _PAIR_OF_SUBCLASS[kind] = found
    return found


def to_fraction(value: Any) -> Fraction:
    """The :class:`Fraction` equal to an exact rational of any backend."""
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int) and not isinstance(value, bool):
        return Fraction(value)
    if isinstance(value, flint.fmpq):
        return Fraction(int(value.p), int(value.q))
    if isinstance(value, flint.fmpz):
        return Fraction(int(value))
    pair = _pair_function(type(value)) if _PAIRS else None
    if pair is not None:
        return Fraction(*pair(value))
    if isinstance(value, Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    num = getattr(value, "numerator", None)
    den = getattr(value, "denominator", None)
    if num is not None and den is not None and not isinstance(value, float):
        num, den = (num() if callable(num) else num), (den() if callable(den) else den)
        return Fraction(int(num), int(den))
    p, q = getattr(value, "p", None), getattr(value, "q", None)  # sympy Rational
    if p is not None and q is not None:
        return Fraction(int(p), int(q))
    raise TypeError(f"{value!r} is not an exact rational")


def format_rational(value: Any) -> str:
    """The canonical text of an exact rational: ``"7/5"``, ``"-2"``."""
    frac = to_fraction(value)
    numerator = format_integer(frac.numerator)
    return numerator if frac.denominator == 1 else f"{numerator}/{format_integer(frac.denominator)}"


def _numerator_denominator(x: Any) -> tuple[int, int]:
    kind = type(x)
    if kind is int:
        return x, 1
    if kind is flint.fmpq:
        return int(x.p), int(x.q)
    if kind is Fraction:
        return x.numerator, x.denominator
    pair = _pair_function(kind) if _PAIRS else None
    if pair is not None:
        return pair(x)
    frac = to_fraction(x)
    return frac.numerator, frac.denominator


def primitive_integer_vector(vector: Iterable[Any]) -> tuple[int, ...]:
    """The positive multiple of a rational vector with coprime integer entries.

    >>> primitive_integer_vector([Fraction(1, 2), Fraction(-3, 4), 0])
    (2, -3, 0)
    """
    entries = tuple(vector)
    kinds = set(map(type, entries))
    if kinds == {int}:
        ints: Sequence[int] = entries
    elif kinds == {flint.fmpq}:
        return _primitive_fmpq_vector(entries)
    else:
        pairs = [_numerator_denominator(x) for x in entries]
        lcm = math.lcm(*(d for _, d in pairs)) if pairs else 1
        ints = [n * (lcm // d) for n, d in pairs]
    g = math.gcd(*ints) if ints else 0
    if g <= 1:
        return tuple(ints)
    return tuple(i // g for i in ints)


def _primitive_fmpq_vector(entries: tuple) -> tuple[int, ...]:
    # FLINT keeps an fmpq_poly as integer coefficients over one positive denominator, coprime
    # to their content: a positive multiple of the vector, primitive after dividing by the
    # content (non-negative).  One call into FLINT instead of a Python loop over fractions.
    numerator = flint.fmpq_poly(list(entries)).numer()
    content = abs(numerator.content())
    coefficients = numerator.coeffs()  # without trailing zeros
    if content > 1:
        coefficients = [c // content for c in coefficients]
    return tuple(map(int, coefficients)) + (0,) * (len(entries) - len(coefficients))


def dot(a: Sequence[Any], b: Sequence[Any]) -> Any:
    """Exact scalar product (the result is in whatever field the entries are in)."""
    return sum(map(mul, a, b))


from . import optional_backends  # noqa: E402,F401  (registers gmpy2 and sympy; imports neither)

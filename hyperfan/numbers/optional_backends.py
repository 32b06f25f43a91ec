"""Optional exact backends: gmpy2's ``mpq`` and sympy's ``Rational``.

Both are installed by the extra ``backends`` (``pip install 'hyperfan[backends]'``).  This
module never imports gmpy2 or sympy itself: it registers the backends by name, and a
backend's library is imported when the backend is first asked for.  A missing library is a
:class:`~hyperfan.errors.BackendUnavailableError` that names the extra:

>>> from hyperfan.numbers import get_backend
>>> get_backend("gmpy2").rational(6, 4)
mpq(3,2)
>>> get_backend("sympy").parse("1.25") * 2
5/2

Each backend also teaches the number layer how to read its numbers back quickly
(:func:`~hyperfan.numbers.register_number_type`), so ``to_fraction`` and
``primitive_integer_vector`` take a direct path instead of the generic one.

Notes on the two libraries, both checked by the tests:

* gmpy2's ``mpq`` is GMP's ``mpq_t``, like FLINT's ``fmpq`` underneath; ``mpq`` with ``int``
  stays ``mpq``.  Never mix it with gmpy2's ``mpz`` inside sympy (sympy turns
  ``Rational * mpz`` into a ``Float``); hyperfan's integers are plain Python ``int``.
* sympy's ``Rational`` has subclasses (``Integer``, ``Zero``, ``One``, ``Half``, ...), which
  all count as the backend's numbers.  Its comparisons return sympy booleans, which work in
  ``if`` but not in arithmetic: the core writes ``1 if x > 0 else ...``, never
  ``(x > 0) - (x < 0)``.
"""

from __future__ import annotations

import importlib
from typing import Any

from ..errors import BackendUnavailableError
from . import Backend, register_backend, register_number_type

__all__ = ["Gmpy2Backend", "SympyBackend", "OPTIONAL_BACKENDS", "is_installed"]

EXTRA = "backends"

#: backend name -> the importable module it needs
OPTIONAL_BACKENDS = {"gmpy2": "gmpy2", "sympy": "sympy"}


def _require(backend: str) -> Any:
    module = OPTIONAL_BACKENDS[backend]
    try:
        return importlib.import_module(module)
    except ImportError:
        raise BackendUnavailableError(
            f"the arithmetic backend {backend!r} needs the Python package {module!r}, which is not installed; "
            f"install it with: pip install 'hyperfan[{EXTRA}]' (or pip install {module})"
        ) from None


def is_installed(backend: str) -> bool:
    """Whether the library of an optional backend can be imported (``True`` for built-in ones)."""
    module = OPTIONAL_BACKENDS.get(backend)
    if module is None:
        return True
    try:
        importlib.import_module(module)
    except ImportError:
        return False
    return True


class Gmpy2Backend(Backend):
    """gmpy2's ``mpq`` (GMP rationals)."""

    name = "gmpy2"

    def __init__(self) -> None:
        gmpy2 = _require(self.name)
        self._mpq = gmpy2.mpq
        self.number_type = type(gmpy2.mpq(0))
        register_number_type(self.number_type, _mpq_pair)

    def rational(self, numerator: int, denominator: int = 1) -> Any:
        return self._mpq(numerator, denominator)


def _mpq_pair(x: Any) -> tuple[int, int]:
    return int(x.numerator), int(x.denominator)


class SympyBackend(Backend):
    """sympy's ``Rational`` (and its subclasses ``Integer``, ``Zero``, ``One``, ...)."""

    name = "sympy"

    def __init__(self) -> None:
        sympy = _require(self.name)
        self._rational = sympy.Rational
        self.number_type = sympy.Rational
        register_number_type(sympy.Rational, _sympy_pair)

    def rational(self, numerator: int, denominator: int = 1) -> Any:
        return self._rational(numerator, denominator)


def _sympy_pair(x: Any) -> tuple[int, int]:
    return int(x.p), int(x.q)  # already Python ints (or gmpy2 mpz with sympy's gmpy ground types)


register_backend("gmpy2", Gmpy2Backend)
register_backend("sympy", SympyBackend)

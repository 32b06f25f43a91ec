"""The optional exact backends gmpy2 (``mpq``) and sympy (``Rational``), issue 7.

``bash scripts/setup`` installs both (the extra ``backends``); under CI a missing one fails
these tests instead of skipping them.
"""

from __future__ import annotations

import os
import sys
from fractions import Fraction

import pytest
from optional_packages import require_module

import hyperfan.numbers as numbers
from hyperfan.errors import BackendUnavailableError, NumberError
from hyperfan.numbers import (
    available_backends,
    format_rational,
    get_backend,
    parse_rational,
    primitive_integer_vector,
    register_number_type,
    to_fraction,
)
from hyperfan.numbers.optional_backends import Gmpy2Backend, SympyBackend, is_installed

ALL_BACKENDS = ["flint", "fraction", "gmpy2", "sympy"]


def require(module: str):
    return require_module(module, "bash scripts/setup, the extra 'backends'")


@pytest.fixture
def gmpy2():
    return require("gmpy2")


@pytest.fixture
def sympy():
    return require("sympy")


def test_all_four_backends_are_registered_and_flint_is_the_default():
    assert set(ALL_BACKENDS) <= set(available_backends())
    assert get_backend().name == "flint"


def test_registering_does_not_import_the_optional_libraries():
    import subprocess

    code = "import sys, hyperfan, hyperfan.numbers; print('gmpy2' in sys.modules, 'sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


@pytest.mark.parametrize("name", ALL_BACKENDS)
def test_numbers_are_the_backends_own_and_exact(name):
    require({"gmpy2": "gmpy2", "sympy": "sympy"}.get(name, "fractions"))
    backend = get_backend(name)
    assert backend.name == name
    for text, value in [("7/5", Fraction(7, 5)), ("1.25", Fraction(5, 4)), (" -3/6 ", Fraction(-1, 2)), (12, Fraction(12)), ("0", Fraction(0))]:
        x = parse_rational(text, name)
        assert backend.holds(x), (name, type(x))
        assert to_fraction(x) == value
        assert numbers._numerator_denominator(x) == (value.numerator, value.denominator)
    x, y = backend.parse("2/3"), backend.parse("5/7")
    for result in (x + y, x * y, x / y, x - y, -x, (x * y + y) / x):
        assert backend.holds(result), (name, type(result))
    assert format_rational((x * y + y) / x) == "25/14"
    assert x < y and y > x and x != y and (x <= x) and bool(x)
    assert not backend.zero and backend.one == 1


@pytest.mark.parametrize("name", ALL_BACKENDS)
def test_backends_convert_each_others_numbers_exactly(name):
    target = get_backend(name)
    for source in ALL_BACKENDS:
        value = get_backend(source).parse("-22/7")
        converted = target.convert(value)
        assert target.holds(converted) and to_fraction(converted) == Fraction(-22, 7)


@pytest.mark.parametrize("name", ALL_BACKENDS)
def test_floats_are_refused(name):
    with pytest.raises(NumberError, match="float, which is not exact"):
        parse_rational(1.2, name)
    with pytest.raises(NumberError):
        parse_rational("1e3", name)


def test_library_floats_are_refused_too(gmpy2, sympy):
    for name in ALL_BACKENDS:
        for value in (gmpy2.mpfr("1.5"), sympy.Float(1.5), 1.5):
            with pytest.raises(NumberError):
                parse_rational(value, name)


def test_gmpy2_fast_path(gmpy2):
    get_backend("gmpy2")
    x = gmpy2.mpq(-6, 4)
    assert numbers._numerator_denominator(x) == (-3, 2)
    assert all(type(v) is int for v in numbers._numerator_denominator(x))
    assert to_fraction(x) == Fraction(-3, 2)
    assert primitive_integer_vector([gmpy2.mpq(1, 2), gmpy2.mpq(-3, 4), gmpy2.mpq(0)]) == (2, -3, 0)


def test_sympy_fast_path_covers_its_subclasses(sympy):
    get_backend("sympy")
    for value, pair in [(sympy.Rational(-6, 4), (-3, 2)), (sympy.Integer(5), (5, 1)), (sympy.S.One, (1, 1)),
                        (sympy.S.Zero, (0, 1)), (sympy.S.Half, (1, 2)), (sympy.S.NegativeOne, (-1, 1))]:
        assert numbers._numerator_denominator(value) == pair
        assert to_fraction(value) == Fraction(*pair)
    assert primitive_integer_vector([sympy.Rational(1, 2), sympy.S.Zero, sympy.Integer(-1)]) == (1, 0, -2)
    # sympy's comparisons are sympy booleans: the core must not do arithmetic with them
    from hyperfan.surface.delaunay import sign_at

    assert [sign_at((sympy.Rational(1, 3), sympy.Integer(-1)), w) for w in [(3, 0), (3, 1), (0, 2)]] == [1, 0, -1]


def test_register_number_type_for_subclasses():
    class Ratio:
        def __init__(self, p, q):
            self.a, self.b = p, q

    class Half(Ratio):
        pass

    calls = []

    def pair(x):
        calls.append(x)
        return x.a, x.b

    register_number_type(Ratio, pair)
    try:
        assert to_fraction(Half(1, 2)) == Fraction(1, 2) and calls
        assert numbers._numerator_denominator(Half(3, 4)) == (3, 4)
        assert primitive_integer_vector([Ratio(1, 2), Half(1, 3)]) == (3, 2)
    finally:
        del numbers._PAIRS[Ratio]
        numbers._PAIR_OF_SUBCLASS.clear()


@pytest.mark.parametrize("backend_class, module", [(Gmpy2Backend, "gmpy2"), (SympyBackend, "sympy")])
def test_a_missing_library_names_the_pip_extra(monkeypatch, backend_class, module):
    monkeypatch.setitem(sys.modules, module, None)  # makes "import module" fail
    monkeypatch.delitem(numbers._INSTANCES, module, raising=False)
    assert not is_installed(module)
    with pytest.raises(BackendUnavailableError, match=r"pip install 'hyperfan\[backends\]'") as caught:
        get_backend(module)
    assert isinstance(caught.value, ValueError)  # an input problem, reported as such by the CLI
    with pytest.raises(BackendUnavailableError, match=module):
        backend_class()


def test_cli_reports_a_missing_backend_library(monkeypatch, capsys):
    from hyperfan.cli.main import main

    monkeypatch.setitem(sys.modules, "gmpy2", None)
    monkeypatch.delitem(numbers._INSTANCES, "gmpy2", raising=False)
    surface = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "thrice_punctured_sphere.json")
    assert main(["fan", surface, "--arithmetic", "gmpy2", "--quiet"]) == 2
    assert "hyperfan[backends]" in capsys.readouterr().err

"""The compiled double description (``_motzkin.c``) against the Python one it replaces.

The compiled version must give exactly the Python version's answer (same rays, same zero
sets, same order) whenever it answers, and decline (``None``) when its 64-bit numbers or
masks do not suffice; then the public function falls back to Python.  ``bash scripts/setup``
builds it, so under CI a missing extension is a failure.
"""

from __future__ import annotations

import os
import random
import subprocess
import sys

import pytest
from hypothesis import given
from hypothesis import strategies as st
from optional_packages import require_module
from strategies import PROPERTY

from hyperfan.polyhedra import double_description as dd
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.library import random_surface, sphere

python_dd = dd.python_orthant_incidences


def _module():
    return require_module("hyperfan.polyhedra._motzkin", "a C compiler and `bash scripts/setup`")


@pytest.fixture(scope="module")
def compiled():
    return _module().orthant_incidences


@st.composite
def forms(draw, bound: int = 6):
    n = draw(st.integers(1, 7))
    k = draw(st.integers(0, 12))
    entries = st.integers(-bound, bound)
    return [tuple(draw(entries) for _ in range(n)) for _ in range(k)], n


@PROPERTY
@given(forms())
def test_compiled_equals_python_on_random_forms(compiled, case):
    system, n = case
    assert compiled(system, n) == python_dd(system, n)


def test_compiled_incidences_with_more_rays_than_bits_in_a_word(compiled):
    # masks over more than 64 rays are built as Python integers of several words
    rng = random.Random(1)
    seen = 0
    for _ in range(60):
        system = [tuple(rng.randint(-3, 6) for _ in range(7)) for _ in range(rng.randint(5, 40))]
        answer = python_dd(system, 7)
        assert compiled(system, 7) == answer
        seen = max(seen, len(answer[0]))
    assert seen > 64


@PROPERTY
@given(forms(bound=2**40))
def test_compiled_declines_or_agrees_when_numbers_grow(compiled, case):
    # entries of 40 bits: products of values and coordinates pass 64 bits quickly
    system, n = case
    answer = compiled(system, n)
    assert answer is None or answer == python_dd(system, n)
    assert dd.orthant_incidences(system, n) == python_dd(system, n)


def test_compiled_declines_exactly_where_it_must(compiled):
    big = 2**63  # does not fit in a signed 64-bit integer
    assert compiled([(big, -1)], 2) is None
    assert dd.orthant_incidences([(big, -1)], 2) == python_dd([(big, -1)], 2) == (((1, 0), (1, big)), [0, 1, 2])
    # overflow on the way: the first form makes the ray (2^62 + 1, 2^62), where the second
    # form's value needs 2^124
    assert compiled([(2**62, -(2**62) - 1), (-(2**62), 2**62 - 1)], 2) is None
    # more constraints than bits in a zero set
    many = [(1, 1)] * 63
    assert compiled(many, 2) is None and dd.orthant_incidences(many, 2) == python_dd(many, 2)
    assert compiled(many[:62], 2) == python_dd(many[:62], 2)


def test_compiled_rejects_what_is_not_integer_forms(compiled):
    with pytest.raises(ValueError):
        compiled([(1, 2, 3)], 2)
    with pytest.raises(TypeError):
        compiled([(1, 0.5)], 2)
    with pytest.raises(ValueError):
        compiled([], 0)


@pytest.mark.parametrize("surface", [sphere(5), random_surface(1, 2, seed=3), random_surface(0, 5, seed=8)], ids=["sphere5", "torus2", "sphere5-random"])
def test_fans_with_and_without_the_compiled_path_agree(compiled, monkeypatch, surface):
    fast = secondary_fan(surface)
    monkeypatch.setattr(dd, "_COMPILED", None)
    slow = secondary_fan(surface)
    assert fast.rays == slow.rays
    assert [c.ray_indices for c in fast.fan_cones] == [c.ray_indices for c in slow.fan_cones]
    assert [[(f.rays, f.weakly_delaunay, f.flip_sequence) for f in c.facets] for c in fast.fan_cones] == [
        [(f.rays, f.weakly_delaunay, f.flip_sequence) for f in c.facets] for c in slow.fan_cones
    ]


def test_the_environment_can_turn_the_compiled_path_off(compiled):
    code = "from hyperfan.polyhedra import double_description as dd; print(dd.COMPILED)"
    env = {**os.environ, "HYPERFAN_PURE_PYTHON": "1"}
    off = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    env.pop("HYPERFAN_PURE_PYTHON")
    on = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert (off.stdout.strip(), on.stdout.strip()) == ("False", "True")

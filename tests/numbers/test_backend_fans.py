"""The same fans with every exact backend, computed in that backend's numbers (issue 7).

Not a conversion at the door: while the fan is computed, every triangulation made by a
flip and every edge form is checked to hold the chosen backend's numbers (and never a
float); afterwards so is every cone's triangulation.  The fans, and the fan files, must be
identical across backends.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from optional_packages import require_module

import hyperfan.surface.delaunay as delaunay
from hyperfan import read_surface, secondary_fan
from hyperfan.cli.main import main
from hyperfan.numbers import get_backend
from hyperfan.io.fan_json import fan_to_data
from hyperfan.surface.library import hexagonal_torus, thrice_punctured_sphere
from hyperfan.surface.triangulation import DecoratedTriangulation

ROOT = Path(__file__).resolve().parents[2]
BACKENDS = ["flint", "fraction", "gmpy2", "sympy"]
BACKENDS_EXTRA = "bash scripts/setup, the extra 'backends'"
EXAMPLES = ["tetrahedron_generic", "torus3_polymake", "square_torus"]


@pytest.fixture(autouse=True)
def optional_libraries_installed():
    for module in ("gmpy2", "sympy"):
        require_module(module, BACKENDS_EXTRA)


class Spy:
    """Checks the numbers inside every flip and every edge form while a fan is computed."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch, backend: str):
        self.backend = get_backend(backend)
        self.flips = 0
        self.forms = 0
        flip, edge_form = DecoratedTriangulation.flip, delaunay.edge_form

        def checked_flip(t, e):
            result = flip(t, e)
            self.check("a flipped triangulation's lengths", result.lengths)
            self.check("angle sums", result.angle_sums())
            assert result.backend is self.backend
            self.flips += 1
            return result

        def checked_form(t, e, corners=None):
            form = edge_form(t, e, corners)
            self.check(f"the form of edge {e}", form)
            self.forms += 1
            return form

        monkeypatch.setattr(DecoratedTriangulation, "flip", checked_flip)
        monkeypatch.setattr(delaunay, "edge_form", checked_form)

    def check(self, what, values):
        for x in values:
            assert self.backend.holds(x) and not isinstance(x, float), (
                f"{what} holds {x!r} of type {type(x).__name__}, not a {self.backend.name} number"
            )


def fan_with(surface: DecoratedTriangulation, backend: str, monkeypatch: pytest.MonkeyPatch):
    converted = surface.with_backend(backend)
    spy = Spy(monkeypatch, backend)
    fan = secondary_fan(converted)
    monkeypatch.undo()
    assert spy.flips > 0 and spy.forms > 0, "the spies saw nothing: did the flip or form code move?"
    for cone in fan.fan_cones:
        t = cone.triangulation
        assert t.backend.name == backend
        spy.check("a cone's triangulation", t.lengths)
        spy.check("a cone's edge forms", (x for form in delaunay.edge_forms(t) for x in form))
    spy.check("the surface", fan.surface.lengths)
    return fan


SURFACES = {
    "thrice_punctured_sphere": lambda: thrice_punctured_sphere(["1", "2", "3/2"]),
    "hexagonal_torus": lambda: hexagonal_torus(),
    **{name: (lambda name=name: read_surface(ROOT / "examples" / f"{name}.json")) for name in EXAMPLES},
}


@pytest.mark.parametrize("name", sorted(SURFACES))
def test_every_backend_computes_the_same_fan_in_its_own_numbers(name, monkeypatch):
    surface = SURFACES[name]()
    fans = {b: fan_with(surface, b, monkeypatch) for b in BACKENDS}
    reference = fan_to_data(fans["flint"])
    for backend, fan in fans.items():
        assert fan.f_vector == fans["flint"].f_vector
        assert fan.cone_sets() == fans["flint"].cone_sets()
        assert fan_to_data(fan) == reference, f"the fan file computed with {backend} differs from flint's"


def test_a_long_flip_sequence_stays_in_the_backend_and_agrees():
    from hyperfan.bench.workloads import bit_size, once_punctured_torus, ptolemy_sequence

    results = {}
    for b in BACKENDS:
        t = ptolemy_sequence(once_punctured_torus(backend=b), 200)
        assert all(t.backend.holds(x) for x in t.lengths)
        results[b] = t
    assert len(set(results.values())) == 1  # == compares exact lengths
    assert bit_size(results["flint"]) > 4000


def test_the_fan_command_computes_with_the_chosen_arithmetic(tmp_path, capsys):
    surface = str(ROOT / "examples" / "tetrahedron_generic.json")
    files = {}
    for b in BACKENDS:
        out = tmp_path / f"{b}.json"
        assert main(["fan", surface, "--arithmetic", b, "--quiet", "-o", str(out)]) == 0
        printed = capsys.readouterr().out
        assert f"arithmetic:" in printed and printed.split("arithmetic:")[1].split()[0] == b
        data = json.loads(out.read_text())
        data.pop("command", None)
        files[b] = data
    assert all(files[b] == files["flint"] for b in BACKENDS)


def test_the_fan_command_refuses_an_unknown_arithmetic(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["fan", str(ROOT / "examples" / "tetrahedron.json"), "--arithmetic", "float"])
    assert stop.value.code == 2
    assert "invalid choice: 'float'" in capsys.readouterr().err

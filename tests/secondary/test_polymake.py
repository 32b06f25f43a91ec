"""polymake 4 (``topaz::HyperbolicSurface``, ``SECONDARY_FAN``) computes the same fans.

polymake is started once for all surfaces (its start-up takes seconds): one script builds
every surface from its DCEL (:func:`hyperfan.surface.formats.polymake_script_lines`) and
prints a block per surface with its rays, maximal cones and f-vector.  polymake's rays are
in the same horocycle-length coordinates (punctures numbered by its head labels, which
hyperfan's polymake writer uses), each scaled so that its first non-zero entry is 1; hyperfan's
primitive integer rays are normalised the same way before comparing.

Surfaces: the reference surfaces of tests/data/surfaces/polymake.json, the thesis' tori
(also starting from triangulations whose cone is a facet or {0}) and random surfaces with
at most four punctures (random gluings, random lengths p/q, several genera).
"""

from __future__ import annotations

import re
import subprocess
from fractions import Fraction

import pytest

from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from hyperfan.surface.formats import from_data, polymake_script_lines, to_data

from .fan_checks import normalised, normalised_cone_sets
from .reference_surfaces import SPHERE3_DCEL, GENUS2_DCEL, TORUS2_DCEL, TORUS3_DCEL, hexagonal_torus_with, polymake_surface

pytestmark = pytest.mark.peer


REFERENCE = {
    "sphere3": lambda: library.thrice_punctured_sphere(),
    "sphere3_generic": lambda: library.thrice_punctured_sphere(["3/2", "2", "5"]),
    "tetrahedron": lambda: library.tetrahedron(),
    "tetrahedron_1_to_6": lambda: library.tetrahedron([1, 2, 3, 4, 5, 6]),
    "torus3_2_1": lambda: polymake_surface(TORUS3_DCEL, [2, 1, 1, 1, 1, 1, 1, 1, 1]),
    "torus3_ones": lambda: polymake_surface(TORUS3_DCEL, [1] * 9),
    "torus2": lambda: polymake_surface(TORUS2_DCEL, [1] * 6),
    "genus2_2punctures": lambda: polymake_surface(GENUS2_DCEL, [1] * 12),
    "hexagonal_torus": lambda: library.hexagonal_torus(),
    "hexagonal_torus_6_5": lambda: hexagonal_torus_with({0: Fraction(6, 5)}),
    "hexagonal_torus_facet_start": lambda: library.hexagonal_torus().flip(0),
    "hexagonal_torus_empty_start": lambda: hexagonal_torus_with({4: 1000, 7: 1000}),
    "square_torus": lambda: library.square_torus(),
}

# (genus, punctures, seed); polymake's CPU time on the reference machine: about 0.5 s for
# (0, 3), 2-10 s for (0, 4), 1.5 s for (1, 2), 20 s for (1, 3), 4 s for (2, 2); all cases
# together about 70 s plus 4 s start-up.
RANDOM = [(0, 3, 0), (0, 3, 1), (0, 4, 0), (0, 4, 1), (1, 1, 0), (1, 2, 0), (1, 2, 1),
          (1, 3, 1), (2, 1, 0), (2, 2, 0), (2, 2, 1)]  # fmt: skip

CASES = dict(REFERENCE)
for _genus, _punctures, _seed in RANDOM:
    CASES[f"random_g{_genus}_n{_punctures}_s{_seed}"] = (
        lambda g=_genus, n=_punctures, s=_seed: library.random_surface(g, n, seed=s)
    )


def polymake_script(surfaces: dict[str, object]) -> str:
    blocks = ["use application 'fan';", "use application 'topaz';"]
    for name, t in surfaces.items():
        blocks.append(
            "eval {\n"
            "  my $cpu = (times)[0];\n"
            f"  {polymake_script_lines(t)}\n"
            '  my $f = $s->give("SECONDARY_FAN");\n'
            f'  print "BEGIN {name}\\n", "RAYS\\n", $f->RAYS, "CONES\\n", $f->MAXIMAL_CONES,\n'
            f'        "FVECTOR ", $f->F_VECTOR, "\\nEND {name}\\n", "CPU {name} ", (times)[0] - $cpu, "\\n";\n'
            "  1;\n"
            f'}} or print "ERROR {name}: $@\\n";'
        )
    return "\n".join(blocks) + "\n"


def parse_blocks(output: str) -> dict[str, dict]:
    """``{name: {"rays": [...], "cones": [...], "f_vector": (...)}}`` from the script's output."""
    answers = {}
    for match in re.finditer(r"^BEGIN (\S+)\nRAYS\n(.*?)CONES\n(.*?)FVECTOR ([\d ]*)\nEND \1$", output, re.S | re.M):
        name, rays_text, cones_text, f_vector = match.groups()
        rays = [tuple(Fraction(x) for x in line.split()) for line in rays_text.splitlines() if line.strip()]
        cones = [[int(x) for x in line.strip().strip("{}").split()] for line in cones_text.splitlines() if line.strip()]
        answers[name] = {"rays": rays, "cones": cones, "f_vector": tuple(int(x) for x in f_vector.split())}
    for match in re.finditer(r"^ERROR (\S+): (.*)$", output, re.M):
        answers[match.group(1)] = {"error": match.group(2)}
    return answers


_ANSWERS: dict[str, dict] = {}


def polymake_answers(executable: str, tmp_path_factory) -> dict[str, dict]:
    """polymake's fans of every case, computed by one polymake run (cached for the module)."""
    if not _ANSWERS:
        script = tmp_path_factory.mktemp("polymake") / "secondary_fans.pl"
        script.write_text(polymake_script({name: make() for name, make in CASES.items()}))
        done = subprocess.run([executable, "--script", str(script)], capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, f"polymake failed ({done.returncode}):\n{done.stderr[-3000:]}"
        _ANSWERS.update(parse_blocks(done.stdout))
        _ANSWERS["_stdout"] = {"text": done.stdout}
    return _ANSWERS


@pytest.mark.parametrize("name", CASES)
def test_polymake_computes_the_same_fan(name, polymake, tmp_path_factory):
    answers = polymake_answers(polymake, tmp_path_factory)
    assert name in answers, f"polymake printed no block for {name}:\n{answers['_stdout']['text'][-2000:]}"
    theirs = answers[name]
    assert "error" not in theirs, f"polymake failed on {name}: {theirs.get('error')}"
    surface = CASES[name]()
    ours = secondary_fan(surface)
    # polymake's convention, which the comparison relies on
    assert all(next(x for x in r if x != 0) == 1 for r in theirs["rays"])
    assert len(theirs["rays"]) == len(set(theirs["rays"]))
    assert ours.f_vector == theirs["f_vector"]
    assert len(ours.maximal_cones) == len(theirs["cones"])
    assert {normalised(r) for r in ours.rays} == set(theirs["rays"])
    their_cones = {frozenset(theirs["rays"][i] for i in cone) for cone in theirs["cones"]}
    assert normalised_cone_sets(ours) == their_cones


def test_polymake_script_parses():
    """The parser reads polymake's printing of rays (rationals), cones and f-vectors."""
    output = (
        "BEGIN a\nRAYS\n1 1/2 0\n0 1 3/7\nCONES\n{0 1}\nFVECTOR 2 1\nEND a\n"
        "polymake: used package ppl\nERROR b: some failure\n"
    )
    answers = parse_blocks(output)
    assert answers["a"] == {
        "rays": [(1, Fraction(1, 2), 0), (0, 1, Fraction(3, 7))],
        "cones": [[0, 1]],
        "f_vector": (2, 1),
    }
    assert answers["b"] == {"error": "some failure"}
    script = polymake_script({"x": library.thrice_punctured_sphere()})
    dcel = ",".join("[" + ",".join(map(str, row)) + "]" for row in SPHERE3_DCEL)
    assert f"DCEL=>new Matrix<Int>([{dcel}])" in script  # the README's DCEL of the pin-cushion


def test_random_surfaces_have_the_intended_types():
    for genus, punctures, seed in RANDOM:
        t = CASES[f"random_g{genus}_n{punctures}_s{seed}"]()
        assert (t.genus, t.num_punctures) == (genus, punctures) and punctures <= 4
        assert from_data(to_data(t, "polymake")) == t  # polymake gets this very surface

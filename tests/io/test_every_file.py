"""Every kind of fan file the command line writes is read back by ``read_fan`` as the fan
that was computed, and every command taking a fan accepts it (issue 14)."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

import hyperfan
from hyperfan.cli.main import main
from hyperfan.io import read_fan
from hyperfan.plot import FanSection
from hyperfan.surface.formats import read_surface
from optional_packages import require_module

ROOT = Path(__file__).resolve().parents[2]
TETRAHEDRON = str(ROOT / "examples" / "tetrahedron.json")
HEXAGON = "0 0\n1 0\n2 1\n2 2\n1 2\n0 1\n"

# name -> (command line after "hyperfan", format read_fan reports, kind of fan)
WRITERS = {
    "fan.json": (["fan", TETRAHEDRON], "hyperfan", "surface"),
    "fan.jsonl": (["fan", TETRAHEDRON], "jsonl", "surface"),
    "fan.poly": (["fan", TETRAHEDRON, "--format", "polymake"], "polymake", "surface"),
    "fan.gfan": (["fan", TETRAHEDRON, "--format", "gfan"], "gfan", "surface"),
    "reverse.jsonl": (["fan", TETRAHEDRON, "--jobs", "2"], "jsonl", "surface"),
    "checkpointed.jsonl": (["fan", TETRAHEDRON, "--checkpoint", "CK"], "jsonl", "surface"),
    "symmetric.json": (["fan", TETRAHEDRON, "--symmetry"], "hyperfan", "surface"),
    "orbits.json": (["fan", TETRAHEDRON, "--symmetry", "--orbits"], "orbits", "surface"),
    "planar.json": (["planar", "POINTS"], "hyperfan", "planar"),
    "planar.poly": (["planar", "POINTS", "--format", "polymake"], "polymake", "planar"),
    "planar.gfan": (["planar", "POINTS", "--format", "gfan"], "gfan", "planar"),
}


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("every")
    points = folder / "hexagon.txt"
    points.write_text(HEXAGON)
    files = {}
    for name, (command, _, _) in WRITERS.items():
        arguments = [str(points) if a == "POINTS" else str(folder / "ck") if a == "CK" else a for a in command]
        assert main([*arguments, "--quiet", "-o", str(folder / name)]) == 0, name
        files[name] = folder / name
    return files


@pytest.fixture(scope="module")
def computed():
    return {
        "surface": hyperfan.secondary_fan(read_surface(TETRAHEDRON)),
        "planar": hyperfan.planar_fan(read_points_text(HEXAGON)),
    }


def read_points_text(text):
    from hyperfan.planar.formats import points_from_text

    return points_from_text(text)


@pytest.mark.parametrize("name", list(WRITERS))
def test_read_fan_gives_back_the_fan_computed(written, computed, name):
    _, fmt, kind = WRITERS[name]
    fan = read_fan(written[name])
    expected = computed[kind]
    assert fan == expected and fan.rays == expected.rays and fan.f_vector == expected.f_vector
    assert fan.source_format == fmt and fan.support == expected.support
    if fmt in ("hyperfan", "jsonl", "orbits"):  # hyperfan's own files give back the secondary fan
        assert type(fan) is type(expected)


@pytest.mark.parametrize("name", list(WRITERS))
def test_every_fan_command_accepts_it(written, name, tmp_path, capsys):
    _, _, kind = WRITERS[name]
    path = str(written[name])
    assert main(["verify", path]) == 0
    assert "a valid fan" in capsys.readouterr().out
    assert main(["polytopal", path, "--certificate", str(tmp_path / "cert.json")]) == 0
    assert json.loads((tmp_path / "cert.json").read_text())["polytopal"] is True
    assert main(["polytopal", path, "--check", str(tmp_path / "cert.json")]) == 0
    capsys.readouterr()
    require_module("matplotlib")
    assert main(["plot", path, "-o", str(tmp_path / "fan.png")]) == 0
    require_module("matplotlib.pyplot").close("all")  # type: ignore[attr-defined]
    assert (tmp_path / "fan.png").read_bytes()[:4] == b"\x89PNG"
    out = capsys.readouterr().out
    if kind == "planar":  # six heights: the dual graph, one bistellar flip across each of its 21 walls
        assert out.startswith("dual graph of 14 maximal cones") and "(21 segments, 0 facet marks" in out  # issue 17: no "1" marks
    else:
        assert out.startswith("projection of 47 maximal cones")


def test_polymake_loads_a_surface_fan_back_with_the_same_check_fan_verdict(polymake, tmp_path):
    """``hyperfan fan --format polymake``: polymake reads the same rays and cones, its
    check_fan accepts them as hyperfan's verify does, and the support (the orthant) is kept."""
    fans = {
        "sphere": hyperfan.secondary_fan(hyperfan.library.thrice_punctured_sphere()),
        "torus": hyperfan.secondary_fan(hyperfan.library.hexagonal_torus([1, 1, 1, 2, 1, 1, 1, 1, 1])),
        "random": hyperfan.secondary_fan(hyperfan.library.random_surface(0, 4, seed=1, max_numerator=9, max_denominator=4)),
    }
    lines = ['use application "fan";']
    for name, fan in fans.items():
        path = tmp_path / f"{name}.poly"
        hyperfan.write_surface(fan.surface, tmp_path / f"{name}.json")
        assert main(["fan", str(tmp_path / f"{name}.json"), "--quiet", "-o", str(path), "--format", "polymake"]) == 0
        lines.append(f'my $f_{name} = load_data("{path}");')
        lines.append(f'print "{name} RAYS\\n", $f_{name}->RAYS, "{name} CONES\\n", $f_{name}->MAXIMAL_CONES;')
        lines.append(f'print "{name} check_fan ", (eval {{ check_fan($f_{name}->RAYS, $f_{name}->MAXIMAL_CONES); 1 }} ? 1 : 0), "\\n";')
        lines.append(f'print "{name} support\\n", $f_{name}->get_attachment("SUPPORT_INEQUALITIES"), "{name} end\\n";')
    script = tmp_path / "load.pl"
    script.write_text("\n".join(lines) + "\n")
    out = subprocess.run([polymake, "--script", str(script)], capture_output=True, text=True, timeout=300, check=True).stdout
    for name, fan in fans.items():
        ray_text = out.split(f"{name} RAYS\n")[1].split(f"{name} CONES\n")[0]
        cone_text = out.split(f"{name} CONES\n")[1].split(f"{name} check_fan")[0]
        rays = [[int(x) for x in line.split()] for line in ray_text.splitlines() if line.strip()]
        cones = [[int(x) for x in line.strip("{} ").split()] for line in cone_text.splitlines() if line.strip()]
        assert hyperfan.Fan(rays, cones) == fan
        verdict = out.split(f"{name} check_fan ")[1].split()[0]
        assert verdict == str(int(hyperfan.verify(fan, support=None).is_valid)) == "1"  # the fan axioms alone
        support = out.split(f"{name} support\n")[1].split(f"{name} end")[0]
        inequalities = [[int(x) for x in line.split()] for line in support.splitlines() if line.strip()]
        assert hyperfan.Cone.from_inequalities(inequalities) == hyperfan.Cone.orthant(fan.ambient_dim)
        assert read_fan(tmp_path / f"{name}.poly").support == "orthant"


def test_gfan_reads_a_surface_fan_back(gfan, tmp_path):
    fan = hyperfan.secondary_fan(hyperfan.library.tetrahedron())
    path = tmp_path / "fan.gfan"
    fan.write(path, format="gfan")
    refined = subprocess.run([gfan, "_fancommonrefinement", "-i1", str(path), "-i2", str(path)], capture_output=True, text=True, check=True).stdout
    back = hyperfan.io.parse_fan(refined)
    assert back == fan and back.f_vector == fan.f_vector


def test_a_stream_whose_cones_are_not_a_fan_is_judged_by_verify(written, tmp_path, capsys):
    """A cone written twice is not a fan: verify says so (exit 1), the reader does not crash."""
    lines = written["fan.jsonl"].read_text().splitlines(keepends=True)
    twice = tmp_path / "twice.jsonl"
    cones = lines[1:-1]
    twice.write_text(lines[0] + "".join(cones) + cones[0] + json.dumps({"end": True, "maximal_cones": len(cones) + 1}) + "\n")
    fan = read_fan(twice)
    assert len(fan) == 48 and fan.support == "orthant" and not fan.verify().is_valid
    assert main(["verify", str(twice)]) == 1
    assert "duplicated cone: cones 0 and 47" in capsys.readouterr().out


def test_an_orbits_file_whose_orbits_are_not_a_fan_is_refused(written, tmp_path, capsys):
    data = json.loads(written["orbits.json"].read_text())
    data["representatives"] = data["representatives"][1:]  # an orbit missing: facets with one cone
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps(data))
    assert main(["verify", str(broken)]) == 2
    assert "the orbits of its representatives are not a fan" in capsys.readouterr().err


@pytest.mark.parametrize("name", [n for n, (_, _, kind) in WRITERS.items() if kind == "surface"])
def test_interactive_names_cones_from_every_surface_fan_file(written, name):
    import sys

    result = subprocess.run(
        [sys.executable, "-m", "hyperfan", "interactive", TETRAHEDRON, "--fan", str(written[name])],
        input="show\n", capture_output=True, text=True, timeout=120, cwd=ROOT,
    )
    assert result.returncode == 0, result.stderr
    fan = read_fan(written[name])
    own = fan.index_of(hyperfan.triangulation_cone(read_surface(TETRAHEDRON)).cone)
    letter = FanSection(fan).labels[own]  # the tetrahedron's own cone, lettered as 'plot' letters it
    assert f"cone: a maximal cone, cone {letter} of the fan" in result.stdout

"""``hyperfan cone`` and ``hyperfan convert``: through ``python -m hyperfan`` (a real
process) and through ``hyperfan.cli.main.main`` (in-process)."""

from __future__ import annotations

import json
import re
from fractions import Fraction
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from hyperfan.cli.main import main
from hyperfan.surface.formats import FORMATS, detect_format, from_data, read_surface, write_surface
from hyperfan.surface import library
from hyperfan.surface.library import hexagonal_torus, thrice_punctured_sphere

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hyperfan", *args], capture_output=True, text=True, timeout=120)


def parse_cone_output(text: str) -> dict:
    """Rays, and per facet (normal, ray indices, weakly Delaunay edges), from ``hyperfan cone``."""
    lines = text.splitlines()
    header = next(line for line in lines if line.startswith("cone: dimension"))
    dim = int(re.match(r"cone: dimension (\d+) of", header).group(1))
    i = next(k for k, line in enumerate(lines) if line.startswith("rays ("))
    count = int(re.match(r"rays \((\d+)\)", lines[i]).group(1))
    rays = [tuple(int(x) for x in lines[i + 1 + k].split(":")[1].split()) for k in range(count)]
    j = next(k for k, line in enumerate(lines) if line.startswith("facets ("))
    facets = []
    for line in lines[j + 1 :]:
        normal, ray_ids, edges = (part.strip() for part in line.split("|"))
        facets.append((tuple(map(int, normal.split())), tuple(map(int, ray_ids.split())), edges.replace("(orthant boundary)", "").split()))
    return {"dim": dim, "rays": rays, "facets": facets}


def test_cone_of_the_pin_cushion_in_a_subprocess():
    """Thesis 5.1: the central triangle; on each facet w_i = w_j + w_k exactly one edge, the one
    opposite puncture i, is weakly Delaunay (its inequality is w_i <= w_j + w_k)."""
    result = run("cone", str(EXAMPLES / "thrice_punctured_sphere.json"))
    assert result.returncode == 0, result.stderr
    out = parse_cone_output(result.stdout)
    assert out["dim"] == 3 and sorted(out["rays"]) == [(0, 1, 1), (1, 0, 1), (1, 1, 0)]
    t = thrice_punctured_sphere()
    assert len(out["facets"]) == 3
    for normal, ray_ids, edges in out["facets"]:
        i = normal.index(-1)
        assert sorted(normal) == [-1, 1, 1]
        assert all(sum(a * b for a, b in zip(normal, out["rays"][r])) == 0 for r in ray_ids) and len(ray_ids) == 2
        (e,) = edges
        assert {t.tail(int(e)), t.head(int(e)), i} == {0, 1, 2}  # the edge opposite puncture i


def test_cone_of_the_hexagonal_torus_needs_three_flips_per_facet(capsys):
    assert main(["cone", str(EXAMPLES / "hexagonal_torus.json")]) == 0
    out = parse_cone_output(capsys.readouterr().out)
    assert sorted(out["rays"]) == [(0, 1, 1), (1, 0, 1), (1, 1, 0)]
    assert sorted(len(edges) for _, _, edges in out["facets"]) == [3, 3, 3]
    # the three sides share one facet, the spokes to either kind of corner the other two (5.2)
    assert ["0", "1", "2"] in [sorted(edges) for _, _, edges in out["facets"]]


@pytest.mark.parametrize(
    "lengths, dim, kind",
    [
        ([1, 1, 1, 1, 1, 1, 1, 2, 3], 1, "lower-dimensional"),
        ([1, 1, 1, 1, 1, 1, 1, 3, 3], 0, "{0} (empty)"),
    ],
)
def test_cone_reports_lower_dimensional_and_empty_cones(tmp_path, capsys, lengths, dim, kind):
    """The hexagonal torus lengths of tests/surface/test_thesis_single_triangulations.py."""
    path = tmp_path / "torus.json"
    write_surface(hexagonal_torus(lengths), path)
    assert main(["cone", str(path)]) == 0
    text = capsys.readouterr().out
    assert f"cone: dimension {dim} of 3, {kind}" in text
    assert parse_cone_output(text)["rays"] == ([(2, 3, 5)] if dim == 1 else [])


def test_cone_of_a_ray_names_no_edges_that_vanish_on_the_whole_cone(tmp_path, capsys):
    path = tmp_path / "torus.json"
    write_surface(hexagonal_torus([1, 1, 1, 1, 1, 1, 1, 2, 3]), path)
    assert main(["cone", str(path)]) == 0
    (facet,) = parse_cone_output(capsys.readouterr().out)["facets"]
    assert not {"0", "1", "7", "8"} & set(facet[2])  # these four vanish on the whole ray


@pytest.mark.parametrize("target", FORMATS)
def test_convert_in_a_subprocess_round_trips(tmp_path, target):
    t = thrice_punctured_sphere(["1", "3/2", "2"]).flip(1)  # punctures not by the scanning rule
    source = tmp_path / "in.json"
    write_surface(t, source, "halfedges")
    result = run("convert", str(source), "--to", target)
    assert result.returncode == 0, result.stderr
    printed = from_data(json.loads(result.stdout))
    assert printed == t and printed.punctures() == t.punctures()
    assert detect_format(json.loads(result.stdout)) == target
    out = tmp_path / "out.json"
    result = run("convert", str(source), "--to", target, "-o", str(out))
    assert result.returncode == 0 and result.stdout == ""
    assert read_surface(out) == t and read_surface(out).punctures() == t.punctures()


def test_convert_defaults_to_hyperfan_format(capsys):
    assert main(["convert", str(EXAMPLES / "tetrahedron_halfedges.json")]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"triangulation", "lengths", "punctures"}
    assert data["triangulation"].count("(") == 4


def test_convert_refuses_an_unknown_format(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["convert", str(EXAMPLES / "tetrahedron.json"), "--to", "sage"])
    assert caught.value.code == 2
    assert "invalid choice: 'sage'" in capsys.readouterr().err


def test_bad_input_exits_2_without_a_traceback_in_a_subprocess(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": [1, 1.5, 1]}')
    for command in ("cone", "convert"):
        result = run(command, str(path))
        assert result.returncode == 2
        assert result.stdout == ""
        assert result.stderr.strip() == (
            f'hyperfan {command}: error: {path}: length of edge 1: 1.5 is a float, which is not exact; '
            'write it as a fraction string such as "3/2"'
        )
    path.write_text('{"triangulation": "(0,1,2)(0,~2,~1)", "lengths": [1, 1, 1]}')
    result = run("cone", str(path))
    assert result.returncode == 2 and "not orientable" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize("command, words", [
    ("cone", ["rays", "facets", "weakly Delaunay"]),
    ("convert", ["--to", "hyperfan,halfedges,polymake", "--output"]),
    ("surface", ["sphere N", "torus N", "genus G N", "random G N", "tetrahedron", "--seed", "--numerators", "--to"]),
])  # fmt: skip
def test_help(command, words, capsys):
    with pytest.raises(SystemExit) as caught:
        main([command, "--help"])
    assert caught.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith(f"usage: hyperfan {command}")
    for word in words:
        assert word in text


def test_help_in_a_subprocess_lists_the_commands():
    result = run("--help")
    assert result.returncode == 0
    for command in ("cone", "convert"):
        assert re.search(rf"^\s+{command}\s", result.stdout, re.M)
    result = run("cone", "--help")
    assert result.returncode == 0 and result.stdout.startswith("usage: hyperfan cone")


def test_console_script_is_the_same_entry_point():
    import tomllib

    pyproject = tomllib.loads((EXAMPLES.parent / "pyproject.toml").read_text())
    assert pyproject["project"]["scripts"]["hyperfan"] == "hyperfan.cli.main:run"
    assert "run()" in (EXAMPLES.parent / "hyperfan" / "__main__.py").read_text()


def test_the_quick_exit_loses_no_output(tmp_path):
    # cli.main.run ends the process with os._exit after main returns: everything printed and
    # written must be there, and the exit status kept
    out = tmp_path / "fan.json"
    result = run("fan", str(EXAMPLES / "tetrahedron.json"), "-o", str(out))
    assert result.returncode == 0
    assert result.stdout.splitlines()[-1].startswith("time by phase:") and "maximal cones:" in result.stdout
    assert f"written:                         {out}" in result.stdout
    assert json.loads(out.read_text())["format"] == "hyperfan-fan/1"
    piped = subprocess.run(
        f"{shlex.quote(sys.executable)} -m hyperfan fan {shlex.quote(str(EXAMPLES / 'sphere5.json'))} | head -c 100000",
        shell=True, capture_output=True, text=True, cwd=EXAMPLES.parent,
    )
    assert piped.returncode == 0 and piped.stdout.count("\n") >= 10 and "f-vector:" in piped.stdout
    bad = run("fan", str(tmp_path / "missing.json"))
    assert bad.returncode == 2 and "error" in bad.stderr


# -- hyperfan surface (issue 13: the library's surfaces without writing Python) ---------------

SURFACE_KINDS = [
    # command line, genus, punctures, the library's surface it must be (None: checked otherwise)
    (["sphere", "7"], 0, 7, library.sphere(7)),
    (["sphere", "3"], 0, 3, library.thrice_punctured_sphere()),
    (["torus", "1"], 1, 1, None),
    (["torus", "3"], 1, 3, library.hexagonal_torus()),
    (["torus", "4"], 1, 4, library.square_torus()),
    (["torus", "5"], 1, 5, None),
    (["genus", "2", "1"], 2, 1, None),
    (["genus", "2", "2"], 2, 2, None),
    (["genus", "3", "3"], 3, 3, library.genus_three_punctures(3)),
    (["genus", "0", "5"], 0, 5, library.sphere(5)),
    (["thrice-punctured-sphere"], 0, 3, library.thrice_punctured_sphere()),
    (["tetrahedron"], 0, 4, read_surface(EXAMPLES / "tetrahedron.json")),
    (["bipyramid", "6"], 0, 6, read_surface(EXAMPLES / "sphere6.json")),
    (["hexagonal-torus"], 1, 3, read_surface(EXAMPLES / "hexagonal_torus.json")),
    (["square-torus"], 1, 4, read_surface(EXAMPLES / "square_torus.json")),
    (["genus-three-punctures", "2"], 2, 3, None),
    (["random", "2", "1", "--seed", "7"], 2, 1, library.random_surface(2, 1, seed=7)),
    (["random", "0", "6", "--seed", "1"], 0, 6, library.random_surface(0, 6, seed=1)),
]  # fmt: skip


@pytest.mark.parametrize("command, genus, punctures, expected", SURFACE_KINDS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_surface_writes_the_library_surface_in_every_format(tmp_path, capsys, command, genus, punctures, expected, fmt):
    out = tmp_path / "surface.json"
    assert main(["surface", *command, "--to", fmt, "-o", str(out)]) == 0
    assert f"written: {out} ({fmt}; genus {genus}, {punctures} punctures" in capsys.readouterr().out
    t = read_surface(out)
    assert (t.genus, t.num_punctures) == (genus, punctures)
    assert t.num_edges == 3 * (2 * genus - 2 + punctures)  # Euler: -3 chi edges
    if expected is not None:
        assert t == expected
    else:
        assert all(x == 1 for x in t.lengths)
    assert main(["surface", *command, "--to", fmt]) == 0  # standard output: the same text as the file
    assert capsys.readouterr().out == out.read_text()


def test_surface_random_lengths_are_reproducible_and_in_range(capsys):
    def lengths(*arguments: str) -> list[Fraction]:
        assert main(["surface", *arguments]) == 0
        return [Fraction(x) for x in json.loads(capsys.readouterr().out)["lengths"]]

    ranges = ["--numerators", "4..12", "--denominators", "4..9"]
    first = lengths("sphere", "6", "--seed", "6", *ranges)
    assert first == lengths("sphere", "6", "--seed", "6", *ranges)
    assert first != lengths("sphere", "6", "--seed", "7", *ranges)
    assert all(Fraction(4, 9) <= x <= 3 for x in first) and len(set(first)) > 1
    assert all(Fraction(1, 4) <= x <= 9 for x in lengths("genus", "2", "2", "--seed", "1"))  # default: 1..9 over 1..4
    assert lengths("sphere", "6", "--lengths", *map(str, range(1, 13))) == list(range(1, 13))
    # random gluings: the seed makes the same surface again, another seed another one
    random_ones = [lengths("random", "1", "3", "--seed", str(seed)) for seed in (3, 3, 4)]
    assert random_ones[0] == random_ones[1] != random_ones[2]
    narrow = lengths("random", "1", "3", "--seed", "3", "--numerators", "2..2", "--denominators", "3..3")
    assert narrow == [Fraction(2, 3)] * 9


@pytest.mark.parametrize("arguments, message", [
    (["sphere"], "sphere takes 1 number (punctures), got 0"),
    (["genus", "2"], "genus takes 2 numbers (genus, punctures), got 1: 2"),
    (["tetrahedron", "4"], "tetrahedron takes no numbers, got 1: 4"),
    (["sphere", "2"], "not hyperbolic"),
    (["genus", "1", "0"], "no hyperbolic surface of genus 1 with 0 punctures"),
    (["random", "1", "2"], "needs --seed"),
    (["sphere", "5", "--lengths", "1", "2"], "9 edges need 9 lengths"),
    (["sphere", "5", "--lengths", "1", "-2", "1", "1", "1", "1", "1", "1", "1"], "must be positive"),
    (["sphere", "5", "--seed", "1", "--numerators", "3..1"], "1 <= low <= high"),
    (["sphere", "5", "--seed", "1", "--denominators", "x"], "--denominators takes a range"),
    (["sphere", "5", "--flips", "3"], "--flips is for 'random'"),
    (["sphere", "5", "-o", "/nonexistent folder/s.json"], "cannot write /nonexistent folder/s.json"),
])  # fmt: skip
def test_surface_bad_input_exits_2(capsys, arguments, message):
    assert main(["surface", *arguments]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hyperfan surface: error: ") and message in err, err

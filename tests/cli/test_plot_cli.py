"""``hyperfan plot``, ``hyperfan draw`` and ``hyperfan interactive`` (driven through standard input)."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import pytest
from optional_packages import require_module

from hyperfan.cli.interactive import Session, run_session
from hyperfan.cli.main import main
from hyperfan.surface import library
from hyperfan.surface.formats import read_surface, write_surface

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def _need(module: str) -> None:
    require_module(module, "pip install 'hyperfan[plot]' or bash scripts/setup")


@pytest.fixture(scope="module")
def fan_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fans")
    files = {}
    for name in ("thrice_punctured_sphere", "tetrahedron", "sphere5"):
        files[name] = folder / f"{name}.json"
        assert main(["fan", str(EXAMPLES / f"{name}.json"), "-o", str(files[name]), "--quiet"]) == 0
    return files


@pytest.mark.parametrize("suffix", [".png", ".svg", ".pdf"])
def test_plot_three_punctures(fan_files, tmp_path, capsys, suffix):
    _need("matplotlib")
    out = tmp_path / f"fan{suffix}"
    assert main(["plot", str(fan_files["thrice_punctured_sphere"]), "-o", str(out), "--triangulations"]) == 0
    assert out.stat().st_size > 1000
    assert "section of 4 maximal cones written" in capsys.readouterr().out


def test_plot_four_punctures(fan_files, tmp_path, capsys):
    _need("matplotlib")
    _need("plotly")
    assert main(["plot", str(fan_files["tetrahedron"]), "-o", str(tmp_path / "p.png"), "--face", "all"]) == 0
    assert "projection of 47 maximal cones" in capsys.readouterr().out
    assert main(["plot", str(fan_files["tetrahedron"]), "-o", str(tmp_path / "v.html"), "--shrink", "0.7"]) == 0
    assert "self-contained" in capsys.readouterr().out
    assert "<script src=" not in (tmp_path / "v.html").read_text()[:10000]
    assert main(["plot", str(fan_files["sphere5"]), "-o", str(tmp_path / "g.png")]) == 0
    assert "dual graph" in capsys.readouterr().out


@pytest.mark.parametrize("points, walls", [
    ("0 0\n2 0\n0 2\n2 2\n1 1\n", 3),  # square and centre: a complete fan of 3 rays (mod lineality), 3 walls
    ("0 0\n1 0\n0 1\n1 1\n", 1),  # square: two triangulations, one wall
    ("0 0\n1 0\n0 1\n", 0),  # triangle: one cone
])
def test_plot_planar_fan(tmp_path, capsys, points, walls):
    """Issue 13: 'hyperfan plot' of a planar fan ended in KeyError: 'weakly_delaunay'.  It draws the
    dual graph; each wall is one bistellar flip, so every mark is 1."""
    _need("matplotlib")
    (tmp_path / "points.txt").write_text(points)
    fan = tmp_path / "fan.json"
    assert main(["planar", str(tmp_path / "points.txt"), "-o", str(fan), "--quiet"]) == 0
    cones = int(json.loads(fan.read_text())["regular_triangulations"])
    capsys.readouterr()
    picture = tmp_path / "fan.png"
    assert main(["plot", str(fan), "-o", str(picture), "--triangulations"]) == 0
    out = capsys.readouterr().out
    assert f"dual graph of {cones} maximal cones written" in out
    assert f"({walls} segments, {walls} facet marks, 0 not 1)" in out
    assert picture.stat().st_size > 1000
    assert main(["plot", str(fan), "-o", str(tmp_path / "fan.html")]) == 2
    assert "planar point set" in capsys.readouterr().err


@pytest.mark.parametrize("arguments,message", [
    (["-o", "fan.gif"], "must end in"),
    (["-o", "fan.html"], "four punctures"),
    (["-o", "fan.png", "--face", "x"], "--face"),
])
def test_plot_bad_input(fan_files, tmp_path, capsys, arguments, message):
    arguments = [a if not a.startswith("fan.") else str(tmp_path / a) for a in arguments]
    assert main(["plot", str(fan_files["thrice_punctured_sphere"])] + arguments) == 2
    assert message in capsys.readouterr().err


def test_plot_needs_a_fan_file(tmp_path, capsys):
    assert main(["plot", str(EXAMPLES / "tetrahedron.json"), "-o", str(tmp_path / "x.png")]) == 2
    assert "not a hyperfan fan file" in capsys.readouterr().err


def test_draw(tmp_path, capsys):
    _need("matplotlib")
    out = tmp_path / "tri.png"
    assert main(["draw", str(EXAMPLES / "hexagonal_torus.json"), "-o", str(out), "--highlight", "3"]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert "6 triangles, 3 glued pairs of sides, 8 horocycles" in capsys.readouterr().out
    assert main(["draw", str(EXAMPLES / "hexagonal_torus.json"), "-o", str(tmp_path / "s.svg"), "--panels", "disk"]) == 0
    assert main(["draw", str(EXAMPLES / "hexagonal_torus.json"), "-o", str(tmp_path / "x.png"), "--highlight", "42"]) == 2
    assert main(["draw", str(EXAMPLES / "hexagonal_torus.json"), "-o", str(tmp_path / "x.png"), "--centre", "9"]) == 2
    assert main(["draw", str(EXAMPLES / "thrice_punctured_sphere.json"), "-o", str(tmp_path / "x.png"), "--centre", "0"]) == 2
    err = capsys.readouterr().err
    assert "no edge 42" in err and "punctures are 0..2" in err and "cannot be the centre" in err


@pytest.mark.parametrize("command", ["plot", "draw", "interactive"])
def test_help(command, capsys):
    with pytest.raises(SystemExit) as exit_:
        main([command, "--help"])
    assert exit_.value.code == 0
    assert "usage: hyperfan " + command in capsys.readouterr().out


# -- interactive ------------------------------------------------------------------------------


def _drive(surface, lines: list[str], fan=None) -> tuple[Session, str]:
    out = io.StringIO()
    session = Session(surface, out, fan)
    assert run_session(session, io.StringIO("".join(line + "\n" for line in lines))) == 0
    return session, out.getvalue()


def test_interactive_shows_the_cone_and_the_flips_per_facet():
    session, text = _drive(library.hexagonal_torus(), ["quit"])
    assert "triangulation: (0,~4,3)(1,~5,4)(2,~6,5)(~0,~7,6)(~1,~8,7)(~2,~3,8)" in text
    assert "cone: a maximal cone" in text
    assert "rays: (0,1,1)  (1,0,1)  (1,1,0)" in text
    assert text.count("(3 flips)") == 3  # thesis 5.2: each facet three flips


def test_interactive_flip_cross_undo_save(tmp_path):
    lines = ["flip 0", "undo", "cross 0", "history", "undo", "cross 0", "save " + str(tmp_path / "now.json"), "quit"]
    session, text = _drive(library.thrice_punctured_sphere(), lines)
    assert "flipped 0" in text and "undone: flip 0" in text
    assert "crossed facet 0 by flipping 1" in text
    assert "1. cross 0 (flips 1)" in text
    saved = read_surface(tmp_path / "now.json")
    assert saved == session.current == library.thrice_punctured_sphere().flip(1)
    assert len(session.steps) == 1


def test_interactive_bad_commands_keep_the_surface(tmp_path):
    start = library.thrice_punctured_sphere()
    # after flipping 0, edge 2 is self-folded and facets 1 and 2 of the cone lie in the orthant's boundary
    lines = ["frobnicate", "flip", "flip 7", "flip x", "flip 0", "flip 2", "cross 1", "cross 5", "cross",
             "undo 5", "delaunay 1 2", "delaunay 0 1 1", "save", "save a.json weird", 'flip "unclosed',
             "picture out.gif", "save " + str(tmp_path / "missing" / "x.json"), "help", "quit"]
    session, text = _drive(start, lines)
    assert session.current == start.flip(0)  # only the one good flip happened
    assert "unknown command 'frobnicate'" in text
    assert "there is no edge 7" in text and "'x' is not an edge label" in text
    assert "edge 2 cannot be flipped" in text  # self-folded after flipping 0
    assert "orthant's boundary" in text and "there is no facet 5" in text
    assert "only 1 step(s) to undo" in text and "one per puncture" in text and "positive weight" in text
    assert "unknown format 'weird'" in text and "cannot read the command" in text
    assert text.count("(nothing was changed)") >= 12
    assert "commands:" in text and "bye" in text


def test_interactive_delaunay_and_fan_names():
    lengths = [1000, 1, 1, 1000] + [1] * 5  # edges of two different facets: the cone is {0} (notebook 5.2)
    session, text = _drive(library.hexagonal_torus(lengths), ["delaunay", "fan", "quit"])
    assert "cone: {0}: empty" in text
    assert "flip algorithm at (1,...,1) perturbed: flipped" in text
    assert "the fan has" in text and "the current cone is " in text
    assert session.cone.cone.is_full_dimensional


def test_interactive_picture(tmp_path):
    _need("matplotlib")
    _, text = _drive(library.hexagonal_torus(), ["picture " + str(tmp_path / "now.png"), "quit"])
    assert "picture written" in text and (tmp_path / "now.png").stat().st_size > 1000


def test_interactive_through_standard_input(tmp_path, fan_files):
    surface = tmp_path / "s.json"
    write_surface(library.thrice_punctured_sphere(), surface)
    commands = "cross 1\nbogus\nundo\nflip ~2\nsave {}\n".format(tmp_path / "after.json")  # ends at end of input
    result = subprocess.run(
        [sys.executable, "-m", "hyperfan", "interactive", str(surface), "--fan", str(fan_files["thrice_punctured_sphere"])],
        input=commands, capture_output=True, text=True, timeout=120, cwd=ROOT,
    )
    assert result.returncode == 0, result.stderr
    assert "> cross 1" in result.stdout and "unknown command 'bogus'" in result.stdout
    assert "cone: a maximal cone, cone C of the fan" in result.stdout  # the pin-cushion's cone, as 'plot' letters it
    assert json.loads((tmp_path / "after.json").read_text())["triangulation"]
    assert read_surface(tmp_path / "after.json") == library.thrice_punctured_sphere().flip(2)

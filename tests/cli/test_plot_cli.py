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
    dual graph; each wall is one bistellar flip, so no edge is marked (issue 17: marks only
    where they carry information)."""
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
    assert f"({walls} segments, 0 facet marks, 0 not 1)" in out
    assert picture.stat().st_size > 1000
    assert main(["plot", str(fan), "-o", str(tmp_path / "fan.html")]) == 2
    assert "planar point set" in capsys.readouterr().err


def test_plot_section_and_graphs(fan_files, tmp_path, capsys):
    _need("matplotlib")
    _need("plotly")
    _need("networkx")
    sphere5 = str(fan_files["sphere5"])
    assert main(["plot", sphere5, "-o", str(tmp_path / "s.html"), "--section"]) == 0
    out = capsys.readouterr().out
    cones = int(out.split("3D view of ")[1].split()[0])
    assert 0 < cones < 286 and "section w4 = 1\\u002f5" in (tmp_path / "s.html").read_text()  # plotly escapes /
    assert main(["plot", sphere5, "-o", str(tmp_path / "s.png"), "--section", "w4=1/3"]) == 0
    assert "projection of" in capsys.readouterr().out
    assert main(["plot", sphere5, "-o", str(tmp_path / "o.png"), "--graph", "orbits"]) == 0
    assert "orbit graph of 286 maximal cones" in capsys.readouterr().out
    assert main(["plot", sphere5, "-o", str(tmp_path / "d.svg"), "--graph", "dual", "--flips", "several"]) == 0
    out = capsys.readouterr().out
    assert "dual graph of 286 maximal cones" in out and "24 facet marks, 24 not 1" in out


def test_plot_planar_pictures(tmp_path, capsys):
    _need("matplotlib")
    (tmp_path / "hexagon.txt").write_text("2 0\n1 2\n-1 2\n-2 0\n-1 -2\n1 -2\n")
    fan = tmp_path / "fan.json"
    assert main(["planar", str(tmp_path / "hexagon.txt"), "-o", str(fan), "--quiet"]) == 0
    capsys.readouterr()
    assert main(["plot", str(fan), "-o", str(tmp_path / "g.png"), "--planar", "gallery"]) == 0
    assert "gallery of 14 regular triangulations" in capsys.readouterr().out
    assert main(["plot", str(fan), "-o", str(tmp_path / "p.pdf"), "--planar", "polytope"]) == 0
    assert "dimension 3 written" in capsys.readouterr().out and (tmp_path / "p.pdf").read_bytes()[:4] == b"%PDF"
    # issue 17: the planar fan's section (heights w4, w5 fixed), drawn like a fan of four punctures
    assert main(["plot", str(fan), "-o", str(tmp_path / "s.png"), "--section"]) == 0
    assert "projection of 14 maximal cones written" in capsys.readouterr().out  # all meet it at the barycentre
    assert main(["plot", str(fan), "-o", str(tmp_path / "s.html"), "--section", "w4=1/3,w5=1/10"]) == 0
    cones = int(capsys.readouterr().out.split("3D view of ")[1].split()[0])
    assert 0 < cones < 14 and "section w4 = 1\\u002f3, w5 = 1\\u002f10" in (tmp_path / "s.html").read_text()
    assert main(["plot", str(fan), "-o", str(tmp_path / "x.png"), "--section", "--planar", "gallery"]) == 2
    assert "two different pictures" in capsys.readouterr().err and not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("arguments,message", [
    (["-o", "fan.png", "--section"], "five or more punctures"),
    (["-o", "fan.png", "--planar", "gallery"], "planar point set"),
    (["-o", "fan.gif"], "must end in"),
    (["-o", "fan.html"], "four punctures"),
    (["-o", "fan.png", "--face", "x"], "--face"),
])
def test_plot_bad_input(fan_files, tmp_path, capsys, arguments, message):
    arguments = [a if not a.startswith("fan.") else str(tmp_path / a) for a in arguments]
    assert main(["plot", str(fan_files["thrice_punctured_sphere"])] + arguments) == 2
    assert message in capsys.readouterr().err


@pytest.mark.parametrize("arguments,message", [
    (["--section", "w4=1"], "sum to less than 1"),
    (["--section", "w4=x"], "exact number"),
    (["--section", "w3=1/5,w4=1/5"], "fix 1 of the 5"),
    (["--section", "w7=1/5"], "coordinates are 0..4"),
    (["--section", "--graph", "dual"], "two different pictures"),
])
def test_plot_bad_section(fan_files, tmp_path, capsys, arguments, message):
    out = tmp_path / "fan.png"
    assert main(["plot", str(fan_files["sphere5"]), "-o", str(out)] + arguments) == 2
    assert message in capsys.readouterr().err and not out.exists()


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


# -- interactive: the snags of issue 13 ---------------------------------------------------------


class FakeTerminal(io.StringIO):
    """Standard input on a terminal, typed ahead; ``interrupt_at`` lines raise Ctrl-C instead."""

    def __init__(self, text: str, interrupt_at: tuple[int, ...] = ()):
        super().__init__(text)
        self.interrupt_at = interrupt_at
        self.lines_read = 0

    def isatty(self) -> bool:
        return True

    def readline(self, *args) -> str:
        self.lines_read += 1
        if self.lines_read in self.interrupt_at:
            raise KeyboardInterrupt
        return super().readline(*args)


def _drive_terminal(surface, lines: list[str], interrupt_at: tuple[int, ...] = ()) -> tuple[Session, str]:
    out = io.StringIO()
    session = Session(surface, out)
    assert run_session(session, FakeTerminal("".join(line + "\n" for line in lines), interrupt_at)) == 0
    return session, out.getvalue()


def test_interactive_draw_is_the_readme_s_name_and_picture_an_alias(tmp_path):
    _need("matplotlib")
    _, text = _drive(library.hexagonal_torus(), [f"draw {tmp_path / 'a.png'}", f"picture {tmp_path / 'b.png'}", "quit"])
    assert text.count("picture written") == 2
    assert (tmp_path / "a.png").stat().st_size > 1000 and (tmp_path / "b.png").stat().st_size > 1000


def test_interactive_help_for_one_command():
    _, text = _drive(library.thrice_punctured_sphere(), ["help cross", "help picture", "help nonsense", "quit"])
    assert "    cross K            cross facet K: the flip algorithm" in text and "the maximal cone on the other side" in text
    assert "    draw FILE" in text  # the alias's help is the command's
    assert "flip E [E ...]" not in text  # one command's help, not all
    assert "no command 'nonsense'; the commands are flip, cross" in text


def test_interactive_leaving_with_unsaved_changes_on_a_terminal_offers_to_save(tmp_path):
    start = library.thrice_punctured_sphere()
    target = tmp_path / "kept.json"
    missing = tmp_path / "no folder" / "x.json"
    session, text = _drive_terminal(start, ["flip 0", "quit", str(missing), str(target)])
    assert "the current surface has unsaved changes (1 step(s)" in text
    assert text.count("save it to (file name; empty: leave without saving): ") == 2  # asked again after a failed save
    assert f"cannot write {missing}" in text and ".tmp" not in text  # the user's file, never the temporary one
    assert f"surface saved: {target}" in text and read_surface(target) == start.flip(0) == session.current
    # Ctrl-D at the question, or an empty answer: leave without saving, without hanging
    for answer in ([], [""]):
        _, text = _drive_terminal(start, ["flip 0", "quit", *answer])
        assert "unsaved changes" in text and "left without saving" in text and "bye" in text
    # saved, or back where it started: nothing to ask
    for lines in (["flip 0", f"save {tmp_path / 'b.json'}", "quit"], ["flip 0", "undo", "quit"]):
        _, text = _drive_terminal(start, lines)
        assert "unsaved" not in text and "bye" in text


def test_interactive_end_of_input_with_unsaved_changes_says_so_and_exits(tmp_path):
    _, text = _drive(library.thrice_punctured_sphere(), ["flip 0"])  # no quit: the input just ends
    assert "unsaved changes" in text and "not saved: no terminal to ask on" in text and text.endswith("'save' keeps a surface)\n")
    surface = tmp_path / "s.json"
    write_surface(library.thrice_punctured_sphere(), surface)
    result = subprocess.run([sys.executable, "-m", "hyperfan", "interactive", str(surface)], input="flip 0\n",
                            capture_output=True, text=True, timeout=60)  # fmt: skip
    assert result.returncode == 0 and "not saved: no terminal to ask on" in result.stdout


def test_interactive_ctrl_c_cancels_the_command_not_the_session(monkeypatch):
    start = library.thrice_punctured_sphere()

    def interrupted_fan(self, arguments):
        raise KeyboardInterrupt  # as if Ctrl-C came while the fan was computed

    monkeypatch.setattr(Session, "cmd_fan", interrupted_fan)
    session, text = _drive_terminal(start, ["flip 0", "fan", "show", "the line typed when Ctrl-C came", "undo", "quit"],
                                    interrupt_at=(4,))  # fmt: skip
    assert "interrupted: the command was cancelled and nothing was changed" in text
    assert "(line dropped; 'quit' leaves)" in text
    assert "undone: flip 0" in text and session.current == start and not session.steps  # the session went on
    assert "bye" in text


def test_interactive_line_editing_and_history_on_a_real_terminal(tmp_path):
    """Under a pty the session reads with readline: the up arrow recalls the last line."""
    require_module("readline")
    import os
    import pty

    surface = tmp_path / "s.json"
    write_surface(library.thrice_punctured_sphere(), surface)
    saved = tmp_path / "after.json"
    history = tmp_path / "state" / "history"
    typed = [b"flip 0\r", b"undo\r", b"\x1b[A\x1b[A\r", "save {}\r".format(saved).encode(), b"quit\r"]
    text = _session_on_a_pty(surface, typed, history)
    assert "^[[A" not in text  # the arrow key was understood, not printed
    assert read_surface(saved) == library.thrice_punctured_sphere().flip(0), text  # 'flip 0' recalled twice back
    lines = history.read_text().splitlines()
    assert lines == ["flip 0", "undo", "flip 0", f"save {saved}", "quit"]
    # the next session recalls the last one's lines: up three times is 'flip 0'
    again = tmp_path / "again.json"
    text = _session_on_a_pty(surface, [b"\x1b[A\x1b[A\x1b[A\r", "save {}\r".format(again).encode(), b"quit\r"], history)
    assert read_surface(again) == library.thrice_punctured_sphere().flip(0), text


def _session_on_a_pty(surface: Path, typed: list[bytes], history: Path) -> str:
    """What ``hyperfan interactive SURFACE`` shows on a pty for the keys ``typed`` (one item
    per prompt), with its line history kept in ``history``."""
    import os
    import pty

    pid, fd = pty.fork()
    if pid == 0:  # the child: the session on the pty
        os.execve(sys.executable, [sys.executable, "-m", "hyperfan", "interactive", str(surface)],
                  {**os.environ, "HYPERFAN_HISTORY": str(history)})
    output = b""
    try:
        for keys in typed:
            output += _read_until(fd, b"hyperfan> ")
            os.write(fd, keys)
        output += _read_until(fd, b"bye")
    finally:
        _, status = os.waitpid(pid, 0)
        os.close(fd)
    text = output.decode(errors="replace")
    assert os.waitstatus_to_exitcode(status) == 0, text
    return text


def test_interactive_history_file_follows_the_environment(monkeypatch, tmp_path):
    from hyperfan.cli.interactive import history_file

    monkeypatch.delenv("HYPERFAN_HISTORY", raising=False)
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    assert history_file() == tmp_path / "hyperfan" / "history"
    monkeypatch.setenv("HYPERFAN_HISTORY", "")
    assert history_file() is None
    monkeypatch.setenv("HYPERFAN_HISTORY", str(tmp_path / "h"))
    assert history_file() == tmp_path / "h"


def test_interactive_fan_reports_progress_through_the_command_line_s_phases():
    """Issue 13's leftover: 'fan' in a session runs as a phase of the command line, so a
    terminal shows its progress as for 'hyperfan fan' (the phase is timed even off a terminal)."""
    from hyperfan.cli.progress import Phases

    out = io.StringIO()
    phases = Phases(io.StringIO(), enabled=False, tick=None)
    session = Session(library.tetrahedron(), out, phases=phases)
    session.execute("fan")
    assert "the fan has 47 maximal cones" in out.getvalue()
    assert "traversal" in phases.times


def _read_until(fd: int, marker: bytes, timeout: float = 60.0) -> bytes:
    import os
    import select
    import time

    data = b""
    deadline = time.monotonic() + timeout
    while marker not in data:
        ready, _, _ = select.select([fd], [], [], max(0.0, deadline - time.monotonic()))
        if not ready:
            raise AssertionError(f"no {marker!r} from the session; it printed {data!r}")
        try:
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        data += chunk
    return data

"""Importing hyperfan and calling it leave the host process as it was (issue 14): Python's
digit limit on integer conversions and the cyclic garbage collector are the caller's; long
integers still work everywhere hyperfan reads or writes them, with the limit on."""

from __future__ import annotations

import gc
import subprocess
import sys
import textwrap
from fractions import Fraction

import pytest

from hyperfan.numbers import format_integer, format_rational, parse_integer, parse_rational, to_fraction
from hyperfan.numbers.text import json_dumps, json_loads
from hyperfan.planar.fan import secondary_fan as planar_secondary_fan
from hyperfan.planar.points import PointConfiguration
from hyperfan.polyhedra.cone import Cone
from hyperfan.polyhedra.fan import Fan
from hyperfan.io import parse_fan, read_fan, to_text, write_fan
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface.formats import dumps, read_surface, write_surface
from hyperfan.surface.library import tetrahedron, thrice_punctured_sphere

HUGE = 7**6000  # 5071 digits: beyond Python's default limit of 4300


@pytest.fixture
def digit_limit():
    """Python's default guard, on for the test whatever the session has."""
    before = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(4300)
    yield
    sys.set_int_max_str_digits(before)


def test_importing_and_computing_leave_the_digit_limit_and_the_collector_alone():
    script = textwrap.dedent(
        """
        import gc, sys
        sys.set_int_max_str_digits(5000)
        before = (sys.get_int_max_str_digits(), gc.isenabled())
        import hyperfan
        from hyperfan.planar.fan import secondary_fan as planar
        from hyperfan.planar.points import PointConfiguration
        from hyperfan.surface.library import tetrahedron
        after_import = (sys.get_int_max_str_digits(), gc.isenabled())
        fan = hyperfan.secondary_fan(tetrahedron())
        assert fan.f_vector == (42, 132, 138, 47), fan.f_vector
        assert planar(PointConfiguration([(0, 0), (2, 0), (0, 2), (2, 2), (1, 1)])).num_regular == 3
        print(before, after_import, (sys.get_int_max_str_digits(), gc.isenabled()))
        """
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert done.stdout.split(")")[:3] == ["(5000, True", " (5000, True", " (5000, True"], done.stdout


def test_the_collector_stays_on_during_library_traversals():
    assert gc.isenabled()
    seen = []

    def progress(done, known):
        seen.append(gc.isenabled())

    secondary_fan(tetrahedron(), progress=progress)
    planar_secondary_fan(PointConfiguration([(0, 0), (3, 0), (0, 3), (3, 3), (1, 1), (2, 1)]), progress=progress)
    assert seen and all(seen) and gc.isenabled()


def test_the_command_line_pauses_the_collector_only_while_it_runs_and_keeps_the_digit_limit(digit_limit, monkeypatch):
    """Issue 16: the big-integer guard stays on while a command runs (the CLI no longer lifts it)."""
    from hyperfan.cli import fan_command
    from hyperfan.cli.main import main

    seen = []
    original = fan_command.secondary_fan

    def watched(*args, **kwargs):
        seen.append((sys.get_int_max_str_digits(), gc.isenabled()))
        return original(*args, **kwargs)

    monkeypatch.setattr(fan_command, "secondary_fan", watched)
    assert main(["fan", "examples/thrice_punctured_sphere.json", "--quiet"]) == 0
    assert seen == [(4300, False)]
    assert gc.isenabled() and sys.get_int_max_str_digits() == 4300


def test_fans_of_more_than_4300_digits_through_the_command_line_with_the_limit_on(tmp_path, digit_limit, capsys):
    """Issue 16: with Python's guard on, the CLI reads, computes, writes and re-reads fans whose
    rays have more than 4300 digits: planar points with a 5071-digit coordinate in every fan format, verify and polytopal on the file; a surface with
    5071-digit lengths, plainly and through a checkpointed, streamed reverse search."""
    from hyperfan.cli.main import main

    points = tmp_path / "points.txt"
    points.write_text("".join(f"{format_integer(x)} {format_integer(y)}\n" for x, y in [(0, 0), (HUGE, 0), (0, 1), (1, 1)]))
    for fmt, name in (("hyperfan", "fan.json"), ("polymake", "fan.poly"), ("gfan", "fan.gfan")):
        assert main(["planar", str(points), "-o", str(tmp_path / name), "--format", fmt, "--quiet"]) == 0, capsys.readouterr().err
        fan = read_fan(tmp_path / name)
        assert max(abs(x) for r in fan.rays for x in r) > 10**4300, fmt
        assert main(["verify", str(tmp_path / name)]) == 0, fmt
    assert main(["verify", str(tmp_path / "fan.json"), "--json"]) == 0
    assert main(["polytopal", str(tmp_path / "fan.json"), "--certificate", str(tmp_path / "cert.json"), "--quiet"]) == 0
    assert format_integer(HUGE) in (tmp_path / "cert.json").read_text()
    assert main(["polytopal", str(tmp_path / "fan.json"), "--check", str(tmp_path / "cert.json"), "--quiet"]) == 0
    assert "Traceback" not in capsys.readouterr().err
    surface = tmp_path / "surface.json"
    write_surface(thrice_punctured_sphere([HUGE, 1, HUGE + 2], backend="fraction"), surface)
    assert main(["fan", str(surface), "-o", str(tmp_path / "s.json"), "--quiet"]) == 0
    assert main(["fan", str(surface), "--checkpoint", str(tmp_path / "ck"), "-o", str(tmp_path / "s.jsonl"), "--quiet"]) == 0
    assert main(["fan", str(surface), "--checkpoint", str(tmp_path / "ck"), "--resume", "--quiet"]) == 0
    assert read_fan(tmp_path / "s.jsonl").fan_cones == read_fan(tmp_path / "s.json").fan_cones
    assert format_integer(HUGE) in (tmp_path / "ck").read_text()  # the surface inside the checkpoint, in full
    assert sys.get_int_max_str_digits() == 4300


def test_long_integers_as_text_with_the_limit_on(digit_limit):
    with pytest.raises(ValueError):
        str(HUGE)  # the guard is really on
    text = format_integer(-HUGE)
    assert len(text) == 5072 and parse_integer(text) == -HUGE and parse_integer(f" +{text[1:]}\n") == HUGE
    with pytest.raises(ValueError):
        parse_integer(text + "x")
    for value in (Fraction(HUGE, HUGE + 2), Fraction(-HUGE), Fraction(HUGE, 7**5000 * 2)):
        assert parse_rational(format_rational(value), "fraction") == value
        assert to_fraction(parse_rational(format_rational(value))) == value  # through FLINT as well
    assert parse_rational(format_integer(HUGE) + ".25", "fraction") == Fraction(4 * HUGE + 1, 4)
    data = {"rays": [[HUGE, -1], [1, -HUGE]], "name": "x", "small": [1, 2]}
    assert json_loads(json_dumps(data, separators=(",", ":"))) == data
    assert json_loads(json_dumps(data).encode()) == data


def test_long_integers_cross_pycddlib_and_the_fan_files_with_the_limit_on(tmp_path, digit_limit):
    cone = Cone.from_rays([(HUGE, 1), (1, HUGE)])  # through cdd.gmp, which talks in decimal strings
    assert cone.rays == ((1, HUGE), (HUGE, 1))
    assert cone.facets == ((-1, HUGE), (HUGE, -1))
    assert sys.get_int_max_str_digits() == 4300  # restored after the call that needed it lifted
    digits = format_integer(HUGE)  # the repr does not fail (Python's parser itself would refuse to read it back)
    assert repr(cone) == f"Cone.from_rays([[1, {digits}], [{digits}, 1]], ambient_dim=2)"
    fan = Fan([(1, 0), (HUGE, 1), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 3], [3, 0]])
    for fmt in ("hyperfan", "polymake", "gfan"):
        path = tmp_path / f"fan.{fmt}"
        write_fan(fan, path, format=fmt)
        assert read_fan(path) == fan, fmt
    assert parse_fan(path.read_text()).rays == fan.rays


def test_long_numbers_in_surface_and_planar_files_with_the_limit_on(tmp_path, digit_limit):
    length = Fraction(HUGE, 3)
    t = thrice_punctured_sphere([length, 1, 1], backend="fraction")
    write_surface(t, tmp_path / "s.json")
    assert read_surface(tmp_path / "s.json", backend="fraction").lengths == t.lengths
    assert format_rational(length) in dumps(t)
    config = PointConfiguration([(0, 0), (HUGE, 0), (0, 1), (1, 1)])
    fan = planar_secondary_fan(config)
    back = parse_fan(to_text(fan, "gfan"))
    assert back == fan and back.rays == fan.rays and max(abs(x) for r in back.rays for x in r) > 10**4300
    polymake = parse_fan(to_text(fan, "polymake"))
    assert polymake == fan and polymake.rays == fan.rays
    assert parse_fan(to_text(fan, "hyperfan")).fan_cones == fan.fan_cones

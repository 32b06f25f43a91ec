"""hyperfan against the real peers (TOPCOM, gfan, polymake) on random small configurations.

The peers get the input they want: TOPCOM homogenised points ``[x, y, 1]``
(``topcom-points2triangs --regular``), gfan a coordinate 1 prepended (``gfan
_secondaryfan``), polymake a ``PointConfiguration`` with a leading 1 (one polymake process
for all configurations, as it takes seconds to start).  Under CI a missing peer fails.
"""

from __future__ import annotations

import random
from fractions import Fraction
import subprocess

import pytest

from hyperfan.planar.fan import secondary_fan
from hyperfan.io import parse_fan
from hyperfan.planar.formats import read_topcom_triangulations
from hyperfan.polyhedra.fan import Fan
from hyperfan.planar.points import PointConfiguration

pytestmark = pytest.mark.peer


def random_configurations(count=5, seed=2024):
    rng = random.Random(seed)
    result = []
    while len(result) < count:
        n = rng.randint(5, 7)
        points = set()
        while len(points) < n:
            points.add((rng.randint(0, 5), rng.randint(0, 5)))
        try:
            result.append(PointConfiguration(sorted(points)))
        except ValueError:
            continue  # all on a line
    return result


CONFIGURATIONS = random_configurations()
MOTHER = PointConfiguration([(0, 0), (4, 0), (0, 4), (1, 1), (2, 1), (1, 2)])


def run(command, text, timeout=120):
    return subprocess.run(command, input=text, capture_output=True, text=True, timeout=timeout, check=True).stdout


def topcom_input(config):
    return "[" + ",".join(f"[{x},{y},1]" for x, y in config.coordinates) + "]\n"


def test_topcom_regular_triangulations(topcom):
    for config in [*CONFIGURATIONS, MOTHER]:
        fan = secondary_fan(config)
        theirs = read_topcom_triangulations(run([topcom, "--regular"], topcom_input(config)))
        assert len(theirs) == len(set(theirs)) and set(theirs) == {c.triangulation.triangles for c in fan.fan_cones}


def test_topcom_counts_the_mother_of_all_examples(topcom):
    count = run([topcom.replace("points2triangs", "points2ntriangs")], topcom_input(MOTHER)).split()[-1]
    regular = run([topcom.replace("points2triangs", "points2ntriangs"), "--regular"], topcom_input(MOTHER)).split()[-1]
    assert (int(count), int(regular)) == (18, 16) == (18, secondary_fan(MOTHER).num_regular)


def test_gfan_secondary_fan(gfan):
    for config in [*CONFIGURATIONS, MOTHER]:
        fan = secondary_fan(config)
        text = run([gfan, "_secondaryfan"], "{" + ",".join(f"(1,{x},{y})" for x, y in config.coordinates) + "}\n")
        theirs = parse_fan(text)
        assert theirs.rays == fan.rays and theirs == fan


def test_gfan_cannot_read_huge_coordinates_hyperfan_can(gfan):
    big = 10**12
    config = PointConfiguration([(0, 0), (big, 1), (2 * big, 4), (3 * big, 9), (4 * big, 17), (big + 7, 3)])
    result = subprocess.run(
        [gfan, "_secondaryfan"],
        input="{" + ",".join(f"(1,{x},{y})" for x, y in config.coordinates) + "}\n",
        capture_output=True, text=True, timeout=60,
    )
    fan = secondary_fan(config)
    assert fan.num_regular > 0
    if result.returncode == 0:  # a future gfan that copes must agree
        assert parse_fan(result.stdout) == fan


def test_polymake_secondary_fan_and_our_polymake_files(polymake, tmp_path):
    configs = [*CONFIGURATIONS, MOTHER]
    files = []
    lines = ['use application "fan";']
    for k, config in enumerate(configs):
        points = ",".join(f"[1,{x},{y}]" for x, y in config.coordinates)
        lines.append(f"my $f{k} = secondary_fan(new polytope::PointConfiguration(POINTS=>[{points}]));")
        lines.append(f'print "BEGIN {k}\\n", $f{k}->RAYS, "CONES\\n", $f{k}->MAXIMAL_CONES, "END\\n";')
        path = tmp_path / f"ours{k}.json"
        secondary_fan(config).write(path, format="polymake")
        files.append(path)
        lines.append(f'my $g{k} = load_data("{path}"); print "LOADED {k} ", $g{k}->N_MAXIMAL_CONES, " ", $g{k}->F_VECTOR, "\\n";')
    script = tmp_path / "check.pl"
    script.write_text("\n".join(lines) + "\n")
    output = subprocess.run([polymake, "--script", str(script)], capture_output=True, text=True, timeout=170, check=True).stdout
    for k, config in enumerate(configs):
        fan = secondary_fan(config)
        block = output.split(f"BEGIN {k}\n")[1].split("END\n")[0]
        ray_text, cone_text = block.split("CONES\n")
        rays = [tuple(Fraction(x) for x in line.split()) for line in ray_text.splitlines() if line.strip()]
        cones = [tuple(int(x) for x in line.strip("{} ").split()) for line in cone_text.splitlines() if line.strip()]
        assert Fan(rays, cones, fan.lineality) == fan
        loaded = output.split(f"LOADED {k} ")[1].splitlines()[0].split()
        assert [int(x) for x in loaded] == [len(fan.maximal_cones), *fan.f_vector]

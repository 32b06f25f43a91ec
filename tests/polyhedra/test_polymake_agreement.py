"""Agreement with polymake: it loads our files, we load its; check_fan verdicts, REGULAR on
complete fans, PSEUDO_REGULAR on orthant fans, f-vectors.  One polymake process for all."""

from __future__ import annotations

import subprocess
from fractions import Fraction

import pytest

from hyperfan.polyhedra.examples import mother_of_all_examples as mother
from hyperfan.polyhedra.fan import Fan
from hyperfan.io import read_fan, write_fan
from hyperfan.polyhedra.polytopal import polytopality
from hyperfan.polyhedra.verify import verify

pytestmark = [pytest.mark.peer, pytest.mark.slow]




SQUARE = [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1)]
COMPLETE = {"p2": Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]]), "mother0": mother(0), "mother_half": mother(Fraction(1, 2))}
BROKEN = {
    "overlap": Fan(SQUARE, [[0, 1], [1, 2], [2, 3], [3, 0], [4, 2]]),
    "improper": Fan([(1, 0, 0), (0, 1, 0), (0, 0, 1), (2, -1, 0), (1, 1, 0), (0, 0, -1)], [[0, 1, 2], [3, 4, 5]]),
    "gap": Fan(SQUARE, [[0, 1], [1, 2], [2, 3]]),
}


def test_polymake_agrees(polymake, tmp_path, surface_fans):
    # polymake's PSEUDO_REGULAR took 52 s and check_fan 18 s on a 47-cone fan, and this one
    # process ran past 10 minutes with every random fan of up to 12 cones: the two smallest only
    small = sorted((fan for fan in surface_fans if len(fan) <= 6), key=len)[:2]
    assert small, "the random surface fans include some with at most 6 cones"
    orthant = {f"surface{i}": fan for i, fan in enumerate(small)}
    orthant["pin_cushion"] = Fan([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1)], [[3, 4, 5], [0, 3, 4], [1, 3, 5], [2, 4, 5]])
    every = {**COMPLETE, **BROKEN, **orthant}
    for name, fan in every.items():
        write_fan(fan, tmp_path / f"{name}.poly", "polymake")
    lines = ["use application 'fan';", "my $f;"]
    for name in every:
        lines.append(f'$f = load("{tmp_path}/{name}.poly");')
        lines.append(f'print "{name} check_fan ", (eval {{ check_fan($f->RAYS, $f->MAXIMAL_CONES); 1 }} ? 1 : 0), "\\n";')
        if name not in BROKEN:
            lines.append(f'print "{name} F_VECTOR ", $f->F_VECTOR, "\\n";')
        if name in COMPLETE:
            lines.append(f'print "{name} REGULAR ", ($f->REGULAR ? 1 : 0), "\\n";')
        if name in orthant:
            lines.append(f'print "{name} PSEUDO_REGULAR ", ($f->PSEUDO_REGULAR ? 1 : 0), "\\n";')
    lines.append('my $own = new PolyhedralFan(INPUT_RAYS=>[[1,0,0],[0,1,0],[-1,-1,0]], INPUT_CONES=>[[0,1],[1,2],[2,0]], INPUT_LINEALITY=>[[0,0,2]]);')
    lines.append('$own->F_VECTOR;')
    lines.append(f'save($own, "{tmp_path}/own.poly");')
    script = tmp_path / "agree.pl"
    script.write_text("\n".join(lines) + "\n")
    out = subprocess.run([polymake, "--script", str(script)], capture_output=True, text=True, timeout=600).stdout
    answers = {}
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[0] in every:
            answers[(parts[0], parts[1])] = parts[2].strip()
    for name, fan in every.items():
        assert answers[(name, "check_fan")] == str(int(verify(fan, None).is_valid)), name
        if name not in BROKEN:
            assert answers[(name, "F_VECTOR")] == " ".join(map(str, fan.f_vector)), name
        if name in COMPLETE:
            assert verify(fan, "complete").is_valid
            assert answers[(name, "REGULAR")] == str(int(polytopality(fan).polytopal)), name
        if name in orthant:
            assert verify(fan, "orthant").is_valid
            assert answers[(name, "PSEUDO_REGULAR")] == str(int(polytopality(fan).polytopal)), name
    own = read_fan(tmp_path / "own.poly")
    assert own.source_format == "polymake" and own.support is None
    assert own == Fan([(1, 0, 0), (0, 1, 0), (-1, -1, 0)], [[0, 1], [1, 2], [2, 0]], lineality=[(0, 0, 1)])

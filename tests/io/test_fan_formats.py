"""Fan files: ours, polymake's and gfan's, read and written, round trips through real peers."""

from __future__ import annotations

import json
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

from hyperfan.errors import FormatError
from hyperfan.polyhedra.cone import Cone
from hyperfan.polyhedra.fan import Fan
from hyperfan.io import parse_fan, read_fan, to_text, write_fan

PEERS = Path(__file__).resolve().parents[1] / "data" / "planar"
P2 = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])
WITH_LINEALITY = Fan([(1, 0, 0), (0, 1, 0), (-1, -1, 0)], [[0, 1], [1, 2], [2, 0]], lineality=[(0, 0, 1)])


@pytest.mark.parametrize("fan", [P2, WITH_LINEALITY], ids=["P2", "lineality"])
@pytest.mark.parametrize("fmt", ["gfan", "polymake", "hyperfan"])
def test_round_trips(fan, fmt):
    back = parse_fan(to_text(fan, fmt))
    assert back == fan and back.rays == fan.rays and back.source_format == fmt


def test_our_fan_file_with_support_and_extra_keys(tetrahedron_fan_file):
    fan = read_fan(tetrahedron_fan_file)
    assert fan.source_format == "hyperfan" and fan.support == "orthant"
    assert len(fan) == 47 and fan.f_vector == (42, 132, 138, 47)
    data = json.loads(to_text(P2, "hyperfan", support=Cone.from_inequalities([(1, 0), (0, 1)])))
    assert data["support"] == {"inequalities": [[0, 1], [1, 0]], "equations": []}
    assert parse_fan(json.dumps(data)).support == Cone.orthant(2)


def test_rational_rays_and_sparse_polymake_matrices():
    text = json.dumps({
        "_type": "fan::PolyhedralFan<Rational>",
        "RAYS": [["1/2", "0", "0"], ["0", "3", "0"], ["-1", "-1", "0"]],
        "MAXIMAL_CONES": [[0, 1], [1, 2], [0, 2], {"cols": 3}],
        "LINEALITY_SPACE": [{"2": "2"}, {"cols": 3}],
    })
    assert parse_fan(text) == WITH_LINEALITY


def test_peer_files_agree():
    for name in ("ngon6", "pent1", "grid3x3"):
        gfan = read_fan(PEERS / f"{name}.gfan.txt")
        polymake = read_fan(PEERS / f"{name}.polymake.poly")
        assert (gfan.source_format, polymake.source_format) == ("gfan", "polymake")
        assert gfan == polymake


@pytest.mark.parametrize(
    "text, message",
    [
        ("{", "malformed JSON"),
        ('{"format": "hyperfan-fan/1", "rays": []}', "no \"ambient_dim\""),
        ('{"format": "hyperfan-fan/1", "ambient_dim": 2, "rays": [[1, 0]], "maximal_cones": [[3]]}', "refers to ray 3"),
        ('{"format": "hyperfan-fan/1", "ambient_dim": 2, "rays": [[1.5, 0]], "maximal_cones": [[0]]}', "float"),
        ('{"_type": "polytope::Polytope<Rational>"}', "not a fan::PolyhedralFan"),
        ('{"a": 1}', "neither"),
        ("hello", "not a fan file"),
        ("RAYS\n1 0\n\nMAXIMAL_CONES\n{0 x}\n", "cannot read the cone"),
    ],
)
def test_unreadable_input(text, message):
    with pytest.raises(FormatError, match=message):
        parse_fan(text)


def test_gfan_reads_ours_and_we_read_gfan(gfan, tmp_path):
    points = "{(1,0,0),(1,1,0),(1,0,1),(1,1,1),(1,2,1),(1,0,2)}"
    produced = subprocess.run([gfan, "_secondaryfan"], input=points, capture_output=True, text=True, check=True).stdout
    fan = parse_fan(produced)
    assert fan.verify("complete").is_valid and fan.lineality_dim == 3
    ours = tmp_path / "ours.gfan"
    write_fan(fan, ours, "gfan")
    refined = subprocess.run([gfan, "_fancommonrefinement", "-i1", str(ours), "-i2", str(ours)], capture_output=True, text=True, check=True).stdout
    assert parse_fan(refined) == fan
    mother = Fan([(4, 0, 0), (0, 4, 0), (0, 0, 4), (2, 1, 1), (1, 2, 1), (1, 1, 2), (-1, -1, -1)],
                 [(0, 1, 4), (0, 3, 4), (1, 2, 5), (1, 4, 5), (0, 2, 3), (2, 3, 5), (3, 4, 5), (6, 0, 1), (6, 1, 2), (6, 2, 0)])
    write_fan(mother, ours, "gfan")
    again = subprocess.run([gfan, "_fancommonrefinement", "-i1", str(ours), "-i2", str(ours)], capture_output=True, text=True, check=True).stdout
    assert parse_fan(again) == mother

"""Planar secondary fans are decided without an LP: the GKZ vectors are the heights, checked
by the same exact checker as every certificate (issue 15)."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest

from hyperfan.errors import CertificateError
from hyperfan.planar.fan import secondary_fan
from hyperfan.planar.points import PointConfiguration
from hyperfan.polyhedra.polytopal import check_certificate, polytopality
from optional_packages import require_module

CONFIGURATIONS = {
    "hexagon": [(2, 0), (1, 2), (-1, 2), (-2, 0), (-1, -2), (1, -2)],
    "grid 3x2": [(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (2, 1)],
    "pentagon with a point inside": [(0, 0), (4, 0), (5, 3), (2, 5), (-1, 3), (2, 2)],
}


@pytest.mark.parametrize("name", sorted(CONFIGURATIONS))
def test_the_gkz_certificate_passes_the_checker_and_a_tampered_one_fails(name):
    fan = secondary_fan(PointConfiguration(CONFIGURATIONS[name]))
    result = polytopality(fan)
    assert result.polytopal and result.method == "GKZ vectors, checked"
    assert [tuple(v) for v in result.heights] == [tuple(v) for v in fan.gkz_heights()]
    data = json.loads(json.dumps(result.certificate_data()))
    assert check_certificate(fan, data).startswith("polytopal")
    for k in (0, len(fan) - 1):
        swapped = copy.deepcopy(data)  # the vertex of another triangulation: concave the wrong way somewhere
        swapped["heights"][k] = data["heights"][(k + 1) % len(fan)]
        with pytest.raises(CertificateError, match="not (strictly concave|continuous)"):
            check_certificate(fan, swapped)
    moved = copy.deepcopy(data)
    moved["heights"][0][0] = str(Fraction(moved["heights"][0][0]) + 1)
    with pytest.raises(CertificateError):
        check_certificate(fan, moved)


def test_the_gkz_route_agrees_with_the_lp():
    require_module("highspy", "pip install 'hyperfan[lp]'")
    fan = secondary_fan(PointConfiguration(CONFIGURATIONS["hexagon"]))
    for method in ("exact", "float"):
        other = polytopality(fan, method=method)
        assert other.polytopal and other.method != "GKZ vectors, checked"
        assert check_certificate(fan, other.certificate_data()).startswith("polytopal")

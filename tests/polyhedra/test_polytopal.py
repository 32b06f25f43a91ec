"""Polytopality with certificates: the mother of all examples, surface fans, planar fans."""

from __future__ import annotations

import copy
import json
from fractions import Fraction
from pathlib import Path

import pytest

from hyperfan.errors import CertificateError
from hyperfan.polyhedra.examples import mother_of_all_examples as mother
from hyperfan.polyhedra.fan import Fan
from hyperfan.io import read_fan
from hyperfan.polyhedra.polytopal import check_certificate, polytopality

PEERS = Path(__file__).resolve().parents[1] / "data" / "planar"




def roundtrip(data):
    return json.loads(json.dumps(data))


def test_mother_of_all_examples_is_not_polytopal_at_epsilon_zero():
    fan = mother(0)
    assert fan.verify("complete").is_valid
    result = polytopality(fan)
    assert not result.polytopal and result.reason == "not polytopal"
    data = roundtrip(result.certificate_data())
    assert data["polytopal"] is False and data["walls"]
    assert check_certificate(fan, data) == "not polytopal: Farkas certificate checked"


def test_mother_of_all_examples_is_polytopal_at_epsilon_one_half():
    fan = mother(Fraction(1, 2))
    result = polytopality(fan)
    assert result.polytopal
    data = roundtrip(result.certificate_data())
    assert len(data["heights"]) == 10 and data["polyhedron"]["recession_rays"] == []
    assert check_certificate(fan, data, exhaustive=True).startswith("polytopal")


def test_certificates_do_not_transfer_between_epsilons():
    good = roundtrip(polytopality(mother(Fraction(1, 2))).certificate_data())
    with pytest.raises(CertificateError, match="another fan"):
        check_certificate(mother(0), good)


def test_tampered_certificates_are_rejected():
    fan = mother(Fraction(1, 2))
    data = roundtrip(polytopality(fan).certificate_data())
    bent = copy.deepcopy(data)
    bent["heights"][0] = [str(Fraction(x) + 1) for x in bent["heights"][0]]
    with pytest.raises(CertificateError):
        check_certificate(fan, bent)
    flat = copy.deepcopy(data)
    flat["heights"] = [["0", "0", "0"]] * len(flat["heights"])
    with pytest.raises(CertificateError, match="not strictly concave"):
        check_certificate(fan, flat)
    farkas = roundtrip(polytopality(mother(0)).certificate_data())
    wrong = copy.deepcopy(farkas)
    wrong["walls"][0]["multiplier"] = str(Fraction(wrong["walls"][0]["multiplier"]) * 2)
    with pytest.raises(CertificateError, match="does not vanish"):
        check_certificate(mother(0), wrong)
    negative = copy.deepcopy(farkas)
    negative["walls"][0]["multiplier"] = "-1"
    with pytest.raises(CertificateError):
        check_certificate(mother(0), negative)
    claim = copy.deepcopy(farkas)
    claim["polytopal"] = True
    with pytest.raises(CertificateError):
        check_certificate(mother(0), claim)


def test_non_convex_support_is_reported_as_such():
    fan = Fan([(1, 0), (0, 1), (-1, 0), (0, -1)], [[0, 1], [1, 2], [2, 3]])
    result = polytopality(fan)
    assert result.reason == "non-convex support" and not result.polytopal
    assert {v.kind for v in result.report.violations} == {"gap"}
    assert check_certificate(fan, roundtrip(result.certificate_data())).startswith("non-convex support")


def test_not_a_fan_is_reported():
    fan = Fan([(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1)], [[0, 1], [1, 2], [2, 3], [3, 0], [4, 2]])
    assert polytopality(fan).reason == "not a fan"


def test_simple_fans():
    # the normal fan of a triangle, of the square, of an orthant polyhedron
    assert polytopality(Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])).polytopal
    assert polytopality(Fan([(1, 0), (0, 1), (-1, 0), (0, -1)], [[0, 1], [1, 2], [2, 3], [3, 0]])).polytopal
    orthant = Fan([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)], [[0, 1, 3], [1, 2, 3], [2, 0, 3]])
    result = polytopality(orthant)
    assert result.polytopal and len(result.certificate_data()["polyhedron"]["recession_rays"]) == 3
    assert check_certificate(orthant, roundtrip(result.certificate_data()), exhaustive=True).startswith("polytopal")


def test_every_random_surface_fan_is_polytopal_with_a_checked_certificate(surface_fans):
    for fan in surface_fans:
        result = polytopality(fan)
        assert result.polytopal, "Joswig-Loewe-Springborn: secondary fans of surfaces are polytopal"
        data = roundtrip(result.certificate_data())
        assert check_certificate(fan, data, exhaustive=len(fan) <= 60).startswith("polytopal")


@pytest.mark.parametrize("name", ["ngon6", "pent1", "rand7_s7"])
def test_planar_secondary_fans_are_polytopal(name):
    fan = read_fan(PEERS / f"{name}.gfan.txt")
    result = polytopality(fan)
    assert result.polytopal
    assert check_certificate(fan, roundtrip(result.certificate_data()), exhaustive=True).startswith("polytopal")


@pytest.mark.slow
def test_the_1494_cone_fan_is_polytopal(sphere6_fan_file):
    fan = read_fan(sphere6_fan_file)
    result = polytopality(fan)
    assert result.polytopal
    assert check_certificate(fan, roundtrip(result.certificate_data())).startswith("polytopal")

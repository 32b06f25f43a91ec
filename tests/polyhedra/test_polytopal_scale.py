"""Polytopality by the floating-point proposer, made exact and checked: products of fans,
random surface fans (Hypothesis), tampered certificates, the size guard of the exact LP."""

from __future__ import annotations

import copy
import json
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from strategies import surfaces

from hyperfan import limits
from hyperfan.errors import CertificateError
from hyperfan.polyhedra import polytopal
from hyperfan.polyhedra.examples import mother_of_all_examples as mother
from hyperfan.polyhedra.fan import Fan
from hyperfan.polyhedra.polytopal import WorkTooLargeError, check_certificate, polytopality
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from optional_packages import require_module


@pytest.fixture(autouse=True)
def _highspy():
    require_module("highspy", "pip install 'hyperfan[lp]'")


def roundtrip(data):
    return json.loads(json.dumps(data))


def test_product_fans_have_the_product_structure():
    square = Fan([(1, 0), (0, 1), (-1, 0), (0, -1)], [[0, 1], [1, 2], [2, 3], [3, 0]])
    line = Fan([(1,), (-1,)], [[0], [1]])
    product = square.product(line)
    assert product.ambient_dim == 3 and len(product) == 8 and len(product.rays) == 6
    assert product.verify("complete").is_valid
    assert product.f_vector == (6, 12, 8)  # the octahedron's normal fan: the cube's face numbers


def test_mother_of_all_examples_times_a_surface_fan_is_refused_with_a_checked_farkas_certificate():
    surface = secondary_fan(library.sphere(5))
    fan = mother(0).product(surface)
    assert len(fan) == 10 * len(surface) > 2000
    result = polytopality(fan)
    assert result.reason == "not polytopal" and result.method.startswith("floating-point")
    data = roundtrip(result.certificate_data())
    assert check_certificate(fan, data) == "not polytopal: Farkas certificate checked"
    tampered = copy.deepcopy(data)
    tampered["walls"][0]["multiplier"] = str(Fraction(tampered["walls"][0]["multiplier"]) * 2)
    with pytest.raises(CertificateError, match="does not vanish"):
        check_certificate(fan, tampered)


def test_polytopal_times_polytopal_is_polytopal():
    surface = secondary_fan(library.tetrahedron())
    fan = mother(Fraction(1, 2)).product(surface)
    result = polytopality(fan)
    assert result.polytopal
    assert check_certificate(fan, roundtrip(result.certificate_data())).startswith("polytopal")


def test_the_proposer_and_the_exact_lp_agree_on_the_mother_of_all_examples():
    for epsilon in (0, Fraction(1, 2), Fraction(1, 5)):
        fan = mother(epsilon)
        proposed, exact = polytopality(fan, method="float"), polytopality(fan, method="exact")
        assert proposed.reason == exact.reason
        for result in (proposed, exact):
            check_certificate(fan, roundtrip(result.certificate_data()))


def test_cone_relations_in_a_farkas_certificate_are_checked():
    # a non-simplicial factor: its cones have linear relations among their rays
    square_pyramid = Fan([(1, 0, 1), (0, 1, 1), (-1, 0, 1), (0, -1, 1), (0, 0, -1)], [[0, 1, 2, 3], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
    fan = mother(0).product(square_pyramid)
    result = polytopality(fan)
    assert result.reason == "not polytopal"
    data = roundtrip(result.certificate_data())
    check_certificate(fan, data)
    k, relation = polytopal.cone_relations(fan)[0]
    entry = {"cone": k, "relation": [list(pair) for pair in relation]}
    cancelled = copy.deepcopy(data)
    cancelled["cone_relations"] += [{**entry, "multiplier": "3/7"}, {**entry, "multiplier": "-3/7"}]
    assert check_certificate(fan, cancelled) == "not polytopal: Farkas certificate checked"
    changed = copy.deepcopy(data)
    changed["cone_relations"].append({**entry, "multiplier": "1"})
    with pytest.raises(CertificateError, match="does not vanish"):
        check_certificate(fan, changed)
    elsewhere = copy.deepcopy(data)
    other = next(j for j, rays in enumerate(fan.cone_rays) if not {r for r, _ in relation} <= rays)
    elsewhere["cone_relations"].append({**entry, "cone": other, "multiplier": "0"})
    with pytest.raises(CertificateError, match="not in the cone"):
        check_certificate(fan, elsewhere)


def test_the_exact_lp_is_refused_beyond_its_size_bound(monkeypatch):
    monkeypatch.setattr(polytopal, "EXACT_LP_ENTRIES", 10)
    with pytest.raises(WorkTooLargeError, match="would have"):
        polytopality(mother(0), method="exact")


def test_the_steps_are_reported_through_progress():
    seen = []
    polytopality(mother(Fraction(1, 2)), progress=lambda done, total: seen.append((done, total)))
    assert seen == [(k, polytopal.POLYTOPALITY_STEPS) for k in range(1, 5)] and len(polytopal.POLYTOPALITY_PHASES) == 4


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(surfaces(max_punctures=4, max_edges=9))
def test_random_surface_fans_get_checked_certificates_and_tampering_is_caught(surface):
    fan = secondary_fan(surface)
    result = polytopality(fan)
    assert result.polytopal, "Joswig-Loewe-Springborn: secondary fans of surfaces are polytopal"
    data = roundtrip(result.certificate_data())
    assert check_certificate(fan, data).startswith("polytopal")
    if len(fan) > 1:
        for k in (0, len(fan) - 1):
            bent = copy.deepcopy(data)
            bent["heights"][k] = [str(Fraction(x) + (i + 1)) for i, x in enumerate(bent["heights"][k])]
            with pytest.raises(CertificateError):
                check_certificate(fan, bent)


def test_work_that_does_not_fit_in_memory_is_refused_before_it_starts(monkeypatch):
    monkeypatch.setattr(limits, "available_memory", lambda: 1000)
    for method in ("float", "exact"):
        with pytest.raises(WorkTooLargeError, match="GiB of memory"):
            polytopality(mother(0), method=method)


def test_the_command_line_exits_2_when_the_work_does_not_fit(tmp_path, monkeypatch, capsys):
    from hyperfan.cli.main import main
    from hyperfan.io import write_fan

    path = tmp_path / "mother.json"
    write_fan(mother(0), path, "hyperfan")
    monkeypatch.setattr(limits, "available_memory", lambda: 1000)
    assert main(["polytopal", str(path)]) == 2
    assert f"reading {path} whole would need" in capsys.readouterr().err  # before the file is read


def test_a_fan_file_too_big_for_the_memory_is_refused_before_it_is_read(tmp_path, monkeypatch):
    """Issue 15: never exhaust the machine.  read_fan estimates the memory of the fan from the
    file's size (the factor measured on fans of 8k-149k cones) and refuses before reading."""
    from hyperfan.io import READ_BYTES_PER_BYTE, read_fan, write_fan

    path = tmp_path / "mother.json"
    write_fan(mother(0), path, "hyperfan")
    size = path.stat().st_size
    monkeypatch.setattr(limits, "available_memory", lambda: READ_BYTES_PER_BYTE * size - 1)
    with pytest.raises(WorkTooLargeError, match="GiB of memory"):
        read_fan(path)
    monkeypatch.setattr(limits, "available_memory", lambda: READ_BYTES_PER_BYTE * size)
    assert read_fan(path).f_vector == mother(0).f_vector

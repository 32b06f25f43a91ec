"""The propagation plan and the exact extension of piecewise linear functions (issue 15):
cross-checked against the dense kernel of the cone relations, on non-simplicial fans (lengths
1) and on fans whose plan has conflicts (solved parameters)."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from strategies import surfaces

from hyperfan.numbers import to_fraction
from hyperfan.polyhedra import pl_functions, polytopal
from hyperfan.polyhedra.examples import mother_of_all_examples as mother
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from hyperfan.surface.library import random_surface
from optional_packages import require_module


@pytest.fixture(autouse=True)
def _numpy():
    require_module("numpy", "pip install 'hyperfan[lp]'")  # the plan's modular pass; highspy brings it


def plan_of(fan):
    return pl_functions.propagation_plan(fan.rays, fan.cone_rays, polytopal._complement_basis(fan, fan.convex_hull()))


def values_at_rays(fan, heights):
    """The values <v_C, r> at every ray from every cone containing it: one value per ray if
    the function is continuous."""
    seen: dict[int, set] = {}
    for v, rays in zip(heights, fan.cone_rays):
        for r in rays:
            seen.setdefault(r, set()).add(sum(a * b for a, b in zip(v, fan.rays[r])))
    return seen


def assert_extension_is_piecewise_linear(fan, plan, seed):
    rng = random.Random(seed)
    values = [Fraction(rng.randint(-50, 50), rng.randint(1, 7)) for _ in plan.free]
    heights = pl_functions.extend(fan.rays, plan, values)
    assert heights is not None and len(heights) == len(fan)
    seen = values_at_rays(fan, heights)
    assert all(len(s) == 1 for s in seen.values()), "one value per ray: continuous"
    h = [next(iter(seen[r])) for r in range(len(fan.rays))]
    for _k, relation in polytopal.cone_relations(fan):  # the dense route's relations, computed independently
        assert sum(c * h[r] for r, c in relation) == 0
    for i, r in enumerate(plan.free):
        if i not in plan.solved:
            assert to_fraction(h[r]) == values[i], "the given values are kept at the free rays"
    assert all(sum(a * b for a, b in zip(v, p)) == 0 for v in heights for p in plan.perp)


SPHERE5 = secondary_fan(library.sphere(5))  # lengths 1: 286 cones, 139 of them not simplicial, two conflicts
TORUS3 = secondary_fan(random_surface(1, 3, 0, max_numerator=3, max_denominator=2))  # one conflict


@pytest.mark.parametrize("fan", [SPHERE5, TORUS3, secondary_fan(library.tetrahedron()), mother(Fraction(1, 2))], ids=["sphere5", "torus3", "tetrahedron", "mother"])
def test_the_plan_has_the_dimension_of_the_piecewise_linear_functions_and_extends_exactly(fan):
    plan = plan_of(fan)
    assert len(plan.free) - len(plan.solved) == len(polytopal.piecewise_linear_basis(fan))
    assert sorted(plan.order) == list(range(len(fan)))
    determined = [r for k in plan.order for r in plan.determined[k]]
    assert sorted(determined + list(plan.free)) == list(range(len(fan.rays))), "every ray is free or determined once"
    assert_extension_is_piecewise_linear(fan, plan, seed=len(fan))


def test_the_lengths_1_fans_go_through_the_conflicts_of_the_sparse_path():
    require_module("highspy", "pip install 'hyperfan[lp]'")
    assert not SPHERE5.is_simplicial and len(plan_of(SPHERE5).solved) == 2 and len(plan_of(TORUS3).solved) == 1
    result = polytopal.polytopality(SPHERE5)
    assert result.polytopal and "propagation plan" in result.method
    assert polytopal.check_certificate(SPHERE5, result.certificate_data()).startswith("polytopal")


def test_values_that_are_not_those_of_a_function_are_caught():
    plan = plan_of(TORUS3)
    rng = random.Random(3)
    heights = pl_functions.extend(TORUS3.rays, plan, [rng.randint(-9, 9) for _ in plan.free])
    bent = list(heights)
    bent[plan.order[-1]] = tuple(x + 1 for x in bent[plan.order[-1]])
    assert polytopal._local_problem(TORUS3, tuple(bent)) is not None
    assert any(len(s) > 1 for s in values_at_rays(TORUS3, bent).values())


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(surfaces(max_punctures=4, max_edges=9))
def test_random_surface_fans_extend_exactly(surface):
    fan = secondary_fan(surface)
    plan = plan_of(fan)
    assert len(plan.free) - len(plan.solved) == len(polytopal.piecewise_linear_basis(fan))
    assert_extension_is_piecewise_linear(fan, plan, seed=7)

"""Property: every fan of a random decorated surface survives every format, and the point
location of the fan agrees with a scan of its cones."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

import hyperfan
from hyperfan.io import parse_fan, to_text
from strategies import FEW, positive_weights, surfaces


@FEW
@given(surfaces(max_punctures=4, max_edges=9))
def test_every_format_gives_back_the_fan(surface):
    fan = hyperfan.secondary_fan(surface)
    for fmt in ("hyperfan", "polymake", "gfan"):
        back = parse_fan(to_text(fan, fmt))
        assert back == fan and back.rays == fan.rays and back.support == "orthant" and back.f_vector == fan.f_vector
    assert parse_fan(to_text(fan, "hyperfan")).fan_cones == fan.fan_cones


@FEW
@given(st.data())
def test_cone_containing_finds_a_cone_that_contains_the_point(data):
    surface = data.draw(surfaces(max_punctures=4, max_edges=9))
    w = data.draw(positive_weights(surface.num_punctures))
    fan = hyperfan.secondary_fan(surface)
    k = fan.cone_containing(w)
    assert fan.maximal_cones[k].contains(w)
    assert [j for j, c in enumerate(fan.maximal_cones) if c.relative_interior_contains(w)] in ([k], [])

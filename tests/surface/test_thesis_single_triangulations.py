"""The thesis' facts about single triangulations (sections 5.1 and 5.2), as named tests."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from strategies import FEW, PROPERTY, lengths, positive_weights
from surface_slices import cone_of_three_punctures, forms_from_thesis

from hyperfan.numbers import dot, to_fraction
from hyperfan.polyhedra.cone import Cone
from hyperfan.secondary.traversal import secondary_fan
from hyperfan.secondary.triangulation_cone import triangulation_cone
from hyperfan.surface.delaunay import edge_form, edge_forms
from hyperfan.surface.library import hexagonal_torus, thrice_punctured_sphere

CENTRAL_TRIANGLE = Cone.from_rays([(0, 1, 1), (1, 0, 1), (1, 1, 0)])


def test_pin_cushion_with_lengths_1_has_the_central_triangle_of_7():
    """5.1: with all lengths 1 every term of (6) is 1 and (7) reads u_i <= u_j + u_k: the
    cone spanned by e1+e2, e1+e3, e2+e3."""
    tc = triangulation_cone(thrice_punctured_sphere())
    assert tc.cone == CENTRAL_TRIANGLE
    assert tc.cone.rays == ((0, 1, 1), (1, 0, 1), (1, 1, 0))
    assert tc.cone.is_full_dimensional and not tc.trivial_edges
    # each facet w_i = w_j + w_k is where exactly one edge is weakly Delaunay
    assert sorted(len(tc.weakly_delaunay_on_facet(i)) for i in range(3)) == [1, 1, 1]


@PROPERTY
@given(lengths(3))
def test_pin_cushion_cone_is_formula_7_for_arbitrary_lengths(ls):
    """(7): with l_i = ell_jk^2 (jk the edge opposite vertex i) the cone in the thesis'
    scaling variables u is  l_i u_i <= l_j u_j + l_k u_k.  A corner at v scales by u_v, so
    the horocycle length is w_v = u_v S_v, S_v the angle sum of the given decoration; here
    S_i = 2 ell_jk / (ell_ij ell_ik) (two equal corners, formula (1)).  So in w-coordinates
    (7) is  (l_i/S_i) w_i <= (l_j/S_j) w_j + (l_k/S_k) w_k  with l_i/S_i = ell_12 ell_13 ell_23 / 2
    for every i: the central triangle, whatever the lengths (mathematics.md)."""
    t = thrice_punctured_sphere(ls)
    ell = {frozenset((t.tail(e), t.head(e))): ls[e] for e in range(3)}  # edge by its two ends
    assert len(ell) == 3  # the pin-cushion has no loops: every pair of punctures is one edge
    l, S = {}, {}
    for i in range(3):
        j, k = sorted({0, 1, 2} - {i})
        l[i] = ell[frozenset((j, k))] ** 2
        S[i] = 2 * ell[frozenset((j, k))] / (ell[frozenset((i, j))] * ell[frozenset((i, k))])
    inequalities_u = []
    for i in range(3):
        j, k = sorted({0, 1, 2} - {i})
        row = [Fraction(0)] * 3
        row[i], row[j], row[k] = -l[i], l[j], l[k]
        inequalities_u.append(row)
    inequalities_w = [[a / S[v] for v, a in enumerate(row)] for row in inequalities_u]
    orthant = [[int(u == v) for u in range(3)] for v in range(3)]
    expected = Cone.from_inequalities(inequalities_w + orthant)
    cone = triangulation_cone(t).cone
    assert cone == expected == CENTRAL_TRIANGLE
    assert to_fraction(t.angle_sums()[0]) == S[0]
    # the normalised inequality of each edge is proportional to w_i <= w_j + w_k, i opposite it
    for e, form in enumerate(edge_forms(t)):
        i = ({0, 1, 2} - {t.tail(e), t.head(e)}).pop()
        assert form[i] < 0 and all(form[v] == -form[i] for v in range(3) if v != i)


@FEW
@given(lengths(3), positive_weights(3))
def test_self_folded_edge_after_a_pin_cushion_flip_is_strictly_delaunay(ls, w):
    """5.1, figure 8: after a flip of the pin-cushion the other two edges are self-folded; the
    inequality of such an edge is 2 c_1 u_1 <= 2 c_1 u_1 + 2 c_2 u_2, strictly positive on the
    open orthant.  In w-coordinates the enclosed puncture has one corner only, so the form
    is exactly 2 e_v (v the enclosed puncture)."""
    for flipped in range(3):
        t = thrice_punctured_sphere(ls).flip(flipped)
        folded = [e for e in range(3) if t.is_self_folded(e)]
        assert len(folded) == 2
        for e in folded:
            form = edge_form(t, e)
            enclosed = [v for v in range(3) if [h for h in t.half_edges if t.tail(h) == v] in ([e], [~e])]
            assert len(enclosed) == 1
            assert form == tuple(2 if v == enclosed[0] else 0 for v in range(3))
            assert all(x >= 0 for x in form) and any(form)
            assert dot([to_fraction(x) for x in form], w) > 0  # strictly Delaunay at a positive weight


@pytest.mark.parametrize("side", [0, 1, 2])
def test_perturbed_hexagonal_torus_has_a_maximal_cone_with_a_trivial_inequality(side):
    """5.2, figure 11-4: on the hexagonal torus with one side's length changed from 1 to 1.2
    (the thesis' "topmost vertical edge"; the three sides are equivalent under the torus'
    rotation, so each is tried), some maximal cone has a triangulation with an edge whose
    inequality is identically zero; flipping that edge gives a second triangulation with the
    same maximal cone."""
    ls = [1] * 9
    ls[side] = "6/5"
    fan = secondary_fan(hexagonal_torus(ls))
    found = [c for c in fan.fan_cones if c.removed_edges]
    assert found
    for c in found:
        t = c.triangulation
        tc = triangulation_cone(t)
        assert tc.cone == c.cone and c.cone.is_full_dimensional
        for e in c.removed_edges:
            assert e in tc.trivial_edges
            assert not any(forms_from_thesis(t)[e])  # recomputed from the thesis' formulas
            other = t.flip(e)
            assert other != t and triangulation_cone(other).cone == c.cone
            assert e in triangulation_cone(other).trivial_edges


def test_hexagonal_torus_with_lengths_1_has_the_central_cone_and_three_flips_per_facet():
    tc = triangulation_cone(hexagonal_torus())
    assert tc.cone == CENTRAL_TRIANGLE
    assert sorted(len(tc.weakly_delaunay_on_facet(i)) for i in range(3)) == [3, 3, 3]


# Lengths of the hexagonal torus (sides 0, 1, 2; spokes 3..8 from the centre, puncture 2, to
# the corners) found by a search over lengths in {1, 2, 3}^9 (all 19683 were tried):
#   spokes 7, 8 of lengths 1, 1 -> the central cone; 2, 3 -> a single ray; 3, 3 -> {0}.
RAY_LENGTHS = [1, 1, 1, 1, 1, 1, 1, 2, 3]
EMPTY_LENGTHS = [1, 1, 1, 1, 1, 1, 1, 3, 3]


def test_hexagonal_torus_triangulation_can_have_a_lower_dimensional_cone():
    """With RAY_LENGTHS the cone is the ray through (2, 3, 5).  Certificate, checked exactly
    without cdd: (2, 3, 5) satisfies every inequality, and f0 + 3/2 f7 + f8 = 0 and
    f1 + f7 + f8 = 0 (f_e the form of edge e), so f0, f1, f7, f8 vanish on the cone; they
    have rank 2, so the cone lies on the line through (2, 3, 5)."""
    t = hexagonal_torus(RAY_LENGTHS)
    f = forms_from_thesis(t)
    r = (2, 3, 5)
    assert all(dot(form, r) >= 0 for form in f)
    zero = (0, 0, 0)
    assert tuple(a + Fraction(3, 2) * b + c for a, b, c in zip(f[0], f[7], f[8])) == zero
    assert tuple(a + b + c for a, b, c in zip(f[1], f[7], f[8])) == zero
    for e in (0, 1, 7, 8):
        assert dot(f[e], r) == 0
    cross = tuple(f[0][(i + 1) % 3] * f[7][(i + 2) % 3] - f[0][(i + 2) % 3] * f[7][(i + 1) % 3] for i in range(3))
    assert any(cross)  # f0, f7 independent: together with r they pin the line down
    cone = triangulation_cone(t).cone
    assert cone.dim == 1 and cone.rays == (r,)
    assert cone_of_three_punctures(f) == (1, (r,))


def test_hexagonal_torus_triangulation_can_have_the_empty_cone():
    """With EMPTY_LENGTHS the cone is {0}.  Certificate (Gordan): 56 f0 + 81 f7 + 53 f8 has all
    coordinates negative, so no non-zero w >= 0 satisfies the three inequalities."""
    t = hexagonal_torus(EMPTY_LENGTHS)
    f = forms_from_thesis(t)
    combination = [56 * a + 81 * b + 53 * c for a, b, c in zip(f[0], f[7], f[8])]
    assert all(x < 0 for x in combination)
    cone = triangulation_cone(t).cone
    assert cone.dim == 0 and cone.rays == ()
    assert cone_of_three_punctures(f) == (0, ())


@pytest.mark.parametrize(
    "big, dim",
    [
        ((0, 1), 3),  # two sides: the three sides are the edges weakly Delaunay on one facet
        ((3, 5), 3),  # two spokes of another facet
        ((0, 3), 0),  # a side and a spoke of one triangle
        ((0, 4), 0),  # a side and a spoke from the other facet
    ],
)
def test_hexagonal_torus_with_two_edges_of_length_1000(big, dim):
    """5.2 sets two edges "corresponding to the same facet" of the standard fan to 1000 and
    gets an empty cone.  Read as two of the three edges weakly Delaunay on one facet of the
    central cone, that does not happen here (the cone stays full-dimensional); two edges
    from different facets do give {0}.  Checked against the independent polygon clipping."""
    ls = [1] * 9
    for e in big:
        ls[e] = 1000
    t = hexagonal_torus(ls)
    tc = triangulation_cone(t)
    assert tc.cone.dim == dim
    assert cone_of_three_punctures(forms_from_thesis(t)) == (tc.cone.dim, tc.cone.rays)
    facets = {tuple(triangulation_cone(hexagonal_torus()).weakly_delaunay_on_facet(i)) for i in range(3)}
    assert any(set(big) <= set(facet) for facet in facets) == (dim == 3)

"""The table of facts in ``docs/mathematics.md`` (section 10) is what hyperfan computes.

Each row names a surface, its lengths, the number of maximal cones and the f-vector; this
test builds the surfaces of the rows, in order, and compares.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

from hyperfan.secondary.traversal import secondary_fan
from hyperfan.surface import library
from hyperfan.surface.formats import read_surface

from .reference_surfaces import GENUS2_DCEL, TORUS2_DCEL, TORUS3_DCEL, hexagonal_torus_with, polymake_surface

ROOT = Path(__file__).resolve().parents[2]

# (start of the row's first column, the surfaces it speaks of)
ROWS = [
    ("thrice-punctured sphere", [library.thrice_punctured_sphere, lambda: library.thrice_punctured_sphere(["3/2", "2", "5"])]),
    ("hexagonal torus", [library.hexagonal_torus]),
    ("the same, spoke 0 of length 6/5", [lambda: hexagonal_torus_with({0: Fraction(6, 5)})]),
    ("the same, edges 4 and 7 of length 1000", [lambda: hexagonal_torus_with({4: 1000, 7: 1000})]),
    ("polymake's three-punctured torus", [lambda: polymake_surface(TORUS3_DCEL, [2] + [1] * 8)]),
    ("the same", [lambda: polymake_surface(TORUS3_DCEL, [1] * 9)]),
    ("sphere with four punctures", [library.tetrahedron]),
    ("the same, polymake's edge order", [lambda: library.tetrahedron([1, 2, 3, 4, 5, 6])]),
    ("torus with four punctures", [library.square_torus]),
    ("polymake's torus with two punctures", [lambda: polymake_surface(TORUS2_DCEL, [1] * 6), lambda: polymake_surface(GENUS2_DCEL, [1] * 12)]),
    ("sphere with five punctures", [lambda: read_surface(ROOT / "examples" / "sphere5.json")]),
    ("sphere with six punctures", [lambda: read_surface(ROOT / "examples" / "sphere6.json")]),
]


def table_rows() -> list[list[str]]:
    text = (ROOT / "docs" / "mathematics.md").read_text()
    section = text.split("## 10. Facts the tests use", 1)[1]
    lines = [line for line in section.splitlines() if line.startswith("| ")]
    return [[cell.strip() for cell in line.strip("|").split("|")] for line in lines[2:]]  # without the header and its rule


def test_every_row_of_the_facts_table_is_what_hyperfan_computes():
    rows = table_rows()
    assert len(rows) == len(ROWS)
    for row, (start, surfaces) in zip(rows, ROWS):
        assert row[0].startswith(start), (row[0], start)
        for surface in surfaces:
            fan = secondary_fan(surface())
            assert (str(len(fan.maximal_cones)), " ".join(map(str, fan.f_vector))) == (row[2], row[3]), row[0]

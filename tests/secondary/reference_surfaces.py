"""The reference surfaces of ``tests/data/surfaces/polymake.json`` (polymake's DCELs) and of the
thesis, for the tests of this folder."""

from __future__ import annotations

from hyperfan.surface import library
from hyperfan.surface.formats import from_data

# polymake's DCELs: rows [head(2i), head(2i+1), next(2i), next(2i+1)] for edge i
SPHERE3_DCEL = [[1, 0, 2, 5], [2, 1, 4, 1], [0, 2, 0, 3]]
TORUS3_DCEL = [[1, 0, 2, 17], [2, 1, 4, 14], [0, 2, 0, 6], [1, 2, 8, 16], [0, 1, 5, 10], [2, 1, 12, 1], [0, 2, 9, 3], [0, 1, 13, 7], [0, 2, 15, 11]]
TETRAHEDRON_DCEL = [[1, 0, 2, 6], [2, 1, 4, 9], [0, 2, 0, 11], [3, 0, 8, 5], [1, 3, 1, 10], [2, 3, 3, 7]]
TORUS2_DCEL = [[0, 0, 6, 5], [0, 0, 1, 10], [0, 0, 8, 2], [1, 0, 11, 4], [1, 0, 7, 3], [1, 0, 9, 0]]
GENUS2_DCEL = [
    [0, 0, 8, 10], [0, 0, 12, 14], [0, 0, 16, 18], [0, 0, 20, 22], [1, 0, 23, 2], [1, 0, 13, 3],
    [1, 0, 9, 1], [1, 0, 11, 4], [1, 0, 15, 6], [1, 0, 21, 7], [1, 0, 17, 5], [1, 0, 19, 0],
]  # fmt: skip


def polymake_surface(dcel, lengths):
    """The surface of a polymake DCEL with the given Penner coordinates (lambda-lengths)."""
    return from_data({"DCEL": dcel, "PENNER_COORDINATES": [str(x) for x in lengths]})


def hexagonal_torus_with(changes: dict[int, object]):
    """The hexagonal torus with all lengths 1 except ``changes`` (edge -> length)."""
    lengths: list[object] = [1] * 9
    for e, x in changes.items():
        lengths[e] = x
    return library.hexagonal_torus(lengths)

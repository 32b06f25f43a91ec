"""Standard fans for examples and tests.

>>> from hyperfan.polyhedra.polytopal import polytopality
>>> polytopality(mother_of_all_examples(0)).polytopal, polytopality(mother_of_all_examples("1/2")).polytopal
(False, True)
"""

from __future__ import annotations

from typing import Any

from ..numbers import parse_rational
from .fan import Fan

__all__ = ["mother_of_all_examples"]


def mother_of_all_examples(epsilon: Any = 0) -> Fan:
    """The complete fan in R^3 of the "mother of all examples" (De Loera, Rambau, Santos,
    *Triangulations*, 7.1.1), with the rays and cones of the docstring of Sage's
    ``RationalPolyhedralFan.is_polytopal``: not polytopal for epsilon 0, polytopal for 1/2."""
    e = parse_rational(epsilon, what="epsilon")
    rays = [(4 - e, e, 0), (0, 4 - e, e), (e, 0, 4 - e), (2, 1, 1), (1, 2, 1), (1, 1, 2), (-1, -1, -1)]
    cones = [(0, 1, 4), (0, 3, 4), (1, 2, 5), (1, 4, 5), (0, 2, 3), (2, 3, 5), (3, 4, 5), (6, 0, 1), (6, 1, 2), (6, 2, 0)]
    return Fan(rays, cones)

"""Planar point configurations: regular triangulations, the secondary fan and polytope.

>>> from hyperfan.planar import PointConfiguration, secondary_fan, check_normal_fan
>>> hexagon = PointConfiguration([(x, x * x) for x in range(6)])
>>> fan = secondary_fan(hexagon)
>>> fan.num_regular, len(fan.rays), fan.f_vector      # Catalan(4); the 3-associahedron
(14, 9, (9, 21, 14))
>>> check_normal_fan(fan).ok
True

Conventions (lower hulls, inner normal fans, GKZ vectors in normalised volume, rays as
projections orthogonal to the lineality space) are in ``docs/planar.md``.
"""

from .fan import PlanarFan, secondary_fan
from .formats import read_points
from .lower_hull import PerturbedHeights, lower_hull_triangulation, regular_subdivision, regular_triangulation
from .points import PointConfiguration
from .secondary_polytope import SecondaryPolytope, check_normal_fan
from .triangulation import Triangulation

__all__ = [
    "PerturbedHeights",
    "PlanarFan",
    "PointConfiguration",
    "SecondaryPolytope",
    "Triangulation",
    "check_normal_fan",
    "lower_hull_triangulation",
    "read_points",
    "regular_subdivision",
    "regular_triangulation",
    "secondary_fan",
]

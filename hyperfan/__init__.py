"""hyperfan: exact secondary fans of decorated punctured Riemann surfaces.

>>> import hyperfan
>>> fan = hyperfan.secondary_fan(hyperfan.library.tetrahedron())
>>> len(fan.maximal_cones), fan.f_vector
(47, (42, 132, 138, 47))

The core (numbers, surfaces, cones, fans, traversal) imports neither plotting nor the CLI.
"""

__version__ = "0.1.0"

from .errors import HyperfanError, InputError, InternalError  # noqa: E402
from .numbers import get_backend, parse_rational  # noqa: E402
from .polyhedra.cone import Cone  # noqa: E402
from .surface import library  # noqa: E402
from .surface.delaunay import PerturbedWeight, edge_forms, flip_to_delaunay, is_delaunay  # noqa: E402
from .surface.formats import read_surface, write_surface  # noqa: E402
from .surface.triangulation import DecoratedTriangulation  # noqa: E402
from .secondary.traversal import SurfaceFan, secondary_fan  # noqa: E402
from .secondary.triangulation_cone import triangulation_cone  # noqa: E402

__all__ = [
    "Cone",
    "DecoratedTriangulation",
    "HyperfanError",
    "InputError",
    "InternalError",
    "PerturbedWeight",
    "SurfaceFan",
    "edge_forms",
    "flip_to_delaunay",
    "get_backend",
    "is_delaunay",
    "library",
    "parse_rational",
    "read_surface",
    "secondary_fan",
    "triangulation_cone",
    "write_surface",
]

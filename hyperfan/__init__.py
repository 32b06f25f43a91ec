"""hyperfan: exact secondary fans of decorated punctured Riemann surfaces.

>>> import hyperfan
>>> fan = hyperfan.secondary_fan(hyperfan.library.tetrahedron())
>>> len(fan.maximal_cones), fan.f_vector
(47, (42, 132, 138, 47))
>>> isinstance(fan, hyperfan.Fan), hyperfan.verify(fan).is_valid
(True, True)

The core (numbers, surfaces, cones, fans, traversal) imports neither plotting nor the CLI.
The names below are imported on first use (PEP 562), so that ``hyperfan fan`` loads only
the modules it needs.
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

# public name -> module that defines it
_PUBLIC = {
    "HyperfanError": ".errors",
    "InputError": ".errors",
    "InternalError": ".errors",
    "get_backend": ".numbers",
    "parse_rational": ".numbers",
    "Cone": ".polyhedra.cone",
    "Fan": ".polyhedra.fan",
    "FanCone": ".polyhedra.fan",
    "FanFacet": ".polyhedra.fan",
    "verify": ".polyhedra.verify",
    "polytopality": ".polyhedra.polytopal",
    "read_fan": ".io",
    "write_fan": ".io",
    "PlanarFan": ".planar.fan",
    "PointConfiguration": ".planar.points",
    "planar_fan": ".planar.fan",
    "library": ".library",
    "PerturbedWeight": ".surface.delaunay",
    "edge_forms": ".surface.delaunay",
    "flip_to_delaunay": ".surface.delaunay",
    "is_delaunay": ".surface.delaunay",
    "read_surface": ".surface.formats",
    "write_surface": ".surface.formats",
    "DecoratedTriangulation": ".surface.triangulation",
    "SurfaceFan": ".secondary.traversal",
    "secondary_fan": ".secondary.traversal",
    "triangulation_cone": ".secondary.triangulation_cone",
    "read_census_spec": ".secondary.census",
    "run_census": ".secondary.census",
    "census_table": ".secondary.census",
    "Session": ".cli.interactive",
}

# public names defined under another name in their module
_ALIASES = {"planar_fan": "secondary_fan", "read_census_spec": "read_spec", "census_table": "format_table"}

__all__ = sorted(_PUBLIC)


def __getattr__(name: str) -> Any:
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'hyperfan' has no attribute {name!r}")
    if name == "library":
        value: Any = importlib.import_module(module, __name__)
    else:
        value = getattr(importlib.import_module(module, __name__), _ALIASES.get(name, name))
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])

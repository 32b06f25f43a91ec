"""Pictures of fans and surfaces; imported by the CLI and by users, never by the core.

Nothing here imports a plotting library at module level: the geometry (:mod:`.fan_geometry`,
:mod:`.surface_layout`) is plain Python, and the drawing functions import matplotlib or plotly
when called, raising :class:`~.extras.MissingExtraError` ("pip install 'hyperfan[plot]'") when
they are missing.

``plot_fan(fan, "fan.png")``
    the section of the fan by the simplex (3 punctures), projections onto a face (4), the dual
    graph of the maximal cones (5 or more): :mod:`.fan_pictures`.
``write_fan_html(fan, "fan.html")``
    the interactive 3D view for 4 punctures (or a section), one self-contained HTML file:
    :mod:`.fan3d`; its screenshot in headless Chromium, for the gallery and the tests:
    :mod:`.browser`.
``statistics_picture(fan)``, ``triangulation_gallery(planar_fan)``, ``secondary_polytope_picture(planar_fan)``
    rays per cone, flips per facet and orbit sizes (:mod:`.statistics`); the regular
    triangulations and the secondary polytope of a planar fan (:mod:`.planar_pictures`); the
    graphs of cones are :mod:`.graphs`.
``draw_surface(surface, "tri.png")``
    the glued triangles and the Poincaré disk with horocycles: :mod:`.surface_pictures`.
``FanSection``, ``face_projection``
    what the fan pictures draw, computed exactly before anything is drawn (of any fan, or of a fan
    file; the projection of the 4-puncture pictures): :mod:`.fan_geometry`.

Each picture's ``figure`` is closed in pyplot once drawn: a notebook shows it where it is
displayed (``picture.figure``), once.
"""

from __future__ import annotations

from typing import Any

__all__ = ["plot_fan", "write_fan_html", "fan_3d_figure", "draw_surface", "FanSection", "face_projection",
           "statistics_picture", "triangulation_gallery", "secondary_polytope_picture"]


def __getattr__(name: str) -> Any:
    if name == "plot_fan":
        from .fan_pictures import plot_fan

        return plot_fan
    if name in ("write_fan_html", "fan_3d_figure"):
        from . import fan3d

        return getattr(fan3d, name)
    if name in ("FanSection", "face_projection"):
        from . import fan_geometry

        return getattr(fan_geometry, name)
    if name == "statistics_picture":
        from .statistics import statistics_picture

        return statistics_picture
    if name in ("triangulation_gallery", "secondary_polytope_picture"):
        from . import planar_pictures

        return getattr(planar_pictures, name)
    if name == "draw_surface":
        from .surface_pictures import draw_surface

        return draw_surface
    raise AttributeError(f"module 'hyperfan.plot' has no attribute {name!r}")

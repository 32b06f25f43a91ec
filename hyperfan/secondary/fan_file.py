"""The fan file ``hyperfan-fan/1`` (documented in ``docs/formats.md``).

A JSON object.  Keys every fan file has, which the verifier, the pictures and the census read:

``format``        ``"hyperfan-fan/1"``
``ambient_dim``   number of coordinates (punctures)
``rays``          primitive integer vectors, sorted
``maximal_cones`` lists of ray indices, one per maximal cone
``support``       ``"orthant"`` for surface fans (``"complete"`` for planar ones)
``f_vector``      numbers of cones of dimension 1 .. ambient_dim

Surface fans also carry ``surface`` (the input, hyperfan's surface format, punctures
explicit), ``boundary_facets`` (ray index lists of the facets in the orthant's boundary),
``command`` and ``generator`` (what produced the file), and ``cones``: per maximal cone its
``rays``, a ``triangulation`` (surface format, punctures explicit), the ``removed_edges``
(weakly Delaunay on the whole cone), the ``epstein_penner_cells`` (boundary cycles), and
``facets``: ``rays``, inner ``normal``, ``neighbour`` (cone index or null in the boundary),
``weakly_delaunay`` (the thesis' flips on this side) and ``flips`` (the edges the perturbed
flip algorithm flipped to cross it from this cone; empty if it was crossed from the other
side).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from .. import __version__
from ..errors import FormatError
from ..files import written
from ..progress import ProgressCallback, every
from ..surface.formats import from_data, to_data
from .traversal import SurfaceFan, format_cycle

FORMAT = "hyperfan-fan/1"

__all__ = ["FORMAT", "fan_to_data", "write_fan", "read_fan_data", "surface_of"]


def fan_to_data(fan: SurfaceFan, command: str | None = None, progress: ProgressCallback | None = None) -> dict[str, Any]:
    """The fan file's data; ``progress(cones done, cones)`` is called as the cones are converted."""
    cones = []
    report = every(progress, 64)
    for done, c in enumerate(fan.maximal_cones, 1):
        if report is not None:
            report(done, len(fan.maximal_cones))
        cones.append(
            {
                "rays": sorted(c.ray_indices),
                "triangulation": to_data(c.triangulation),
                "removed_edges": list(c.removed_edges),
                "epstein_penner_cells": [format_cycle(cell) for cell in c.epstein_penner_cells()],
                "facets": [
                    {
                        "rays": sorted(f.rays),
                        "normal": list(f.normal),
                        "neighbour": f.neighbour,
                        "weakly_delaunay": list(f.weakly_delaunay),
                        "flips": list(f.flip_sequence),
                    }
                    for f in c.facets
                ],
            }
        )
    return {
        "format": FORMAT,
        "generator": f"hyperfan {__version__}",
        "command": command,
        "surface": to_data(fan.surface),
        "ambient_dim": fan.ambient_dim,
        "support": "orthant",
        "rays": [list(r) for r in fan.rays],
        "maximal_cones": [sorted(c.ray_indices) for c in fan.maximal_cones],
        "f_vector": list(fan.f_vector),
        "boundary_facets": [sorted(f) for f in fan.boundary_facets()],
        "cones": cones,
    }


def write_fan(fan: SurfaceFan, path: str | Path, command: str | None = None, progress: ProgressCallback | None = None) -> None:
    """Write the fan file atomically (a temporary file renamed into place); ``progress`` as for
    :func:`fan_to_data`."""
    data = fan_to_data(fan, command, progress)
    with written(path) as handle:
        json.dump(data, handle, separators=(",", ":"))
        handle.write("\n")


def read_fan_data(path: str | Path) -> dict[str, Any]:
    """The parsed fan file, with its format checked."""
    try:
        data = json.loads(Path(path).read_text())
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    except json.JSONDecodeError as error:
        raise FormatError(f"{path}: malformed JSON at line {error.lineno}: {error.msg}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise FormatError(f"{path}: not a hyperfan fan file (expected \"format\": \"{FORMAT}\")")
    return data


def surface_of(data: dict[str, Any]):
    """The surface a fan file was computed from."""
    return from_data(data["surface"])

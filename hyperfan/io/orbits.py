"""The orbits file ``hyperfan-fan-orbits/1``: one cone per orbit of the isometry group.

A JSON object with ``surface``, ``group`` (``isometries``, ``orientation_reversing``,
``acting_order`` and ``generators``, permutations ``sigma`` of the punctures with
``sigma[v]`` the image of ``v``, acting on weights and rays by ``(sigma x)_{sigma(v)} = x_v``),
``maximal_cones`` and ``f_vector`` of the full fan, and ``representatives``: one cone per
orbit in the layout of a streamed fan file's cone lines (:mod:`.stream`) plus its
``orbit_size``.  :func:`fan_from_orbits` rebuilds the full fan, checked
(:func:`hyperfan.secondary.orbits.expand_orbits`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .. import __version__
from ..errors import FormatError, InternalError
from ..numbers.text import json_dumps
from ..secondary.orbits import expand_orbits
from ..secondary.records import ConeRecord
from ..secondary.traversal import SurfaceFan
from ..surface.formats import from_data, to_data
from .atomic import atomic_write

ORBITS_FORMAT = "hyperfan-fan-orbits/1"

__all__ = ["ORBITS_FORMAT", "orbits_to_data", "write_orbits", "fan_from_orbits"]


def orbits_to_data(fan: SurfaceFan, command: str | None = None) -> dict[str, Any]:
    """The document ``hyperfan-fan-orbits/1`` of a fan traversed by orbits."""
    orbits = fan.orbits
    if orbits is None:
        raise FormatError("an orbits file needs a fan traversed by orbits (hyperfan fan --symmetry)")
    group = orbits.group
    return {
        "format": ORBITS_FORMAT,
        "generator": f"hyperfan {__version__}",
        "command": command,
        "surface": to_data(fan.surface),
        "ambient_dim": fan.ambient_dim,
        "group": {
            "isometries": group.order if group else None,
            "orientation_reversing": group.orientation_reversing if group else None,
            "acting_order": len(orbits.permutations),
            "generators": [list(g) for g in orbits.generators()],
        },
        "maximal_cones": len(fan.fan_cones),
        "f_vector": list(fan.f_vector),
        "representatives": [dict(record.to_json(), orbit_size=size) for record, size in orbits.representatives],
    }


def write_orbits(fan: SurfaceFan, path: str | Path, command: str | None = None) -> None:
    """Write the orbits file of a fan traversed by orbits (atomically)."""
    atomic_write(path, json_dumps(orbits_to_data(fan, command), separators=(",", ":")) + "\n")


def fan_from_orbits(data: dict[str, Any], name: str = "<data>") -> SurfaceFan:
    """The full fan of a ``hyperfan-fan-orbits/1`` document."""
    try:
        surface = from_data(data["surface"])
        generators = [tuple(g) for g in data["group"]["generators"]]
        representatives = [(ConeRecord.from_json(rep), int(rep.get("orbit_size", 0))) for rep in data["representatives"]]
    except (KeyError, TypeError, ValueError) as error:
        raise FormatError(f"{name}: a malformed orbits file ({type(error).__name__}: {error})") from None
    try:
        return expand_orbits(surface, generators, representatives)
    except InternalError as error:  # the file's orbits, not hyperfan, are wrong
        raise FormatError(f"{name}: the orbits of its representatives are not a fan: {error}") from None
    except (KeyError, TypeError, ValueError, IndexError) as error:
        if isinstance(error, FormatError):
            raise
        raise FormatError(f"{name}: the orbits file does not fit its surface ({type(error).__name__}: {error})") from None

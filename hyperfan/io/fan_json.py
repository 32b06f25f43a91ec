"""The fan file ``hyperfan-fan/1``: one JSON object (documented in ``docs/formats.md``).

Keys every fan file has, which every reader needs: ``format`` (``"hyperfan-fan/1"``),
``ambient_dim``, ``rays`` (vectors: integers or rational strings), ``maximal_cones`` (ray
index lists); optional ``lineality`` (vectors), ``support`` (``"complete"``, ``"orthant"``,
``"none"`` or ``{"inequalities": [...], "equations": [...]}``) and ``f_vector``.

A surface fan (:class:`~hyperfan.secondary.traversal.SurfaceFan`) also has ``surface`` (the
input, hyperfan's surface format, punctures explicit), ``boundary_facets``, ``command`` and
``generator``, and ``cones``: per maximal cone its ``rays``, a ``triangulation`` (surface
format), the ``removed_edges`` (weakly Delaunay on the whole cone), the
``epstein_penner_cells`` (boundary cycles) and ``facets``: ``rays``, inner ``normal``,
``neighbour`` (cone index, null in the boundary), ``weakly_delaunay`` and ``flips``.
A planar fan (:class:`~hyperfan.planar.fan.PlanarFan`) has ``"kind": "planar"``, ``points``
and per cone its ``triangulation`` (triangles), ``fine``, ``gkz`` and facets with their
``circuit`` (``docs/planar.md``).  :func:`fan_from_data` gives back the same kind of fan; a
file with only the common keys is a plain :class:`~hyperfan.polyhedra.fan.Fan`.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import IO, Any, Iterator

from .. import __version__
from ..errors import FormatError
from ..limits import LIMITS, check_digits, check_dimension
from ..numbers import format_rational, parse_rational
from ..polyhedra.cone import Cone
from ..polyhedra.fan import Fan, FanCone, FanFacet
from ..progress import ProgressCallback, every

FORMAT = "hyperfan-fan/1"

__all__ = ["FORMAT", "fan_to_data", "fan_from_data", "support_to_data", "support_from_data", "cones_of_file"]


# -- writing ---------------------------------------------------------------------------------


def support_to_data(support: Any) -> Any:
    if support is None or isinstance(support, str):
        return support
    return {"inequalities": [list(a) for a in support.facets], "equations": [list(e) for e in support.equations]}


def fan_to_data(fan: Fan, command: str | None = None, support: Any = None, progress: ProgressCallback | None = None) -> dict[str, Any]:
    """The ``hyperfan-fan/1`` object of any fan (with the surface or planar keys when it is
    a secondary fan); ``support`` overrides the fan's own; ``progress(cones done, cones)`` is
    called as a surface fan's cones are converted."""
    from ..planar.fan import PlanarFan
    from ..secondary.traversal import SurfaceFan

    if isinstance(fan, SurfaceFan):
        return _surface_fan_data(fan, command, progress)
    if isinstance(fan, PlanarFan):
        return _planar_fan_data(fan, command)
    data: dict[str, Any] = {
        "format": FORMAT,
        "ambient_dim": fan.ambient_dim,
        "rays": [list(r) for r in fan.rays],
        "maximal_cones": [sorted(c) for c in fan.cone_rays],
    }
    if fan.lineality:
        data["lineality"] = [list(v) for v in fan.lineality]
    support = fan.support if support is None else support
    if support is not None:
        data["support"] = support_to_data(support)
    return data


def _surface_fan_data(fan: Any, command: str | None, progress: ProgressCallback | None = None) -> dict[str, Any]:
    from ..secondary.traversal import epstein_penner_cells, format_cycle
    from ..surface.formats import to_data

    cones = []
    report = every(progress, 64)
    for done, c in enumerate(fan.fan_cones, 1):
        if report is not None:
            report(done, len(fan.fan_cones))
        cones.append(
            {
                "rays": sorted(c.ray_indices),
                "triangulation": to_data(c.triangulation),
                "removed_edges": list(c.removed_edges),
                "epstein_penner_cells": [format_cycle(cell) for cell in epstein_penner_cells(c.triangulation, c.removed_edges)],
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
        "maximal_cones": [sorted(c) for c in fan.cone_rays],
        "f_vector": list(fan.f_vector),
        "boundary_facets": [sorted(f) for f in fan.boundary_facets()],
        "cones": cones,
    }


def _planar_fan_data(fan: Any, command: str | None) -> dict[str, Any]:
    cones = []
    for c in fan.fan_cones:
        cones.append(
            {
                "rays": list(c.ray_indices),
                "triangulation": c.triangulation.to_data(),
                "fine": c.triangulation.is_fine,
                "gkz": [format_rational(x) for x in c.triangulation.gkz_vector()],
                "facets": [
                    {"rays": sorted(f.rays), "normal": list(f.normal), "circuit": list(f.circuit), "neighbour": f.neighbour}
                    for f in c.facets
                ],
            }
        )
    return {
        "format": FORMAT,
        "generator": f"hyperfan {__version__}",
        "command": command,
        "kind": "planar",
        "points": fan.config.to_data(),
        "ambient_dim": fan.ambient_dim,
        "support": "complete",
        "lineality": [list(v) for v in fan.lineality],
        "ray_representatives": "orthogonal projection onto the complement of the lineality space, primitive integer",
        "rays": [list(r) for r in fan.rays],
        "maximal_cones": [list(c.ray_indices) for c in fan.fan_cones],
        "f_vector": list(fan.f_vector),
        "f_vector_convention": "cones modulo the lineality space, of dimension 1 .. ambient_dim - 3",
        "gkz_scale": "normalised volume (twice the Euclidean area)",
        "regular_triangulations": fan.num_regular,
        "fine_regular_triangulations": fan.num_fine_regular,
        "cones": cones,
    }


# -- reading ---------------------------------------------------------------------------------


def vectors(value: Any, what: str, name: str) -> list[list[Any]]:
    if not isinstance(value, list) or not all(isinstance(v, list) for v in value):
        raise FormatError(f"{name}: {what} must be a list of vectors")
    return [[parse_rational(x, what=f"{what} entry") for x in v] for v in value]


def index_lists(value: Any, what: str, name: str) -> list[list[int]]:
    if not isinstance(value, list) or not all(isinstance(c, list) and all(isinstance(i, int) and not isinstance(i, bool) for i in c) for c in value):
        raise FormatError(f"{name}: {what} must be a list of lists of ray indices")
    return value


def support_from_data(value: Any, dim: int, name: str) -> Any:
    if value is None or value in ("complete", "orthant"):
        return value
    if value == "none":
        return None
    if isinstance(value, dict):
        inequalities = vectors(value.get("inequalities", []), "support inequalities", name)
        equations = vectors(value.get("equations", []), "support equations", name)
        return Cone.from_inequalities(inequalities, equations, ambient_dim=dim)
    if isinstance(value, list):
        return Cone.from_inequalities(vectors(value, "support inequalities", name), ambient_dim=dim)
    raise FormatError(f'{name}: "support" must be "complete", "orthant", "none" or {{"inequalities": ..., "equations": ...}}')


def fan_from_data(data: dict[str, Any], name: str = "<data>") -> Fan:
    """The fan of a ``hyperfan-fan/1`` object: a surface fan, a planar fan or a plain fan
    with its claimed ``support`` (see the module docstring)."""
    for key in ("ambient_dim", "rays", "maximal_cones"):
        if key not in data:
            raise FormatError(f'{name}: the fan file has no "{key}"')
    dim = data["ambient_dim"]
    if not isinstance(dim, int) or isinstance(dim, bool) or dim < 0:
        raise FormatError(f'{name}: "ambient_dim" must be a non-negative integer')
    check_dimension(dim, name)
    try:
        if isinstance(data.get("cones"), list) and data.get("surface") is not None:
            return _surface_fan(data)
        if isinstance(data.get("cones"), list) and data.get("kind") == "planar":
            return _planar_fan(data)
    except (KeyError, TypeError, ValueError, IndexError) as error:
        if isinstance(error, FormatError):
            raise
        raise FormatError(f"{name}: a secondary fan's cones are malformed ({type(error).__name__}: {error})") from None
    fan = Fan(
        vectors(data["rays"], "rays", name),
        index_lists(data["maximal_cones"], "maximal_cones", name),
        vectors(data.get("lineality", []), "lineality", name),
        ambient_dim=dim,
    )
    fan.support = support_from_data(data.get("support"), dim, name)
    return fan


def _surface_fan(data: dict[str, Any]) -> Fan:
    from ..secondary.records import triangulation_of
    from ..secondary.traversal import SurfaceFan
    from ..surface.formats import from_data

    surface = from_data(data["surface"])
    n = surface.num_punctures
    rays = [tuple(int(x) for x in r) for r in data["rays"]]
    index = {r: i for i, r in enumerate(rays)}
    cones = []
    for c in data["cones"]:
        facets = [
            FanFacet(frozenset(f["rays"]), tuple(f["normal"]), f["neighbour"], tuple(f["weakly_delaunay"]), tuple(f.get("flips", ())))
            for f in c["facets"]
        ]
        cone = Cone([rays[i] for i in c["rays"]], (), [f.normal for f in facets], n)
        cones.append(FanCone(cone, tuple(index[r] for r in cone.rays), facets, triangulation_of(c["triangulation"], surface.backend), tuple(c["removed_edges"])))
    return SurfaceFan(surface, rays, cones)


def _planar_fan(data: dict[str, Any]) -> Fan:
    from ..planar.fan import PlanarFan, quotient_ray
    from ..planar.formats import points_from_data
    from ..planar.triangulation import Triangulation

    config = points_from_data({"points": data["points"]})
    n = config.num_points
    rays = [tuple(int(x) for x in r) for r in data["rays"]]
    cones = []
    for c in data["cones"]:
        facets = [FanFacet(frozenset(f["rays"]), tuple(f["normal"]), f["neighbour"], circuit=tuple(f["circuit"])) for f in c["facets"]]
        ray_ids = tuple(c["rays"])
        cone = Cone([rays[i] for i in ray_ids], config.lineality, [f.normal for f in facets], n)
        cones.append(FanCone(cone, ray_ids, facets, Triangulation(config, c["triangulation"], check=False)))
    return PlanarFan(config, rays, [quotient_ray(config, r) for r in rays], cones)


# -- reading one cone at a time (verify at scale) -----------------------------------------------


class _Pieces:
    """One JSON document read from a file a piece at a time: values are decoded by the
    standard library's decoder (``raw_decode``) from a buffer that holds the rest of the
    current value only.  Written here because the standard library decodes a document whole,
    and a fan file of 10^5 cones decodes to a few GiB of Python objects; the only structure
    read by hand is the top-level object and one array in it (``{``, keys, ``:``, ``,``,
    ``[``, ``]``, ``}``).  Any irregularity raises ``ValueError`` (malformed JSON, and what
    the standard decoder raises)."""

    PIECE = 1 << 20
    SPACE = re.compile(r"[ \t\n\r]*")

    def __init__(self, handle: IO[str]):
        self.handle, self.text, self.at, self.done = handle, "", 0, False
        self.decoder = json.JSONDecoder()

    def _more(self) -> bool:
        if self.done:
            return False
        piece = self.handle.read(max(self.PIECE, len(self.text) - self.at))
        if not piece:
            self.done = True
            return False
        self.text, self.at = self.text[self.at :] + piece, 0
        return True

    def peek(self) -> str:
        """The next character that is not white space ('' at the end)."""
        while True:
            self.at = self.SPACE.match(self.text, self.at).end()
            if self.at < len(self.text):
                return self.text[self.at]
            if not self._more():
                return ""

    def take(self, char: str) -> None:
        if self.peek() != char:
            raise ValueError(f"expected {char!r}")
        self.at += 1

    def value(self) -> Any:
        self.peek()
        while True:
            try:
                value, end = self.decoder.raw_decode(self.text, self.at)
            except json.JSONDecodeError:
                if not self._more():
                    raise
                continue
            if end < len(self.text) or not self._more():  # a number may go on in the next piece
                check_digits(self.text[self.at : end] if end - self.at > LIMITS.digits else "", "the fan file")
                self.at = end
                return value

    def separated(self, close: str) -> Iterator[None]:
        """Once per element of the open array or object, up to ``close``."""
        if self.peek() == close:
            self.at += 1
            return
        while True:
            yield
            following = self.peek()
            self.at += 1
            if following == close:
                return
            if following != ",":
                raise ValueError(f"expected ',' or {close!r}")


def _secondary(head: dict[str, Any]) -> bool:
    """Whether the keys read so far are those of a secondary fan (surface or planar), whose
    cones are read from ``cones``."""
    return head.get("surface") is not None or head.get("kind") == "planar"


def cones_of_file(path: str | Path) -> tuple[dict[str, Any], Iterator[tuple[list[int], Any]]]:
    """A ``hyperfan-fan/1`` file's keys other than the per-cone records, and an iterator over
    its maximal cones, one at a time: per cone the indices of its rays into ``rays`` and the
    facets it records (``(normal, ray indices)``, ``None`` for a plain fan), the cones of
    :func:`fan_from_data` (``cones`` for a surface or planar fan, else ``maximal_cones``).
    Memory: the keys before ``cones`` and one cone record; a surface or planar fan's
    ``maximal_cones`` and ``boundary_facets`` (which repeat ``cones``) are only counted.
    ``ValueError`` (or ``KeyError``, ``TypeError``) for anything irregular: the caller then
    reads the file whole (:func:`hyperfan.io.read_fan`), which says what is wrong."""
    handle = Path(path).open(encoding="utf-8")
    pieces = _Pieces(handle)
    head: dict[str, Any] = {}
    members = pieces.separated("}")
    try:
        pieces.take("{")
        for _ in members:
            key = pieces.value()
            pieces.take(":")
            if key == "cones" and isinstance(head.get("rays"), list) and _secondary(head):
                break
            if key in head or not isinstance(key, str):
                raise ValueError(f"the key {key!r} twice")
            if key in ("maximal_cones", "boundary_facets") and _secondary(head):
                # a secondary fan's cones are read from "cones": these lists are decoded (so
                # checked) one element at a time, and only counted
                pieces.take("[")
                head[key] = sum(1 for _ in pieces.separated("]") if pieces.value() is not None)
                continue
            head[key] = pieces.value()
        else:
            handle.close()
            if head.get("format") != FORMAT or isinstance(head.get("cones"), list) and _secondary(head):
                raise ValueError("not a fan file read here")
            return head, ((c, None) for c in index_lists(head["maximal_cones"], "maximal_cones", str(path)))
    except BaseException:
        handle.close()
        raise
    if head.get("format") != FORMAT:
        handle.close()
        raise ValueError("not a hyperfan-fan/1 file")

    # what fan_from_data reads of each cone and facet must be there (verify judges the rest)
    cone_keys, facet_keys = (("triangulation",), ("neighbour", "circuit")) if head.get("kind") == "planar" and head.get("surface") is None else (
        ("triangulation", "removed_edges"), ("neighbour", "weakly_delaunay"))

    def records() -> Iterator[tuple[list[int], Any]]:
        with handle:
            pieces.take("[")
            for _ in pieces.separated("]"):
                cone = pieces.value()
                for key in cone_keys:
                    cone[key]
                for f in cone["facets"]:
                    for key in facet_keys:
                        f[key]
                yield cone["rays"], [(f["normal"], f["rays"]) for f in cone["facets"]]
            for _ in members:  # the keys after the cones may not change what the cones mean
                key = pieces.value()
                pieces.take(":")
                if key in head or key in ("surface", "kind", "lineality", "support", "rays", "ambient_dim"):
                    raise ValueError(f"the key {key!r} after the cones")
                pieces.value()
            if pieces.peek():
                raise ValueError("text after the fan")

    return head, records()

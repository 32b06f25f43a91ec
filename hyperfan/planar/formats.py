"""Planar files: point configurations in, secondary fans out (hyperfan, polymake, gfan),
and readers for the peers' answers (gfan, polymake, TOPCOM) used to cross-check.

POINTS files: one point per line, ``x y`` (integers, fractions ``7/5`` or exact decimals,
separated by spaces or a comma), ``#`` starts a comment; or JSON ``{"points": [["0", "0"],
...]}``.

>>> config = points_from_text("# a square\\n0 0\\n1 0\\n0 1\\n1/1 1  # the last corner\\n")
>>> config.num_points, config.to_data()[3]
(4, ['1', '1'])
>>> points_from_text("0 0\\n1\\n", "square.txt")
Traceback (most recent call last):
...
hyperfan.errors.FormatError: square.txt, line 2: expected two coordinates "x y", found 1

Fan files: ``hyperfan-fan/1`` (the schema of the surface fans, ``support: "complete"``,
see ``docs/planar.md``), polymake's JSON ``fan::PolyhedralFan<Rational>`` and gfan's text
format (``gfan _secondaryfan``).  All three list the same rays: primitive integer
representatives, orthogonal to the lineality space, sorted.
"""

from __future__ import annotations

import json
import re
from fractions import Fraction
from pathlib import Path
from typing import Any, Iterable, Sequence

from .. import __version__
from ..errors import FormatError, NumberError, PointConfigurationError
from ..files import written
from ..numbers import format_rational, primitive_integer_vector
from ..numbers.linalg import kernel, project_orthogonally
from .fan import PlanarFan
from .points import PointConfiguration

FORMAT = "hyperfan-fan/1"
FAN_FORMATS = ("hyperfan", "polymake", "gfan")
POLYMAKE_NAMESPACE = {"polymake": ["https://polymake.org", "4.6"]}

__all__ = [
    "FAN_FORMATS",
    "read_points",
    "points_from_text",
    "points_from_data",
    "fan_to_data",
    "fan_to_polymake",
    "fan_to_gfan",
    "write_fan",
    "read_gfan_fan",
    "read_polymake_fan",
    "read_topcom_triangulations",
    "cone_sets_modulo",
]


# -- points in ---------------------------------------------------------------------------------


def points_from_text(text: str, source: str = "points") -> PointConfiguration:
    points = []
    for number, line in enumerate(text.splitlines(), start=1):
        content = line.split("#", 1)[0].replace(",", " ").split()
        if not content:
            continue
        if len(content) != 2:
            raise FormatError(f'{source}, line {number}: expected two coordinates "x y", found {len(content)}')
        points.append(content)
        for token in content:
            if not re.fullmatch(r"[-+]?(\d+(/\d+)?|\d*\.\d+|\d+\.)", token):
                raise FormatError(f"{source}, line {number}: {token!r} is not an exact number (integer, fraction or decimal)")
    return _configuration(points, source)


def points_from_data(data: Any, source: str = "points") -> PointConfiguration:
    if not isinstance(data, dict) or "points" not in data:
        raise FormatError(f'{source}: expected a JSON object with the key "points"')
    points = data["points"]
    if not isinstance(points, list):
        raise FormatError(f'{source}: "points" must be a list of [x, y] pairs')
    return _configuration(points, source)


def _configuration(points: list, source: str) -> PointConfiguration:
    try:
        return PointConfiguration(points)
    except (PointConfigurationError, NumberError) as error:
        raise type(error)(f"{source}: {error}") from None


def read_points(path: str | Path) -> PointConfiguration:
    """A point configuration from a POINTS file (text or JSON, told apart by the first
    character)."""
    try:
        text = Path(path).read_text()
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    if text.lstrip().startswith("{"):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise FormatError(f"{path}: malformed JSON at line {error.lineno}: {error.msg}") from None
        return points_from_data(data, str(path))
    return points_from_text(text, str(path))


# -- fans out ----------------------------------------------------------------------------------


def fan_to_data(fan: PlanarFan, command: str | None = None) -> dict[str, Any]:
    """The fan as a ``hyperfan-fan/1`` object (see ``docs/planar.md``)."""
    cones = []
    for c in fan.maximal_cones:
        cones.append(
            {
                "rays": list(c.ray_indices),
                "triangulation": c.triangulation.to_data(),
                "fine": c.is_fine,
                "gkz": [format_rational(x) for x in c.gkz_vector()],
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
        "maximal_cones": [list(c.ray_indices) for c in fan.maximal_cones],
        "f_vector": list(fan.f_vector),
        "f_vector_convention": "cones modulo the lineality space, of dimension 1 .. ambient_dim - 3",
        "gkz_scale": "normalised volume (twice the Euclidean area)",
        "regular_triangulations": fan.num_regular,
        "fine_regular_triangulations": fan.num_fine_regular,
        "cones": cones,
    }


def fan_to_polymake(fan: PlanarFan) -> dict[str, Any]:
    """The fan as polymake's JSON ``fan::PolyhedralFan<Rational>`` (polymake 4.6)."""
    return {
        "_ns": POLYMAKE_NAMESPACE,
        "_type": "fan::PolyhedralFan<Rational>",
        "FAN_AMBIENT_DIM": fan.ambient_dim,
        "RAYS": [[str(x) for x in r] for r in fan.rays] if fan.rays else [{"cols": fan.ambient_dim}],
        "LINEALITY_SPACE": [[str(x) for x in v] for v in fan.lineality],
        "LINEALITY_DIM": len(fan.lineality),
        "MAXIMAL_CONES": [list(c.ray_indices) for c in fan.maximal_cones] + [{"cols": len(fan.rays)}],
        "N_RAYS": len(fan.rays),
        "N_MAXIMAL_CONES": len(fan.maximal_cones),
    }


def fan_to_gfan(fan: PlanarFan) -> str:
    """The fan in gfan's text format, as ``gfan _secondaryfan`` prints it (same rays, same
    lineality and orthogonal complement bases; cones of one dimension sorted
    lexicographically)."""
    n, lin = fan.ambient_dim, len(fan.lineality)
    by_dim: dict[int, list[tuple[int, ...]]] = {lin: [()]}
    for face, dim in fan.faces.items():
        by_dim.setdefault(dim + lin, []).append(tuple(sorted(face)))
    simplicial = all(len(face) == dim for face, dim in fan.faces.items())

    def rows(vectors: Iterable[Sequence[int]]) -> list[str]:
        return [" ".join(map(str, v)) for v in vectors]

    def cone_lines(groups: dict[int, list[tuple[int, ...]]]) -> list[str]:
        lines = []
        for dim in sorted(groups):
            for k, cone in enumerate(sorted(groups[dim])):
                text = "{" + " ".join(map(str, cone)) + "}"
                lines.append(f"{text}\t# Dimension {dim}" if k == 0 else text)
        return lines

    maximal = {n: [tuple(c.ray_indices) for c in fan.maximal_cones]}
    sections = [
        ("AMBIENT_DIM", [str(n)]),
        ("DIM", [str(n)]),
        ("LINEALITY_DIM", [str(lin)]),
        ("RAYS", [f"{text}\t# {k}" for k, text in enumerate(rows(fan.rays))]),
        ("N_RAYS", [str(len(fan.rays))]),
        ("LINEALITY_SPACE", rows(fan.lineality)),
        ("ORTH_LINEALITY_SPACE", rows(kernel(list(fan.lineality), n))),
        ("F_VECTOR", [" ".join(map(str, (1, *fan.f_vector)))]),
        ("SIMPLICIAL", [str(int(simplicial))]),
        ("PURE", ["1"]),
        ("CONES", cone_lines(by_dim)),
        ("MAXIMAL_CONES", cone_lines(maximal)),
    ]
    out = ["_application fan", "_version 2.2", "_type SymmetricFan", ""]
    for name, lines in sections:
        out.extend([name, *lines, ""])
    return "\n".join(out[:-1]) + "\n"


def write_fan(fan: PlanarFan, path: str | Path, format: str = "hyperfan", command: str | None = None) -> None:
    """Write the fan file atomically (a temporary file renamed into place)."""
    if format not in FAN_FORMATS:
        raise FormatError(f"unknown fan format {format!r}; choose one of {', '.join(FAN_FORMATS)}")
    with written(path) as handle:
        if format == "gfan":
            handle.write(fan_to_gfan(fan))
        else:
            data = fan_to_data(fan, command) if format == "hyperfan" else fan_to_polymake(fan)
            json.dump(data, handle, separators=(",", ":"))
            handle.write("\n")


# -- the peers' answers in ---------------------------------------------------------------------


def _sections(text: str) -> dict[str, list[str]]:
    sections: dict[str, list[str]] = {}
    current: list[str] | None = None
    for line in text.splitlines():
        content = line.split("#", 1)[0].strip()
        if re.fullmatch(r"[A-Z_]+", content):
            current = sections.setdefault(content, [])
        elif content and current is not None:
            current.append(content)
    return sections


def read_gfan_fan(text: str) -> tuple[list[tuple[int, ...]], list[tuple[int, ...]], list[tuple[int, ...]]]:
    """Rays, lineality basis and maximal cones (ray index tuples) of a gfan fan file."""
    sections = _sections(text)
    if "RAYS" not in sections or "MAXIMAL_CONES" not in sections:
        raise FormatError("not a gfan fan: RAYS or MAXIMAL_CONES missing")
    rays = [tuple(int(x) for x in line.split()) for line in sections["RAYS"]]
    lineality = [tuple(int(x) for x in line.split()) for line in sections.get("LINEALITY_SPACE", [])]
    cones = [tuple(int(x) for x in line.strip("{}").split()) for line in sections["MAXIMAL_CONES"]]
    return rays, lineality, cones


def read_polymake_fan(data: dict[str, Any]) -> tuple[list[tuple[Fraction, ...]], list[tuple[Fraction, ...]], list[tuple[int, ...]]]:
    """Rays, lineality basis and maximal cones of a polymake JSON ``PolyhedralFan`` (dense
    or sparse matrices)."""
    dim = int(data["FAN_AMBIENT_DIM"])

    def matrix(rows: list) -> list[tuple[Fraction, ...]]:
        result = []
        for row in rows:
            if isinstance(row, dict):
                if set(row) == {"cols"}:
                    continue
                dense = [Fraction(0)] * dim
                for key, value in row.items():
                    if key != "cols":
                        dense[int(key)] = Fraction(value)
                result.append(tuple(dense))
            else:
                result.append(tuple(Fraction(x) for x in row))
        return result

    cones = [tuple(c) for c in data["MAXIMAL_CONES"] if not isinstance(c, dict)]
    return matrix(data.get("RAYS", [])), matrix(data.get("LINEALITY_SPACE", [])), cones


def read_topcom_triangulations(text: str) -> list[tuple[tuple[int, int, int], ...]]:
    """The triangulations ``T[i] := {{0,1,2},...};`` of TOPCOM's output, canonical."""
    result = []
    for line in text.splitlines():
        if ":=" not in line:
            continue
        body = line.split(":=", 1)[1]
        triangles = re.findall(r"\{(\d+),(\d+),(\d+)\}", body.replace(" ", ""))
        result.append(tuple(sorted(tuple(sorted(int(x) for x in t)) for t in triangles)))
    return result


def cone_sets_modulo(rays: Sequence[Sequence[Any]], cones: Iterable[Sequence[int]], lineality: Sequence[Sequence[int]]) -> set[frozenset[tuple[int, ...]]]:
    """Maximal cones as sets of ray representatives modulo ``lineality``: each ray projected
    orthogonally onto the complement and made primitive (for comparing fans exactly)."""
    integral = [primitive_integer_vector(r) for r in rays]
    projected = project_orthogonally(integral, lineality)
    return {frozenset(projected[i] for i in cone) for cone in cones}

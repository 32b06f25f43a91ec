"""Reading and writing fans: hyperfan's JSON, polymake's JSON ``PolyhedralFan``, gfan's text.

``read_fan(path)`` recognises the format by content and returns a :class:`FanFile`: the
:class:`~.fan.Fan` and the support the file claims (``"complete"``, ``"orthant"``, a
:class:`~.cone.Cone`, or ``None`` when the file says nothing).

hyperfan (``"format": "hyperfan-fan/1"``, what ``hyperfan fan`` writes): ``ambient_dim``,
``rays`` (integer or rational-string vectors), ``maximal_cones`` (ray index lists), optional
``lineality`` (vectors) and ``support`` (``"complete"``, ``"orthant"`` or
``{"inequalities": [...], "equations": [...]}``).  Every other key is ignored.

polymake (4.6): a JSON object with ``"_type": "fan::PolyhedralFan<Rational>"`` and
``"_ns"``; ``RAYS`` (or ``INPUT_RAYS``) as rows of rational strings, ``MAXIMAL_CONES`` (or
``INPUT_CONES``) as index lists, ``LINEALITY_SPACE`` (or ``INPUT_LINEALITY``); matrices may
end with a ``{"cols": n}`` entry and have sparse rows ``{"2": "1/3"}``.  polymake refuses a
file without ``_type``, so we always write it.  A ``topaz::HyperbolicSurface`` file is read
through its ``SECONDARY_FAN``.  ``COMPLETE: true`` is taken as the claimed support.

gfan (what ``gfan _secondaryfan`` prints): blocks ``NAME`` followed by lines up to a blank
line; ``RAYS`` integer rows (``# 3`` comments), ``LINEALITY_SPACE``, ``MAXIMAL_CONES`` as
``{0 1 2}``, ``AMBIENT_DIM``.

>>> from hyperfan.polyhedra.fan import Fan
>>> fan = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])
>>> parse_fan(to_gfan_text(fan)).fan == fan == parse_fan(to_polymake_text(fan)).fan
True
>>> parse_fan(to_hyperfan_text(fan, "complete")).support
'complete'
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Union

from ..errors import FormatError, InputError
from ..numbers import format_integer, format_rational, parse_rational
from ..numbers.text import json_dumps, json_loads
from .cone import Cone
from .fan import Fan

__all__ = ["FanFile", "read_fan", "parse_fan", "write_fan", "to_hyperfan_text", "to_polymake_text", "to_gfan_text", "FORMATS"]

FORMATS = ("hyperfan", "polymake", "gfan")
HYPERFAN_FORMAT = "hyperfan-fan/1"
Support = Union[str, Cone, None]


@dataclass(frozen=True)
class FanFile:
    """A fan as read from a file, the support the file claims, and the file's format."""

    fan: Fan
    support: Support
    format: str


def read_fan(path: str | Path) -> FanFile:
    """Read a fan file in any of the three formats (see the module docstring)."""
    try:
        text = Path(path).read_text()
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    except UnicodeDecodeError:
        raise FormatError(f"{path}: not a text file") from None
    return parse_fan(text, str(path))


def parse_fan(text: str, name: str = "<string>") -> FanFile:
    stripped = text.lstrip()
    try:
        if stripped.startswith("{"):
            try:
                data = json_loads(text)
            except json.JSONDecodeError as error:
                raise FormatError(f"{name}: malformed JSON at line {error.lineno}: {error.msg}") from None
            if not isinstance(data, dict):
                raise FormatError(f"{name}: a fan file is a JSON object")
            if data.get("format") == HYPERFAN_FORMAT:
                return _from_hyperfan(data, name)
            if "_type" in data or "SECONDARY_FAN" in data:
                return _from_polymake(data, name)
            raise FormatError(f'{name}: JSON, but neither a hyperfan fan ("format": "{HYPERFAN_FORMAT}") nor a polymake PolyhedralFan ("_type")')
        if re.search(r"^(RAYS|MAXIMAL_CONES)\s*$", text, re.MULTILINE):
            return _from_gfan(text, name)
    except FormatError:
        raise
    except InputError as error:
        raise FormatError(f"{name}: {error}") from None
    raise FormatError(f"{name}: not a fan file (hyperfan JSON, polymake JSON or gfan text)")


# -- hyperfan -------------------------------------------------------------------------------


def _vectors(value: Any, what: str, name: str) -> list[list[Any]]:
    if not isinstance(value, list) or not all(isinstance(v, list) for v in value):
        raise FormatError(f"{name}: {what} must be a list of vectors")
    return [[parse_rational(x, what=f"{what} entry") for x in v] for v in value]


def _index_lists(value: Any, what: str, name: str) -> list[list[int]]:
    if not isinstance(value, list) or not all(isinstance(c, list) and all(isinstance(i, int) and not isinstance(i, bool) for i in c) for c in value):
        raise FormatError(f"{name}: {what} must be a list of lists of ray indices")
    return value


def _from_hyperfan(data: dict[str, Any], name: str) -> FanFile:
    for key in ("ambient_dim", "rays", "maximal_cones"):
        if key not in data:
            raise FormatError(f'{name}: the fan file has no "{key}"')
    dim = data["ambient_dim"]
    if not isinstance(dim, int) or isinstance(dim, bool) or dim < 0:
        raise FormatError(f'{name}: "ambient_dim" must be a non-negative integer')
    fan = Fan(
        _vectors(data["rays"], "rays", name),
        _index_lists(data["maximal_cones"], "maximal_cones", name),
        _vectors(data.get("lineality", []), "lineality", name),
        ambient_dim=dim,
    )
    return FanFile(fan, _support_from_data(data.get("support"), dim, name), "hyperfan")


def _support_from_data(value: Any, dim: int, name: str) -> Support:
    if value is None or value in ("complete", "orthant"):
        return value
    if value == "none":
        return None
    if isinstance(value, dict):
        inequalities = _vectors(value.get("inequalities", []), "support inequalities", name)
        equations = _vectors(value.get("equations", []), "support equations", name)
        return Cone.from_inequalities(inequalities, equations, ambient_dim=dim)
    if isinstance(value, list):
        return Cone.from_inequalities(_vectors(value, "support inequalities", name), ambient_dim=dim)
    raise FormatError(f'{name}: "support" must be "complete", "orthant", "none" or {{"inequalities": ..., "equations": ...}}')


def _support_to_data(support: Support) -> Any:
    if support is None or isinstance(support, str):
        return support
    return {"inequalities": [list(a) for a in support.facets], "equations": [list(e) for e in support.equations]}


def fan_to_data(fan: Fan, support: Support = None) -> dict[str, Any]:
    """Our JSON for a fan (the keys the verifier reads)."""
    data: dict[str, Any] = {
        "format": HYPERFAN_FORMAT,
        "ambient_dim": fan.ambient_dim,
        "rays": [list(r) for r in fan.rays],
        "maximal_cones": [sorted(c) for c in fan.cone_rays],
    }
    if fan.lineality:
        data["lineality"] = [list(v) for v in fan.lineality]
    if support is not None:
        data["support"] = _support_to_data(support)
    return data


def to_hyperfan_text(fan: Fan, support: Support = None) -> str:
    return json_dumps(fan_to_data(fan, support), separators=(",", ":")) + "\n"


# -- polymake -------------------------------------------------------------------------------


def _polymake_matrix(value: Any, what: str, name: str) -> tuple[list[list[Any]], Optional[int]]:
    """Rows of a polymake matrix (dense or sparse rows, optional trailing ``{"cols": n}``)."""
    if not isinstance(value, list):
        raise FormatError(f"{name}: polymake property {what} is not a matrix")
    cols = None
    rows = []
    for row in value:
        if isinstance(row, dict) and set(row) == {"cols"}:
            cols = row["cols"]
        else:
            rows.append(row)
    result = []
    for row in rows:
        if isinstance(row, dict):
            if cols is None:
                raise FormatError(f"{name}: sparse row in {what} without a \"cols\" entry")
            dense: list[Any] = [0] * cols
            for key, x in row.items():
                if key == "cols":
                    continue
                dense[int(key)] = parse_rational(x, what=f"{what} entry")
            result.append(dense)
        elif isinstance(row, list):
            result.append([parse_rational(x, what=f"{what} entry") for x in row])
        else:
            raise FormatError(f"{name}: unexpected row {row!r} in {what}")
    return result, cols


def _polymake_sets(value: Any, what: str, name: str) -> list[list[int]]:
    if not isinstance(value, list):
        raise FormatError(f"{name}: polymake property {what} is not a list of sets")
    sets = [row for row in value if not (isinstance(row, dict) and set(row) == {"cols"})]
    return _index_lists(sets, what, name)


def _from_polymake(data: dict[str, Any], name: str) -> FanFile:
    kind = str(data.get("_type", ""))
    if "SECONDARY_FAN" in data and "PolyhedralFan" not in kind:
        data = data["SECONDARY_FAN"]
        kind = "fan::PolyhedralFan"
    if "PolyhedralFan" not in kind:
        raise FormatError(f"{name}: a polymake object of type {kind!r}, not a fan::PolyhedralFan")
    rays_key, cones_key, lin_key = ("RAYS", "MAXIMAL_CONES", "LINEALITY_SPACE")
    if "RAYS" not in data or "MAXIMAL_CONES" not in data:
        rays_key, cones_key, lin_key = ("INPUT_RAYS", "INPUT_CONES", "INPUT_LINEALITY")
    if rays_key not in data or cones_key not in data:
        raise FormatError(f"{name}: the polymake fan has neither RAYS and MAXIMAL_CONES nor INPUT_RAYS and INPUT_CONES")
    rays, ray_cols = _polymake_matrix(data[rays_key], rays_key, name)
    lineality, lin_cols = _polymake_matrix(data.get(lin_key, []), lin_key, name)
    dim = data.get("FAN_AMBIENT_DIM")
    if dim is None:
        dim = len(rays[0]) if rays else (ray_cols if ray_cols is not None else lin_cols)
    if not isinstance(dim, int):
        raise FormatError(f"{name}: cannot tell the ambient dimension (no FAN_AMBIENT_DIM)")
    fan = Fan(rays, _polymake_sets(data[cones_key], cones_key, name), lineality, ambient_dim=dim)
    support = "complete" if data.get("COMPLETE") is True else None
    return FanFile(fan, support, "polymake")


def to_polymake_text(fan: Fan) -> str:
    """A JSON file that polymake 4.6 loads as a ``fan::PolyhedralFan<Rational>``."""
    n = fan.ambient_dim
    data = {
        "_type": "fan::PolyhedralFan<Rational>",
        "_ns": {"polymake": ["https://polymake.org", "4.6"]},
        "FAN_AMBIENT_DIM": n,
        "RAYS": [[format_rational(x) for x in r] for r in fan.rays] or [{"cols": n}],
        "MAXIMAL_CONES": [sorted(c) for c in fan.cone_rays] + [{"cols": len(fan.rays)}],
        "LINEALITY_SPACE": [[format_rational(x) for x in v] for v in fan.lineality] or [{"cols": n}],
    }
    return json_dumps(data, separators=(",", ":")) + "\n"


# -- gfan -----------------------------------------------------------------------------------


def _gfan_blocks(text: str) -> dict[str, list[str]]:
    blocks: dict[str, list[str]] = {}
    current: Optional[list[str]] = None
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            if raw.strip() == "":
                current = None
            continue
        if line.startswith("_"):
            current = None
            continue
        if re.fullmatch(r"[A-Z][A-Z0-9_]*", line):
            current = blocks.setdefault(line, [])
            continue
        if current is None:
            raise FormatError(f"gfan text: line {raw!r} outside a block")
        current.append(line)
    return blocks


def _from_gfan(text: str, name: str) -> FanFile:
    try:
        blocks = _gfan_blocks(text)
    except FormatError as error:
        raise FormatError(f"{name}: {error}") from None
    if "RAYS" not in blocks or "MAXIMAL_CONES" not in blocks:
        raise FormatError(f"{name}: gfan fan without RAYS or MAXIMAL_CONES")

    def rows(key: str) -> list[list[Any]]:
        return [[parse_rational(x, what=f"{key} entry") for x in line.split()] for line in blocks.get(key, [])]

    cones = []
    for line in blocks["MAXIMAL_CONES"]:
        match = re.fullmatch(r"\{([0-9\s]*)\}", line)
        if not match:
            raise FormatError(f"{name}: cannot read the cone {line!r} (expected {{0 1 2}})")
        cones.append([int(x) for x in match.group(1).split()])
    dim_lines = blocks.get("AMBIENT_DIM", [])
    dim = int(dim_lines[0]) if dim_lines else None
    fan = Fan(rows("RAYS"), cones, rows("LINEALITY_SPACE"), ambient_dim=dim)
    return FanFile(fan, None, "gfan")


def to_gfan_text(fan: Fan) -> str:
    """gfan's text format (as ``gfan _secondaryfan`` prints it), for a valid fan."""
    lattice = fan.face_lattice

    def vec(v: tuple[int, ...]) -> str:
        return " ".join(map(format_integer, v))

    orth = _orthogonal_basis(fan)
    out = ["_application fan", "_version 2.2", "_type PolyhedralFan", ""]
    out += ["AMBIENT_DIM", str(fan.ambient_dim), "", "DIM", str(fan.dim), "", "LINEALITY_DIM", str(fan.lineality_dim), ""]
    out += ["RAYS", *(f"{vec(r)}\t# {i}" for i, r in enumerate(fan.rays)), "", "N_RAYS", str(len(fan.rays)), ""]
    out += ["LINEALITY_SPACE", *(vec(v) for v in fan.lineality), "", "ORTH_LINEALITY_SPACE", *(vec(v) for v in orth), ""]
    out += ["F_VECTOR", " ".join(str(x) for x in lattice.f_vector), ""]
    out += ["SIMPLICIAL", str(int(fan.is_simplicial)), "", "PURE", str(int(fan.is_pure)), ""]
    out.append("CONES")
    last = None
    for face, d in zip(lattice.faces, lattice.dims):
        label = f"\t# Dimension {d}" if d != last else ""
        last = d
        out.append("{" + " ".join(str(i) for i in sorted(face)) + "}" + label)
    out += ["", "MAXIMAL_CONES"]
    last = None
    for cone, rays in sorted(zip(fan.maximal_cones, fan.cone_rays), key=lambda p: p[0].dim):
        label = f"\t# Dimension {cone.dim}" if cone.dim != last else ""
        last = cone.dim
        out.append("{" + " ".join(str(i) for i in sorted(rays)) + "}" + label)
    return "\n".join(out) + "\n"


def _orthogonal_basis(fan: Fan) -> tuple[tuple[int, ...], ...]:
    from ..numbers.linalg import kernel

    return kernel(fan.lineality, fan.ambient_dim) if fan.lineality else tuple(
        tuple(int(i == j) for j in range(fan.ambient_dim)) for i in range(fan.ambient_dim)
    )


# -- writing --------------------------------------------------------------------------------


def write_fan(fan: Fan, path: str | Path, format: str = "hyperfan", support: Support = None) -> None:
    """Write ``fan`` to ``path`` in ``format`` (``hyperfan``, ``polymake`` or ``gfan``)."""
    if format == "hyperfan":
        text = to_hyperfan_text(fan, support)
    elif format == "polymake":
        text = to_polymake_text(fan)
    elif format == "gfan":
        text = to_gfan_text(fan)
    else:
        raise InputError(f"unknown fan format {format!r}: use one of {', '.join(FORMATS)}")
    Path(path).write_text(text)

"""polymake's JSON fans (``fan::PolyhedralFan<Rational>``, polymake 4.6): one reader, one writer.

Reading: a JSON object with ``"_type": "fan::PolyhedralFan<Rational>"`` and ``"_ns"``;
``RAYS`` (or ``INPUT_RAYS``) as rows of rational strings, ``MAXIMAL_CONES`` (or
``INPUT_CONES``) as index lists, ``LINEALITY_SPACE`` (or ``INPUT_LINEALITY``); matrices may
end with a ``{"cols": n}`` entry and have sparse rows ``{"2": "1/3"}``.  A
``topaz::HyperbolicSurface`` file is read through its ``SECONDARY_FAN``.  The claimed
support is ``COMPLETE: true``, or the attachments ``SUPPORT_INEQUALITIES`` and
``SUPPORT_EQUATIONS`` (a cone: what hyperfan writes for a surface fan, the positive orthant).

Writing: polymake refuses a file without ``_type``, so it is always there; the fan's support
is recorded as above (polymake keeps attachments with the object and ignores them
otherwise, so ``check_fan`` and every property see the same fan).
"""

from __future__ import annotations

from typing import Any, Optional

from ..errors import FormatError
from ..limits import check_dimension
from ..numbers.text import json_dumps
from ..numbers import format_rational, parse_rational
from ..polyhedra.cone import Cone
from ..polyhedra.fan import Fan
from .fan_json import index_lists

__all__ = ["fan_from_polymake", "to_polymake_data", "to_polymake_text", "NAMESPACE"]

NAMESPACE = {"polymake": ["https://polymake.org", "4.6"]}
_MATRIX = "Matrix<Rational, NonSymmetric>"


def _matrix(value: Any, what: str, name: str) -> tuple[list[list[Any]], Optional[int]]:
    """Rows of a polymake matrix (dense or sparse rows, optional trailing ``{"cols": n}``)."""
    if not isinstance(value, list):
        raise FormatError(f"{name}: polymake property {what} is not a matrix")
    cols = None
    rows = []
    for row in value:
        if isinstance(row, dict) and set(row) == {"cols"}:
            cols = row["cols"]
            if not isinstance(cols, int) or isinstance(cols, bool) or cols < 0:
                raise FormatError(f"{name}: {what}: \"cols\" must be a whole number, not {cols!r}")
            check_dimension(cols, f"{name}: {what}", "number of columns")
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
                if not key.isdigit() or int(key) >= cols:
                    raise FormatError(f"{name}: sparse row {len(result)} of {what}: the column {key!r} is not one of 0..{cols - 1}")
                dense[int(key)] = parse_rational(x, what=f"{what} entry")
            result.append(dense)
        elif isinstance(row, list):
            result.append([parse_rational(x, what=f"{what} entry") for x in row])
        else:
            raise FormatError(f"{name}: unexpected row {row!r} in {what}")
    return result, cols


def _sets(value: Any, what: str, name: str) -> list[list[int]]:
    if not isinstance(value, list):
        raise FormatError(f"{name}: polymake property {what} is not a list of sets")
    return index_lists([row for row in value if not (isinstance(row, dict) and set(row) == {"cols"})], what, name)


def fan_from_polymake(data: dict[str, Any], name: str = "<data>") -> Fan:
    """The fan of a polymake JSON object, with its claimed :attr:`~Fan.support`."""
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
    rays, ray_cols = _matrix(data[rays_key], rays_key, name)
    lineality, lin_cols = _matrix(data.get(lin_key, []), lin_key, name)
    dim = data.get("FAN_AMBIENT_DIM")
    if dim is None:
        dim = len(rays[0]) if rays else (ray_cols if ray_cols is not None else lin_cols)
    if not isinstance(dim, int) or isinstance(dim, bool) or dim < 0:
        raise FormatError(f"{name}: cannot tell the ambient dimension (FAN_AMBIENT_DIM must be a whole number, not {dim!r})")
    check_dimension(dim, name)
    fan = Fan(rays, _sets(data[cones_key], cones_key, name), lineality, ambient_dim=dim)
    if data.get("COMPLETE") is True:
        fan.support = "complete"
    elif "SUPPORT_INEQUALITIES" in data or "SUPPORT_EQUATIONS" in data:
        inequalities = _matrix(data.get("SUPPORT_INEQUALITIES", []), "SUPPORT_INEQUALITIES", name)[0]
        equations = _matrix(data.get("SUPPORT_EQUATIONS", []), "SUPPORT_EQUATIONS", name)[0]
        support = Cone.from_inequalities(inequalities, equations, ambient_dim=dim)
        fan.support = "orthant" if support == Cone.orthant(dim) else support
    return fan


def _rows(vectors: Any, cols: int) -> list[Any]:
    return [[format_rational(x) for x in v] for v in vectors] or [{"cols": cols}]


def to_polymake_data(fan: Fan, support: Any = None) -> dict[str, Any]:
    """The JSON object polymake 4.6 loads as this ``fan::PolyhedralFan<Rational>``, with the
    support (``support``, else the fan's own) recorded as in the module docstring."""
    n = fan.ambient_dim
    data: dict[str, Any] = {
        "_ns": NAMESPACE,
        "_type": "fan::PolyhedralFan<Rational>",
        "FAN_AMBIENT_DIM": n,
        "RAYS": _rows(fan.rays, n),
        "LINEALITY_SPACE": _rows(fan.lineality, n),
        "LINEALITY_DIM": fan.lineality_dim,
        "MAXIMAL_CONES": [sorted(c) for c in fan.cone_rays] + [{"cols": len(fan.rays)}],
        "N_RAYS": len(fan.rays),
        "N_MAXIMAL_CONES": len(fan.cone_rays),
    }
    support = fan.support if support is None else support
    if support == "complete":
        data["COMPLETE"] = True
    elif support is not None:
        cone = Cone.orthant(n) if support == "orthant" else support
        data["SUPPORT_INEQUALITIES"] = _rows(cone.facets, n)
        data["SUPPORT_EQUATIONS"] = _rows(cone.equations, n)
        data["_attrs"] = {key: {"attachment": True, "_type": _MATRIX} for key in ("SUPPORT_INEQUALITIES", "SUPPORT_EQUATIONS")}
    return data


def to_polymake_text(fan: Fan, support: Any = None) -> str:
    return json_dumps(to_polymake_data(fan, support), separators=(",", ":")) + "\n"

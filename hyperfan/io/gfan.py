"""gfan's text fans (what ``gfan _secondaryfan`` prints): one reader, one writer.

Blocks ``NAME`` followed by lines up to a blank line; ``RAYS`` rows (``# 3`` comments),
``LINEALITY_SPACE``, ``MAXIMAL_CONES`` as ``{0 1 2}``, ``AMBIENT_DIM``.  gfan has no place
for a support, so hyperfan writes it as a comment line ``# support: orthant`` (``complete``,
or ``inequalities ... equations ...``) before the first block, which gfan skips and
:func:`fan_from_gfan` reads back.  The writer prints what gfan prints, block for block
(cones of one dimension sorted, the first of each dimension marked; the maximal cones in
the fan's order within each dimension, so that cone indices survive the round trip: the
secondary fans' order is gfan's).
"""

from __future__ import annotations

import re
from typing import Any, Iterable, Optional, Sequence

from ..errors import FormatError
from ..limits import check_dimension, load_json
from ..numbers.text import json_dumps
from ..numbers import format_integer, parse_rational
from ..numbers.linalg import kernel
from ..polyhedra.fan import Fan
from .fan_json import support_from_data, support_to_data

__all__ = ["fan_from_gfan", "to_gfan_text", "looks_like_gfan"]

_SUPPORT = "# support: "


def looks_like_gfan(text: str) -> bool:
    return re.search(r"^(RAYS|MAXIMAL_CONES)\s*$", text, re.MULTILINE) is not None


def _blocks(text: str) -> dict[str, list[str]]:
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


def fan_from_gfan(text: str, name: str = "<text>") -> Fan:
    """The fan of gfan's text, with the support of hyperfan's comment if there is one."""
    try:
        blocks = _blocks(text)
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
    dim = None
    if dim_lines:
        if len(dim_lines) != 1 or not re.fullmatch(r"[0-9]+", dim_lines[0]):
            raise FormatError(f"{name}: AMBIENT_DIM must be one whole number, not {' '.join(dim_lines)!r}")
        dim = int(dim_lines[0])
        check_dimension(dim, name)
    fan = Fan(rows("RAYS"), cones, rows("LINEALITY_SPACE"), ambient_dim=dim)
    for line in text.splitlines():
        if line.startswith(_SUPPORT):
            try:
                value = load_json(line[len(_SUPPORT):], name)
            except FormatError:
                raise FormatError(f"{name}: cannot read the support comment {line!r}") from None
            fan.support = support_from_data(value, fan.ambient_dim, name)
            break
    return fan


def to_gfan_text(fan: Fan, support: Any = None) -> str:
    """gfan's text of a valid fan, as ``gfan _secondaryfan`` prints it, with the support
    (``support``, else the fan's own) in a comment (see the module docstring)."""
    n, lin = fan.ambient_dim, fan.lineality_dim
    by_dim: dict[int, list[tuple[int, ...]]] = {lin: [()]}
    for face, dim in fan.faces.items():
        by_dim.setdefault(dim, []).append(tuple(sorted(face)))
    simplicial = all(len(face) == dim - lin for face, dim in fan.faces.items())

    def rows(vectors: Iterable[Sequence[int]]) -> list[str]:
        return [" ".join(map(format_integer, v)) for v in vectors]

    def cone_lines(groups: dict[int, list[tuple[int, ...]]], order: bool = True) -> list[str]:
        lines = []
        for dim in sorted(groups):
            for k, cone in enumerate(sorted(groups[dim]) if order else groups[dim]):
                text = "{" + " ".join(map(str, cone)) + "}"
                lines.append(f"{text}\t# Dimension {dim}" if k == 0 else text)
        return lines

    maximal: dict[int, list[tuple[int, ...]]] = {}
    for cone, rays in zip(fan.maximal_cones, fan.cone_rays):
        maximal.setdefault(cone.dim, []).append(tuple(sorted(rays)))
    orth = kernel(list(fan.lineality), n) if fan.lineality else tuple(tuple(int(i == j) for j in range(n)) for i in range(n))
    counts = [0] * (fan.dim - lin + 1)
    for d, cones in by_dim.items():
        counts[d - lin] = len(cones)
    sections = [
        ("AMBIENT_DIM", [str(n)]),
        ("DIM", [str(fan.dim)]),
        ("LINEALITY_DIM", [str(lin)]),
        ("RAYS", [f"{text}\t# {k}" for k, text in enumerate(rows(fan.rays))]),
        ("N_RAYS", [str(len(fan.rays))]),
        ("LINEALITY_SPACE", rows(fan.lineality)),
        ("ORTH_LINEALITY_SPACE", rows(orth)),
        ("F_VECTOR", [" ".join(map(str, counts))]),
        ("SIMPLICIAL", [str(int(simplicial))]),
        ("PURE", [str(int(fan.is_pure))]),
        ("CONES", cone_lines(by_dim)),
        ("MAXIMAL_CONES", cone_lines(maximal, order=False)),  # the fan's order within a dimension
    ]
    support = fan.support if support is None else support
    out = ["_application fan", "_version 2.2", "_type SymmetricFan", ""]
    if support is not None:
        out.insert(0, _SUPPORT + json_dumps(support_to_data(support), separators=(",", ":")))
    for name, lines in sections:
        out.extend([name, *lines, ""])
    return "\n".join(out[:-1]) + "\n"

"""Reading and writing decorated triangulations.

Three formats, all JSON (see ``docs/formats.md``):

``hyperfan``
    ``{"triangulation": "(0,1,2)(~0,~2,~1)", "lengths": ["1", "3/2", "2"]}``; lengths are
    indexed by edge label and written as exact strings (JSON integers are accepted, JSON
    floats refused).  An optional ``"punctures"`` lists, for each edge ``e``,
    ``[tail of e, tail of ~e]``; without it punctures follow the scanning rule.
``halfedges``
    The thesis' half-edge form: ``{"half_edges": [{"partner": 1, "successor": 2,
    "length": "1"}, ...]}``, half-edges numbered by their position; each half-edge names its
    partner (twin) and its successor in the triangle on its left; partners carry the same
    length.  An optional ``"puncture"`` per half-edge (at its tail) fixes the numbering.
``polymake``
    ``topaz::HyperbolicSurface``: ``{"DCEL": [[head(2i), head(2i+1), next(2i), next(2i+1)],
    ...], "PENNER_COORDINATES": [...]}``, also inside polymake's own JSON object file
    (``"_type": "topaz::HyperbolicSurface"``).  polymake's vertex labels (the heads) become
    the puncture numbering.  Half-edges ``2i, 2i+1`` are hyperfan's ``i, ~i``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

from ..errors import FormatError, InputError, LengthError, TriangulationError
from ..limits import load_json
from ..numbers import format_rational, parse_rational
from ..numbers.text import json_dumps
from .triangulation import DecoratedTriangulation, half_edge_label

__all__ = ["FORMATS", "detect_format", "from_data", "to_data", "read_surface", "write_surface", "dumps"]

FORMATS = ("hyperfan", "halfedges", "polymake")
POLYMAKE_TYPE = "topaz::HyperbolicSurface"


def detect_format(data: Any) -> str:
    """Which of :data:`FORMATS` a parsed JSON document is in."""
    if not isinstance(data, Mapping):
        raise FormatError(f"a surface file must hold a JSON object, not {type(data).__name__}")
    if "triangulation" in data:
        return "hyperfan"
    if "half_edges" in data:
        return "halfedges"
    if "DCEL" in data:
        return "polymake"
    raise FormatError(
        "cannot tell the surface format: expected a key 'triangulation' (hyperfan), "
        "'half_edges' (thesis' half-edges) or 'DCEL' (polymake)"
    )


def from_data(data: Any, backend: Any = None) -> DecoratedTriangulation:
    """A triangulation from a parsed JSON document of any of :data:`FORMATS`."""
    fmt = detect_format(data)
    return {"hyperfan": _from_hyperfan, "halfedges": _from_halfedges, "polymake": _from_polymake}[fmt](data, backend)


def to_data(t: DecoratedTriangulation, fmt: str = "hyperfan") -> dict[str, Any]:
    """The JSON document of ``t`` in format ``fmt``; reading it back gives ``t`` exactly."""
    if fmt == "hyperfan":
        return _to_hyperfan(t)
    if fmt == "halfedges":
        return _to_halfedges(t)
    if fmt == "polymake":
        return _to_polymake(t)
    raise FormatError(f"unknown surface format {fmt!r}; choose one of {', '.join(FORMATS)}")


def dumps(t: DecoratedTriangulation, fmt: str = "hyperfan") -> str:
    """The file text of ``t`` in format ``fmt`` (one JSON object; half-edges one per line)."""
    data = to_data(t, fmt)
    if fmt == "halfedges":
        rows = ",\n  ".join(json_dumps(r) for r in data["half_edges"])
        return '{"half_edges": [\n  ' + rows + "\n]}\n"
    return json_dumps(data) + "\n"


def read_surface(path: str | Path, backend: Any = None) -> DecoratedTriangulation:
    """Read a surface file (format detected from its content)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    except UnicodeDecodeError as error:
        raise FormatError(f"{path}: not a text file (byte {error.start} is not UTF-8); a surface file is JSON") from None
    data = load_json(text, str(path))
    try:
        return from_data(data, backend)
    except InputError as error:
        raise type(error)(f"{path}: {error}") from None


def write_surface(t: DecoratedTriangulation, path: str | Path, fmt: str = "hyperfan") -> None:
    """Write ``t`` atomically (:mod:`hyperfan.io.atomic`, a leaf module every layer that
    writes files uses)."""
    from ..io.atomic import atomic_write

    atomic_write(path, dumps(t, fmt))


# -- hyperfan -------------------------------------------------------------------------------


def _require(data: Mapping, key: str, kind: type, what: str) -> Any:
    if key not in data:
        raise FormatError(f"{what}: the key {key!r} is missing")
    value = data[key]
    if not isinstance(value, kind):
        raise FormatError(f"{what}: {key!r} must be a {kind.__name__}, not {type(value).__name__}")
    return value


def _from_hyperfan(data: Mapping, backend: Any) -> DecoratedTriangulation:
    text = _require(data, "triangulation", str, "hyperfan surface")
    lengths = _require(data, "lengths", list, "hyperfan surface")
    punctures = data.get("punctures")
    if punctures is not None and not isinstance(punctures, list):
        raise FormatError("hyperfan surface: 'punctures' must be a list of [tail of e, tail of ~e] per edge")
    return DecoratedTriangulation.from_string(text, lengths, punctures, backend)


def _to_hyperfan(t: DecoratedTriangulation) -> dict[str, Any]:
    return {
        "triangulation": t.cycle_string(),
        "lengths": [format_rational(x) for x in t.lengths],
        "punctures": [list(p) for p in t.punctures()],
    }


# -- the thesis' half-edges -----------------------------------------------------------------


def _from_halfedges(data: Mapping, backend: Any) -> DecoratedTriangulation:
    records = _require(data, "half_edges", list, "half-edge surface")
    count = len(records)
    partner, successor, tail = _halfedge_records(records)
    _check_halfedge_gluing(partner, successor)
    # label half-edges: edge k for the k-th partner pair in order, lower number forwards
    label: dict[int, int] = {}
    lengths: list[Any] = []
    for i in range(count):
        if i in label:
            continue
        e = len(lengths)
        label[i], label[partner[i]] = e, ~e
        a = parse_rational(records[i]["length"], backend, f"length of half-edge {i}")
        b = parse_rational(records[partner[i]]["length"], backend, f"length of half-edge {partner[i]}")
        if a <= 0:
            raise LengthError(f"length of half-edge {i} is {format_rational(a)}; Penner lengths must be positive")
        if a != b:
            raise TriangulationError(f"half-edges {i} and {partner[i]} are partners but have lengths {records[i]['length']} and {records[partner[i]]['length']}")
        lengths.append(records[i]["length"])
    faces, seen = [], set()
    for i in range(count):
        if i not in seen:
            face = (i, successor[i], successor[successor[i]])
            seen.update(face)
            faces.append(tuple(label[h] for h in face))
    punctures = None
    if any(x is not None for x in tail):
        if any(x is None for x in tail):
            raise TriangulationError("half-edge surface: give a 'puncture' for every half-edge or for none")
        by_label = {label[i]: tail[i] for i in range(count)}
        punctures = [[by_label[e], by_label[~e]] for e in range(len(lengths))]
    return DecoratedTriangulation(faces, lengths, punctures, backend)


def _halfedge_records(records: list) -> tuple[list[int], list[int], list[Any]]:
    """Partner, successor and puncture (or None) of every half-edge record, each checked to
    be there and to name a half-edge."""
    count = len(records)
    if count == 0 or count % 2:
        raise TriangulationError(f"half-edge surface: {count} half-edges cannot be paired into edges")
    partner: list[int] = []
    successor: list[int] = []
    tail: list[Any] = []
    for i, record in enumerate(records):
        if not isinstance(record, Mapping):
            raise FormatError(f"half-edge {i} must be an object with 'partner', 'successor' and 'length'")
        for key, into in (("partner", partner), ("successor", successor)):
            value = record.get(key)
            if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < count:
                raise TriangulationError(f"half-edge {i}: {key} {value!r} is not a half-edge number 0..{count - 1}")
            into.append(value)
        if "length" not in record:
            raise TriangulationError(f"half-edge {i} has no length")
        tail.append(record.get("puncture"))
    return partner, successor, tail


def _check_halfedge_gluing(partner: list[int], successor: list[int]) -> None:
    """Partners are an involution without fixed points and successors a permutation of order
    three on every half-edge (the faces are triangles)."""
    count = len(partner)
    for i in range(count):
        j = partner[i]
        if j == i:
            raise TriangulationError(f"half-edge {i} is its own partner; partners are the two different halves of an edge")
        if partner[j] != i:
            raise TriangulationError(f"half-edge {i}: partner {j} does not name {i} as its partner")
    for i in range(count):
        steps = _cycle_length(successor, i)
        if steps != 3:
            raise TriangulationError(
                f"half-edge {i}: following successors from it {_describe_cycle(steps)}, so its face is not a triangle"
            )
    if len(set(successor)) != count:
        raise TriangulationError("two half-edges have the same successor")


def _to_halfedges(t: DecoratedTriangulation) -> dict[str, Any]:
    number = {h: (2 * h if h >= 0 else 2 * ~h + 1) for h in t.half_edges}
    records = [None] * (2 * t.num_edges)
    for h in t.half_edges:
        records[number[h]] = {
            "label": half_edge_label(h),
            "partner": number[~h],
            "successor": number[t.next(h)],
            "length": format_rational(t.length(h)),
            "puncture": t.tail(h),
        }
    return {"half_edges": records}


# -- polymake's DCEL ------------------------------------------------------------------------


def _from_polymake(data: Mapping, backend: Any) -> DecoratedTriangulation:
    if "_type" in data and data["_type"] != POLYMAKE_TYPE:
        raise FormatError(f"polymake object of type {data['_type']!r}, expected {POLYMAKE_TYPE}")
    rows = _strip_dimensions(_require(data, "DCEL", list, "polymake surface"))
    if len(rows) == 1 and isinstance(rows[0], list) and rows[0] and all(isinstance(r, (list, str)) for r in rows[0]):
        rows = _strip_dimensions(rows[0])  # polymake's own files wrap the matrix once more
    coords = _strip_dimensions(_require(data, "PENNER_COORDINATES", list, "polymake surface"))
    num_edges = len(rows)
    if num_edges == 0:
        raise TriangulationError("polymake surface: the DCEL has no rows")
    head, nxt = {}, {}
    for i, row in enumerate(rows):
        if isinstance(row, str):  # polymake writes matrix rows as strings "1 0 2 5"
            row = row.split()
            try:
                row = [int(x) for x in row]
            except ValueError:
                raise FormatError(f"DCEL row {i}: {rows[i]!r} is not four integers") from None
        if not isinstance(row, list) or len(row) != 4 or any(isinstance(x, bool) or not isinstance(x, int) for x in row):
            raise TriangulationError(f"DCEL row {i} must be four integers [head(2i), head(2i+1), next(2i), next(2i+1)], got {rows[i]!r}")
        head[2 * i], head[2 * i + 1], nxt[2 * i], nxt[2 * i + 1] = row
    for h, n in nxt.items():
        if not 0 <= n < 2 * num_edges:
            raise TriangulationError(f"DCEL: next of half-edge {h} is {n}, not a half-edge 0..{2 * num_edges - 1}")
    if len(set(nxt.values())) != 2 * num_edges:
        raise TriangulationError("inconsistent DCEL: two half-edges have the same next")

    def ours(h: int) -> int:
        return h // 2 if h % 2 == 0 else ~(h // 2)

    faces, seen = [], set()
    for h in range(2 * num_edges):
        if h in seen:
            continue
        face = (h, nxt[h], nxt[nxt[h]])
        steps = _cycle_length(nxt, h)
        if steps != 3:
            raise TriangulationError(
                f"inconsistent DCEL: the face of half-edge {h} is not a triangle (following next from it {_describe_cycle(steps)})"
            )
        seen.update(face)
        faces.append(tuple(ours(g) for g in face))
    # consistency of heads: head(h) must be the tail of next(h) = head of twin(next h)
    for h in range(2 * num_edges):
        if head[h] != head[nxt[h] ^ 1]:
            raise TriangulationError(
                f"inconsistent DCEL: half-edge {h} ends at vertex {head[h]} but its next, {nxt[h]}, starts at vertex {head[nxt[h] ^ 1]}"
            )
    punctures = [[head[2 * i + 1], head[2 * i]] for i in range(num_edges)]
    # coordinates may be strings or JSON numbers; the number layer refuses floats clearly
    return DecoratedTriangulation(faces, list(coords), punctures, backend)


def _cycle_length(successor: Mapping[int, int] | list[int], start: int, limit: int = 4) -> int:
    """Steps until ``successor`` returns to ``start`` (at most ``limit``: 'longer')."""
    h, steps = successor[start], 1
    while h != start and steps < limit:
        h, steps = successor[h], steps + 1
    return steps


def _describe_cycle(steps: int) -> str:
    if steps < 3:
        return f"returns to it after {steps} step{'s' if steps > 1 else ''}"
    return "does not return to it after three steps"


def _strip_dimensions(items: list) -> list:
    """polymake appends ``{"cols": n}`` to some matrices and vectors; drop it."""
    return [x for x in items if not isinstance(x, Mapping)]


def _to_polymake(t: DecoratedTriangulation) -> dict[str, Any]:
    number = {h: (2 * h if h >= 0 else 2 * ~h + 1) for h in t.half_edges}
    rows = []
    for e in range(t.num_edges):
        rows.append([t.head(e), t.head(~e), number[t.next(e)], number[t.next(~e)]])
    return {
        "_type": POLYMAKE_TYPE,
        "_ns": {"polymake": ["https://polymake.org", "4.6"]},
        "DCEL": [rows],
        "PENNER_COORDINATES": [format_rational(x) for x in t.lengths],
    }


def polymake_script_lines(t: DecoratedTriangulation, variable: str = "$s") -> str:
    """Perl lines that build ``t`` as a polymake ``HyperbolicSurface`` named ``variable``."""
    data = _to_polymake(t)
    dcel = ",".join("[" + ",".join(map(str, row)) + "]" for row in data["DCEL"][0])
    coords = ",".join(f'"{x}"' if "/" in x else x for x in data["PENNER_COORDINATES"])
    return (
        f"my {variable} = new HyperbolicSurface(DCEL=>new Matrix<Int>([{dcel}]), "
        f"PENNER_COORDINATES=>new Vector<Rational>([{coords}]));"
    )

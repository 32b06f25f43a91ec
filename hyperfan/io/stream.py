"""The streamed fan file ``hyperfan-fan-stream/1``: one maximal cone per line.

A fan with a hundred thousand maximal cones does not fit comfortably in one JSON document
(writing ``hyperfan-fan/1`` builds it whole in memory first).  The stream is written while
the traversal runs, one line per cone, and read back one line at a time.  It is JSON lines
(UTF-8, one JSON object per line, ``\\n`` after each):

line 1, the header
    ``{"format": "hyperfan-fan-stream/1", "generator": "hyperfan 0.1.0", "surface": {...},
    "ambient_dim": n, "root_point": [q_0, ..., q_{n-1}]}``: the input surface (hyperfan
    surface format, punctures explicit) and the point ``q`` that fixes the reverse-search
    tree (:mod:`hyperfan.secondary.reverse_search`).
one line per maximal cone, in no particular order
    ``{"rays": [[...], ...], "triangulation": {...}, "removed_edges": [...], "facets": [...]}``:
    the cone's primitive rays (sorted; the cone is their conical hull), a triangulation
    Delaunay on it (surface format, punctures explicit), its edges weakly Delaunay on the
    whole cone, and per facet its inner ``normal``, the indices of its ``rays`` in the cone's
    own ray list, ``boundary`` (whether it lies in a coordinate hyperplane), the edges
    ``weakly_delaunay`` on it and the ``flips`` the perturbed flip algorithm made to cross it
    from this cone (``null`` when it was crossed from the other side).  Rays are written as
    vectors, not as global indices, so that a line needs no knowledge of the others.
    An optional ``lower_dimensional`` lists fingerprints of intermediate triangulations
    with lower-dimensional cones (census runs only).
the last line, only in a complete file
    ``{"end": true, "maximal_cones": N}`` (files written from memory by :func:`write_stream`
    also give ``"rays": R``).

A file without the end line is incomplete (a run still going, or killed: its checkpoint
can resume it).  :func:`read_stream` checks the header and, by default, the end line;
:func:`fan_from_stream` builds the :class:`~hyperfan.secondary.traversal.SurfaceFan`
(what :func:`hyperfan.io.read_fan` returns for such a file);
:func:`stream_summary` counts cones, rays and the f-vector in one pass, holding each cone's
rays and facets as small integers, never the cones' triangulations.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import IO, Any, Iterator

from .. import __version__
from ..errors import FormatError
from ..limits import check_dimension, load_json
from ..polyhedra.face_lattice import fan_f_vector
from ..secondary.assembly import assemble_fan
from ..secondary.records import ConeRecord, records_of_fan
from ..secondary.traversal import SurfaceFan
from ..numbers.text import json_dumps, json_loads
from ..surface.formats import from_data, to_data
from ..surface.triangulation import DecoratedTriangulation
from .atomic import atomic_writer

STREAM_FORMAT = "hyperfan-fan-stream/1"

__all__ = [
    "STREAM_FORMAT",
    "header",
    "dump_line",
    "is_stream_file",
    "read_stream",
    "fan_from_stream",
    "stream_summary",
    "write_stream",
    "write_fan_stream",
]


def header(surface: DecoratedTriangulation, root_point: tuple[int, ...]) -> dict[str, Any]:
    return {
        "format": STREAM_FORMAT,
        "generator": f"hyperfan {__version__}",
        "surface": to_data(surface),
        "ambient_dim": surface.num_punctures,
        "root_point": list(root_point),
    }


def dump_line(data: dict[str, Any]) -> str:
    return json_dumps(data, separators=(",", ":")) + "\n"


def _open(path: str | Path) -> IO[str]:
    try:
        return Path(path).open()
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None


def read_stream(path: str | Path, require_end: bool = True) -> tuple[dict[str, Any], Iterator[ConeRecord]]:
    """The header and an iterator over the cone records of a streamed fan file.

    The iterator raises :class:`FormatError` at the end if the file has no end line (unless
    ``require_end=False``) or if the end line's count disagrees with the lines read.
    """
    handle = _open(path)
    try:
        head = _header_of(handle.readline(), path)
    except (FormatError, UnicodeDecodeError) as error:
        handle.close()
        if isinstance(error, UnicodeDecodeError):
            raise FormatError(f"{path}: line 1 is not text (byte {error.start} is not UTF-8)") from None
        raise

    dim = head["ambient_dim"]

    def records() -> Iterator[ConeRecord]:
        count = 0
        ended = False
        with handle:
            for number, line in enumerate(handle, start=2):
                if not line.endswith("\n"):
                    if require_end:
                        raise FormatError(f"{path}: line {number} is cut off (the run was interrupted)")
                    return
                data = load_json(line, f"{path}: line {number}")
                if not isinstance(data, dict):
                    raise FormatError(f"{path}: line {number}: a cone record is a JSON object")
                if data.get("end"):
                    if data.get("maximal_cones") != count:
                        raise FormatError(f"{path}: the end line counts {data.get('maximal_cones')} cones, the file has {count}")
                    ended = True
                    break
                count += 1
                yield _record(data, dim, f"{path}: line {number}")
        if require_end and not ended:
            raise FormatError(f"{path}: no end line: the fan is incomplete (resume the run from its checkpoint)")

    return head, records()


def _header_of(first: str, path: str | Path) -> dict[str, Any]:
    """The checked header line of a stream: its format, a surface object and the ambient
    dimension (a whole number within :data:`~hyperfan.limits.LIMITS`)."""
    try:
        head = load_json(first, f"{path}: line 1")
    except FormatError:
        raise FormatError(f"{path}: line 1 is not JSON; expected a {STREAM_FORMAT} header") from None
    if not isinstance(head, dict) or head.get("format") != STREAM_FORMAT:
        raise FormatError(f"{path}: not a streamed fan file (expected \"format\": \"{STREAM_FORMAT}\" on line 1)")
    dim = head.get("ambient_dim")
    if not isinstance(dim, int) or isinstance(dim, bool) or dim < 0:
        raise FormatError(f"{path}: line 1: the header needs \"ambient_dim\", a whole number, not {dim!r}")
    check_dimension(dim, f"{path}: line 1")
    if not isinstance(head.get("surface"), dict):
        raise FormatError(f"{path}: line 1: the header needs \"surface\", a surface object")
    return head


def _record(data: dict[str, Any], dim: int, where: str) -> ConeRecord:
    """The cone record of a line, its shape checked (rays of the ambient dimension, facets
    with their keys); what the numbers mean, ``verify`` judges."""
    rays = data.get("rays")
    if not isinstance(rays, list) or not all(
        type(r) is list and len(r) == dim and all(type(x) is int for x in r) for r in rays  # not bool, a subclass
    ):
        raise FormatError(f"{where}: \"rays\" must be a list of integer vectors of length {dim}")
    try:
        record = ConeRecord.from_json(data)
    except (KeyError, TypeError, ValueError) as error:
        what = f"the key {error}" if isinstance(error, KeyError) else str(error)
        raise FormatError(f"{where}: a malformed cone record ({type(error).__name__}: {what})") from None
    count = len(rays)
    for _, local, *_ in record.facets:  # min and max: this runs for every facet of every cone
        if local and (not all(type(i) is int for i in local) or min(local) < 0 or max(local) >= count):
            raise FormatError(f"{where}: a facet's \"rays\" must be indices into the cone's {len(rays)} rays")
    return record


def is_stream_file(path: str | Path) -> bool:
    """Whether the file's first line is a ``hyperfan-fan-stream/1`` header."""
    try:
        with Path(path).open() as handle:
            first = handle.readline()
    except (OSError, UnicodeDecodeError):
        return False
    if STREAM_FORMAT not in first:
        return False
    try:
        head = json_loads(first)
    except json.JSONDecodeError:
        return False
    return isinstance(head, dict) and head.get("format") == STREAM_FORMAT


def fan_from_stream(path: str | Path, seconds: float = 0.0, backend: Any = None, check: bool = True) -> SurfaceFan:
    """The whole fan of a complete streamed fan file (checked as :func:`assemble_fan` does,
    unless ``check=False``: then a file whose cones miss some of the fan is read as it is, and
    :func:`~hyperfan.polyhedra.verify.verify` says what is wrong with it)."""
    head, records = read_stream(path)
    surface = from_data(head["surface"], backend)
    return assemble_fan(surface, records, seconds, check=check)


def write_stream(path: str | Path, surface: DecoratedTriangulation, root_point: tuple[int, ...], records: list[ConeRecord]) -> None:
    """Write a complete streamed fan file (atomically) from records held in memory."""
    rays: set[tuple[int, ...]] = set()
    with atomic_writer(path) as handle:
        handle.write(dump_line(header(surface, root_point)))
        for record in records:
            rays.update(record.rays)
            handle.write(dump_line(record.to_json()))
        handle.write(dump_line({"end": True, "maximal_cones": len(records), "rays": len(rays)}))


def write_fan_stream(fan: SurfaceFan, path: str | Path) -> None:
    """Write a surface fan as a complete streamed fan file (atomically); the header's root
    point is the reverse-search root's (:func:`~hyperfan.secondary.reverse_search.root_of`)."""
    from ..secondary.reverse_search import root_of

    write_stream(path, fan.surface, root_of(fan.surface)[1], records_of_fan(fan))


def stream_summary(path: str | Path) -> dict[str, Any]:
    """Maximal cones, rays and f-vector of a streamed fan file, in one pass over it.

    Memory: per cone its global ray indices and facets as small integers (not its
    triangulation), and while counting (:func:`~hyperfan.polyhedra.face_lattice.fan_f_vector`)
    the faces of two dimensions at a time.
    """
    head, records = read_stream(path)
    n = head["ambient_dim"]
    ray_index: dict[tuple[int, ...], int] = {}
    cones = []
    for record in records:
        ids = [ray_index.setdefault(tuple(r), len(ray_index)) for r in record.rays]
        cones.append((ids, n, [[ids[j] for j in local] for _, local, *_ in record.facets]))
    by_dim = fan_f_vector(cones, 0, 1)
    return {"maximal cones": len(cones), "rays": len(ray_index), "f_vector": tuple(by_dim.get(d, 0) for d in range(1, n + 1))}

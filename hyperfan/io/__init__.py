"""Fan files in and out: one reader and one writer per format, one atomic writer.

``read_fan(path)`` recognises the format by content and returns the fan, with the support
the file claims as its ``support`` (``"complete"``, ``"orthant"``, a
:class:`~hyperfan.polyhedra.cone.Cone`, or ``None``) and the format as ``source_format``:

========================  ==========================================  =======================
format                    file                                        fan returned
========================  ==========================================  =======================
``hyperfan``              ``hyperfan-fan/1`` JSON (:mod:`.fan_json`)   surface, planar or plain
``jsonl``                 ``hyperfan-fan-stream/1`` (:mod:`.stream`)  surface fan
``orbits``                ``hyperfan-fan-orbits/1`` (:mod:`.orbits`)  surface fan, with orbits
``polymake``              ``fan::PolyhedralFan`` (:mod:`.polymake`)   plain fan
``gfan``                  gfan's text (:mod:`.gfan`)                   plain fan
========================  ==========================================  =======================

``write_fan(fan, path, format)`` writes ``hyperfan``, ``jsonl`` (surface fans), ``orbits``
(fans traversed by orbits), ``polymake`` or ``gfan``, always through
:func:`.atomic.atomic_write`.  (``Fan.write`` is the same.)

>>> from hyperfan.polyhedra.fan import Fan
>>> fan = Fan([(1, 0), (0, 1), (-1, -1)], [[0, 1], [1, 2], [2, 0]])
>>> parse_fan(to_text(fan, "gfan")) == fan == parse_fan(to_text(fan, "polymake"))
True
>>> parse_fan(to_text(fan, "hyperfan", support="complete")).support
'complete'

Nothing here is imported by ``import hyperfan.io`` but this module; the format modules
load when first used.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..errors import FormatError, InputError, InternalError
from ..limits import check_digits, check_dimension, load_json
from ..numbers.text import json_dumps

__all__ = ["FORMATS", "read_fan", "parse_fan", "write_fan", "to_text", "atomic_write", "verify_file"]

FORMATS = ("hyperfan", "jsonl", "orbits", "polymake", "gfan")


def atomic_write(path: str | Path, content: str | bytes) -> None:
    """See :func:`.atomic.atomic_write`."""
    from .atomic import atomic_write as write

    write(path, content)


READ_BYTES_PER_BYTE = 20  # memory of a fan read whole per byte of its file (measured 16-17 at 8k-149k cones: docs/limits.md)


def _is_stream(path: str | Path) -> bool:
    """Whether ``path`` is a streamed fan: its header, the first line, names the format first
    (read bounded: a JSON file is one line of any length); :class:`FormatError` if the file
    cannot be read as text."""
    from .stream import STREAM_FORMAT

    try:
        with Path(path).open(encoding="utf-8") as handle:
            return STREAM_FORMAT in handle.readline(1 << 20)
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    except UnicodeDecodeError:
        raise FormatError(f"{path}: not a text file") from None


def read_fan(path: str | Path) -> Any:
    """The fan in ``path``, any of the formats above (:class:`FormatError` naming the
    problem otherwise)."""
    from ..limits import check_memory
    from .stream import fan_from_stream

    try:
        check_memory(f"reading {path} whole", READ_BYTES_PER_BYTE * Path(path).stat().st_size)
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    if _is_stream(path):
        try:
            try:
                fan = fan_from_stream(path, check=False)  # verify, not the reader, judges the cones
            except InternalError:  # not even a collection with at most two cones at a facet
                fan = _plain_fan_of_stream(path)
        except InputError as error:
            if str(error).startswith(str(path)):
                raise
            raise FormatError(f"{path}: {error}") from None
        except (KeyError, TypeError, ValueError, IndexError) as error:  # cones that are no cones of this surface
            raise FormatError(f"{path}: the cone records do not fit the surface ({type(error).__name__}: {error})") from None
        fan.source_format = "jsonl"
        return fan
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None
    except UnicodeDecodeError:
        raise FormatError(f"{path}: not a text file") from None
    return parse_fan(text, str(path))


def verify_file(path: str | Path, support: Any = None, progress: Any = None) -> Any:
    """:func:`~hyperfan.polyhedra.verify.verify` of the fan in ``path`` against ``support``
    (the file's own when ``None``; ``"none"``: the fan axioms only), the same report.

    A ``hyperfan-fan/1`` file or a stream is first checked one cone at a time
    (:func:`~hyperfan.polyhedra.verify.verify_stream`, memory proportional to the facets
    not matched yet, not to the cones), with ``progress(cones done, cones)``; only a file that
    this does not find valid is read whole (:func:`read_fan`) and verified in memory, which
    names every violation (or the problem with the file, as :func:`read_fan` does)."""
    from ..polyhedra.verify import verify, verify_stream

    try:
        cones, rays, dim, claimed, lineality, total = _cones_of(path, support)
        report = verify_stream(cones, rays, dim, claimed, lineality, progress=progress, total=total)
    except (ValueError, KeyError, TypeError, IndexError, AttributeError, RecursionError, OSError, InputError, InternalError):
        report = None  # FormatError is an InputError: read_fan says what it is
    if report is not None:
        return report
    fan = read_fan(path)
    claimed = fan.support if support is None else support
    return verify(fan, support=None if claimed == "none" else claimed)


def _cones_of(path: str | Path, support: Any) -> tuple[Any, ...]:
    """The arguments of :func:`~hyperfan.polyhedra.verify.verify_stream` for the fan in a
    ``hyperfan-fan/1`` file or a stream (``ValueError`` for other files)."""
    from .stream import read_stream

    if _is_stream(path):
        head, records = read_stream(path)
        _check_header(head)
        rays: list[tuple[int, ...]] = []
        index: dict[tuple[int, ...], int] = {}

        def stream_cones() -> Any:
            for record in records:
                for r in record.rays:
                    if r not in index:
                        index[r] = len(rays)
                        rays.append(r)
                ids = [index[r] for r in record.rays]
                yield ids, [(normal, [ids[j] for j in local]) for normal, local, *_ in record.facets]

        return stream_cones(), rays, head["ambient_dim"], "orthant" if support is None else support, (), 0
    from .fan_json import cones_of_file

    head, cones = cones_of_file(path)
    _check_header(head)
    dim = head["ambient_dim"]
    if not isinstance(dim, int) or isinstance(dim, bool) or dim < 0:
        raise ValueError("ambient_dim")
    check_dimension(dim, str(path))
    file_rays = [tuple(r) for r in head["rays"]]
    if not all(len(r) == dim and all(type(x) is int for x in r) for r in file_rays):
        raise ValueError("rays that are not integer vectors")
    lineality = [tuple(v) for v in head.get("lineality", [])]
    if not all(len(v) == dim and all(type(x) is int for x in v) for v in lineality):
        raise ValueError("lineality")
    claimed = head.get("support") if support is None else support
    if claimed is None or claimed == "none" or not isinstance(claimed, str):
        raise ValueError("a support verify_stream does not take")

    shared = list(range(len(file_rays)))  # one int object per ray index, not one per mention

    def file_cones() -> Any:
        for ids, recorded in cones:
            if not all(type(i) is int and 0 <= i < len(file_rays) for i in ids):
                raise ValueError("a ray index out of range")
            yield [shared[i] for i in ids], recorded
    counted = head.get("maximal_cones")
    total = counted if type(counted) is int else len(counted) if isinstance(counted, list) else 0
    return file_cones(), file_rays, dim, claimed, lineality, total


def _check_header(head: dict[str, Any]) -> None:
    """What :func:`read_fan` reads of a secondary fan's file besides its cones: the surface
    (or the point configuration), so that a file it refuses is not verified instead."""
    if head.get("surface") is not None:
        from ..surface.formats import from_data

        from_data(head["surface"])
    elif head.get("kind") == "planar":
        from ..planar.formats import points_from_data

        points_from_data({"points": head["points"]})


def _plain_fan_of_stream(path: str | Path) -> Any:
    """The cones of a stream whose cones are not a fan (a cone twice, or three at a facet) as
    a plain fan in the orthant, for :func:`~hyperfan.polyhedra.verify.verify` to judge."""
    from ..polyhedra.fan import Fan
    from .stream import read_stream

    head, records = read_stream(path)
    ray_index: dict[tuple[int, ...], int] = {}
    cones = [[ray_index.setdefault(tuple(r), len(ray_index)) for r in record.rays] for record in records]
    fan = Fan(list(ray_index), cones, ambient_dim=head["ambient_dim"])
    fan.support = "orthant"
    return fan


def parse_fan(text: str, name: str = "<string>") -> Any:
    """The fan of a file's text (see :func:`read_fan`; not the stream, which is read by line)."""
    from . import fan_json, gfan, orbits, polymake

    try:
        if text.lstrip().startswith("{"):
            data = load_json(text, name)
            if not isinstance(data, dict):
                raise FormatError(f"{name}: a fan file is a JSON object")
            if data.get("format") == fan_json.FORMAT:
                fan, kind = fan_json.fan_from_data(data, name), "hyperfan"
            elif data.get("format") == orbits.ORBITS_FORMAT:
                fan, kind = orbits.fan_from_orbits(data, name), "orbits"
            elif "_type" in data or "SECONDARY_FAN" in data:
                fan, kind = polymake.fan_from_polymake(data, name), "polymake"
            else:
                raise FormatError(
                    f'{name}: not a hyperfan fan file (JSON, but neither "format": "{fan_json.FORMAT}" or '
                    f'"{orbits.ORBITS_FORMAT}" nor a polymake PolyhedralFan "_type")'
                )
        elif gfan.looks_like_gfan(text):
            check_digits(text, name)
            fan, kind = gfan.fan_from_gfan(text, name), "gfan"
        else:
            raise FormatError(f"{name}: not a fan file (hyperfan JSON or JSON lines, polymake JSON or gfan text)")
    except FormatError:
        raise
    except InputError as error:
        raise FormatError(f"{name}: {error}") from None
    fan.source_format = kind
    return fan


def to_text(fan: Any, format: str = "hyperfan", command: str | None = None, support: Any = None, progress: Any = None) -> str:
    """The text of ``fan`` in ``format`` (``hyperfan``, ``orbits``, ``polymake`` or ``gfan``;
    the stream is written by :func:`write_fan`)."""
    if format == "hyperfan":
        from .fan_json import fan_to_data

        return json_dumps(fan_to_data(fan, command, support, progress), separators=(",", ":")) + "\n"
    if format == "orbits":
        from .orbits import orbits_to_data

        return json_dumps(orbits_to_data(fan, command), separators=(",", ":")) + "\n"
    if format == "polymake":
        from .polymake import to_polymake_text

        return to_polymake_text(fan, support)
    if format == "gfan":
        from .gfan import to_gfan_text

        return to_gfan_text(fan, support)
    raise InputError(f"unknown fan format {format!r}: use one of {', '.join(FORMATS)}")


def write_fan(fan: Any, path: str | Path, format: str = "hyperfan", command: str | None = None, support: Any = None,
              progress: Any = None) -> None:
    """Write ``fan`` to ``path`` atomically in ``format`` (see the module docstring);
    ``progress(cones done, cones)`` while a surface fan's cones are converted (hyperfan's
    JSON)."""
    if format == "jsonl":
        from ..secondary.traversal import SurfaceFan
        from .stream import write_fan_stream

        if not isinstance(fan, SurfaceFan):
            raise InputError("the stream format hyperfan-fan-stream/1 holds surface fans only")
        write_fan_stream(fan, path)
        return
    if format not in FORMATS:
        raise InputError(f"unknown fan format {format!r}: use one of {', '.join(FORMATS)}")
    text = to_text(fan, format, command, support, progress)
    atomic_write(path, text)

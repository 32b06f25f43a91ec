"""Checkpoints of a reverse-search run: what is done, what is left, written atomically.

A run (:func:`hyperfan.secondary.parallel.run_reverse_search`) keeps two files:

``PATH``  the state, ``hyperfan-checkpoint/2``, one JSON object:
    ``surface`` (the input, surface format) and ``surface_sha256`` (the SHA-256 of its
    canonical JSON, :func:`surface_hash`), ``root_point`` (``q``), ``stream`` (the path of the
    cone stream, relative to ``PATH``'s folder and inside it), ``stream_bytes`` and ``cones``
    (how much of the stream, in bytes and in cone lines, is covered by this state),
    ``stream_sha256`` (the SHA-256 of those first ``stream_bytes`` bytes), ``pending`` (the
    roots of the subtrees not walked yet, as lists of triangulations in surface format;
    subtrees being walked when the state was written count as pending), ``elapsed``
    (seconds of computation so far), ``complete`` and ``arithmetic`` (the number backend).
``PATH.cones.jsonl``  the cone stream (:mod:`hyperfan.io.stream`).

Invariant: the first ``cones`` cone lines of the stream and the subtrees below ``pending``
partition the reverse-search tree.  The stream is only appended to, and flushed to disk
(``fsync``) before the state that covers it is written; the state is written by the one
atomic writer (:mod:`hyperfan.io.atomic`: a temporary file, ``fsync``-ed and renamed over the
old one, then the folder ``fsync``-ed).  The stream is the one file hyperfan writes in place
rather than through that writer: it is appended to, ``fsync``-ed before every state, and its
covered prefix is guarded by ``stream_sha256``.  So a run killed at any moment (SIGKILL, power
loss) leaves an old or a new state, never a torn one, and at most some cone lines past
``stream_bytes``, which resuming cuts off before walking ``pending`` again.  Resuming twice,
or from a state of a finished run, is harmless.

A checkpoint is untrusted input.  :func:`read_state` checks every key's presence and type
(naming the key), and that ``stream`` is a relative path that stays in the checkpoint's
folder (no absolute path, no ``..``, no symbolic link that leads out); resuming checks the
surface's hash and the covered stream's hash and refuses a different surface or a damaged
stream, naming which.  A run holds an exclusive lock (``fcntl.flock``) on the stream for its
whole length, so a second run on the same checkpoint is refused instead of interleaving.
Checkpoints of format ``hyperfan-checkpoint/1`` (no hashes) are refused with a message: their
stream cannot be checked, and a wrong fan reported as a success is worse than a rerun.
"""

from __future__ import annotations

import hashlib
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from ..errors import FormatError, InputError
from ..io.atomic import atomic_write
from ..limits import read_json
from ..numbers.text import json_dumps

CHECKPOINT_FORMAT = "hyperfan-checkpoint/2"
OLD_FORMATS = ("hyperfan-checkpoint/1",)

__all__ = [
    "CHECKPOINT_FORMAT",
    "State",
    "write_state",
    "read_state",
    "stream_path_of",
    "surface_hash",
    "stream_location",
    "lock_stream",
    "check_stream",
]


@dataclass
class State:
    surface: dict[str, Any]
    root_point: list[int]
    stream: str
    stream_bytes: int = 0
    cones: int = 0
    pending: list[list[dict[str, Any]]] = field(default_factory=list)
    elapsed: float = 0.0
    complete: bool = False
    arithmetic: str = "flint"
    surface_sha256: str = ""
    stream_sha256: str = ""

    def to_json(self) -> dict[str, Any]:
        return {
            "format": CHECKPOINT_FORMAT,
            "surface": self.surface,
            "surface_sha256": self.surface_sha256 or surface_hash(self.surface),
            "root_point": self.root_point,
            "stream": self.stream,
            "stream_bytes": self.stream_bytes,
            "stream_sha256": self.stream_sha256,
            "cones": self.cones,
            "pending": self.pending,
            "elapsed": round(self.elapsed, 3),
            "complete": self.complete,
            "arithmetic": self.arithmetic,
        }


def surface_hash(surface_data: dict[str, Any]) -> str:
    """The SHA-256 (hex) of a surface's data in canonical JSON (sorted keys, no spaces)."""
    text = json_dumps(surface_data, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def stream_path_of(path: str | Path) -> Path:
    """Where the cone stream of checkpoint ``path`` lives."""
    path = Path(path)
    return path.with_name(path.name + ".cones.jsonl")


def write_state(path: str | Path, state: State) -> None:
    atomic_write(path, json_dumps(state.to_json(), separators=(",", ":")) + "\n")


def _integer(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _hex64(value: Any) -> bool:
    return isinstance(value, str) and len(value) == 64 and all(c in "0123456789abcdef" for c in value)


# key: (test, what the value must be)
_KEYS: dict[str, tuple[Any, str]] = {
    "surface": (lambda v: isinstance(v, dict), "an object (a surface)"),
    "surface_sha256": (_hex64, "a SHA-256 in hex (64 digits 0-9a-f)"),
    "root_point": (lambda v: isinstance(v, list) and all(_integer(x) for x in v), "a list of integers"),
    "stream": (lambda v: isinstance(v, str) and v != "", "a non-empty relative path"),
    "stream_bytes": (lambda v: _integer(v) and v >= 0, "a non-negative integer"),
    "stream_sha256": (_hex64, "a SHA-256 in hex (64 digits 0-9a-f)"),
    "cones": (lambda v: _integer(v) and v >= 0, "a non-negative integer"),
    "pending": (
        lambda v: isinstance(v, list) and all(isinstance(t, list) and all(isinstance(x, dict) for x in t) for t in v),
        "a list of lists of triangulations",
    ),
    "elapsed": (
        lambda v: isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= 0,
        "a non-negative number of seconds",
    ),
    "complete": (lambda v: isinstance(v, bool), "true or false"),
    "arithmetic": (lambda v: isinstance(v, str), "the name of a number backend"),
}


def read_state(path: str | Path) -> State:
    """The state of checkpoint ``path``, every key checked (a missing key or a value of the wrong
    type is a :class:`FormatError` naming the key); the surface's hash is checked against
    the surface stored beside it."""
    data = read_json(path, f"no checkpoint at {path}: nothing to resume (run without --resume to start)")
    if isinstance(data, dict) and data.get("format") in OLD_FORMATS:
        raise FormatError(
            f"{path}: a {data['format']} checkpoint (written by an older hyperfan) records no hashes of its surface "
            "and stream, so resuming it cannot be checked; start the run again (without --resume, with --force)"
        )
    if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT:
        raise FormatError(f"{path}: not a hyperfan checkpoint (expected \"format\": \"{CHECKPOINT_FORMAT}\")")
    for key, (test, what) in _KEYS.items():
        if key not in data:
            raise FormatError(f"{path}: the key \"{key}\" is missing")
        if not test(data[key]):
            raise FormatError(f"{path}: \"{key}\" must be {what}, not {json_dumps(data[key])[:60]}")
    if surface_hash(data["surface"]) != data["surface_sha256"]:
        raise FormatError(f"{path}: the surface stored in the checkpoint does not match its surface_sha256 (edited or damaged)")
    return State(
        data["surface"],
        list(data["root_point"]),
        data["stream"],
        data["stream_bytes"],
        data["cones"],
        data["pending"],
        float(data["elapsed"]),
        data["complete"],
        data["arithmetic"],
        data["surface_sha256"],
        data["stream_sha256"],
    )


def stream_location(checkpoint: str | Path, stream: str | Path) -> tuple[Path, str]:
    """The stream's path and its name relative to the checkpoint's folder, which it may not
    leave: an absolute path, a ``..`` or a symbolic link out of the folder is an
    :class:`InputError` (for a stored ``stream`` as for a new run's)."""
    folder = Path(checkpoint).parent
    if isinstance(stream, str):  # as stored in a checkpoint: relative to it
        relative = Path(stream)
        if relative.is_absolute() or ".." in relative.parts:
            raise FormatError(f"{checkpoint}: the stream path {stream!r} leaves the checkpoint's folder")
        path = folder / relative
    else:
        path = Path(stream)
    try:
        inside = os.path.realpath(path).startswith(os.path.join(os.path.realpath(folder), ""))
    except OSError:
        inside = False
    name = os.path.relpath(os.path.abspath(path), os.path.abspath(folder))
    if not inside or name.startswith(".."):
        raise InputError(
            f"the cone stream {path} is not inside the folder of the checkpoint {checkpoint}: "
            "keep the checkpoint and a streamed OUTPUT.jsonl in one folder"
        )
    return path, name


def lock_stream(handle: IO[bytes], checkpoint: str | Path) -> None:
    """Hold an exclusive lock on the open stream for as long as it is open; a run already
    holding it makes this an :class:`InputError`.  (Without ``fcntl``, as on Windows, no lock.)"""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        return
    try:
        fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.close()
        raise InputError(f"another run is using the checkpoint {checkpoint} (its stream is locked); wait for it to end") from None


def check_stream(handle: IO[bytes], state: State, checkpoint: str | Path) -> Any:
    """Check that the stream's first ``stream_bytes`` bytes hash to ``stream_sha256``; the
    running hash of that prefix (a :mod:`hashlib` object) to go on with."""
    digest = hashlib.sha256()
    handle.seek(0)
    left = state.stream_bytes
    while left:
        chunk = handle.read(min(left, 1 << 20))
        if not chunk:
            raise FormatError(
                f"the cone stream of checkpoint {checkpoint} is shorter ({state.stream_bytes - left} bytes) "
                f"than the {state.stream_bytes} bytes the checkpoint covers: it was cut or replaced"
            )
        digest.update(chunk)
        left -= len(chunk)
    if digest.hexdigest() != state.stream_sha256:
        raise FormatError(
            f"the cone stream of checkpoint {checkpoint} is damaged: its first {state.stream_bytes} bytes "
            "do not match the checkpoint's stream_sha256 (edited or corrupted); start the run again"
        )
    return digest

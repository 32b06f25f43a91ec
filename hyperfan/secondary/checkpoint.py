"""Checkpoints of a reverse-search run: what is done, what is left, written atomically.

A run (:func:`hyperfan.secondary.parallel.run_reverse_search`) keeps two files:

``PATH``  the state, ``hyperfan-checkpoint/1``, one JSON object:
    ``surface`` (the input, surface format), ``root_point`` (``q``), ``stream`` (the path of
    the cone stream, relative to ``PATH``'s folder), ``stream_bytes`` and ``cones`` (how much
    of the stream, in bytes and in cone lines, is covered by this state), ``pending`` (the
    roots of the subtrees not walked yet, as lists of triangulations in surface format;
    subtrees being walked when the state was written count as pending), ``elapsed``
    (seconds of computation so far), ``complete`` and ``arithmetic`` (the number backend).
``PATH.cones.jsonl``  the cone stream (:mod:`hyperfan.io.stream`).

Invariant: the first ``cones`` cone lines of the stream and the subtrees below ``pending``
partition the reverse-search tree.  The stream is only appended to, and flushed to disk
(``fsync``) before the state that covers it is written; the state is written by the one
atomic writer (:mod:`hyperfan.io.atomic`: a temporary file, ``fsync``-ed and renamed over the
old one, then the folder ``fsync``-ed).  So a run killed at any moment (SIGKILL, power loss) leaves
an old or a new state, never a torn one, and at most some cone lines past ``stream_bytes``,
which resuming cuts off before walking ``pending`` again.  Resuming twice, or from a state
of a finished run, is harmless.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import FormatError, InputError
from ..io.atomic import atomic_write
from ..numbers.text import json_dumps

CHECKPOINT_FORMAT = "hyperfan-checkpoint/1"

__all__ = ["CHECKPOINT_FORMAT", "State", "write_state", "read_state", "read_json", "stream_path_of"]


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

    def to_json(self) -> dict[str, Any]:
        return {
            "format": CHECKPOINT_FORMAT,
            "surface": self.surface,
            "root_point": self.root_point,
            "stream": self.stream,
            "stream_bytes": self.stream_bytes,
            "cones": self.cones,
            "pending": self.pending,
            "elapsed": round(self.elapsed, 3),
            "complete": self.complete,
            "arithmetic": self.arithmetic,
        }


def stream_path_of(path: str | Path) -> Path:
    """Where the cone stream of checkpoint ``path`` lives."""
    path = Path(path)
    return path.with_name(path.name + ".cones.jsonl")


def write_state(path: str | Path, state: State) -> None:
    atomic_write(path, json_dumps(state.to_json(), separators=(",", ":")) + "\n")


def read_json(path: str | Path, missing: str | None = None) -> Any:
    """A JSON file's content; unreadable or malformed files are :class:`FormatError` (a missing
    one an :class:`InputError` with the message ``missing``, if given)."""
    from ..limits import load_json

    try:
        return load_json(Path(path).read_bytes(), str(path))
    except FileNotFoundError:
        if missing is None:
            raise FormatError(f"cannot read {path}: no such file") from None
        raise InputError(missing) from None
    except OSError as error:
        raise FormatError(f"cannot read {path}: {error.strerror}") from None


def read_state(path: str | Path) -> State:
    data = read_json(path, f"no checkpoint at {path}: nothing to resume (run without --resume to start)")
    if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT:
        raise FormatError(f"{path}: not a hyperfan checkpoint (expected \"format\": \"{CHECKPOINT_FORMAT}\")")
    return State(
        data["surface"],
        list(data["root_point"]),
        data["stream"],
        int(data["stream_bytes"]),
        int(data["cones"]),
        data["pending"],
        float(data["elapsed"]),
        bool(data["complete"]),
        str(data.get("arithmetic", "flint")),
    )

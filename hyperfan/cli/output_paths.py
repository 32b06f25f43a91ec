"""Output paths are checked before the work starts: :func:`check_output_path`.

A run that computes for an hour and then cannot write its result has lost the hour.  So
:func:`~hyperfan.cli.main.main` checks every output option of the command line
(:data:`OUTPUT_OPTIONS`) before it runs the command: the folder must exist and be writable,
and the path must not be a folder.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from ..errors import InputError

__all__ = ["OUTPUT_OPTIONS", "check_output_path", "check_output_options"]

# argparse destination -> the option as the user writes it; a value that is not a string
# (``verify --json`` and ``bench --markdown`` are switches) is no path and is not checked
OUTPUT_OPTIONS = {
    "output": "-o",
    "certificate": "--certificate",
    "markdown": "--markdown",
    "checkpoint": "--checkpoint",
    "json": "--json",
    "csv": "--csv",
}


def check_output_path(path: str | os.PathLike[str] | None, option: str = "-o") -> None:
    """Refuse (:class:`InputError`, exit status 2) an output path hyperfan could not write:
    a folder, a path in a missing folder or in a folder without write permission."""
    if path is None:
        return
    target = Path(path)
    if str(path) == "" or target.is_dir():
        raise InputError(f"cannot write {path} ({option}): it is a folder, not a file")
    folder = target.absolute().parent
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist"
        raise InputError(f"cannot write {path} ({option}): the folder {folder} {what}")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"cannot write {path} ({option}): the folder {folder} is not writable")


def check_output_options(args: argparse.Namespace) -> None:
    """:func:`check_output_path` for every output option of ``args`` that is set."""
    for dest, option in OUTPUT_OPTIONS.items():
        value = getattr(args, dest, None)
        if isinstance(value, str):
            check_output_path(value, option)
    folder = getattr(args, "output_dir", None)
    if isinstance(folder, str) and not Path(folder).is_dir():
        raise InputError(f"--output-dir {folder}: no such folder")

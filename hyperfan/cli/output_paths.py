"""A command's files are checked before the work starts: :func:`check_command_paths`.

A run that computes for an hour and then cannot write its result has lost the hour, and one
that writes its result over its input has lost the input.  So :func:`~hyperfan.cli.main.main`
collects, for whatever command it runs, the input files (:data:`INPUT_ARGUMENTS`) and the
output options (:data:`OUTPUT_OPTIONS`) of the command line, plus the files a command adds
through its parser's ``paths`` default (a function ``args -> (inputs, outputs)``: the cone
stream of a checkpoint, the files a census spec lists, the files ``bench --output-dir``
writes), and passes them to the one check, :func:`hyperfan.io.atomic.check_paths`: every
output must be writable, and none may be an input or another output.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Callable, Optional

from ..errors import InputError

__all__ = ["INPUT_ARGUMENTS", "OUTPUT_OPTIONS", "Paths", "check_command_paths"]

Paths = dict[str, Optional[str]]

# argparse destination -> what messages call the file
INPUT_ARGUMENTS = {
    "surface": "the surface",
    "fan": "the fan file",
    "spec": "the spec",
    "points": "the points file",
    "check": "the certificate to check",
}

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


def _given(args: argparse.Namespace, names: dict[str, str]) -> Paths:
    return {name: value for dest, name in names.items() if isinstance(value := getattr(args, dest, None), str)}


def check_command_paths(args: argparse.Namespace) -> None:
    """Refuse (:class:`InputError`, exit status 2) an output of ``args`` that could not be
    written or that would overwrite an input or another output; before anything is read."""
    from ..io.atomic import check_paths

    folder = getattr(args, "output_dir", None)
    if isinstance(folder, str) and not Path(folder).is_dir():
        raise InputError(f"--output-dir {folder}: no such folder")
    inputs, outputs = _given(args, INPUT_ARGUMENTS), _given(args, OUTPUT_OPTIONS)
    more: Optional[Callable[[argparse.Namespace], tuple[Paths, Paths]]] = getattr(args, "paths", None)
    if more is not None:
        extra_inputs, extra_outputs = more(args)
        inputs.update(extra_inputs)
        outputs.update(extra_outputs)
    check_paths(inputs, outputs)

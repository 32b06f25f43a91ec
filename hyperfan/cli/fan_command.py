"""``hyperfan fan``: the complete secondary fan of a decorated surface."""

from __future__ import annotations

import argparse
import os
import shlex
import sys
import time

from ..numbers import DEFAULT_BACKEND, available_backends
from ..errors import FormatError
from ..io import write_fan
from ..secondary.traversal import secondary_fan
from .fan_scale import add_scale_arguments, run_scale, uses_scale
from ..surface.formats import read_surface


def register(subparsers: argparse._SubParsersAction) -> None:
    fan = subparsers.add_parser(
        "fan",
        help="the complete secondary fan of a decorated surface",
        description="Compute the complete secondary fan of the surface in the orthant of horocycle lengths, "
        "exactly, print a summary and optionally write the fan file (format hyperfan-fan/1).",
    )
    fan.add_argument("surface", help="surface file (hyperfan, half-edge or polymake JSON)")
    fan.add_argument("-o", "--output", help="write the fan to this file (a name ending in .jsonl: the streamed format)")
    fan.add_argument(
        "--format", choices=["hyperfan", "polymake", "gfan"], default=None,
        help="format of the fan file (default hyperfan-fan/1, or the stream for .jsonl); polymake and gfan files "
        "record the support, the positive orthant",
    )
    fan.add_argument(
        "--check", action="store_true", help="cross every interior facet and check where it leads (slower self-test)"
    )
    fan.add_argument("--quiet", action="store_true", help="no progress display")
    fan.add_argument(
        "--arithmetic",
        choices=available_backends(),
        default=DEFAULT_BACKEND,
        help=f"exact rationals to compute with (default {DEFAULT_BACKEND}; gmpy2 and sympy need "
        "pip install 'hyperfan[backends]'); the fan is the same with every one",
    )
    add_scale_arguments(fan)
    fan.set_defaults(func=run_fan)


class Progress:
    """A one-line progress display on a terminal; silent otherwise."""

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self.last = 0.0

    def __call__(self, done: int, known: int) -> None:
        now = time.monotonic()
        if self.enabled and now - self.last > 0.2:
            self.last = now
            print(f"\r  {done} cones done, {known} found", end="", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.enabled and self.last:
            print("\r" + " " * 40 + "\r", end="", file=sys.stderr, flush=True)


def check_writable(path: str | None) -> None:
    """Refuse an output path that cannot be written, before any long computation."""
    if path is None:
        return
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise FormatError(f"cannot write {path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise FormatError(f"cannot write {path}: the folder {folder} is not writable")


def output_format(args: argparse.Namespace) -> str:
    """The format ``-o`` writes: ``--format``, else the stream for a ``.jsonl`` name, else
    hyperfan's JSON."""
    if args.format is not None:
        return args.format
    return "jsonl" if args.output and args.output.endswith(".jsonl") else "hyperfan"


def run_fan(args: argparse.Namespace) -> int:
    check_writable(args.output)
    surface = read_surface(args.surface)
    if surface.backend.name != args.arithmetic:
        surface = surface.with_backend(args.arithmetic)
    progress = Progress(sys.stderr.isatty() and not args.quiet)
    if uses_scale(args):
        return run_scale(surface, args, progress)
    try:
        fan = secondary_fan(surface, progress=progress, cross_every_facet=args.check)
    finally:
        progress.close()
    for key, value in fan.summary().items():
        print(f"{key + ':':32} {value}")
    print(f"{'arithmetic:':32} {fan.surface.backend.name}")
    if args.output:
        command = "hyperfan fan " + " ".join(shlex.quote(a) for a in sys.argv[2:]) if len(sys.argv) > 2 else None
        write_fan(fan, args.output, output_format(args), command=command)
        print(f"{'written:':32} {args.output}")
    return 0

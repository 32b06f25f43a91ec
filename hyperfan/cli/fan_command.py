"""``hyperfan fan``: the complete secondary fan of a decorated surface."""

from __future__ import annotations

import argparse
import shlex
import sys
import time

from ..secondary.fan_file import write_fan
from ..secondary.traversal import secondary_fan
from ..surface.formats import read_surface


def register(subparsers: argparse._SubParsersAction) -> None:
    fan = subparsers.add_parser(
        "fan",
        help="the complete secondary fan of a decorated surface",
        description="Compute the complete secondary fan of the surface in the orthant of horocycle lengths, "
        "exactly, print a summary and optionally write the fan file (format hyperfan-fan/1).",
    )
    fan.add_argument("surface", help="surface file (hyperfan, half-edge or polymake JSON)")
    fan.add_argument("-o", "--output", help="write the fan to this JSON file")
    fan.add_argument(
        "--check", action="store_true", help="cross every interior facet and check where it leads (slower self-test)"
    )
    fan.add_argument("--quiet", action="store_true", help="no progress display")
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


def run_fan(args: argparse.Namespace) -> int:
    surface = read_surface(args.surface)
    progress = Progress(sys.stderr.isatty() and not args.quiet)
    try:
        fan = secondary_fan(surface, progress=progress, cross_every_facet=args.check)
    finally:
        progress.close()
    for key, value in fan.summary().items():
        print(f"{key + ':':32} {value}")
    if args.output:
        command = "hyperfan fan " + " ".join(shlex.quote(a) for a in sys.argv[2:]) if len(sys.argv) > 2 else None
        write_fan(fan, args.output, command=command)
        print(f"{'written:':32} {args.output}")
    return 0

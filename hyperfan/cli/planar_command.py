"""``hyperfan planar``: the secondary fan and secondary polytope of a planar point set."""

from __future__ import annotations

import argparse
import shlex
import sys

from ..planar.fan import secondary_fan
from ..io import write_fan
from ..planar.formats import read_points
from ..planar.secondary_polytope import check_normal_fan
from .fan_command import Progress


def register(subparsers: argparse._SubParsersAction) -> None:
    planar = subparsers.add_parser(
        "planar",
        help="the secondary fan of a planar point configuration (regular triangulations, GKZ vectors)",
        description="Compute the complete secondary fan of a planar point configuration exactly: one maximal "
        "cone per regular triangulation (fine or not), with the 3-dimensional lineality space of affine heights; "
        "print a summary and optionally write the fan (hyperfan-fan/1, polymake JSON or gfan text).",
    )
    planar.add_argument("points", help='POINTS file: one point "x y" per line (# comments), or JSON {"points": [["0","0"], ...]}')
    planar.add_argument("-o", "--output", help="write the fan to this file")
    planar.add_argument("--format", choices=("hyperfan", "polymake", "gfan"), default="hyperfan", help="format of the fan file (default: hyperfan)")
    planar.add_argument(
        "--check", action="store_true", help="also check exactly that the fan is the normal fan of the secondary polytope"
    )
    planar.add_argument("--quiet", action="store_true", help="no progress display")
    planar.set_defaults(func=run_planar)


def run_planar(args: argparse.Namespace) -> int:
    config = read_points(args.points)
    progress = Progress(sys.stderr.isatty() and not args.quiet)
    try:
        fan = secondary_fan(config, progress=progress)
    finally:
        progress.close()
    for key, value in fan.summary().items():
        print(f"{key + ':':32} {value}")
    status = 0
    if args.check:
        check = check_normal_fan(fan)
        verdict = "yes" if check.ok else f"NO, cones {list(check.mismatches)} differ"
        print(f"{'normal fan of the secondary polytope:':32} {verdict} ({check.seconds:.2f} s)")
        status = 0 if check.ok else 1
    if args.output:
        command = "hyperfan planar " + " ".join(shlex.quote(a) for a in sys.argv[2:]) if len(sys.argv) > 2 else None
        write_fan(fan, args.output, args.format, command=command)
        print(f"{'written:':32} {args.output} ({args.format})")
    return status

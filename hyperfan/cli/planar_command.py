"""``hyperfan planar``: the secondary fan and secondary polytope of a planar point set."""

from __future__ import annotations

import argparse
import shlex

from ..planar.fan import secondary_fan
from ..io import write_fan
from ..limits import check_points
from ..planar.formats import read_points
from ..planar.secondary_polytope import check_normal_fan
from .fan_command import print_summary
from .progress import add_quiet_argument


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
    add_quiet_argument(planar)
    planar.set_defaults(func=run_planar)


def run_planar(args: argparse.Namespace) -> int:
    phases = args.phases
    with phases.phase("reading"):
        config = read_points(args.points)
        check_points(config.num_points, args.points)
    with phases.phase("traversal", "cones", open_ended=True) as progress:
        fan = secondary_fan(config, progress=progress)
    with phases.phase("f-vector"):
        lines = fan.summary()
    del lines["time"]  # the traversal's alone: the phases' times say it all
    status = 0
    if args.check:
        with phases.phase("check"):
            check = check_normal_fan(fan)
        verdict = "yes" if check.ok else f"NO, cones {list(check.mismatches)} differ"
        lines["normal fan of the secondary polytope"] = f"{verdict} ({check.seconds:.2f} s)"
        status = 0 if check.ok else 1
    if args.output:
        command = shlex.join(["hyperfan", *args.argv])
        with phases.phase("writing"):
            write_fan(fan, args.output, args.format, command=command)
        lines["written"] = f"{args.output} ({args.format})"
    lines.update(phases.summary())
    print_summary(lines)
    return status

"""``hyperfan fan``: the complete secondary fan of a decorated surface."""

from __future__ import annotations

import argparse
import shlex

from ..numbers import DEFAULT_BACKEND, available_backends
from ..errors import InternalError
from ..io import write_fan
from ..limits import check_surface
from ..secondary.traversal import secondary_fan
from .progress import add_quiet_argument
from .fan_scale import add_scale_arguments, run_scale, scale_paths, uses_scale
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
    add_quiet_argument(fan)
    fan.add_argument(
        "--arithmetic",
        choices=available_backends(),
        default=DEFAULT_BACKEND,
        help=f"exact rationals to compute with (default {DEFAULT_BACKEND}; gmpy2 and sympy need "
        "pip install 'hyperfan[backends]'); the fan is the same with every one",
    )
    add_scale_arguments(fan)
    fan.set_defaults(func=run_fan, paths=scale_paths)


def output_format(args: argparse.Namespace) -> str:
    """The format ``-o`` writes: ``--format``, else the stream for a ``.jsonl`` name, else
    hyperfan's JSON."""
    if args.format is not None:
        return args.format
    return "jsonl" if args.output and args.output.endswith(".jsonl") else "hyperfan"


def run_fan(args: argparse.Namespace) -> int:
    phases = args.phases
    with phases.phase("reading"):
        surface = read_surface(args.surface)
        check_surface(surface, args.surface)
        if surface.backend.name != args.arithmetic:
            surface = surface.with_backend(args.arithmetic)
    if uses_scale(args):
        return run_scale(surface, args, phases)
    with phases.phase("traversal", "cones", open_ended=True) as progress:
        fan = secondary_fan(surface, progress=progress, cross_every_facet=args.check)
    with phases.phase("f-vector", "faces", open_ended=True) as progress:
        fan.count_faces(progress)
    with phases.phase("summary"):
        lines = fan.summary()
        del lines["time"]  # the traversal's alone: the phases' times below say it all
        lines["arithmetic"] = fan.surface.backend.name
        if args.check:
            lines["check"] = check_report(fan)
    if args.output:
        command = shlex.join(["hyperfan", *args.argv])
        with phases.phase("writing", "cones") as progress:
            write_fan(fan, args.output, output_format(args), command=command, progress=progress)
        lines["written"] = args.output
    lines.update(phases.summary())
    print_summary(lines)
    return 0


def print_summary(lines: dict[str, object]) -> None:
    """The summary of a fan command: one ``key: value`` line each, values aligned."""
    for key, value in lines.items():
        print(f"{key + ':':32} {value}")


def check_report(fan) -> str:
    """What ``--check`` checked and what it found (a failure is an InternalError before this)."""
    interior = fan.interior_facets()
    shared = sum(1 for cones in interior.values() if len(cones) == 2)
    if shared != len(interior) or fan.crossings != 2 * len(interior):
        raise InternalError(
            f"--check: {fan.crossings} crossings for {len(interior)} interior facets ({shared} in two cones); "
            "every interior facet should be crossed once from each of its two cones"
        )
    return (
        f"passed: each of the {len(interior)} interior facets crossed from both of its cones "
        f"({fan.crossings} crossings by the flip algorithm); every crossing arrived at a full-dimensional cone "
        f"having that facet, on its other side, the cone the fan names; {len(fan.boundary_facets())} facets "
        "in the orthant's boundary, not crossed"
    )

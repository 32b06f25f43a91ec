"""``hyperfan verify`` and ``hyperfan polytopal``: any fan file (hyperfan, polymake, gfan)."""

from __future__ import annotations

import argparse

from ..errors import FormatError
from ..io import atomic_write, read_fan, verify_file
from ..numbers.text import json_dumps
from ..limits import read_json
from ..polyhedra.polytopal import check_certificate, polytopality
from .progress import add_quiet_argument


def register(subparsers: argparse._SubParsersAction) -> None:
    check = subparsers.add_parser(
        "verify",
        help="check exactly that a fan file is a fan with the claimed support",
        description="Check exactly that the cones of FAN meet in common faces and cover the support: "
        "the file's own (hyperfan files say it; polymake's COMPLETE counts) unless --support is given. "
        "Exit 0 valid, 1 not a fan or wrong support (the report names every violation with a witness point), "
        "2 unreadable input.",
    )
    check.add_argument("fan", help="fan file: hyperfan JSON, streamed .jsonl or --orbits file, polymake JSON (PolyhedralFan) or gfan text")
    check.add_argument("--support", choices=["complete", "orthant", "none"], help="the support to check against ('none': only the fan axioms)")
    check.add_argument("--json", action="store_true", help="print the report as JSON")
    add_quiet_argument(check)
    check.set_defaults(func=run_verify)

    poly = subparsers.add_parser(
        "polytopal",
        help="decide exactly whether a fan is the normal fan of a polyhedron, with a certificate",
        description="Decide whether FAN is the inner normal fan of a polyhedron (complete fans, orthant fans, "
        "any fan with convex support). Exit 0 polytopal, 1 not polytopal or non-convex support, 2 unreadable input. "
        "The certificate format is documented in docs/polyhedra.md.",
    )
    poly.add_argument("fan", help="fan file: hyperfan JSON, streamed .jsonl or --orbits file, polymake JSON (PolyhedralFan) or gfan text")
    poly.add_argument("--certificate", metavar="FILE", help="write the certificate (heights and polyhedron, or a Farkas certificate) to FILE")
    poly.add_argument("--check", metavar="CERTIFICATE", help="instead of deciding, check an existing certificate against FAN (exit 2 if it proves nothing)")
    add_quiet_argument(poly)
    poly.set_defaults(func=run_polytopal)


def run_verify(args: argparse.Namespace) -> int:
    # one cone at a time for hyperfan's files (the whole fan is read only to diagnose one
    # that is not valid, and for the other formats)
    with args.phases.phase("verify", "cones") as progress:
        report = verify_file(args.fan, support=args.support, progress=progress)
    if args.json:
        print(json_dumps(report.to_data(), indent=1))
    else:
        print(report)
    return 0 if report.is_valid else 1


def run_polytopal(args: argparse.Namespace) -> int:
    with args.phases.phase("reading"):
        fan = read_fan(args.fan)
    if args.check:
        data = read_json(args.check)
        if not isinstance(data, dict):
            raise FormatError(f"{args.check}: a certificate is a JSON object")
        proved = check_certificate(fan, data)
        print(proved)
        return 0 if data.get("polytopal") is True else 1
    with args.phases.phase("polytopal", "steps") as progress:
        result = polytopality(fan, progress=progress)
    if result.polytopal:
        print(f"polytopal: the inner normal fan of a polyhedron with {len(fan)} vertices (heights checked exactly)")
    elif result.reason == "not polytopal":
        print(f"not polytopal: Farkas certificate on {len(result.wall_multipliers or ())} walls")
    else:
        print(f"{result.reason}:")
        print(result.report)
    if args.certificate:
        atomic_write(args.certificate, json_dumps(result.certificate_data(), separators=(",", ":")) + "\n")
        print(f"certificate written: {args.certificate}")
    return 0 if result.polytopal else 1

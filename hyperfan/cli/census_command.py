"""``hyperfan census SPEC``: one table row per surface of a family (issue 8)."""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from pathlib import Path

from ..secondary.census import format_table, read_spec, run_census
from ..io.atomic import atomic_write
from .arguments import check_jobs, positive_int
from .progress import add_quiet_argument


def register(subparsers: argparse._SubParsersAction) -> None:
    census = subparsers.add_parser(
        "census",
        help="secondary fans of a family of surfaces, one table row each",
        description="Compute the secondary fans of the surfaces a spec file lists (genus, punctures, standard or "
        "random decorations, or surface files: the spec format, with an example of each kind of entry, is docs/census.md), "
        "in parallel, and print one Markdown "
        "table row per surface: maximal cones, rays, f-vector, facets needing several flips, facets with "
        "non-commuting flips, triangulations met with lower-dimensional or empty cones, polytopality certificate.",
    )
    census.add_argument("spec", help="census spec file (JSON; the format: docs/census.md)")
    census.add_argument("-j", "--jobs", type=positive_int, help="worker processes (default: the spec's \"jobs\", else 1)")
    census.add_argument("--oversubscribe", action="store_true", help="allow more jobs than cores")
    census.add_argument("-o", "--output", help="also write the rows as JSON to this file")
    census.add_argument("--markdown", help="also write the table to this Markdown file")
    add_quiet_argument(census)
    census.set_defaults(func=run, paths=spec_paths)


def spec_paths(args: argparse.Namespace) -> tuple[dict, dict]:
    """The surface files the spec lists, as inputs (``cli/output_paths.py``): as written and
    relative to the spec's folder."""
    spec = read_spec(args.spec)
    listed = [e["file"] for e in spec["surfaces"] if isinstance(e, dict) and isinstance(e.get("file"), str)]
    inputs = {f"the surface file {name} of the spec": name for name in listed}
    inputs.update({f"the surface file {name} of the spec ": str(Path(spec["_folder"]) / name) for name in listed})
    return inputs, {}


def run(args: argparse.Namespace) -> int:
    spec = read_spec(args.spec)
    check_jobs(args.jobs if args.jobs is not None else int(spec.get("jobs", 1)), args.oversubscribe,
               "--jobs" if args.jobs is not None else "the spec's jobs")
    with args.phases.phase("census", "surfaces") as progress:
        rows = run_census(spec, jobs=args.jobs, progress=progress)
    table = format_table(rows)
    print(table, end="")
    if args.output:
        atomic_write(args.output, json.dumps({"format": "hyperfan-census/1", "rows": [asdict(r) for r in rows]}, indent=1) + "\n")
    if args.markdown:
        atomic_write(args.markdown, table)
    return 0

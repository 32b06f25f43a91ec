"""``hyperfan bench``: one table of exact-arithmetic backend ratios (time relative to flint).

It prints the table and writes files only where it is told to (from any folder; the default
surfaces are the repository's ``examples/*.json``)::

    hyperfan bench                      # ~1-2 minutes; the table on standard output, nothing written
    hyperfan bench --quick              # seconds; a smoke test
    hyperfan bench --json run.json --csv run.csv                    # also write the report
    hyperfan bench --output-dir benchmarks/results                  # the README's run (backends.json, .csv)
    hyperfan bench --table benchmarks/results/backends.json --markdown   # the README's table

The workloads and how the timing is done are described in :mod:`hyperfan.bench.workloads`
and :mod:`hyperfan.bench.report`; ``python3 benchmarks/plot_flip_bits.py`` draws the flip
series of the same run.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import InputError
from ..numbers import available_backends
from .arguments import positive_int

DEFAULT_SURFACES = ["tetrahedron", "tetrahedron_generic", "torus3_polymake", "square_torus", "sphere5"]
QUICK_SURFACES = ["thrice_punctured_sphere", "tetrahedron"]
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"  # the repository's example surfaces


def register(subparsers: argparse._SubParsersAction) -> None:
    bench = subparsers.add_parser(
        "bench",
        help="time the exact-arithmetic backends against each other (one table of ratios)",
        description="Run the backend benchmarks once (fans of example surfaces, a Ptolemy flip sequence with growing "
        "numbers, edge inequalities, the flip algorithm, cone conversions), print one table of times relative to "
        "flint on standard output; --json, --csv or --output-dir also write it (nothing is written otherwise).  Every workload must give the same exact "
        "answer with every backend.  The machine may be shared: compare ratios within one run.",
    )
    bench.add_argument("--quick", action="store_true", help="tiny workloads, one repeat (a smoke test, a few seconds)")
    bench.add_argument(
        "--backends",
        default=",".join(available_backends()),
        help=f"comma-separated backends to compare (default: {','.join(available_backends())})",
    )
    bench.add_argument(
        "--surface",
        action="append",
        metavar="FILE",
        help="a surface file whose fan is timed (repeatable; default: the repository's examples/{"
        + ",".join(DEFAULT_SURFACES)
        + "}.json, with --quick examples/{"
        + ",".join(QUICK_SURFACES)
        + "}.json)",
    )
    bench.add_argument("--repeat", type=positive_int, help="timed runs per backend and workload (default 3, with --quick 1)")
    bench.add_argument("--flips", type=positive_int, help="length of the Ptolemy flip sequence in the table (default 1000, --quick 60)")
    bench.add_argument("--series-flips", type=positive_int, help="length of the flip series for the plot (default 2000, --quick 100)")
    bench.add_argument("--json", metavar="FILE", help="also write the whole report (machine, command, every timing, the flip series) as JSON")
    bench.add_argument("--csv", metavar="FILE", help="also write the table as CSV (one row per workload)")
    bench.add_argument("--output-dir", metavar="DIR",
                       help="also write DIR/backends.json and DIR/backends.csv (the README's table: --output-dir benchmarks/results)")
    bench.add_argument("--no-write", action="store_true", help=argparse.SUPPRESS)  # the default now; old command lines keep working
    bench.add_argument("--markdown", action="store_true", help="print the table as markdown (with machine and command)")
    bench.add_argument("--table", metavar="JSON", help="do not run: print the table of an earlier run's backends.json")
    bench.set_defaults(func=run_bench, paths=report_paths)


def _report_files(args: argparse.Namespace) -> tuple[str | None, str | None]:
    """Where the report goes: ``--json`` and ``--csv``, or the files of ``--output-dir``."""
    json_path, csv_path = args.json, args.csv
    if args.output_dir:
        json_path = json_path or str(Path(args.output_dir) / "backends.json")
        csv_path = csv_path or str(Path(args.output_dir) / "backends.csv")
    return json_path, csv_path


def report_paths(args: argparse.Namespace) -> tuple[dict, dict]:
    """The files checked before the run (``cli/output_paths.py``): the surfaces, the report's
    files and the table read by ``--table``."""
    json_path, csv_path = _report_files(args)
    inputs = {f"--surface {name}": name for name in args.surface or []}
    inputs["--table"] = args.table
    return inputs, {"--json": json_path, "--csv": csv_path}


def run_bench(args: argparse.Namespace) -> int:
    from ..bench import report as bench_report  # imported here: only this command needs it

    if args.table:
        try:
            report = bench_report.load_report(args.table)
        except OSError as error:
            raise InputError(f"cannot read {args.table}: {error.strerror}") from None
        try:
            table = bench_report.format_markdown(report) if args.markdown else bench_report.format_table(report)
        except (KeyError, TypeError, AttributeError, IndexError, ValueError) as error:
            raise InputError(f"{args.table}: not a report of hyperfan bench ({type(error).__name__}: {error})") from None
        print(table)
        return 0
    from ..bench.workloads import default_workloads

    backends = [b.strip() for b in args.backends.split(",") if b.strip()]
    unknown = [b for b in backends if b not in available_backends()]
    if unknown or not backends:
        raise InputError(f"unknown backend {', '.join(unknown) or '(none)'}; choose from {', '.join(available_backends())}")
    names = QUICK_SURFACES if args.quick else DEFAULT_SURFACES
    surfaces = args.surface or [_shown(EXAMPLES / f"{name}.json") for name in names]
    for path in surfaces:
        if not Path(path).is_file():
            where = "" if args.surface else " (hyperfan is not run from its repository: pass --surface FILE)"
            raise InputError(f"surface file {path} not found{where}")
    json_path, csv_path = _report_files(args)
    repeats = args.repeat or (1 if args.quick else 3)
    if repeats < 1:
        raise InputError("--repeat must be at least 1")
    flips = args.flips or (60 if args.quick else 1000)
    series_flips = args.series_flips or (100 if args.quick else 2000)
    workloads = default_workloads(surfaces, flips)
    command = bench_report.command_line(args.argv)
    report = bench_report.run_report(
        workloads,
        backends,
        repeats,
        series_flips,
        series_block=max(1, series_flips // 40),
        command=command,
        log=lambda line: print(line, file=sys.stderr, flush=True),
    )
    print(bench_report.format_markdown(report) if args.markdown else bench_report.format_table(report))
    for path in bench_report.write_report(report, json_path, csv_path):
        print(f"written: {path}")
    return 0


def _shown(path: Path) -> str:
    """``path`` relative to the current folder when it is inside it (so that a run from the
    repository root records ``examples/sphere5.json``), else absolute."""
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)

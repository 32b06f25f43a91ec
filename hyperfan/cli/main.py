"""``hyperfan SUBCOMMAND ...``: the entry point of the console script and ``python -m hyperfan``.

Each subcommand lives in a module of this package with a function ``register(subparsers)``
that adds its parser and sets ``func`` to a function ``(args) -> exit status``; :data:`COMMANDS`
names the module of each, and only the module of the command being run is imported (start-up
time matters for a command-line tool).  The exit statuses (the table is in ``docs/limits.md``):

=====  =====================================================================
0      success
1      a negative answer: not a fan (``verify``), not polytopal (``polytopal``)
2      bad input: a file, argument, spec or output path, or past a limit; the message names it
3      an internal error (a bug in hyperfan): one line asking for a report
130    interrupted (Ctrl-C)
141    standard output was a closed pipe (``hyperfan fan X | head``)
=====  =====================================================================

Every command takes the options of :mod:`hyperfan.limits` (``--max-digits``, ``--max-dim``,
``--max-cones``), and its output paths are checked before it starts
(:mod:`.output_paths`).
"""

from __future__ import annotations

import argparse
import gc
import importlib
import os
import sys
import threading
import time
from typing import NoReturn, Sequence

from .. import __version__
from ..errors import HyperfanError, InputError
from ..limits import LIMITS
from .arguments import positive_int
from .output_paths import check_command_paths
from .progress import Phases

STARTED = time.perf_counter()  # the console script's wall time counts from here (see Phases)

COMMANDS = {
    "fan": "fan_command",
    "cone": "surface_commands",
    "convert": "surface_commands",
    "surface": "surface_commands",
    "verify": "polyhedra_commands",
    "polytopal": "polyhedra_commands",
    "planar": "planar_command",
    "plot": "plot_commands",
    "draw": "plot_commands",
    "interactive": "interactive",
    "census": "census_command",
    "bench": "bench_command",
}


class _Parser(argparse.ArgumentParser):
    """argparse's parser, except that its help and usage messages meet a closed pipe like every
    other output (some Python versions' argparse ignores the error, others raise it)."""

    def _print_message(self, message: str, file=None) -> None:  # type: ignore[override]
        if message:
            (file or sys.stderr).write(message)


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser with every subcommand, or only ``command``'s when it is a known one."""
    parser = _Parser(
        prog="hyperfan",
        description="Exact secondary fans of decorated punctured surfaces and planar point sets.",
    )
    parser.add_argument("--version", action="version", version=f"hyperfan {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    modules = [COMMANDS[command]] if command in COMMANDS else list(dict.fromkeys(COMMANDS.values()))
    for name in modules:
        importlib.import_module(f"{__package__}.{name}").register(subparsers)
    for command_parser in subparsers.choices.values():
        _add_limit_arguments(command_parser)
    return parser


def _add_limit_arguments(parser: argparse.ArgumentParser) -> None:
    """``--max-digits``, ``--max-dim``, ``--max-cones`` (:mod:`hyperfan.limits`, docs/limits.md)."""
    limits = parser.add_argument_group("limits (docs/limits.md)")
    limits.add_argument("--max-digits", type=positive_int, metavar="N", default=LIMITS.digits,
                        help=f"refuse numbers of more than N digits in a file (default {LIMITS.digits:,})")
    limits.add_argument("--max-dim", type=positive_int, metavar="N", default=LIMITS.dimension,
                        help=f"refuse fans of ambient dimension, and surfaces of punctures, above N (default {LIMITS.dimension:,})")
    limits.add_argument("--max-cones", type=positive_int, metavar="N", default=LIMITS.cones,
                        help=f"refuse a computation estimated at more than N maximal cones (default {LIMITS.cones:,})")


def main(argv: Sequence[str] | None = None, started: float | None = None) -> int:
    """Run one command line; ``started`` is when the process started (the console script's
    start, so that the summaries' total time is the wall time), else now.

    Every command gets ``args.phases`` (:class:`~hyperfan.cli.progress.Phases`): the wall time
    by phase, and on a terminal (standard error a tty, no ``--quiet``) a progress line for
    every phase that runs longer than about 2 s, or ``HYPERFAN_PROGRESS_DELAY`` seconds)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(next((a for a in argv if not a.startswith("-")), None))
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_usage(sys.stderr)
        print("hyperfan: error: name a command (hyperfan --help lists them)", file=sys.stderr)
        return 2
    args.argv = argv  # the command line, as the files a command writes record it
    quiet = getattr(args, "quiet", False)
    args.phases = Phases(sys.stderr, enabled=not quiet and sys.stderr.isatty(), started=started, delay=_progress_delay())
    defaults = (LIMITS.digits, LIMITS.dimension, LIMITS.cones)
    LIMITS.digits, LIMITS.dimension, LIMITS.cones = args.max_digits, args.max_dim, args.max_cones
    # The command line, not the library, sets the process up: no cyclic garbage collection
    # (a traversal makes no reference cycles and runs 15-40 % faster without the collector's
    # scans); restored on return.  Python's guard against quadratic decimal conversions of
    # long integers (``sys.set_int_max_str_digits``) stays on: hyperfan's readers and writers
    # convert long integers through the number layer (:mod:`hyperfan.numbers.text`, FLINT).
    collecting = gc.isenabled()
    gc.disable()
    try:
        check_command_paths(args)
        return int(args.func(args) or 0)
    except InputError as error:
        print(f"hyperfan {args.command}: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        raise  # run() ends a closed pipe with status 141
    except OSError as error:  # a file the command reads or writes (a full disk, a permission)
        where = f" {error.filename}" if error.filename else ""
        print(f"hyperfan {args.command}: error:{where} {error.strerror or error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as interrupt:
        said = f": {interrupt}" if str(interrupt) else ""
        print(f"hyperfan {args.command}: interrupted{said}", file=sys.stderr)
        return 130
    except Exception as error:  # a bug: one line, its own status, never 1
        kind = "" if isinstance(error, HyperfanError) else f"{type(error).__name__}: "
        print(f"hyperfan {args.command}: internal error, please report it with the command line: {kind}{error}",
              file=sys.stderr)
        if os.environ.get("HYPERFAN_TRACEBACK"):
            raise
        return INTERNAL_ERROR_STATUS
    finally:
        LIMITS.digits, LIMITS.dimension, LIMITS.cones = defaults
        if collecting:
            gc.enable()


INTERNAL_ERROR_STATUS = 3  # an internal error: never 1, which is a verdict (not a fan, not polytopal)
CLOSED_PIPE_STATUS = 141  # 128 + SIGPIPE: what the shell reports for a C tool writing into a closed pipe


def _progress_delay() -> float:
    """Seconds a phase runs before it shows progress: 2, or ``HYPERFAN_PROGRESS_DELAY``."""
    try:
        return max(0.0, float(os.environ.get("HYPERFAN_PROGRESS_DELAY", "2")))
    except ValueError:
        return 2.0


def run() -> NoReturn:
    """The console script and ``python -m hyperfan``: :func:`main`, then a quick exit.

    When :func:`main` returns, everything the command writes has been written and closed (and
    worker pools shut down).  What would remain is the interpreter's tear-down, which frees
    every object one by one: for the fan of a 10^5-cone surface, seconds spent returning
    memory the operating system takes back at once anyway.  So after flushing standard output
    and error the process ends with :func:`os._exit`, unless some other thread still runs
    (then the ordinary exit waits for it).

    Output into a closed pipe (``hyperfan fan X | head -3``) ends quietly, for every command:
    the reader has what it wanted, so the rest of the output is dropped (standard output goes
    to the null device) and the status is 141, as for a tool stopped by ``SIGPIPE``.  Files the
    command writes are not affected: they are written before or apart from standard output.
    """
    try:
        try:
            status = main(started=STARTED)
        except SystemExit as done:  # argparse's --help and usage errors end this way
            status = _status_of(done)
        sys.stdout.flush()
    except BrokenPipeError:
        status = _drop_closed_pipe()
    try:
        sys.stderr.flush()
    except (BrokenPipeError, ValueError):
        pass
    if threading.active_count() > 1:
        sys.exit(status)
    os._exit(status)


def _status_of(done: SystemExit) -> int:
    """The exit status ``sys.exit(code)`` would give: 0 for ``None``, the number itself, and
    1 for anything else (which Python prints to standard error first)."""
    if done.code is None:
        return 0
    if isinstance(done.code, int):
        return done.code
    print(done.code, file=sys.stderr)
    return 1


def _drop_closed_pipe() -> int:
    """Send what is still buffered for standard output to the null device, so that neither
    this exit nor the interpreter's reports a broken pipe."""
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, sys.stdout.fileno())
    finally:
        os.close(null)
    return CLOSED_PIPE_STATUS


if __name__ == "__main__":  # pragma: no cover
    run()

"""The scale options of ``hyperfan fan``: reverse search in parallel or on Dask, checkpoints,
streamed output, symmetry (issue 8).  :mod:`.fan_command` registers them and hands over to
:func:`run_scale` when one of them is used; without them ``hyperfan fan`` is unchanged."""

from __future__ import annotations

import argparse
import shlex

from ..errors import InputError
from ..io import write_fan
from .arguments import seconds, check_jobs

__all__ = ["add_scale_arguments", "uses_scale", "run_scale", "scale_paths"]


def add_scale_arguments(parser: argparse.ArgumentParser) -> None:
    scale = parser.add_argument_group(
        "scale",
        "Reverse search (no shared visited set) in parallel, on Dask, with checkpoints; symmetry. "
        "Any of --reverse-search, --jobs > 1, --dask, --checkpoint or --resume selects reverse search; "
        "the fan is the same as the plain traversal's.  An OUTPUT ending in .jsonl is written as a "
        "streamed fan file (hyperfan-fan-stream/1, one maximal cone per line).",
    )
    scale.add_argument("--reverse-search", action="store_true", help="use reverse search even serially")
    scale.add_argument(
        "-j", "--jobs", type=int, default=1, metavar="N",
        help="worker processes (default 1; at most the machine's cores unless --oversubscribe)",
    )
    scale.add_argument("--oversubscribe", action="store_true", help="allow more --jobs than cores")
    scale.add_argument(
        "--dask",
        nargs="?",
        const="local",
        metavar="ADDRESS",
        help="run on dask.distributed: an embedded local cluster with --jobs workers, or the scheduler at ADDRESS "
        "(e.g. tcp://host:8786, whose workers have hyperfan installed); needs the extra hyperfan[scale]",
    )
    scale.add_argument("--tls-ca-file", metavar="FILE", help="with --dask tls://ADDRESS: the cluster's CA certificate (PEM)")
    scale.add_argument("--tls-cert", metavar="FILE", help="with --dask tls://ADDRESS: this client's certificate (PEM)")
    scale.add_argument("--tls-key", metavar="FILE", help="with --dask tls://ADDRESS: this client's private key (PEM)")
    scale.add_argument(
        "--checkpoint",
        metavar="PATH",
        help="keep a checkpoint at PATH; the cones stream to PATH.cones.jsonl while the run goes on "
        "(or straight to OUTPUT if it ends in .jsonl, without ever holding the whole fan in memory)",
    )
    scale.add_argument(
        "--checkpoint-interval", type=seconds, default=60.0, metavar="SECONDS", help="seconds between checkpoints (default 60)"
    )
    scale.add_argument("--resume", action="store_true", help="continue the run kept at --checkpoint PATH")
    scale.add_argument("--force", action="store_true", help="let a fresh run replace an existing --checkpoint PATH")
    scale.add_argument(
        "--symmetry",
        action="store_true",
        help="find the isometries of the surface (on its Epstein-Penner decomposition at equal horocycle lengths, "
        "orientation-reversing ones included) and cross facets of one maximal cone per orbit only",
    )
    scale.add_argument(
        "--orbits",
        action="store_true",
        help="with --symmetry: write orbit representatives and the group's generators (hyperfan-fan-orbits/1) "
        "instead of the full fan",
    )


def scale_paths(args: argparse.Namespace) -> tuple[dict, dict]:
    """The file a checkpoint adds to the outputs checked before the run (``cli/output_paths.py``):
    its cone stream, unless the cones stream to ``-o``."""
    streamed = bool(args.output) and args.output.endswith(".jsonl") and args.format is None
    if not args.checkpoint or streamed:
        return {}, {}
    from ..secondary.checkpoint import stream_path_of

    return {}, {"the cone stream": str(stream_path_of(args.checkpoint))}


def uses_scale(args: argparse.Namespace) -> bool:
    return bool(
        args.reverse_search or args.jobs != 1 or args.dask is not None or args.checkpoint or args.resume
        or args.symmetry or args.orbits or args.tls_ca_file or args.tls_cert or args.tls_key
    )


def _security(args: argparse.Namespace):
    if not (args.tls_ca_file or args.tls_cert or args.tls_key):
        return None
    from ..secondary.parallel import dask_security

    return dask_security(args.tls_ca_file, args.tls_cert, args.tls_key)


def _print(key: str, value: object) -> None:
    print(f"{key + ':':32} {value}")


def run_scale(surface, args: argparse.Namespace, phases) -> int:
    tls_files = (args.tls_ca_file, args.tls_cert, args.tls_key)
    if any(tls_files) and args.dask in (None, "", "local"):
        raise InputError("--tls-ca-file, --tls-cert and --tls-key go with --dask tls://ADDRESS (the embedded cluster "
                         "of --dask alone listens on this machine only)")
    if args.orbits and not args.symmetry:
        raise InputError("--orbits needs --symmetry")
    if args.resume and not args.checkpoint:
        raise InputError("--resume needs --checkpoint PATH")
    if args.jobs < 1:
        raise InputError(f"--jobs must be at least 1, got {args.jobs}")
    if args.dask in (None, "", "local"):
        check_jobs(args.jobs, args.oversubscribe)
    reverse = args.reverse_search or args.jobs > 1 or args.dask is not None or args.checkpoint or args.resume
    if args.symmetry and reverse:
        raise InputError("--symmetry runs its own orbit traversal, serially; leave out --jobs, --dask, --checkpoint, --resume")
    if args.check:
        raise InputError("--check is a self-test of the plain traversal; leave out the scale options")
    command = shlex.join(["hyperfan", *args.argv])
    streamed = bool(args.output) and args.output.endswith(".jsonl") and args.format is None
    if args.symmetry:
        return _run_symmetric(surface, args, command, streamed, phases)
    return _run_reverse_search(surface, args, command, streamed, phases)


def fan_root(fan) -> tuple[int, ...]:
    from ..secondary.reverse_search import root_of

    return root_of(fan.surface)[1]


def _write(fan, output: str | None, command: str | None, streamed: bool, phases, root_point=(), fmt: str = "hyperfan") -> None:
    if not output:
        return
    with phases.phase("writing", "cones") as progress:
        if streamed:
            from ..io.stream import write_stream
            from ..secondary.records import records_of_fan

            write_stream(output, fan.surface, tuple(root_point or fan_root(fan)), records_of_fan(fan))
        else:
            write_fan(fan, output, fmt, command=command, progress=progress)
    _print("written", output)


def _run_reverse_search(surface, args: argparse.Namespace, command: str | None, streamed: bool, phases) -> int:
    from ..io.stream import stream_summary
    from ..secondary.parallel import peak_memory_mib, run_reverse_search

    stream = args.output if (streamed and args.checkpoint) else None
    with phases.phase("traversal", "cones", open_ended=True) as progress:
        run = run_reverse_search(
            surface,
            jobs=args.jobs,
            dask=args.dask,
            checkpoint=args.checkpoint,
            stream=stream,
            resume=args.resume,
            interval=args.checkpoint_interval,
            assemble=not stream,
            progress=progress,
            force=args.force,
            dask_security=_security(args),
        )
    if run.fan is not None:
        with phases.phase("f-vector", "faces", open_ended=True) as progress:
            run.fan.count_faces(progress)
        for key, value in run.fan.summary().items():
            if key != "time":
                _print(key, value)
    else:
        with phases.phase("f-vector"):
            summary = stream_summary(run.stream)
        _print("punctures", run.surface.num_punctures)
        _print("genus", run.surface.genus)
        _print("edges", run.surface.num_edges)
        _print("maximal cones", summary["maximal cones"])
        _print("rays", summary["rays"])
        _print("f-vector", " ".join(map(str, summary["f_vector"])))
    _print("arithmetic", run.surface.backend.name)
    where = {"serial": "in this process", "processes": f"{run.workers} processes"}.get(run.kind, f"dask, {run.workers} workers")
    _print("traversal", f"reverse search, {where}, {run.tasks} tasks" + (", resumed" if run.resumed else ""))
    if run.records:
        _print("facets crossed", sum(1 for r in run.records for f in r.facets if f[4] is not None))
    memory = peak_memory_mib()
    workers = f" (largest worker {memory['largest child']} MiB)" if run.kind != "serial" else ""
    _print("peak memory", f"{memory['main']} MiB{workers}")
    if run.fan is not None:
        _write(run.fan, args.output, command, streamed, phases, run.root_point, args.format or "hyperfan")
    elif args.output:
        _print("written", args.output)
    if args.checkpoint:
        _print("checkpoint", args.checkpoint)
    _print_times(phases)
    return 0


def _print_times(phases) -> None:
    for key, value in phases.summary().items():
        _print(key, value)


def _run_symmetric(surface, args: argparse.Namespace, command: str | None, streamed: bool, phases) -> int:
    from ..secondary.orbits import symmetric_fan

    with phases.phase("traversal", "orbits", open_ended=True) as progress:
        fan = symmetric_fan(surface, progress=progress)
    with phases.phase("f-vector", "faces", open_ended=True) as progress:
        fan.count_faces(progress)
    for key, value in fan.summary().items():
        if key != "time":
            _print(key, value)
    if args.output:
        if args.orbits:
            with phases.phase("writing"):
                write_fan(fan, args.output, "orbits", command=command)
            _print("written", args.output)
        else:
            _write(fan, args.output, command, streamed, phases, (), args.format or "hyperfan")
    _print_times(phases)
    return 0

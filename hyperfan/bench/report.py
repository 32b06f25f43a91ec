"""One run over the backends: timings, ratios to flint, shares of a fan's time, files.

How it times (``run_report``): every workload is first run once untimed per backend (imports,
caches, and the exact answers, which must agree across backends), then ``repeats`` times
per backend, the backends interleaved in a rotating order so that a burst of other work on
the (shared) machine hits all of them alike, after a full garbage collection (``hyperfan
bench`` runs with the collector paused, as :mod:`timeit` does; the library leaves it as its
caller has it).  The best time per backend is kept and divided by
flint's: only ratios *within one run* are meaningful on a shared machine.

Shares of a fan's time come from one extra run with flint under a small profiler
(:func:`sys.setprofile`) that times hyperfan's functions by what they do (flips, edge forms,
cones, pycddlib), from entering a group's outermost function to leaving it.  The profiler
slows every Python-level call, so the shares are approximate.
"""

from __future__ import annotations

import csv
import datetime
import gc
import io
import os
import platform
import shlex
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable, Sequence

from ..errors import InternalError
from ..numbers import get_backend
from ..secondary.traversal import secondary_fan
from .workloads import PTOLEMY_LENGTHS, Workload, flip_bit_series

__all__ = ["run_report", "fan_shares", "cpu_model", "machine_info", "write_report", "format_table", "format_markdown", "load_report"]

REFERENCE = "flint"

# share groups, the first that matches (file with "/", function name) wins
_GROUPS: dict[str, Callable[[str, str], bool]] = {
    "pycddlib": lambda f, fn: f.endswith("hyperfan/polyhedra/cdd_adapter.py"),
    "cones": lambda f, fn: "hyperfan/polyhedra/" in f or f.endswith("hyperfan/numbers/linalg.py"),
    "edge forms": lambda f, fn: (
        f.endswith("hyperfan/surface/delaunay.py")
        and fn in {"edge_form", "edge_forms", "integer_edge_forms", "normalised_corners", "sign_at", "sign", "__missing__", "_failing_edges"}
    )
    or (f.endswith("hyperfan/numbers/__init__.py") and fn in {"primitive_integer_vector", "_primitive_fmpq_vector"}),
    "flips": lambda f, fn: f.endswith("hyperfan/surface/triangulation.py") and fn == "flip",
}


def fan_shares(surface: Any) -> dict[str, float]:
    """Share (0..1) of :func:`secondary_fan`'s time spent in each group, from one profiled run.

    A group's time runs from entering its outermost function to leaving it (nested calls of
    the same group are not counted twice); ``cones`` includes ``pycddlib``.
    """
    groups: dict[Any, str | None] = {}
    depth = dict.fromkeys(_GROUPS, 0)
    entered = dict.fromkeys(_GROUPS, 0.0)
    spent = dict.fromkeys(_GROUPS, 0.0)
    stack: list[str | None] = []
    clock = time.perf_counter

    def group_of(code: Any) -> str | None:
        if code not in groups:
            path = code.co_filename.replace(os.sep, "/")
            groups[code] = next((g for g, member in _GROUPS.items() if member(path, code.co_name)), None)
        return groups[code]

    def profiler(frame: Any, event: str, arg: Any) -> None:
        if event == "call":
            g = group_of(frame.f_code)
            stack.append(g)
            if g is not None:
                if depth[g] == 0:
                    entered[g] = clock()
                depth[g] += 1
        elif event == "return" and stack:
            g = stack.pop()
            if g is not None:
                depth[g] -= 1
                if depth[g] == 0:
                    spent[g] += clock() - entered[g]

    started = clock()
    sys.setprofile(profiler)
    try:
        secondary_fan(surface)
    finally:
        sys.setprofile(None)
    total = clock() - started
    return {g: spent[g] / total for g in _GROUPS}


def _timed(workload: Workload, backend: str) -> float:
    state = workload.prepare(get_backend(backend))
    gc.collect()  # (the collector stays as the caller has it: ``hyperfan bench`` pauses it)
    started = time.perf_counter()
    workload.run(state)
    return time.perf_counter() - started


def run_workload(workload: Workload, backends: Sequence[str], repeats: int) -> dict[str, Any]:
    """Time one workload on every backend (see the module docstring); check the answers agree."""
    answers = {}
    details: dict[str, Any] = {}
    for b in backends:
        result = workload.run(workload.prepare(get_backend(b)))
        answers[b] = workload.fingerprint(result)
        if not details:
            details = workload.describe(result)
    first = backends[0]
    for b in backends[1:]:
        if answers[b] != answers[first]:
            raise InternalError(f"benchmark {workload.name!r}: backends {first} and {b} give different answers")
    times: dict[str, list[float]] = {b: [] for b in backends}
    for r in range(repeats):
        for b in backends[r % len(backends):] + backends[: r % len(backends)]:
            times[b].append(_timed(workload, b))
    best = {b: min(ts) for b, ts in times.items()}
    reference = REFERENCE if REFERENCE in best else first
    return {
        "name": workload.name,
        "kind": workload.kind,
        "measures": workload.measures,
        "surface": workload.surface,
        "details": details,
        "seconds": best,
        "runs": times,
        "ratios": {b: best[b] / best[reference] for b in backends},
        "reference": reference,
        "same_answer_on_every_backend": True,
    }


def run_report(
    workloads: Sequence[Workload],
    backends: Sequence[str],
    repeats: int,
    series_flips: int,
    series_block: int,
    command: str,
    log: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Everything of one run: machine, command, the table's rows, fan shares, the flip series
    (one function, as the report is one document assembled in the order it is printed)."""
    backends = list(backends)
    for b in backends:
        get_backend(b)  # fails early, naming the pip extra, if a library is missing
    info = machine_info()
    rows = []
    for workload in workloads:
        if log:
            log(f"bench: {workload.name} ...")
        row = run_workload(workload, backends, repeats)
        if workload.kind == "fan":
            reference = row["reference"]
            row["shares"] = {reference: fan_shares(workload.prepare(get_backend(reference)))}
        rows.append(row)
    fan_seconds = {r["surface"]: r["seconds"] for r in rows if r["kind"] == "fan"}
    for r in rows:
        if r["kind"].startswith("cone conversions") and r["surface"] in fan_seconds:
            fans = fan_seconds[r["surface"]]
            r["share_of_fan"] = {b: r["seconds"][b] / fans[b] for b in backends}
    if log:
        log("bench: flip sequence series ...")
    series: dict[str, list] = {}
    for b in backends:
        best: list[tuple[int, int, float]] | None = None
        for _ in range(max(1, min(repeats, 2))):
            run = flip_bit_series(b, series_flips, series_block, time.perf_counter)
            best = run if best is None else [(f, bits, min(s, t)) for (f, bits, s), (_, _, t) in zip(best, run)]
        series[b] = [list(p) for p in best or []]
    info["load_average_end"] = list(os.getloadavg())
    return {
        "benchmark": "hyperfan exact-arithmetic backends: time relative to flint (fmpq), one run",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "command": command,
        "machine": info,
        "backends": backends,
        "repeats": repeats,
        "method": "best of `repeats` timed runs per backend after one untimed run, backends interleaved, "
        "gc off while timing; ratio = best time / best flint time; shares from one profiled run with flint",
        "rows": rows,
        "flip_bits": {
            "sequence": f"once-punctured torus (0,1,2)(~0,~1,~2), lengths {', '.join(PTOLEMY_LENGTHS)}, flips 0,1,0,1,...",
            "flips": series_flips,
            "block": series_block,
            "columns": ["flips", "bits", "seconds_per_flip"],
            "series": series,
        },
    }


def _version(module: str) -> str | None:
    try:
        from importlib.metadata import version

        return version(module)
    except Exception:
        return None


def cpu_model() -> str:
    """The processor's name (from /proc/cpuinfo where there is one)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def machine_info() -> dict[str, Any]:
    cpu = cpu_model()
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10).stdout.strip() or None
    except (OSError, subprocess.TimeoutExpired):
        commit = None
    ground = getattr(sys.modules.get("sympy.external.gmpy"), "GROUND_TYPES", None)  # sympy's integers: gmpy or python
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "python-flint": _version("python-flint"),
        "gmpy2": _version("gmpy2"),
        "sympy": _version("sympy"),
        "sympy_ground_types": ground,
        "pycddlib": _version("pycddlib"),
        "git_commit": commit,
        "load_average_start": list(os.getloadavg()),
        "note": "shared machine: absolute times are noisy; compare ratios within this one run",
    }


# -- output -------------------------------------------------------------------------------


def _size(row: dict[str, Any]) -> str:
    d = row["details"]
    if row["kind"] == "fan":
        return f"{d['maximal_cones']} cones"
    if row["kind"] == "ptolemy":
        return f"{d['bits']} bits"
    if row["kind"] == "edge inequalities":
        return f"{d['triangulations']} triangulations"
    if row["kind"] == "flip algorithm":
        return f"{d['flips']} flips"
    if row["kind"].startswith("cone conversions"):
        return f"{d['cones']} cones"
    return ""


def _share(row: dict[str, Any]) -> str:
    ref = row["reference"]
    if "shares" in row and row["shares"].get(ref):
        s = row["shares"][ref]
        return f"cones {100 * s['cones']:.0f}% (pycddlib {100 * s['pycddlib']:.0f}%), forms {100 * s['edge forms']:.0f}%, flips {100 * s['flips']:.0f}%"
    if "share_of_fan" in row:
        return f"{100 * row['share_of_fan'][ref]:.0f}% of the fan's time"
    return ""


def table_rows(report: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    backends = report["backends"]
    ref = report["rows"][0]["reference"] if report["rows"] else REFERENCE
    header = ["workload", "size", f"{ref} s", *backends, f"share of fan time ({ref})"]
    body = []
    for row in report["rows"]:
        body.append(
            [row["name"], _size(row), f"{row['seconds'][ref]:.4f}", *(f"{row['ratios'][b]:.2f}" for b in backends), _share(row)]
        )
    return header, body


def format_table(report: dict[str, Any]) -> str:
    """The ratio table as aligned plain text."""
    header, body = table_rows(report)
    widths = [max(len(r[i]) for r in [header, *body]) for i in range(len(header))]
    lines = ["  ".join(c.ljust(w) if i in (0, 1, len(header) - 1) else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))) for r in [header, *body]]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(line.rstrip() for line in lines)


def format_markdown(report: dict[str, Any]) -> str:
    """The ratio table in markdown, with the command and the machine (for the README)."""
    m = report["machine"]
    header, body = table_rows(report)
    ref = report["rows"][0]["reference"] if report["rows"] else REFERENCE
    lines = [
        f"Time relative to {ref} (lower is faster; {ref} = 1.00), best of {report['repeats']} runs per backend, "
        f"from one run of `{report['command']}` on {report['date'][:10]}: {m['cpu']}, {m['cores']} cores, "
        f"Python {m['python']}, python-flint {m['python-flint']}, gmpy2 {m['gmpy2']}, sympy {m['sympy']}, "
        f"pycddlib {m['pycddlib']}; load average {m['load_average_start'][0]:.2f} at the start, "
        f"{m.get('load_average_end', [float('nan')])[0]:.2f} at the end (a shared machine: compare ratios, not seconds).",
        "",
        "| " + " | ".join(header) + " |",
        "| " + " | ".join(["---", "---", *(["---:"] * (len(header) - 3)), "---"]) + " |",
    ]
    lines += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(lines) + "\n"


def write_report(report: dict[str, Any], json_path: str | Path | None, csv_path: str | Path | None) -> list[str]:
    """Write the report as JSON (everything) to ``json_path`` and as CSV (the table, one row
    per workload) to ``csv_path``, each only if given; the paths written."""
    import json

    from ..io.atomic import atomic_writer as written

    done = []
    if json_path is not None:
        with written(json_path) as handle:
            handle.write(json.dumps(report, indent=1) + "\n")
        done.append(str(json_path))
    if csv_path is not None:
        with written(csv_path) as handle:
            handle.write(report_csv(report))
        done.append(str(csv_path))
    return done


def report_csv(report: dict[str, Any]) -> str:
    """The table as CSV, one row per workload, with the command, date and machine on every row."""
    backends = report["backends"]
    machine = "; ".join(f"{k}={v}" for k, v in report["machine"].items() if k != "note")
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(
        ["workload", "kind", "surface", "size", *(f"{b}_ratio" for b in backends), *(f"{b}_seconds" for b in backends),
         "share", "command", "date", "machine"]
    )
    for row in report["rows"]:
        writer.writerow(
            [row["name"], row["kind"], row["surface"] or "", _size(row), *(f"{row['ratios'][b]:.4f}" for b in backends),
             *(f"{row['seconds'][b]:.6f}" for b in backends), _share(row), report["command"], report["date"], machine]
        )
    return buffer.getvalue()


def load_report(path: str | Path) -> dict[str, Any]:
    from ..limits import read_json

    return read_json(path)


def command_line(argv: Sequence[str]) -> str:
    return shlex.join(["hyperfan", *argv])

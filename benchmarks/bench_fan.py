"""Whole-process time of ``hyperfan fan`` against polymake's ``SECONDARY_FAN`` (issue 3).

What it measures: wall-clock time of one whole process, start-up included, on the same
surface: ``python3 -m hyperfan fan SURFACE --quiet`` (Python start-up, imports, the
traversal, the f-vector, the summary) and ``polymake --script FILE`` with a script that
builds the same ``topaz::HyperbolicSurface`` (DCEL and Penner coordinates from
:func:`hyperfan.surface.formats.polymake_script_lines`) and prints ``N_MAXIMAL_CONES`` and
``F_VECTOR`` (polymake start-up, about 3-4 s, included).  Both outputs are parsed and must
agree (number of maximal cones and f-vector); a disagreement stops the benchmark.

Reported: the median of the runs of each program, made in one sitting, interleaved
(hyperfan, polymake, hyperfan, ...), and the ratio of the medians, for wall-clock time and
for CPU time (user + system of the child process, from ``getrusage``).  The machine is
shared with other work: single wall-clock runs are noisy, medians less so, CPU times least;
the load average before and after is recorded.

Expected growth: hyperfan's traversal makes one facet crossing (a perturbed flip algorithm
and one exact double description) per maximal cone, so its time grows roughly linearly in
the number of maximal cones times the cost of one cone (which grows with the number of
punctures and edges); polymake's grows much faster (2 s for the 3-punctured sphere, 7-10 s
for the tetrahedron, 31-57 s for the 5-punctured and ~290 s for the 6-punctured sphere on
the reference machine).

Targets (issue 3): the 6-punctured sphere in under 3 s, and at least 100 times faster than
polymake on the 5- and 6-punctured spheres.

Usage (from the repository root)::

    python3 benchmarks/bench_fan.py                      # everything; ~15 minutes
    python3 benchmarks/bench_fan.py --quick              # no polymake on the 5/6-punctured spheres
    python3 benchmarks/bench_fan.py --polymake-max-seconds 150   # polymake once on the 6-punctured sphere

``--polymake-max-seconds S`` (default 1000): once a polymake run on a surface took more than
``S`` CPU seconds, polymake is not run again on it (at 150 the 6-punctured sphere, 165-290 s,
runs once, saving about 6 minutes; CPU rather than wall-clock time, so that a busy machine
does not cut a surface's runs short).
Results go to ``benchmarks/results/fan.json`` and ``benchmarks/results/fan.md``.
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import platform
import re
import resource
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hyperfan.bench.report import cpu_model
from hyperfan.io.atomic import atomic_write  # results replace the old ones whole, or not at all

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
sys.path.insert(0, str(ROOT))

# name, surface file, description, whether polymake is slow on it (skipped by --quick)
SURFACES = [
    ("tetrahedron", "examples/tetrahedron.json", "sphere, 4 punctures (tetrahedron), lengths 1", False),
    ("tetrahedron_generic", "examples/tetrahedron_generic.json", "sphere, 4 punctures (tetrahedron), lengths 1..6", False),
    ("square_torus", "examples/square_torus.json", "torus, 4 punctures (square, thesis 5.4), lengths 1", False),
    ("sphere5", "examples/sphere5.json", "sphere, 5 punctures (bipyramid over a triangle), lengths 1", True),
    ("sphere6", "examples/sphere6.json", "sphere, 6 punctures (bipyramid over a square), lengths 1", True),
]

TARGETS = {"sphere6_seconds": 3.0, "speedup": 100.0, "speedup_surfaces": ["sphere5", "sphere6"]}


def polymake_script(surface_file: Path) -> str:
    from hyperfan.surface.formats import polymake_script_lines, read_surface

    lines = polymake_script_lines(read_surface(surface_file))
    return (
        "use application 'fan';\nuse application 'topaz';\n"
        f"{lines}\n"
        'my $f = $s->give("SECONDARY_FAN");\n'
        'print "RESULT ", $f->N_MAXIMAL_CONES, " ", $f->F_VECTOR, "\\n";\n'
    )


def timed(command: list[str]) -> tuple[float, float, str]:
    """Wall-clock and CPU (user + system of the child) seconds of one run, and its output."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    seconds = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        raise SystemExit(f"bench_fan: {shlex.join(command)} failed ({done.returncode}):\n{done.stderr}")
    return seconds, cpu, done.stdout


def parse_hyperfan(output: str) -> tuple[int, list[int]]:
    fields = dict(line.split(":", 1) for line in output.splitlines() if ":" in line)
    return int(fields["maximal cones"]), [int(x) for x in fields["f-vector"].split()]


def parse_polymake(output: str) -> tuple[int, list[int]]:
    match = re.search(r"^RESULT (\d+) ([\d ]+)$", output, re.MULTILINE)
    if match is None:
        raise SystemExit(f"bench_fan: cannot parse polymake's output:\n{output}")
    return int(match.group(1)), [int(x) for x in match.group(2).split()]


def machine_info() -> dict[str, object]:
    cpu = cpu_model()

    def output(command: list[str]) -> str | None:
        try:
            done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=60)
            return (done.stdout + done.stderr).strip() or None
        except (OSError, subprocess.TimeoutExpired):
            return None

    polymake_version = output(["polymake", "--version"]) if shutil.which("polymake") else None
    dirty = output(["git", "status", "--porcelain", "--untracked-files=no"])
    try:  # identifies the working tree's state when it differs from the commit
        diff = subprocess.run(["git", "diff", "HEAD"], cwd=ROOT, capture_output=True, timeout=60).stdout
        diff_sha1 = hashlib.sha1(diff).hexdigest() if diff else None
    except (OSError, subprocess.TimeoutExpired):
        diff_sha1 = None
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "polymake": polymake_version.splitlines()[0] if polymake_version else None,
        "git_commit": output(["git", "rev-parse", "HEAD"]),
        "git_tracked_files_modified": bool(dirty),
        "git_diff_sha1": diff_sha1,
        "load_average_start": list(os.getloadavg()),
        "note": "shared 2-core machine: single runs are noisy; medians are reported",
        "bytecode": "hyperfan's .pyc files written by compileall before timing (as pip install does)",
    }


def compile_bytecode() -> None:
    """Write hyperfan's ``.pyc`` files once, as ``pip install`` does.  This machine sets
    ``PYTHONDONTWRITEBYTECODE=1``, so an editable checkout would otherwise recompile every
    module from source in every run (about 40 ms), which no installed hyperfan does.
    ``force``: compileall judges a ``.pyc`` fresh by the source's modification time in whole
    seconds, the importer also by its size, so a file edited within a second of the last
    compilation would otherwise be recompiled from source in every run."""
    import compileall

    compileall.compile_dir(str(ROOT / "hyperfan"), quiet=1, force=True)


def run(args: argparse.Namespace) -> dict[str, object]:
    compile_bytecode()
    info = machine_info()
    records = []
    with tempfile.TemporaryDirectory(prefix="bench_fan_") as tmp:
        for name, file, description, slow in SURFACES:
            if args.only and name not in args.only:
                continue
            surface = ROOT / file
            script = Path(tmp) / f"{name}.pl"
            script.write_text(polymake_script(surface))
            with_polymake = not args.no_polymake and not (args.quick and slow)
            hyperfan_command = [sys.executable, "-m", "hyperfan", "fan", file, "--quiet"]
            polymake_command = ["polymake", "--script", str(script)]
            hyperfan_times: list[float] = []
            polymake_times: list[float] = []
            hyperfan_cpu: list[float] = []
            polymake_cpu: list[float] = []
            answer = None
            for i in range(max(args.runs, args.polymake_runs if with_polymake else 0)):
                if i < args.runs:
                    seconds, cpu, out = timed(hyperfan_command)
                    hyperfan_times.append(seconds)
                    hyperfan_cpu.append(cpu)
                    answer = parse_hyperfan(out)
                    print(f"{name}: hyperfan run {i + 1}: {seconds:.2f} s (cpu {cpu:.2f} s)", file=sys.stderr, flush=True)
                too_slow = polymake_cpu and max(polymake_cpu) > args.polymake_max_seconds
                if with_polymake and i < args.polymake_runs and not too_slow:
                    seconds, cpu, out = timed(polymake_command)
                    polymake_times.append(seconds)
                    polymake_cpu.append(cpu)
                    theirs = parse_polymake(out)
                    print(f"{name}: polymake run {i + 1}: {seconds:.2f} s (cpu {cpu:.2f} s)", file=sys.stderr, flush=True)
                    if theirs != answer:
                        raise SystemExit(f"bench_fan: {name}: hyperfan found {answer}, polymake {theirs}")
            hyperfan_median = statistics.median(hyperfan_times)
            polymake_median = statistics.median(polymake_times) if polymake_times else None
            records.append(
                {
                    "name": name,
                    "surface": file,
                    "description": description,
                    "maximal_cones": answer[0],
                    "f_vector": answer[1],
                    "polymake_agrees": bool(polymake_times),
                    "hyperfan_command": shlex.join(["python3", *hyperfan_command[1:]]),
                    "polymake_command": "polymake --script " + script.name,
                    "hyperfan_seconds": hyperfan_times,
                    "polymake_seconds": polymake_times,
                    "hyperfan_cpu_seconds": hyperfan_cpu,
                    "polymake_cpu_seconds": polymake_cpu,
                    "hyperfan_median": hyperfan_median,
                    "polymake_median": polymake_median,
                    "hyperfan_cpu_median": statistics.median(hyperfan_cpu),
                    "polymake_cpu_median": statistics.median(polymake_cpu) if polymake_cpu else None,
                    "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                    "load_average": list(os.getloadavg()),
                    "git_commit": info["git_commit"],
                    "speedup": polymake_median / hyperfan_median if polymake_median else None,
                    "cpu_speedup": statistics.median(polymake_cpu) / statistics.median(hyperfan_cpu) if polymake_cpu else None,
                }
            )
    info["load_average_end"] = list(os.getloadavg())
    return {
        "benchmark": "hyperfan fan vs polymake SECONDARY_FAN, whole process",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "command": shlex.join(["python3", "benchmarks/bench_fan.py", *sys.argv[1:]]),
        "machine": info,
        "targets": TARGETS,
        "results": records,
    }


def markdown(report: dict) -> str:
    m = report["machine"]
    commands = report["command"] if isinstance(report["command"], list) else [report["command"]]
    dates = sorted({r.get("date", report["date"])[:16] for r in report["results"]})
    commits = sorted({str(r.get("git_commit", m["git_commit"]))[:10] for r in report["results"]})
    lines = [
        "# `hyperfan fan` against polymake's `SECONDARY_FAN` (whole process)",
        "",
        f"Command{'s' if len(commands) > 1 else ''}: {', then '.join(f'`{c}`' for c in commands)}; "
        f"{', '.join(dates)} (UTC).  Machine: {m['cpu']}, {m['cores']} cores, "
        f"Python {m['python']}, {m['polymake']}; commit{'s' if len(commits) > 1 else ''} {', '.join(commits)}"
        f"{' with modified files' if m['git_tracked_files_modified'] else ''}; load average "
        f"{m['load_average_start'][0]:.2f} at the start, {m['load_average_end'][0]:.2f} at the end.  "
        "Shared machine: medians of the runs (n = number of runs), noisy.",
        "",
        "Wall-clock time is what a user waits; CPU time (user + system of the process) is less "
        "sensitive to other work on the machine.",
        "",
        "| surface | maximal cones | f-vector | hyperfan wall (n) | polymake wall (n) | speed-up | hyperfan CPU | polymake CPU | CPU speed-up | load after |",
        "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in report["results"]:
        ran = bool(r["polymake_median"])
        poly = f"{r['polymake_median']:.2f} s ({len(r['polymake_seconds'])})" if ran else "not run"
        speed = f"{r['speedup']:.0f}x" if ran else ""
        poly_cpu = f"{r['polymake_cpu_median']:.2f} s" if ran else ""
        cpu_speed = f"{r['cpu_speedup']:.0f}x" if ran else ""
        lines.append(
            f"| {r['description']} | {r['maximal_cones']} | {' '.join(map(str, r['f_vector']))} | "
            f"{r['hyperfan_median']:.2f} s ({len(r['hyperfan_seconds'])}) | {poly} | {speed} | "
            f"{r['hyperfan_cpu_median']:.2f} s | {poly_cpu} | {cpu_speed} | {r.get('load_average', [float('nan')])[0]:.1f} |"
        )
    lines += ["", "Targets: " + "; ".join(target_lines(report)), ""]
    return "\n".join(lines)


def target_lines(report: dict) -> list[str]:
    by_name = {r["name"]: r for r in report["results"]}
    out = []
    def verdict(ok: bool) -> str:
        return "met" if ok else "NOT met"

    if "sphere6" in by_name:
        r = by_name["sphere6"]
        limit = TARGETS["sphere6_seconds"]
        out.append(
            f"6-punctured sphere in {r['hyperfan_median']:.2f} s wall, {r['hyperfan_cpu_median']:.2f} s CPU "
            f"(target < {limit:.0f} s: {verdict(r['hyperfan_median'] < limit)} wall, {verdict(r['hyperfan_cpu_median'] < limit)} CPU)"
        )
    for name in TARGETS["speedup_surfaces"]:
        r = by_name.get(name)
        if r and r["speedup"]:
            goal = TARGETS["speedup"]
            out.append(
                f"{name} {r['speedup']:.0f}x faster wall, {r['cpu_speedup']:.0f}x CPU "
                f"(target >= {goal:.0f}x: {verdict(r['speedup'] >= goal)} wall, {verdict(r['cpu_speedup'] >= goal)} CPU)"
            )
    return out


def merged(old: dict, new: dict) -> dict:
    """``old`` with the surfaces of ``new`` replaced (each record keeps its own date and load)."""
    names = [r["name"] for r in new["results"]]
    kept = []
    for r in old["results"]:
        if r["name"] not in names:
            r.setdefault("date", old["date"])
            r.setdefault("load_average", old["machine"].get("load_average_end"))
            r.setdefault("git_commit", old["machine"].get("git_commit"))
            kept.append(r)
    results = kept + new["results"]
    order = [s[0] for s in SURFACES]
    results.sort(key=lambda r: order.index(r["name"]) if r["name"] in order else len(order))
    commands = old["command"] if isinstance(old["command"], list) else [old["command"]]
    return {**new, "command": [*commands, new["command"]], "results": results}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="hyperfan runs per surface (default 5)")
    parser.add_argument("--polymake-runs", type=int, default=3, help="polymake runs per surface (default 3)")
    parser.add_argument(
        "--polymake-max-seconds",
        type=float,
        default=1000.0,
        help="do not repeat polymake on a surface once a run took more CPU seconds than this (default 1000 s)",
    )
    parser.add_argument("--quick", action="store_true", help="no polymake on the 5- and 6-punctured spheres")
    parser.add_argument("--no-polymake", action="store_true", help="hyperfan only")
    parser.add_argument("--only", nargs="+", metavar="NAME", help=f"only these surfaces ({', '.join(s[0] for s in SURFACES)})")
    parser.add_argument(
        "--merge", action="store_true", help="replace only the surfaces run now in an existing results file"
    )
    parser.add_argument("--output", default=str(RESULTS / "fan"), help="results path without extension (default benchmarks/results/fan)")
    args = parser.parse_args()
    if not args.no_polymake and shutil.which("polymake") is None:
        raise SystemExit("bench_fan: polymake is not installed (bash scripts/setup --peers); use --no-polymake")
    report = run(args)
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    if args.merge and out.with_suffix(".json").exists():
        report = merged(json.loads(out.with_suffix(".json").read_text()), report)
    atomic_write(out.with_suffix(".json"), json.dumps(report, indent=2) + "\n")
    atomic_write(out.with_suffix(".md"), markdown(report))
    print(markdown(report))


if __name__ == "__main__":
    main()

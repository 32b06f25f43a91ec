"""Planar secondary fans: hyperfan against gfan, TOPCOM and polymake, whole processes.

    python3 benchmarks/bench_planar.py [--repeats 3] [--extra] [--no-polymake]

For every configuration of ``tests/data/planar`` (and with ``--extra`` a few larger ones:
convex 10- and 11-gons, where gfan takes seconds, and a random 10-point set, where gfan
overflows) this runs, in one sitting and alternating between the programs, each of

- ``python3 -m hyperfan planar FILE --quiet`` (the fan, its rays, f-vector and summary),
- ``gfan _secondaryfan`` (points with a coordinate 1 prepended),
- ``topcom-points2triangs --regular`` (points homogenised with a trailing 1; TOPCOM lists
  the regular triangulations, it does not compute the cones),
- ``polymake --script`` with ``secondary_fan(PointConfiguration)`` (mostly start-up),

``--repeats`` times and records the median wall-clock time of the whole process, in
``benchmarks/results/planar.json`` and as a markdown table on standard output (and in
``benchmarks/results/planar.md``).  A peer that is missing or fails is recorded as such.

Expected growth: hyperfan does one lower hull (O(n^2) exact sign tests) and one small
double description per regular triangulation, so its time is about (number of regular
triangulations) x 0.1-1 ms plus 0.3 s of Python start-up; gfan's grows faster per cone.
"""

from __future__ import annotations

import argparse
import json
import platform
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hyperfan.io.atomic import atomic_write  # results replace the old ones whole, or not at all

ROOT = Path(__file__).resolve().parents[1]
PEERS = ROOT / "tests" / "data" / "planar"
RESULTS = ROOT / "benchmarks" / "results"


def configurations(extra: bool) -> dict[str, list[tuple[int, int]]]:
    result = {}
    for path in sorted(PEERS.glob("*.points")):
        result[path.stem] = [tuple(int(x) for x in line.split()) for line in path.read_text().splitlines() if line.strip()]
    if extra:
        result["ngon10"] = [(x, x * x) for x in range(10)]
        result["ngon11"] = [(x, x * x) for x in range(11)]
        rng = random.Random(1)
        points: set[tuple[int, int]] = set()
        while len(points) < 10:
            points.add((rng.randint(0, 20), rng.randint(0, 20)))
        result["rand10_s1"] = sorted(points)
    return result


def timed(command: list[str], stdin: str, timeout: float) -> tuple[float | None, str]:
    started = time.perf_counter()
    try:
        result = subprocess.run(command, input=stdin, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timeout"
    seconds = time.perf_counter() - started
    if result.returncode != 0:
        return None, (result.stderr.strip().splitlines() or ["failed"])[-1][:120]
    return seconds, result.stdout


def commands(name: str, points: list[tuple[int, int]], workdir: Path, use_polymake: bool) -> dict[str, tuple[list[str], str]]:
    points_file = workdir / f"{name}.points"
    points_file.write_text("".join(f"{x} {y}\n" for x, y in points))
    result = {"hyperfan": ([sys.executable, "-m", "hyperfan", "planar", str(points_file), "--quiet"], "")}
    if shutil.which("gfan"):
        result["gfan"] = (["gfan", "_secondaryfan"], "{" + ",".join(f"(1,{x},{y})" for x, y in points) + "}\n")
    if shutil.which("topcom-points2triangs"):
        result["topcom"] = (["topcom-points2triangs", "--regular"], "[" + ",".join(f"[{x},{y},1]" for x, y in points) + "]\n")
    if use_polymake and shutil.which("polymake"):
        script = workdir / f"{name}.pl"
        rows = ",".join(f"[1,{x},{y}]" for x, y in points)
        script.write_text(
            'use application "fan";\n'
            f"my $f = secondary_fan(new polytope::PointConfiguration(POINTS=>[{rows}]));\n"
            'print $f->N_MAXIMAL_CONES, " ", $f->N_RAYS, "\\n";\n'
        )
        result["polymake"] = (["polymake", "--script", str(script)], "")
    return result


def count_of(program: str, output: str) -> str:
    if program == "hyperfan":
        return next((line.split()[-1] for line in output.splitlines() if line.startswith("maximal cones:")), "?")
    if program == "gfan":
        return str(output.split("MAXIMAL_CONES", 1)[-1].count("{"))
    if program == "topcom":
        return str(sum(1 for line in output.splitlines() if ":=" in line))
    return output.split()[0] if output.split() else "?"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--extra", action="store_true", help="also larger configurations")
    parser.add_argument("--no-polymake", action="store_true", help="leave polymake out (it takes seconds per run)")
    parser.add_argument("--timeout", type=float, default=600)
    args = parser.parse_args()
    programs = ["hyperfan", "gfan", "topcom", "polymake"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, points in configurations(args.extra).items():
            runs = commands(name, points, Path(tmp), not args.no_polymake and not (args.extra and len(points) > 9))
            times: dict[str, list[float]] = {p: [] for p in runs}
            notes: dict[str, str] = {}
            for _ in range(args.repeats):
                for program, (command, stdin) in runs.items():
                    if program in notes and notes[program].startswith(("failed:", "timeout")):
                        continue
                    seconds, output = timed(command, stdin, args.timeout)
                    if seconds is None:
                        notes[program] = f"failed: {output}" if output != "timeout" else "timeout"
                    else:
                        times[program].append(seconds)
                        notes.setdefault(program, count_of(program, output))
            row = {"config": name, "points": len(points)}
            for program in programs:
                row[program] = statistics.median(times[program]) if times.get(program) else None
                row[program + "_note"] = notes.get(program, "not run")
            rows.append(row)
            print(f"{name}: " + ", ".join(f"{p} {row[p]:.3f}s" if row[p] is not None else f"{p} {row[p + '_note']}" for p in programs), file=sys.stderr, flush=True)
    table = ["| config | points | regular (hyperfan / gfan / TOPCOM) | hyperfan s | gfan s | TOPCOM s | polymake s |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for row in rows:
        def cell(p):
            return f"{row[p]:.3f}" if row[p] is not None else row[p + "_note"][:40]
        counts = " / ".join(row[p + "_note"] if row[p] is not None else "-" for p in ("hyperfan", "gfan", "topcom"))
        table.append(f"| {row['config']} | {row['points']} | {counts} | {cell('hyperfan')} | {cell('gfan')} | {cell('topcom')} | {cell('polymake')} |")
    RESULTS.mkdir(parents=True, exist_ok=True)
    meta = {"repeats": args.repeats, "python": sys.version.split()[0], "machine": platform.machine(), "date": time.strftime("%Y-%m-%d %H:%M")}
    atomic_write(RESULTS / "planar.json", json.dumps({"meta": meta, "rows": rows}, indent=1) + "\n")
    atomic_write(RESULTS / "planar.md", "\n".join(table) + "\n")
    print("\n".join(table))


if __name__ == "__main__":
    main()

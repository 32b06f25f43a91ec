"""Scale (issue 8): the plain traversal vs reverse search serially, on 2 processes, on Dask, and
the orbit traversal, on the 6- and 7-punctured spheres (bipyramids, lengths 1) and generic
5- and 6-punctured spheres.

What it measures: for every surface and mode, one whole process ``python3 -m hyperfan fan
SURFACE --quiet [mode options]`` (start-up, imports, the traversal, the f-vector, the summary):
wall-clock seconds, CPU seconds of the process and its reaped workers (``wait4``), the peak
resident memory of the main process (``wait4``'s ``ru_maxrss``) and of the largest worker (as
the process reports it).  Every mode must give the same number of maximal cones and the same
f-vector; a disagreement stops the benchmark.

Modes: ``plain`` (the breadth-first facet-crossing traversal, the default of ``hyperfan fan``),
``reverse`` (reverse search, serial), ``jobs2`` (reverse search on 2 worker processes),
``dask2`` (reverse search on an embedded Dask LocalCluster with 2 workers), ``symmetry`` (the
orbit traversal, serial, full fan assembled).

Expected growth: all modes are linear in the number of maximal cones times the cost of one
cone.  The plain traversal crosses ``N - 1`` facets; reverse search crosses every interior
facet once (about ``N * facets per cone / 2``, 2.5-4 times as many here), so serially it is
that much slower, and 2 workers can at best halve that: on this 2-core machine ``--jobs 2`` is
not faster than the plain traversal (and with both cores taken by other jobs, as during the
recorded runs, it is not faster than serial reverse search either; ``docs/scale.md``).  The orbit traversal crosses about ``N / |G|`` facets and
then spends its time building the full fan (``|G|`` = 48 for the octahedron, 20 for the
7-punctured bipyramid, 1 for the generic spheres).

The machine is shared (2 cores, other engineers' jobs): the load average before and after
each run is recorded; compare ratios within one run, never seconds across runs.

Usage (from the repository root)::

    python3 benchmarks/bench_scale.py                    # everything; 10-40 minutes, depending on the load
    python3 benchmarks/bench_scale.py --quick            # sphere6 and the generic 5-punctured sphere
    python3 benchmarks/bench_scale.py --surfaces sphere7 --modes symmetry,plain
    python3 benchmarks/bench_scale.py --surfaces sphere8 --modes plain,symmetry   # 148,700 cones; about 8 minutes

Results go to ``benchmarks/results/scale.json`` and ``benchmarks/results/scale.md``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hyperfan.io.atomic import atomic_write  # results replace the old ones whole, or not at all

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
sys.path.insert(0, str(ROOT))

MODES = {
    "plain": [],
    "reverse": ["--reverse-search"],
    "jobs2": ["--jobs", "2"],
    "dask2": ["--dask", "--jobs", "2"],
    "symmetry": ["--symmetry"],
}
DEFAULT_MODES = ["plain", "reverse", "jobs2", "symmetry"]


def surfaces() -> dict[str, tuple[str, list[str]]]:
    """Each surface: its description and the ``hyperfan surface`` arguments that make it."""
    generic = ["--numerators", "4..12", "--denominators", "4..9"]
    return {
        "sphere6": ("sphere, 6 punctures (octahedron), lengths 1", ["sphere", "6"]),
        "sphere7": ("sphere, 7 punctures (pentagonal bipyramid), lengths 1", ["sphere", "7"]),
        "sphere8": ("sphere, 8 punctures (hexagonal bipyramid), lengths 1: 148,700 cones", ["sphere", "8"]),
        "sphere5_generic": ("sphere, 5 punctures (bipyramid), generic lengths (seed 5)", ["sphere", "5", "--seed", "5", *generic]),
        "sphere6_generic": ("sphere, 6 punctures (octahedron), generic lengths (seed 6)", ["sphere", "6", "--seed", "6", *generic]),
    }


def _parse(out: str) -> dict[str, str]:
    return {k.strip(): v.strip() for k, _, v in (line.partition(":") for line in out.splitlines()) if v}


def run_one(surface_file: Path, mode: str, timeout: float) -> dict[str, object]:
    command = [sys.executable, "-m", "hyperfan", "fan", str(surface_file), "--quiet", *MODES[mode]]
    load_before = os.getloadavg()
    started = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out:
        process = subprocess.Popen(command, cwd=ROOT, stdout=out, stderr=subprocess.STDOUT, text=True)
        deadline = started + timeout
        while True:
            pid, status, usage = os.wait4(process.pid, os.WNOHANG)
            if pid:
                break
            if time.perf_counter() > deadline:
                process.kill()
                pid, status, usage = os.wait4(process.pid, 0)
                return {"mode": mode, "timed out after": timeout}
            time.sleep(0.05)
        wall = time.perf_counter() - started
        out.seek(0)
        text = out.read()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{' '.join(command)} failed:\n{text}")
    summary = _parse(text)
    worker = re.search(r"largest worker ([\d.]+) MiB", summary.get("peak memory", ""))
    return {
        "mode": mode,
        "command": " ".join(command[1:]),
        "wall_seconds": round(wall, 2),
        "cpu_seconds": round(usage.ru_utime + usage.ru_stime, 2),
        "traversal_seconds": float(re.search(r"(?:^|, )traversal ([\d.]+) s", summary["time by phase"]).group(1)),
        "peak_rss_mib": round(usage.ru_maxrss / 1024, 1),
        "largest_worker_mib": float(worker.group(1)) if worker else None,
        "maximal_cones": int(summary["maximal cones"]),
        "f_vector": summary["f-vector"],
        "traversal": summary.get("traversal", "plain (breadth first)"),
        "isometries": summary.get("isometries"),
        "orbits": summary.get("orbits of maximal cones"),
        "load_before": [round(x, 2) for x in load_before],
        "load_after": [round(x, 2) for x in os.getloadavg()],
        "date": datetime.datetime.now().isoformat(timespec="minutes"),
    }


def markdown(results: dict[str, object]) -> str:
    lines = [
        "# Scale benchmark (issue 8)",
        "",
        f"Written {results['date']}; the runs of "
        + ", ".join(sorted({str(r.get("date", "before dates were recorded"))[:10] for e in results["surfaces"].values() for r in e["runs"]}))
        + f" (each run's date and load averages are in scale.json); {results['machine']['cpus']} cores, shared machine.",
        "Times are whole processes (start-up included); memory is the peak RSS of the main process and of the "
        "largest worker.",
        "",
        "| surface | maximal cones | mode | wall s | CPU s | traversal s | peak MiB (main / worker) |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, entry in results["surfaces"].items():
        for run in entry["runs"]:
            if "timed out after" in run:
                lines.append(f"| {name} | | {run['mode']} | timed out ({run['timed out after']} s) | | | |")
                continue
            worker = run["largest_worker_mib"]
            memory = f"{run['peak_rss_mib']}" + (f" / {worker}" if worker and worker > 5 else "")
            lines.append(
                f"| {name} | {run['maximal_cones']} | {run['mode']} | {run['wall_seconds']} | {run['cpu_seconds']} | "
                f"{run['traversal_seconds']} | {memory} |"
            )
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="sphere6 and the generic 5-punctured sphere only")
    parser.add_argument("--surfaces", help="comma-separated names (" + ", ".join(surfaces()) + "; sphere8 only when named)")
    parser.add_argument("--modes", default=",".join(DEFAULT_MODES), help="comma-separated, from " + ", ".join(MODES))
    parser.add_argument("--timeout", type=float, default=1800.0, help="seconds per run (default 1800)")
    parser.add_argument("--output", default=str(RESULTS / "scale.json"))
    args = parser.parse_args()
    catalogue = surfaces()
    everyday = [name for name in catalogue if name != "sphere8"]  # sphere8 (the 10^5-cone target) only when named
    names = args.surfaces.split(",") if args.surfaces else (["sphere6", "sphere5_generic"] if args.quick else everyday)
    modes = args.modes.split(",")
    for m in modes:
        if m not in MODES:
            parser.error(f"unknown mode {m!r}")
    output = Path(args.output)
    previous = json.loads(output.read_text()) if output.exists() else {}
    results = {
        "benchmark": "bench_scale.py (issue 8)",
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(), "platform": platform.platform()},
        "surfaces": dict(previous.get("surfaces", {})),
    }
    with tempfile.TemporaryDirectory() as folder:
        for name in names:
            description, making = catalogue[name]
            path = Path(folder) / f"{name}.json"
            subprocess.run([sys.executable, "-m", "hyperfan", "surface", *making, "-o", str(path)], check=True,
                           capture_output=True)  # fmt: skip
            runs = []
            for mode in modes:
                print(f"{name} {mode} ...", file=sys.stderr, flush=True)
                run = run_one(path, mode, args.timeout)
                print(f"  {run}", file=sys.stderr, flush=True)
                runs.append(run)
            earlier = results["surfaces"].get(name, {}).get("runs", [])
            answers = {(r["maximal_cones"], r["f_vector"]) for r in runs + earlier if "maximal_cones" in r}
            if len(answers) > 1:
                raise SystemExit(f"{name}: the modes disagree: {answers}")
            # runs of other modes from an earlier sitting are kept (and say when they ran)
            kept = [r for r in results["surfaces"].get(name, {}).get("runs", []) if r["mode"] not in modes]
            for r in runs:
                r["date"] = results["date"]
            results["surfaces"][name] = {"description": description, "runs": kept + runs}
            output.parent.mkdir(parents=True, exist_ok=True)
            atomic_write(output, json.dumps(results, indent=1) + "\n")
            atomic_write(output.with_suffix(".md"), markdown(results))
    print(markdown(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())

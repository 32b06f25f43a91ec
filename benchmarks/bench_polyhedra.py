"""Benchmark: ``hyperfan verify`` and ``hyperfan polytopal`` side by side with polymake.

Run from the repository root::

    python3 benchmarks/bench_polyhedra.py [--repeats 3] [--polymake-timeout 120] [--quick]

What it measures: whole processes (start-up included), the median of ``--repeats`` runs, on
the same files: surface fans of the fan issue (``hyperfan fan`` on the examples: 47, 286
and 1494 maximal cones, support the orthant) and planar secondary fans from gfan
(``gfan _secondaryfan``: grid 3x3 and the 9-gon, 387 and 429 cones, complete with a
3-dimensional lineality space).  hyperfan: ``hyperfan verify FAN`` and ``hyperfan polytopal
FAN``.  polymake 4.6: ``check_fan(RAYS, MAXIMAL_CONES)`` and ``PSEUDO_REGULAR`` (orthant fans)
or ``REGULAR`` (complete fans) on our polymake file, each in its own ``polymake --script``
process.  A polymake run that exceeds ``--polymake-timeout`` is recorded as a lower bound, one
that fails (polymake's ``std::bad_alloc`` on the 1494-cone fan) with its error; neither is
repeated.  Results go to ``benchmarks/results/polyhedra.json``.

Expected growth: verify is about linear in the number of cones (facet matching plus one
point test, see ``hyperfan/polyhedra/verify.py``); polytopal is one exact LP whose size is
the number of interior walls times the dimension of the space of piecewise linear functions.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hyperfan.polyhedra.fan_formats import read_fan, write_fan  # noqa: E402

PEERS = ROOT / "tests" / "data" / "planar"


def timed(command: list[str], timeout: float) -> tuple[float, int | None, str, str]:
    started = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return timeout, None, "", ""
    return time.perf_counter() - started, done.returncode, done.stdout, done.stderr


def median_of(command: list[str], repeats: int, timeout: float, failing: int = 2) -> dict:
    """Median wall time of ``repeats`` runs; a timeout or a failure (exit status ``failing``
    or more, e.g. polymake's std::bad_alloc) is recorded once and not repeated."""
    times, status, out = [], None, ""
    for _ in range(repeats):
        seconds, status, out, err = timed(command, timeout)
        if status is None:
            return {"seconds": None, "at_least": timeout, "runs": 1}
        if status >= failing or (command[0] == "polymake" and status != 0):
            lines = [line for line in err.strip().splitlines() if "ERROR" in line or "WARNING" in line] or err.strip().splitlines()[-1:]
            return {"seconds": None, "failed_after": round(seconds, 3), "exit": status, "error": lines[-2:], "runs": 1}
        times.append(seconds)
    return {"seconds": round(statistics.median(times), 3), "runs": repeats, "exit": status, "output": out.strip().splitlines()[-1:]}


def make_fans(work: Path, quick: bool) -> dict[str, tuple[Path, str]]:
    fans: dict[str, tuple[Path, str]] = {}
    surfaces = ["tetrahedron", "sphere5"] + ([] if quick else ["sphere6"])
    for name in surfaces:
        path = work / f"{name}.json"
        subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(ROOT / "examples" / f"{name}.json"), "-o", str(path), "--quiet"], check=True, capture_output=True, cwd=ROOT)
        fans[name] = (path, "orthant")
    for name in ["grid3x3"] + ([] if quick else ["ngon9"]):
        points = [line.split() for line in (PEERS / f"{name}.points").read_text().splitlines() if line.strip()]
        text = "{" + ",".join(f"(1,{x},{y})" for x, y in points) + "}"
        out = subprocess.run(["gfan", "_secondaryfan"], input=text, capture_output=True, text=True, check=True).stdout
        path = work / f"{name}.gfan"
        path.write_text(out)
        fans[name] = (path, "complete")
    return fans


def polymake_script(work: Path, poly: Path, what: str) -> Path:
    script = work / f"{poly.stem}.{what}.pl"
    body = {
        "check_fan": 'check_fan($f->RAYS, $f->MAXIMAL_CONES); print "ok\\n";',
        "REGULAR": 'print $f->REGULAR, "\\n";',
        "PSEUDO_REGULAR": 'print $f->PSEUDO_REGULAR, "\\n";',
    }[what]
    script.write_text(f'use application "fan";\nmy $f = load("{poly}");\n{body}\n')
    return script


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--polymake-timeout", type=float, default=120.0)
    parser.add_argument("--quick", action="store_true", help="small fans only")
    parser.add_argument("--output", default=str(ROOT / "benchmarks" / "results" / "polyhedra.json"))
    args = parser.parse_args()
    results = []
    with tempfile.TemporaryDirectory(prefix="bench_polyhedra_") as tmp:
        work = Path(tmp)
        for name, (path, support) in make_fans(work, args.quick).items():
            fan = read_fan(path).fan
            poly = work / f"{name}.poly"
            write_fan(fan, poly, "polymake")
            row = {"fan": name, "maximal_cones": len(fan), "rays": len(fan.rays), "ambient_dim": fan.ambient_dim,
                   "lineality_dim": fan.lineality_dim, "support": support}
            hyperfan = [sys.executable, "-m", "hyperfan"]
            row["hyperfan_verify"] = median_of([*hyperfan, "verify", str(path), "--support", support], args.repeats, 3600)
            row["hyperfan_polytopal"] = median_of([*hyperfan, "polytopal", str(path)], args.repeats, 3600)
            regular = "PSEUDO_REGULAR" if support == "orthant" else "REGULAR"
            for what in ("check_fan", regular):
                command = ["polymake", "--script", str(polymake_script(work, poly, what))]
                row[f"polymake_{what}"] = median_of(command, args.repeats, args.polymake_timeout)
            for ours, theirs in (("hyperfan_verify", "polymake_check_fan"), ("hyperfan_polytopal", f"polymake_{regular}")):
                mine, other = row[ours]["seconds"], row[theirs]
                if other["seconds"] is not None:
                    row[f"ratio_{theirs}_over_{ours}"] = f"{other['seconds'] / mine:.1f}"
                elif "at_least" in other:
                    row[f"ratio_{theirs}_over_{ours}"] = f">={other['at_least'] / mine:.1f}"
                else:
                    row[f"ratio_{theirs}_over_{ours}"] = "polymake failed"
            print(json.dumps(row), flush=True)
            results.append(row)
    output = Path(args.output)
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(json.dumps({"machine": platform.platform(), "python": platform.python_version(), "repeats": args.repeats,
                                  "polymake_timeout": args.polymake_timeout, "results": results}, indent=1) + "\n")


if __name__ == "__main__":
    main()

"""Where the time and memory of ``hyperfan polytopal`` go, phase by phase, on fan files.

Run from the repository root::

    python3 benchmarks/profile_polytopal.py FAN [FAN ...] [--output benchmarks/results/polytopal_phases.md]

Phases (the steps of :func:`hyperfan.polyhedra.polytopal.polytopality` on the
floating-point route, called one by one): reading the file, the verifier, the propagation
plan (with its modular pass for conflicts), the interior walls, HiGHS, the least-squares
fit, the exact extension, the exact check.  Seconds of wall time and the process's peak
resident memory after each phase (``ru_maxrss``).  Expected growth: about linear in the
number of cones for every phase but HiGHS (an interior point method on a sparse LP with
about as many rows as rays plus walls).
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hyperfan.io import read_fan  # noqa: E402
from hyperfan.polyhedra import float_lp, pl_functions, polytopal  # noqa: E402
from hyperfan.polyhedra.verify import verify  # noqa: E402


def profile(path: str) -> list[tuple[str, float, float, str]]:
    rows: list[tuple[str, float, float, str]] = []
    started = time.perf_counter()

    def lap(name: str, note: str = "") -> None:
        nonlocal started
        now = time.perf_counter()
        rows.append((name, now - started, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, note))
        print(f"{path}: {name} {now - started:.1f} s {note}", flush=True)
        started = now

    fan = read_fan(path)
    lap("reading", f"{len(fan)} cones, {len(fan.rays)} rays, {sum(len(c) > fan.ambient_dim - fan.lineality_dim for c in fan.cone_rays)} not simplicial")
    hull = fan.convex_hull()
    valid = verify(fan, support=hull).is_valid
    lap("verify", "valid" if valid else "NOT VALID")
    plan = pl_functions.propagation_plan(fan.rays, fan.cone_rays, polytopal._complement_basis(fan, hull))
    lap("plan", f"{len(plan.free)} free rays, {len(plan.solved)} conflicts")
    walls = polytopal._wall_triples(fan)
    lap("walls", f"{len(walls)} interior walls")
    scales = [max(abs(x) for x in ray) for ray in fan.rays]
    bend, floats = float_lp.propose_heights_planned(fan.rays, scales, plan, walls)
    lap("HiGHS", f"smallest normalised bend {bend:.2g}" if bend is not None else "failed")
    fitted = float_lp.fit_to_plan(fan.rays, scales, plan, floats)
    lap("fit")
    scale = polytopal.SCALES[0]
    heights = pl_functions.extend(fan.rays, plan, [Fraction(round(f * scale), scale) * scales[r] for f, r in zip(fitted, plan.free)])
    bits = max((max(x.p.bit_length() + x.q.bit_length() for x in v) for v in heights), default=0) if heights else 0
    lap("exact extension", f"largest entry of a v_C: {bits} bits")
    problem = polytopal._local_problem(fan, tuple(heights)) if heights else "no extension"
    lap("check", "passed" if problem is None else f"FAILED: {problem[:80]}")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fans", nargs="+")
    parser.add_argument("--output", default=str(ROOT / "benchmarks" / "results" / "polytopal_phases.md"))
    args = parser.parse_args()
    lines = [f"Phases of polytopality (`python3 benchmarks/profile_polytopal.py {' '.join(Path(f).name for f in args.fans)}`), one process per run of this script, "
             "peak resident memory of the process so far.", ""]
    for path in args.fans:
        lines += [f"### {Path(path).name}", "", "| phase | seconds | peak MiB | notes |", "| --- | ---: | ---: | --- |"]
        rows = profile(path)
        lines += [f"| {name} | {seconds:.1f} | {peak:.0f} | {note} |" for name, seconds, peak, note in rows]
        lines += [f"| total | {sum(r[1] for r in rows):.1f} | {max(r[2] for r in rows):.0f} | |", ""]
    Path(args.output).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

"""Benchmark: ``hyperfan verify`` and ``hyperfan polytopal`` side by side with polymake.

Run from the repository root::

    python3 benchmarks/bench_polyhedra.py [--repeats 3] [--polymake-timeout 120] [--quick]
        [--exact-timeout 600] [--big DIR] [--only NAME,...] [--baseline TREE --baseline-timeout 300]
        [--memory-limit 4]

What it measures: whole processes (start-up included), the median of ``--repeats`` runs, on
the same files: surface fans of the fan issue (``hyperfan fan`` on the examples: 47, 286
and 1494 maximal cones, support the orthant), random surfaces with random lengths (the
polytopality issue's: a five-punctured sphere, a four-punctured torus, a thrice-punctured
torus with 20-digit lengths), non-polytopal fans (the products of Sage's "mother of all
examples" with the fans of the five- and six-punctured spheres: 2,860 and 14,940 cones, which
are not polytopal as a product is polytopal exactly when both factors are) and planar secondary fans from gfan (``gfan _secondaryfan``: grid
3x3 and the 9-gon, 387 and 429 cones, complete with a 3-dimensional lineality space); with
``--big DIR``, also the fan files ``DIR/generic6.json`` (the polytopality issue's generic
six-punctured sphere, 8,382 cones), ``DIR/sphere7.json`` (24,274 cones) and ``DIR/sphere8.json``
(148,700 cones) where they exist (``hyperfan surface`` + ``hyperfan fan``; ``sphere8`` takes
minutes and ~5 GiB, so they are made once, outside).  hyperfan: ``hyperfan
verify FAN``, ``hyperfan polytopal FAN --certificate C`` (the floating-point proposer, made
exact and checked), ``hyperfan polytopal FAN --check C``, and the previous method, the exact
LP alone (``polytopality(fan, method="exact")``, size guard lifted), with ``--exact-timeout``,
as a ratio in the same run; with ``--baseline TREE`` (a source tree of an earlier commit, e.g.
``git archive <commit> | tar -x -C TREE``), also that tree's ``hyperfan polytopal FAN`` with
``--baseline-timeout``, as a ratio.  Every process runs under an address-space limit of
``--memory-limit`` GiB (the previous code grew to 23 GiB on the generic six-punctured sphere);
one that hits it is recorded as failed, with its error.  polymake 4.6: ``check_fan(RAYS, MAXIMAL_CONES)`` and ``PSEUDO_REGULAR`` (orthant fans)
or ``REGULAR`` (complete fans) on our polymake file, each in its own ``polymake --script``
process.  A polymake run that exceeds ``--polymake-timeout`` is recorded as a lower bound, one
that fails (polymake's ``std::bad_alloc`` on the 1494-cone fan) with its error; neither is
repeated.  Results go to ``benchmarks/results/polyhedra.json``.

Expected growth: verify is about linear in the number of cones (facet matching plus one
point test, see ``hyperfan/polyhedra/verify.py``); polytopal is about linear too apart from
the interior point method (the propagation plan and the exact extension: one small solve per
cone; the check: one product per wall), HiGHS on a sparse LP with about as many rows as rays
plus walls; the previous exact LP grows with the number of interior walls times the
dimension of the space of piecewise linear functions.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


# the previous method: the exact LP alone (with its size guard lifted), in its own process
EXACT = (
    "import sys; sys.path.insert(0, {root!r}); from hyperfan.io import read_fan; "
    "from hyperfan.polyhedra import polytopal; polytopal.EXACT_LP_ENTRIES = 10**18; "
    "print(polytopal.polytopality(read_fan({{path!r}}), method='exact').reason)"
).format(root=str(ROOT))

# the counts of a fan file, and its polymake file for polymake
DESCRIBE = (
    "import sys, json; sys.path.insert(0, {root!r}); from hyperfan.io import read_fan, write_fan; "
    "fan = read_fan({{path!r}}); write_fan(fan, {{poly!r}}, 'polymake'); "
    "print(json.dumps(dict(maximal_cones=len(fan), rays=len(fan.rays), ambient_dim=fan.ambient_dim, lineality_dim=fan.lineality_dim, "
    "non_simplicial=sum(len(c) > fan.ambient_dim - fan.lineality_dim for c in fan.cone_rays))))"
).format(root=str(ROOT))

PEERS = ROOT / "tests" / "data" / "planar"


MEMORY_LIMIT = [4 * 2**30]  # bytes of address space per process (--memory-limit)


def _limit_memory() -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT[0], MEMORY_LIMIT[0]))


def timed(command: list[str], timeout: float, env: dict | None = None, cwd: Path = ROOT) -> tuple[float, int | None, str, str, float]:
    """Wall seconds, exit status (None on timeout), output, errors and peak memory (MiB, from
    ``wait4``, as ``/usr/bin/time -v`` reports it) of one process."""
    started = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        process = subprocess.Popen(command, stdout=out, stderr=err, text=True, cwd=cwd, preexec_fn=_limit_memory,
                                   env=None if env is None else {**os.environ, **env})
        while True:
            pid, status, usage = os.wait4(process.pid, os.WNOHANG)
            if pid:
                break
            if time.perf_counter() - started > timeout:
                process.kill()
                os.wait4(process.pid, 0)
                return timeout, None, "", "", 0.0
            time.sleep(0.02)
        seconds = time.perf_counter() - started
        out.seek(0)
        err.seek(0)
        return seconds, os.waitstatus_to_exitcode(status), out.read(), err.read(), usage.ru_maxrss / 1024


def median_of(command: list[str], repeats: int, timeout: float, failing: int = 2, env: dict | None = None, cwd: Path = ROOT) -> dict:
    """Median wall time of ``repeats`` runs; a timeout or a failure (exit status ``failing``
    or more, e.g. polymake's std::bad_alloc) is recorded once and not repeated."""
    times, status, out, memory = [], None, "", 0.0
    for _ in range(repeats):
        seconds, status, out, err, peak = timed(command, timeout, env, cwd)
        memory = max(memory, peak)
        if status is None:
            return {"seconds": None, "at_least": timeout, "runs": 1}
        if status < 0 or status >= failing or (command[0] == "polymake" and status != 0):
            lines = [line for line in err.strip().splitlines() if "ERROR" in line or "WARNING" in line] or err.strip().splitlines()[-1:]
            return {"seconds": None, "failed_after": round(seconds, 3), "exit": status, "error": lines[-2:], "runs": 1}
        times.append(seconds)
    return {"seconds": round(statistics.median(times), 3), "peak_mib": round(memory, 1), "runs": repeats, "exit": status, "output": out.strip().splitlines()[-1:]}


RANDOM = {  # name: (genus, punctures, seed, largest numerator and denominator of the lengths)
    "sphere5_random": (0, 5, 2, 9, 4),
    "torus4_random": (1, 4, 3, 9, 4),
    "torus3_20digits": (1, 3, 1, 10**20, 10**20),
}
BIG = ["generic6.json", "sphere7.json", "sphere8.json"]


def make_fans(work: Path, quick: bool, big: Path | None) -> dict[str, tuple[Path, str]]:
    from hyperfan.surface import library
    from hyperfan.surface.formats import write_surface

    fans: dict[str, tuple[Path, str]] = {}
    surfaces = {name: ROOT / "examples" / f"{name}.json" for name in ["tetrahedron", "sphere5"] + ([] if quick else ["sphere6"])}
    for name, (genus, punctures, seed, numerator, denominator) in ([] if quick else RANDOM.items()):
        surfaces[name] = work / f"{name}.surface.json"
        write_surface(library.random_surface(genus, punctures, seed=seed, max_numerator=numerator, max_denominator=denominator), surfaces[name])
    for name, surface in surfaces.items():
        path = work / f"{name}.json"
        subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(surface), "-o", str(path), "--quiet"], check=True, capture_output=True, cwd=ROOT)
        fans[name] = (path, "orthant")
    for file in BIG if big else []:
        if (big / file).exists():
            fans[file.split(".")[0]] = (big / file, "orthant")
    if not quick:  # non-polytopal fans at scale: the mother of all examples times a sphere's fan
        from hyperfan.io import write_fan
        from hyperfan.polyhedra.examples import mother_of_all_examples
        from hyperfan.secondary.traversal import secondary_fan

        for punctures in (5, 6):
            name = f"mother_x_sphere{punctures}"
            write_fan(mother_of_all_examples(0).product(secondary_fan(library.sphere(punctures))), work / f"{name}.json", "hyperfan")
            fans[name] = (work / f"{name}.json", "none")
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
    parser.add_argument("--exact-timeout", type=float, default=600.0, help="time limit of the previous method (the exact LP)")
    parser.add_argument("--big", type=Path, help="a directory with generic6.json, sphere7.json, sphere8.json (see above)")
    parser.add_argument("--baseline", type=Path, help="a source tree of the previous code, run as a ratio (see above)")
    parser.add_argument("--baseline-timeout", type=float, default=300.0)
    parser.add_argument("--memory-limit", type=float, default=4.0, help="GiB of address space per process")
    parser.add_argument("--only", help="comma-separated fan names")
    parser.add_argument("--output", default=str(ROOT / "benchmarks" / "results" / "polyhedra.json"))
    args = parser.parse_args()
    MEMORY_LIMIT[0] = int(args.memory_limit * 2**30)
    only = set(args.only.split(",")) if args.only else None
    results = []
    with tempfile.TemporaryDirectory(prefix="bench_polyhedra_") as tmp:
        work = Path(tmp)
        for name, (path, support) in make_fans(work, args.quick, args.big).items():
            if only and name not in only:
                continue
            poly = work / f"{name}.poly"
            # in a child process: the benchmark itself stays small next to the big fans it runs
            described = subprocess.run([sys.executable, "-c", DESCRIBE.format(path=str(path), poly=str(poly))], capture_output=True, text=True, check=True, cwd=ROOT)
            row = {"fan": name, **json.loads(described.stdout), "support": support}
            hyperfan = [sys.executable, "-m", "hyperfan"]
            supported = ["--support", support] if support != "none" else []  # none: the file's own (a product's: none recorded)
            row["hyperfan_verify"] = median_of([*hyperfan, "verify", str(path), *supported], args.repeats, 3600)
            certificate = work / f"{name}.certificate.json"
            row["hyperfan_polytopal"] = median_of([*hyperfan, "polytopal", str(path), "--certificate", str(certificate)], args.repeats, 3600)
            row["hyperfan_polytopal_check"] = median_of([*hyperfan, "polytopal", str(path), "--check", str(certificate)], args.repeats, 3600)
            row["previous_exact_lp"] = median_of([sys.executable, "-c", EXACT.format(path=str(path))], 1, args.exact_timeout, failing=1)
            new = row["hyperfan_polytopal"]["seconds"]
            if args.baseline:
                # in the baseline tree: ``python -m`` puts the working directory first on the path
                row["baseline_polytopal"] = median_of([*hyperfan, "polytopal", str(path)], 1, args.baseline_timeout,
                                                      env={"PYTHONPATH": str(args.baseline)}, cwd=args.baseline.resolve())
            for previous_key, ratio_key in (("previous_exact_lp", "ratio_previous_over_new"), ("baseline_polytopal", "ratio_baseline_over_new")):
                previous = row.get(previous_key)
                if previous is None or not new:
                    continue
                if previous["seconds"] is not None:
                    row[ratio_key] = f"{previous['seconds'] / new:.1f}"
                elif "at_least" in previous:
                    row[ratio_key] = f">={previous['at_least'] / new:.1f} (did not finish in {previous['at_least']:.0f} s)"
                else:
                    row[ratio_key] = f"previous failed after {previous['failed_after']:.0f} s: {' '.join(previous['error'])[-120:]}"
            regular = "REGULAR" if support == "complete" else "PSEUDO_REGULAR"  # a polytope or a polyhedron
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
            write_results(Path(args.output), args, results)


def write_results(output: Path, args: argparse.Namespace, results: list) -> None:
    """The results so far (rewritten after every fan, so that an interrupted run keeps them)."""
    from hyperfan.io.atomic import atomic_write

    output.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(output, json.dumps({"machine": platform.platform(), "python": platform.python_version(), "repeats": args.repeats,
                                  "polymake_timeout": args.polymake_timeout, "exact_timeout": args.exact_timeout,
                                  "baseline": str(args.baseline) if args.baseline else None, "baseline_timeout": args.baseline_timeout,
                                  "memory_limit_gib": args.memory_limit, "results": results}, indent=1) + "\n")
    atomic_write(output.with_suffix(".md"), markdown_table(results))


def _short(ratio: str) -> str:
    return "" if ratio.startswith("previous failed") else ratio.split(" (did not finish")[0]


def _cell(entry: dict | None) -> str:
    if entry is None:
        return ""
    if entry.get("seconds") is not None:
        return f"{entry['seconds']:.1f} s"
    if "at_least" in entry:
        return f"did not finish in {entry['at_least']:.0f} s"
    error = " ".join(entry.get("error", []))
    need = re.search(r"would need about ([0-9.]+ GiB)", error)
    if need:
        return f"refused before starting: would need {need.group(1)}"
    reason = "out of memory under the limit" if "MemoryError" in error or "bad_alloc" in error else ("refused (exit 2)" if entry.get("exit") == 2 else f"exit {entry.get('exit')}")
    return f"failed after {entry['failed_after']:.0f} s ({reason})"


def markdown_table(results: list) -> str:
    """The rows as the Markdown table of ``docs/polyhedra.md``."""
    results = [{**row, **{key: _short(row[key]) for key in row if key.startswith("ratio_")}} for row in results]
    lines = ["| fan | cones | rays | not simplicial | verify | polytopal (new) | peak | --check | previous: exact LP | ratio | previous: baseline tree | ratio | polymake check_fan | polymake (PSEUDO_)REGULAR |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for row in results:
        regular = row.get("polymake_PSEUDO_REGULAR", row.get("polymake_REGULAR"))
        peak = row["hyperfan_polytopal"].get("peak_mib")
        lines.append(" | ".join([
            f"| {row['fan']}", str(row["maximal_cones"]), str(row["rays"]), str(row.get("non_simplicial", "")),
            _cell(row["hyperfan_verify"]), _cell(row["hyperfan_polytopal"]), f"{peak:.0f} MiB" if peak else "",
            _cell(row["hyperfan_polytopal_check"]), _cell(row["previous_exact_lp"]), row.get("ratio_previous_over_new", ""),
            _cell(row.get("baseline_polytopal")), row.get("ratio_baseline_over_new", ""), _cell(row["polymake_check_fan"]), _cell(regular),
        ]) + " |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()

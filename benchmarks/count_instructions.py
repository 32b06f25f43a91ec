"""Instructions executed by ``hyperfan fan`` (valgrind's callgrind), now and at a baseline commit.

Wall-clock time on this shared 2-core machine drifts by a factor of up to two between minutes;
the number of instructions a process executes does not (it varies by well under 1 % between
runs).  So changes to the speed of ``hyperfan fan`` are measured here as ratios of instruction
counts of the whole process (start-up, imports, traversal, f-vector, summary, exit), for the
working tree against a baseline commit exported with ``git archive`` (its compiled module, if
it has one, built in place), with a forced ``compileall`` of both.  Instructions are not time
(a cache miss costs more than an addition), so the timed comparison with polymake stays
``bench_fan.py``'s; this is the steady yardstick for "did this change make it faster".

    python3 benchmarks/count_instructions.py                       # against ab902fb
    python3 benchmarks/count_instructions.py --baseline HEAD~3 --surfaces sphere5
    python3 benchmarks/count_instructions.py --timed 15            # also interleaved timed runs

``--timed N`` also times ``N`` runs of each tree, interleaved (baseline, now, baseline, ...),
and reports the medians of wall-clock and CPU time and their ratio.

``--library`` also counts the library-call path: a process that imports hyperfan and calls
``secondary_fan`` on each surface (with the garbage collector as Python starts it: only the
command line pauses it), and ``--planar`` the planar traversal, ``hyperfan planar`` on
:data:`PLANAR` (10 points, 2573 regular triangulations).

Needs ``valgrind`` (``apt-get install valgrind``); writes ``benchmarks/results/instructions.md``.
"""

from __future__ import annotations

import argparse
import re
import resource
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

from hyperfan.io.atomic import atomic_write  # results replace the old ones whole, or not at all

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = {
    "tetrahedron": "examples/tetrahedron.json",
    "sphere5": "examples/sphere5.json",
    "sphere6": "examples/sphere6.json",
}
# the commit before the compiled double description and the other changes of 2026-12-14
DEFAULT_BASELINE = "ab902fb"
LIBRARY_CALL = (
    "import sys; from hyperfan.surface.formats import read_surface; "
    "from hyperfan.secondary.traversal import secondary_fan; print(secondary_fan(read_surface(sys.argv[1])).f_vector)"
)
PLANAR = [(0, 0), (4, 4), (5, 5), (5, 6), (6, 6), (6, 17), (9, 10), (12, 9), (19, 14), (20, 6)]


def instructions(command: list[str], cwd: Path) -> int:
    """Instructions executed by ``command`` (and nothing else: no children)."""
    run = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", *command],
        cwd=cwd, capture_output=True, text=True, check=True,
    )
    match = re.search(r"Collected : (\d+)", run.stderr)
    if match is None:
        raise SystemExit(f"count_instructions: no count in valgrind's output:\n{run.stderr}")
    return int(match.group(1))


def timed(command: list[str], cwd: Path) -> tuple[float, float]:
    """Wall-clock and CPU seconds (user + system) of one run of ``command``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    subprocess.run(command, cwd=cwd, stdout=subprocess.DEVNULL, check=True)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def prepare(tree: Path) -> None:
    """Bytecode for every module (forced: see bench_fan.compile_bytecode) and, if the tree
    has one, its compiled module built in place."""
    if (tree / "setup.py").exists():
        subprocess.run([sys.executable, "setup.py", "-q", "build_ext", "--inplace"], cwd=tree, check=True, capture_output=True)
    subprocess.run([sys.executable, "-m", "compileall", "-f", "-q", "hyperfan"], cwd=tree, check=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default=DEFAULT_BASELINE, help=f"git revision to compare with (default {DEFAULT_BASELINE})")
    parser.add_argument("--surfaces", default=",".join(EXAMPLES), help="comma-separated, from: " + ", ".join(EXAMPLES))
    parser.add_argument("--timed", type=int, default=0, metavar="N", help="also time N interleaved runs of each tree")
    parser.add_argument("--library", action="store_true", help="also count secondary_fan called from Python on each surface")
    parser.add_argument("--planar", action="store_true", help="also count hyperfan planar on a 10-point configuration")
    args = parser.parse_args()
    if shutil.which("valgrind") is None:
        raise SystemExit("count_instructions: needs valgrind (apt-get install valgrind)")
    surfaces = args.surfaces.split(",")
    commit = subprocess.run(["git", "rev-parse", "--short", args.baseline], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    dirty = bool(subprocess.run(["git", "status", "--porcelain", "hyperfan"], cwd=ROOT, capture_output=True, text=True).stdout.strip())
    with tempfile.TemporaryDirectory() as folder:
        baseline = Path(folder)
        archive = subprocess.run(["git", "archive", args.baseline, "hyperfan", "setup.py"], cwd=ROOT, capture_output=True)
        if archive.returncode != 0:  # a baseline without setup.py
            archive = subprocess.run(["git", "archive", args.baseline, "hyperfan"], cwd=ROOT, capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", str(baseline)], input=archive.stdout, check=True)
        prepare(baseline)
        prepare(ROOT)
        rows = []
        times: list[tuple[str, tuple[float, float], tuple[float, float]]] = []
        fixed = {
            "python3 -c pass": ["-c", "pass"],
            "import flint": ["-c", "import flint"],
            "imports of hyperfan fan": ["-c", "import hyperfan.cli.main, hyperfan.cli.fan_command"],
        }
        for label, tail in fixed.items():
            count = instructions([sys.executable, *tail], ROOT)
            rows.append((label, None, count))
            print(f"{label}: {count / 1e6:.1f} M", file=sys.stderr)
        for name in surfaces:
            surface = str(ROOT / EXAMPLES[name])
            command = [sys.executable, "-m", "hyperfan", "fan", surface, "--quiet"]
            before = instructions(command, baseline)  # -m finds the package in the working directory first
            after = instructions(command, ROOT)
            rows.append((f"hyperfan fan {name}", before, after))
            print(f"{name}: {before / 1e6:.1f} M -> {after / 1e6:.1f} M ({before / after:.2f}x)", file=sys.stderr)
            if args.library:
                call = [sys.executable, "-c", LIBRARY_CALL, surface]
                rows.append((f"secondary_fan({name}) from Python", instructions(call, baseline), instructions(call, ROOT)))
                print(f"{rows[-1][0]}: {rows[-1][1] / 1e6:.1f} M -> {rows[-1][2] / 1e6:.1f} M", file=sys.stderr)
            if args.timed:
                runs: dict[str, list[tuple[float, float]]] = {"baseline": [], "now": []}
                for _ in range(args.timed):
                    runs["baseline"].append(timed(command, baseline))
                    runs["now"].append(timed(command, ROOT))
                medians = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v)) for k, v in runs.items()}
                times.append((name, medians["baseline"], medians["now"]))
                print(f"{name}: {medians['baseline'][0]:.3f} s -> {medians['now'][0]:.3f} s wall", file=sys.stderr)
        if args.planar:
            points = Path(folder) / "points.txt"
            points.write_text("".join(f"{x} {y}\n" for x, y in PLANAR))
            command = [sys.executable, "-m", "hyperfan", "planar", str(points), "--quiet"]
            rows.append(("hyperfan planar (10 points)", instructions(command, baseline), instructions(command, ROOT)))
            print(f"{rows[-1][0]}: {rows[-1][1] / 1e6:.1f} M -> {rows[-1][2] / 1e6:.1f} M", file=sys.stderr)
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M")
    lines = [
        "# Instructions executed by `hyperfan fan` (callgrind), against a baseline",
        "",
        f"Command: `python3 {' '.join(shlex.quote(a) for a in sys.argv)}`; {stamp} (UTC).  "
        f"Baseline {commit}, working tree at {head}{' with uncommitted changes' if dirty else ''}; Python {sys.version.split()[0]}.  "
        "Millions of instructions of the whole process (`python3 -m hyperfan fan SURFACE --quiet`, "
        "or the library call or `hyperfan planar` where named).",
        "",
        f"| process | baseline {commit} | now | ratio |",
        "| --- | ---: | ---: | ---: |",
    ]
    for label, before, after in rows:
        if before is None:
            lines.append(f"| {label} | | {after / 1e6:.0f} M | |")
        else:
            lines.append(f"| {label} | {before / 1e6:.0f} M | {after / 1e6:.0f} M | {before / after:.2f}x |")
    if times:
        lines += [
            "",
            f"Timed, {args.timed} runs of each tree interleaved, medians (a shared machine: the ratios mean more than the seconds):",
            "",
            f"| surface | baseline {commit} wall | now wall | ratio | baseline CPU | now CPU | ratio |",
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        for name, (bw, bc), (nw, nc) in times:
            lines.append(f"| {name} | {bw:.3f} s | {nw:.3f} s | {bw / nw:.2f}x | {bc:.3f} s | {nc:.3f} s | {bc / nc:.2f}x |")
    out = ROOT / "benchmarks" / "results" / "instructions.md"
    atomic_write(out, "\n".join(lines) + "\n")
    print(out.read_text())


if __name__ == "__main__":
    main()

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

Needs ``valgrind`` (``apt-get install valgrind``); writes ``benchmarks/results/instructions.md``.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = {
    "tetrahedron": "examples/tetrahedron.json",
    "sphere5": "examples/sphere5.json",
    "sphere6": "examples/sphere6.json",
}
# the commit before the compiled double description and the other changes of 2026-12-14
DEFAULT_BASELINE = "ab902fb"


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
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M")
    lines = [
        "# Instructions executed by `hyperfan fan` (callgrind), against a baseline",
        "",
        f"Command: `python3 benchmarks/count_instructions.py --baseline {args.baseline}`; {stamp} (UTC).  "
        f"Baseline {commit}, working tree at {head}{' with uncommitted changes' if dirty else ''}; Python {sys.version.split()[0]}.  "
        "Millions of instructions of the whole process (`python3 -m hyperfan fan SURFACE --quiet`).",
        "",
        f"| process | baseline {commit} | now | ratio |",
        "| --- | ---: | ---: | ---: |",
    ]
    for label, before, after in rows:
        if before is None:
            lines.append(f"| {label} | | {after / 1e6:.0f} M | |")
        else:
            lines.append(f"| {label} | {before / 1e6:.0f} M | {after / 1e6:.0f} M | {before / after:.2f}x |")
    out = ROOT / "benchmarks" / "results" / "instructions.md"
    out.write_text("\n".join(lines) + "\n")
    print(out.read_text())


if __name__ == "__main__":
    main()

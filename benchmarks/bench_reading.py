"""``hyperfan verify`` on fan files (issue 15): one source tree against another, in one run.

What it measures: for every fan file and every source tree, one fresh process (``PYTHONPATH``
= the tree) that verifies the file against its own support the way ``hyperfan verify FILE``
does: :func:`hyperfan.io.verify_file` where the tree has it (one cone at a time, the whole
fan read only for a fan that is not valid), else :func:`hyperfan.io.read_fan` then
:func:`hyperfan.polyhedra.verify.verify`.  Per process: CPU seconds (``time.process_time``,
less noisy than the clock on a shared machine), wall seconds of the whole process (start-up
and imports included, measured by this script) and the peak resident memory.  Both trees
must agree on the number of cones and the verdict.  ``--limit S`` and ``--memory GIB`` bound
each process (the old tree on 148,700 cones needs several GiB); a process stopped by them
is reported as "did not finish in S s / within GIB GiB".

It also makes a *plain* copy of each ``.json`` file under 64 MB (``rays`` and
``maximal_cones`` only, the form of polymake and gfan files), whose facets are computed from
the rays in both trees (``json`` reads the file whole here); ``--no-plain`` skips them.

Expected growth: linear in the number of maximal cones; memory, after: the rays and the
facets not yet matched (bounded by the number of facets, in practice far fewer), before: the
whole fan.

Usage (from the repository root)::

    python3 benchmarks/bench_reading.py --trees OLD_TREE . --limit 300 --memory 8 -- F7.json F7.jsonl F8.json F8.jsonl
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

CHILD = r"""
import json, resource, sys, time
t = time.process_time()
import hyperfan.io as io
from hyperfan.polyhedra.verify import verify
if hasattr(io, "verify_file"):
    report = io.verify_file(sys.argv[1])
else:
    fan = io.read_fan(sys.argv[1])
    support = getattr(fan, "support", None)
    report = verify(fan, None if support == "none" else support)
print(json.dumps({"cones": report.num_cones, "valid": report.is_valid, "cpu": time.process_time() - t,
                  "rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def plain_copy(path: Path, folder: Path) -> Path | None:
    if path.suffix != ".json":
        return None
    data = json.loads(path.read_text())
    out = folder / f"{path.stem}-plain.json"
    plain = {k: data[k] for k in ("format", "ambient_dim", "rays", "maximal_cones") if k in data}
    plain["support"] = data.get("support", "orthant")
    out.write_text(json.dumps(plain))
    return out


def run(tree: str, path: Path, limit: float, memory_gib: float) -> dict:
    env = dict(os.environ, PYTHONPATH=str(Path(tree).resolve()))

    def bounded() -> None:
        if memory_gib:
            size = int(memory_gib * 2**30)
            resource.setrlimit(resource.RLIMIT_AS, (size, size))

    started = time.perf_counter()
    try:
        done = subprocess.run([sys.executable, "-c", CHILD, str(path)], env=env, capture_output=True, text=True,
                              cwd="/", timeout=limit or None, preexec_fn=bounded)
    except subprocess.TimeoutExpired:
        return {"failed": f"did not finish in {limit:.0f} s"}
    wall = time.perf_counter() - started
    if done.returncode != 0:
        if "MemoryError" in done.stderr or done.returncode < 0:
            return {"failed": f"did not finish within {memory_gib:g} GiB"}
        sys.exit(f"{tree} on {path}: {done.stderr[-2000:]}")
    return {**json.loads(done.stdout.strip().splitlines()[-1]), "wall": wall}


def cells(result: dict) -> tuple[str, str, str]:
    if "failed" in result:
        return result["failed"], "-", "-"
    return f"{result['cpu']:.2f} s", f"{result['wall']:.1f} s", f"{result['rss_mib']:.0f}"


def ratio(before: dict, after: dict, key: str) -> str:
    if "failed" in before or "failed" in after:
        return "-"
    return f"{before[key] / after[key]:.1f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trees", nargs=2, metavar=("BEFORE", "AFTER"), required=True)
    parser.add_argument("--no-plain", action="store_true", help="no plain copies of the .json files")
    parser.add_argument("--plain-dir", default=None, help="where the plain copies go (default: next to each file)")
    parser.add_argument("--limit", type=float, default=0, help="seconds per process (0: none)")
    parser.add_argument("--memory", type=float, default=0, help="GiB of address space per process (0: no bound)")
    parser.add_argument("files", nargs="+", type=Path)
    args = parser.parse_args()
    files: list[Path] = []
    for f in args.files:
        files.append(f)
        small = f.stat().st_size < 64 * 2**20
        copy = plain_copy(f, Path(args.plain_dir) if args.plain_dir else f.parent) if small and not args.no_plain else None
        if copy is not None:
            files.append(copy)
    print("| file | cones | CPU before | CPU after | ratio | wall before | wall after | ratio | MiB before | MiB after | ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for f in files:
        before, after = (run(t, f, args.limit, args.memory) for t in args.trees)
        if "failed" not in before and "failed" not in after and (before["cones"], before["valid"]) != (after["cones"], after["valid"]):
            sys.exit(f"{f}: the trees disagree: {before} vs {after}")
        if "failed" in after:
            sys.exit(f"{f}: the tree after {after['failed']}")
        (cpu_b, wall_b, mib_b), (cpu_a, wall_a, mib_a) = cells(before), cells(after)
        print(
            f"| {f.name} | {after['cones']} | {cpu_b} | {cpu_a} | {ratio(before, after, 'cpu')} | {wall_b} | {wall_a} "
            f"| {ratio(before, after, 'wall')} | {mib_b} | {mib_a} | {ratio(before, after, 'rss_mib')} |",
            flush=True,
        )


if __name__ == "__main__":
    main()

"""Reading fan files and ``verify`` (issue 15): one tree against another, in one run.

What it measures: for every fan file and every source tree, one fresh process (``PYTHONPATH``
= the tree) that reads the file with :func:`hyperfan.io.read_fan` and runs
:func:`hyperfan.polyhedra.verify.verify` on it with the file's support; CPU seconds of each
phase (``time.process_time``, less noisy than wall clock on a shared machine) and the peak
resident memory.  Both trees must agree on the number of cones and the verdict.

Besides each file it makes a *plain* copy (``rays`` and ``maximal_cones`` only, the form of
polymake and gfan files): reading it builds every cone from its rays (:class:`Fan`'s
constructor), not from the facets hyperfan recorded.

Expected growth: linear in the number of maximal cones (times the cost of one cone).

Usage (from the repository root)::

    python3 benchmarks/bench_reading.py --trees OLD_TREE . -- F6.json F7.json F7.jsonl
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, resource, sys, time
from hyperfan.io import read_fan
from hyperfan.polyhedra.verify import verify
t = time.process_time()
fan = read_fan(sys.argv[1])
read = time.process_time() - t
support = getattr(fan, "support", None)
t = time.process_time()
report = verify(fan, None if support == "none" else support)
checked = time.process_time() - t
print(json.dumps({"cones": len(fan), "valid": report.is_valid, "read": read, "verify": checked,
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


def run(tree: str, path: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(Path(tree).resolve()))
    done = subprocess.run([sys.executable, "-c", CHILD, str(path)], env=env, capture_output=True, text=True, check=True, cwd="/")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trees", nargs=2, metavar=("BEFORE", "AFTER"), required=True)
    parser.add_argument("--plain-dir", default=None, help="where the plain copies go (default: next to each file)")
    parser.add_argument("files", nargs="+", type=Path)
    args = parser.parse_args()
    files: list[Path] = []
    for f in args.files:
        files.append(f)
        copy = plain_copy(f, Path(args.plain_dir) if args.plain_dir else f.parent)
        if copy is not None:
            files.append(copy)
    print("| file | cones | read before | read after | ratio | verify before | verify after | ratio | MiB before | MiB after |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for f in files:
        before, after = (run(t, f) for t in args.trees)
        if (before["cones"], before["valid"]) != (after["cones"], after["valid"]):
            sys.exit(f"{f}: the trees disagree: {before} vs {after}")
        print(
            f"| {f.name} | {after['cones']} | {before['read']:.2f} s | {after['read']:.2f} s | {before['read'] / after['read']:.1f} "
            f"| {before['verify']:.2f} s | {after['verify']:.2f} s | {before['verify'] / after['verify']:.1f} "
            f"| {before['rss_mib']:.0f} | {after['rss_mib']:.0f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()

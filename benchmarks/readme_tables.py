"""Paste the benchmark tables into README.md from the results files (nothing is re-measured).

    python3 benchmarks/readme_tables.py

Replaces the blocks between ``<!-- fan-table -->`` / ``<!-- backend-table -->`` markers and
their ``<!-- end -->`` with ``benchmarks/results/fan.md``'s table and the output of
``hyperfan bench --table benchmarks/results/backends.json --markdown``.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from hyperfan.io.atomic import atomic_write  # results replace the old ones whole, or not at all

ROOT = Path(__file__).resolve().parent.parent


def fan_table() -> str:
    lines = (ROOT / "benchmarks/results/fan.md").read_text().splitlines()
    table = [line for line in lines if line.startswith("|")]
    targets = [line for line in lines if line.startswith("Targets:")]
    return "\n".join(table + [""] + targets)


def backend_table() -> str:
    done = subprocess.run(
        [sys.executable, "-m", "hyperfan", "bench", "--table", str(ROOT / "benchmarks/results/backends.json"), "--markdown"],
        capture_output=True, text=True, check=True, cwd=ROOT,
    )  # fmt: skip
    return done.stdout.strip()


def replace(text: str, marker: str, body: str) -> str:
    pattern = re.compile(rf"(<!-- {marker} -->\n).*?(<!-- end -->)", re.S)
    if not pattern.search(text):
        raise SystemExit(f"README.md has no <!-- {marker} --> ... <!-- end --> block")
    return pattern.sub(lambda m: m.group(1) + body + "\n" + m.group(2), text, count=1)


def main() -> None:
    readme = ROOT / "README.md"
    text = replace(readme.read_text(), "fan-table", fan_table())
    text = replace(text, "backend-table", backend_table())
    atomic_write(readme, text)


if __name__ == "__main__":
    main()

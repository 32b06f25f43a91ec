"""Plot time per Ptolemy flip against the bit size of the lengths, one line per backend.

What it shows: the ``flip_bits`` series of one ``hyperfan bench`` run (the flips 0,1,0,1,...
of the once-punctured torus with lengths 2/3, 5/7, 3/2; about 22 bits more per flip), each
point the best-of-two time per flip over a block of flips, against the largest
``bits(numerator) + bits(denominator)`` at the end of the block.  Expected growth: a flip is
a few multiplications and one exact division (with a gcd) of numbers of ``b`` bits, so the
time per flip grows quasi-linearly in ``b`` for FLINT and GMP (flint, gmpy2) and faster for
Python's integers (fraction; sympy, whose rationals are Python-level objects over Python
or gmpy integers), whose gcd is quadratic; at small ``b`` the per-operation overhead of the
Python object dominates and the curves are flat.

Usage (from the repository root, after ``hyperfan bench --output-dir benchmarks/results``)::

    python3 benchmarks/plot_flip_bits.py [benchmarks/results/backends.json] [-o benchmarks/results/flip_bits.png]

matplotlib is needed here only (``pip install 'hyperfan[bench]'``); hyperfan itself never
imports it.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("report", nargs="?", default=str(RESULTS / "backends.json"), help="backends.json of one run")
    parser.add_argument("-o", "--output", default=str(RESULTS / "flip_bits.png"), help="the PNG to write")
    args = parser.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    report = json.loads(Path(args.report).read_text())
    flip_bits = report["flip_bits"]
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    for backend, points in flip_bits["series"].items():
        bits = [p[1] for p in points]
        micros = [1e6 * p[2] for p in points]
        ax.loglog(bits, micros, marker=".", label=backend)
    ax.set_xlabel("bit size of the lengths (numerator + denominator, largest edge)")
    ax.set_ylabel("time per flip (µs, best of 2)")
    ax.set_title(f"Ptolemy flips: {flip_bits['flips']} flips, blocks of {flip_bits['block']}", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    m = report["machine"]
    fig.text(
        0.01, 0.01,
        f"{flip_bits['sequence']}; {report['command']}, {report['date'][:10]}, {m['cpu']} (shared machine)",
        fontsize=6, color="0.4",
    )
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output)
    print(f"written: {args.output}")


if __name__ == "__main__":
    main()

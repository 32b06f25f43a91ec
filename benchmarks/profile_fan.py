"""Where the time of ``secondary_fan`` goes: cProfile (CPU clock) on one surface.

Profiles the traversal and the f-vector (which ``hyperfan fan`` prints, so it is part of
the command's time), and reports, besides cProfile's tables, the CPU time of a few phases
measured by the cumulative time of the function that owns them.  The profiler roughly
doubles the running time; the unprofiled CPU time is measured first, separately.

    python3 benchmarks/profile_fan.py                 # sphere(6), the issue-3 target
    python3 benchmarks/profile_fan.py --punctures 5

Writes ``benchmarks/results/profile_sphere{n}.txt``; ``docs/performance.md`` interprets it.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pstats
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from hyperfan.secondary.traversal import secondary_fan  # noqa: E402
from hyperfan.surface.library import sphere  # noqa: E402
from hyperfan.io.atomic import atomic_write

# phase -> (file suffix ('~' for built-ins), function names) whose largest cumulative time is that phase.
# Phases overlap (a cached property is charged to whichever caller computes it first).
PHASES = [
    ("whole traversal (secondary_fan)", "secondary/traversal.py", ("secondary_fan",)),
    ("flip algorithm (perturbed flips to the next cone)", "surface/delaunay.py", ("flip_to_delaunay", "delaunay_with_integer_forms")),
    ("  exact edge forms of flipped squares", "surface/delaunay.py", ("edge_form",)),
    ("  ... made primitive integer vectors", "numbers/__init__.py", ("primitive_integer_vector",)),
    ("cone of a triangulation (double description, incidences)", "polyhedra/cone.py", ("in_orthant_with_incidences",)),
    ("  compiled double description (_motzkin.c)", "~", ("<built-in method hyperfan.polyhedra._motzkin.orthant_incidences>",)),
    ("facets of cones (Cone._facet_data, from the zero sets)", "polyhedra/cone.py", ("_facet_data",)),
    ("neighbour checks (_check_neighbour)", "secondary/triangulation_cone.py", ("_check_neighbour",)),
    ("weakly Delaunay edges per facet", "secondary/triangulation_cone.py", ("weakly_delaunay_on_facet",)),
    ("registering new cones (discover)", "secondary/traversal.py", ("discover",)),
    ("canonical numbering (_canonical_fan)", "secondary/traversal.py", ("_canonical_fan",)),
    ("f-vector (fan_f_vector: each face of the fan once)", "polyhedra/face_lattice.py", ("fan_f_vector",)),
]


def run(punctures: int) -> None:
    surface = sphere(punctures)
    started = time.process_time()
    fan = secondary_fan(surface)
    fan.f_vector
    plain = time.process_time() - started

    profiler = cProfile.Profile(time.process_time)
    profiler.enable()
    fan = secondary_fan(sphere(punctures))
    f_vector = fan.f_vector
    profiler.disable()
    stats = pstats.Stats(profiler)
    total = sum(v[3] for k, v in stats.stats.items() if k[2] == "secondary_fan") + sum(
        v[3] for k, v in stats.stats.items() if k[2] == "fan_f_vector"
    )

    out = io.StringIO()
    print(f"sphere({punctures}): {len(fan.maximal_cones)} maximal cones, f-vector {' '.join(map(str, f_vector))}", file=out)
    print(f"CPU time without the profiler: {plain:.2f} s (traversal and f-vector)", file=out)
    print(f"CPU time under the profiler:   {total:.2f} s\n", file=out)
    print("phase (cumulative CPU under the profiler, share of traversal + f-vector):", file=out)
    for label, suffix, names in PHASES:
        seconds = max(
            [sum(v[3] for k, v in stats.stats.items() if k[0].endswith(suffix) and k[2] == name) for name in names]
        )
        print(f"  {label:58} {seconds:6.2f} s  {100 * seconds / total:5.1f} %", file=out)
    print(file=out)
    stats.stream = out
    stats.sort_stats("tottime").print_stats(20)
    stats.sort_stats("cumulative").print_stats(30)
    # paths relative to the repository, the standard library's as <stdlib>/ (no machine's paths in the record)
    stdlib = str(Path(pstats.__file__).resolve().parent)
    text = out.getvalue().replace(str(ROOT) + "/", "").replace(stdlib + "/", "<stdlib>/")
    results = ROOT / "benchmarks" / "results"
    results.mkdir(parents=True, exist_ok=True)
    atomic_write(results / f"profile_sphere{punctures}.txt", text)
    print(text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--punctures", type=int, default=6, help="the sphere with this many punctures (default 6)")
    run(parser.parse_args().punctures)


if __name__ == "__main__":
    main()

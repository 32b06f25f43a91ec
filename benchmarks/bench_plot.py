"""Pictures of large fans, every kind, timed (issue 17: any picture of a fan of up to 10^4 maximal
cones in at most 10 s on the project's machine).

What it measures, for each fan and each kind of picture:

- ``picture s``: the picture alone, in this process: drawing it and writing the file, from the fan
  in memory (reading the fan file is set-up, not timed; the pictures of a fan share the one fan
  object, so what the fan caches for one, such as its symmetries, later ones reuse);
- ``command s``: the whole command a user runs, ``python3 -m hyperfan plot FAN.json -o ...``,
  as a new process: start-up, imports, reading and checking the fan file, the picture (wall
  seconds, and the peak memory of the process).

Fans: made by the command line (``hyperfan surface`` + ``hyperfan fan``, ``hyperfan planar``;
the commands are in the results) into the folder ``--cache``, and reused from there when present:

====================  =========  ====================================================================
fan                   cones      surface
====================  =========  ====================================================================
``grid3x3``           387        the 3x3 grid of points (planar)
``sphere6``           1,494      the octahedron, lengths 1 (the issue's 56 s picture)
``torus5``            4,826      the torus with 5 punctures, lengths 1
``generic6``          8,382      the issue's generic 6-punctured sphere (a bipyramid, generic lengths)
``random_torus5``     10,493     a random torus with 5 punctures (``surface random 1 5 --seed 3``)
``sphere7``           24,274     the 7-punctured sphere: above the bound, only with ``--fans sphere7``
====================  =========  ====================================================================

Pictures: the dual graph, the orbit graph, the statistics, the section at the barycentre as a
projection (png) and as the 3D view (html); for the planar fan the gallery of triangulations
instead of the orbits.  Expected growth: linear in the number of maximal cones, except the
layout of the graphs (pivot MDS: breadth-first searches from 50 nodes, linear) and the section,
which costs a sign test per ray and a double description only per cone met (about a tenth of
them at the barycentre).  The machine is shared (2 cores): the load average is recorded with
each run; compare ratios within one run.

Usage (from the repository root)::

    python3 benchmarks/bench_plot.py --cache /tmp/plot-fans                   # all but sphere7, ~5 min
    python3 benchmarks/bench_plot.py --cache /tmp/plot-fans --fans sphere7    # the 24,274 cones

Results: ``benchmarks/results/plot.json`` and ``benchmarks/results/plot.md`` (the table that
``docs/gallery.md`` shows).  ``python3 -m pytest benchmarks/bench_plot.py`` (pytest-benchmark)
times the pictures of the two small fans, made in a temporary folder.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable

import pytest

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
sys.path.insert(0, str(ROOT))  # this tree's hyperfan, in this process as in the commands it runs

from hyperfan.io.atomic import atomic_write  # noqa: E402  (results replace the old ones whole, or not at all)

GENERIC6 = "4/5 3/2 21/10 21/10 5/2 4/5 6/5 12/5 12/5 11/5 9/5 23/10"
FANS: dict[str, list[str]] = {  # name: the hyperfan commands that make NAME.json (NAME-surface.json first)
    "grid3x3": ["planar tests/data/planar/grid3x3.points -o grid3x3.json"],
    "sphere6": ["surface sphere 6 -o sphere6-surface.json", "fan sphere6-surface.json -o sphere6.json"],
    "torus5": ["surface torus 5 -o torus5-surface.json", "fan torus5-surface.json -o torus5.json"],
    "generic6": [f"surface bipyramid 6 --lengths {GENERIC6} -o generic6-surface.json",
                 "fan generic6-surface.json -o generic6.json"],
    "random_torus5": ["surface random 1 5 --seed 3 -o random_torus5-surface.json",
                      "fan random_torus5-surface.json -o random_torus5.json"],
    "sphere7": ["surface sphere 7 -o sphere7-surface.json", "fan sphere7-surface.json -o sphere7.json"],
}
EVERYDAY = ["grid3x3", "sphere6", "torus5", "generic6", "random_torus5"]

# picture: the options of 'hyperfan plot' (after FAN.json -o OUTPUT); planar fans draw the gallery
# where surface fans draw the orbit graph
PICTURES = {
    "dual graph": ("dual.png", []),
    "orbit graph": ("orbits.png", ["--graph", "orbits"]),
    "gallery": ("gallery.png", ["--planar", "gallery"]),
    "statistics": ("statistics.png", ["--statistics"]),
    "section, projection": ("section.png", ["--section"]),
    "section, 3D view": ("section.html", ["--section"]),
}


def make_fan(name: str, cache: Path) -> Path:
    """``cache/NAME.json``, made by :data:`FANS`' commands unless it is there."""
    path = cache / f"{name}.json"
    if not path.exists():
        cache.mkdir(parents=True, exist_ok=True)
        for command in FANS[name]:
            words = [str(ROOT / w) if w.startswith("tests/") else w for w in command.split()]
            quiet = ["--quiet"] if words[0] in ("fan", "planar") else []
            subprocess.run([sys.executable, "-m", "hyperfan", *words, *quiet], cwd=cache, check=True,
                           stdout=subprocess.DEVNULL, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    return path


def draw(picture: str, fan: Any, folder: Path) -> Callable[[], object]:
    """The picture as the library draws it (what ``hyperfan plot`` calls)."""
    from hyperfan.cli.plot_commands import section_values
    from hyperfan.plot.extras import save_figure
    from hyperfan.plot.fan3d import write_fan_html
    from hyperfan.plot.fan_pictures import plot_fan
    from hyperfan.plot.planar_pictures import triangulation_gallery
    from hyperfan.plot.statistics import statistics_picture
    from hyperfan.polyhedra.section import fan_section

    output = folder / PICTURES[picture][0]

    def section() -> Any:
        return fan_section(fan, section_values("barycentre", fan.ambient_dim))

    return {
        "dual graph": lambda: plot_fan(fan, output),
        "orbit graph": lambda: plot_fan(fan, output, graph="orbits"),
        "gallery": lambda: save_figure(triangulation_gallery(fan)[0], output, 130),
        "statistics": lambda: save_figure(statistics_picture(fan)[0], output, 150),
        "section, projection": lambda: plot_fan(section(), output),
        "section, 3D view": lambda: write_fan_html(section(), output),
    }[picture]


def command_run(fan_file: Path, picture: str, folder: Path) -> dict[str, Any]:
    """One whole ``hyperfan plot`` process: wall seconds and peak memory (``wait4``)."""
    name, options = PICTURES[picture]
    command = [sys.executable, "-m", "hyperfan", "plot", str(fan_file), "-o", str(folder / name), *options]
    started = time.perf_counter()
    process = subprocess.Popen(command, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               env=dict(os.environ, PYTHONPATH=str(ROOT)))
    output = process.stdout.read() if process.stdout else b""
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - started
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{' '.join(command)} failed:\n{output.decode()}")
    return {"command": "hyperfan plot " + " ".join([fan_file.name, "-o", name, *options]),
            "command_seconds": round(wall, 2), "peak_rss_mib": round(usage.ru_maxrss / 1024, 1),
            "says": output.decode().strip().splitlines()[-1][:160]}


def run_fan(name: str, cache: Path) -> dict[str, Any]:
    """Every picture of one fan: first as whole commands (while this process is small: a forked
    child's peak memory counts the parent's pages until it executes), then alone, in this process."""
    fan_file = make_fan(name, cache)
    planar = FANS[name][0].startswith("planar ")
    names = [p for p in PICTURES if p != ("orbit graph" if planar else "gallery")]
    rows = []
    with tempfile.TemporaryDirectory() as temp:
        folder = Path(temp)
        for picture in names:
            print(f"{name}: {picture} as a command ...", file=sys.stderr, flush=True)
            rows.append({"picture": picture, "load_before": round(os.getloadavg()[0], 2),
                         **command_run(fan_file, picture, folder)})
        from hyperfan.io import read_fan

        started = time.perf_counter()
        fan = read_fan(fan_file)
        reading = time.perf_counter() - started
        for row in rows:
            begin = time.perf_counter()
            draw(row["picture"], fan, folder)()
            row["picture_seconds"] = round(time.perf_counter() - begin, 2)
            print(f"  {row['picture']}: {row['picture_seconds']} s alone, {row['command_seconds']} s as a command",
                  file=sys.stderr)
    return {"maximal_cones": len(fan.fan_cones), "ambient_dim": fan.ambient_dim, "reading_seconds": round(reading, 2),
            "made_by": ["hyperfan " + c for c in FANS[name]], "pictures": rows}


def markdown(results: dict[str, Any]) -> str:
    lines = [
        "# Pictures of large fans (issue 17)",
        "",
        "Runs: " + "; ".join(sorted({f"`{e['run_by']}` on {e['date']}" for e in results["fans"].values()}))
        + f".  {results['machine']['cpus']} cores, shared machine "
        "(load average before each picture in plot.json).  *picture*: drawing and writing it, the fan in memory "
        "(one fan object for all its pictures: what it caches for one, later ones reuse); "
        "*command*: the whole `hyperfan plot` process (start-up and reading the fan file included).  Target: 10 s "
        "for up to 10^4 maximal cones.",
        "",
        "| fan | maximal cones | picture | picture s | command s | peak MiB |",
        "|---|---:|---|---:|---:|---:|",
    ]
    for name, entry in results["fans"].items():
        for row in entry["pictures"]:
            lines.append(f"| {name} | {entry['maximal_cones']:,} | {row['picture']} | {row['picture_seconds']} | "
                         f"{row['command_seconds']} | {row['peak_rss_mib']} |")
    lines += ["", "The fans were made by:", "", "```"]
    lines += [c for entry in results["fans"].values() for c in entry["made_by"]] + ["```", ""]
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cache", required=True, help="folder for the fan files (made there once, then reused)")
    parser.add_argument("--fans", help="comma-separated, from " + ", ".join(FANS) + f" (default: {','.join(EVERYDAY)})")
    parser.add_argument("--output", default=str(RESULTS / "plot.json"))
    args = parser.parse_args()
    names = args.fans.split(",") if args.fans else EVERYDAY
    for name in names:
        if name not in FANS:
            parser.error(f"unknown fan {name!r}: the fans are {', '.join(FANS)}")
    output = Path(args.output)
    previous = json.loads(output.read_text()) if output.exists() else {}
    results = {
        "benchmark": "bench_plot.py (issue 17)",
        "command": "python3 benchmarks/bench_plot.py " + " ".join(sys.argv[1:]),
        "date": datetime.datetime.now().isoformat(timespec="minutes"),
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(), "platform": platform.platform()},
        "fans": {k: v for k, v in previous.get("fans", {}).items() if k not in names},  # other fans' rows kept
    }
    for name in names:
        results["fans"][name] = run_fan(name, Path(args.cache)) | {"date": results["date"], "run_by": results["command"]}
        results["fans"] = {k: results["fans"][k] for k in FANS if k in results["fans"]}
        output.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(output, json.dumps(results, indent=1) + "\n")
        atomic_write(output.with_suffix(".md"), markdown(results))
    print(markdown(results))
    return 0


# -- pytest-benchmark: the small fans ---------------------------------------------------------

SMALL = ["grid3x3", "sphere6"]


@pytest.fixture(scope="module")
def small_fans(tmp_path_factory):
    from hyperfan.io import read_fan

    cache = tmp_path_factory.mktemp("fans")
    return {name: read_fan(make_fan(name, cache)) for name in SMALL}


@pytest.mark.parametrize("name,picture", [(n, p) for n in SMALL for p in PICTURES
                                          if p != ("orbit graph" if n == "grid3x3" else "gallery")])
def bench_picture(benchmark, small_fans, name, picture, tmp_path):
    benchmark.extra_info["maximal cones"] = len(small_fans[name].fan_cones)
    benchmark.pedantic(draw(picture, small_fans[name], tmp_path), rounds=1, iterations=1)


if __name__ == "__main__":
    sys.exit(main())

"""Pictures of large fans: every kind of picture, timed (issue 17: at most 10 s for a fan of up
to 10^4 maximal cones on the project's machine).

Run: ``python3 -m pytest benchmarks/bench_plot.py`` (pytest-benchmark), or
``python3 benchmarks/bench_plot.py`` for a table of seconds per picture in one sitting.

Fans: the 5-punctured torus ``library.torus(5)`` (4826 maximal cones, the largest fan the
library computes in seconds), the 6-punctured sphere (1494 cones, the issue's 56 s picture)
and the 9-point grid (387 regular triangulations).  Computing the fans is set-up, not timed;
each picture is drawn and written to a file.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable

import pytest

import hyperfan
from hyperfan.planar.fan import secondary_fan as planar_fan
from hyperfan.planar.points import PointConfiguration
from hyperfan.surface import library

_FANS: dict[str, Any] = {}


def fan(name: str) -> Any:
    if name not in _FANS:
        _FANS[name] = {
            "torus5": lambda: hyperfan.secondary_fan(library.torus(5)),
            "sphere6": lambda: hyperfan.secondary_fan(library.sphere(6)),
            "grid3x3": lambda: planar_fan(PointConfiguration([(x, y) for x in range(3) for y in range(3)])),
        }[name]()
    return _FANS[name]


def pictures(folder: Path) -> dict[str, tuple[str, Callable[[], object]]]:
    from hyperfan.plot.extras import save_figure
    from hyperfan.plot.fan3d import write_fan_html
    from hyperfan.plot.fan_pictures import plot_fan
    from hyperfan.plot.planar_pictures import triangulation_gallery
    from hyperfan.plot.statistics import statistics_picture
    from hyperfan.polyhedra.section import barycentre_values, fan_section

    def section(name: str) -> Any:
        f = fan(name)
        return fan_section(f, barycentre_values(f.ambient_dim, range(4, f.ambient_dim)))

    return {
        "dual graph": ("torus5", lambda: plot_fan(fan("torus5"), folder / "dual.png")),
        "orbit graph": ("torus5", lambda: plot_fan(fan("torus5"), folder / "orbits.png", graph="orbits")),
        "statistics": ("torus5", lambda: save_figure(statistics_picture(fan("torus5"))[0], folder / "stats.png")),
        "section, projection": ("torus5", lambda: plot_fan(section("torus5"), folder / "section.png")),
        "section, 3D HTML": ("torus5", lambda: write_fan_html(section("torus5"), folder / "section.html")),
        "dual graph (sphere6)": ("sphere6", lambda: plot_fan(fan("sphere6"), folder / "dual6.png")),
        "section, 3D HTML (sphere6)": ("sphere6", lambda: write_fan_html(section("sphere6"), folder / "section6.html")),
        "gallery (grid3x3)": ("grid3x3", lambda: save_figure(triangulation_gallery(fan("grid3x3"))[0], folder / "gallery.png")),
    }


NAMES = list(pictures(Path(".")))


@pytest.mark.parametrize("picture", NAMES)
def bench_picture(benchmark, picture, tmp_path):
    source, draw = pictures(tmp_path)[picture]
    benchmark.extra_info["maximal cones"] = len(fan(source).fan_cones)
    benchmark.pedantic(draw, rounds=1, iterations=1)


def main() -> int:
    with tempfile.TemporaryDirectory() as folder:
        rows = []
        for picture, (source, draw) in pictures(Path(folder)).items():
            cones = len(fan(source).fan_cones)
            start = time.perf_counter()
            draw()
            rows.append((picture, source, cones, time.perf_counter() - start))
    print("| picture | fan | maximal cones | seconds |\n|---|---|---:|---:|")
    for picture, source, cones, seconds in rows:
        print(f"| {picture} | {source} | {cones} | {seconds:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The statistics plots: their counts add up to the fan's."""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperfan.cli.main import main
from hyperfan.plot.statistics import fan_statistics, statistics_picture

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

pytestmark = pytest.mark.usefixtures("matplotlib_available")


@pytest.mark.parametrize("name", ["tetrahedron", "sphere5", "square_torus", "perturbed"])
def test_statistics_add_up(fans, name):
    data = fans[name]
    stats = fan_statistics(data)
    assert sum(stats["rays per cone"].values()) == len(data.cones)
    assert sum(k * v for k, v in stats["rays per cone"].items()) == sum(len(c.ray_indices) for c in data.cones)
    assert sum(stats["flips per facet"].values()) == len(data.interior_facets())
    several = sum(1 for c in data.facet_flip_counts().values() if max(c) > 1)
    assert sum(v for k, v in stats["flips per facet"].items() if k > 1) == several
    assert sum(size * count for size, count in stats["orbit sizes"].items()) == len(data.cones)
    figure, _ = statistics_picture(data)
    bars = [len(ax.patches) for ax in figure.axes]
    assert bars == [len(stats[k]) for k in ("rays per cone", "flips per facet", "orbit sizes")]


def test_statistics_on_the_command_line(tmp_path, capsys):
    """The orbits found from the isometry group are those of the orbit traversal."""
    from collections import Counter

    from hyperfan.secondary.orbits import symmetric_fan
    from hyperfan.surface import library

    fan = tmp_path / "fan.json"
    assert main(["fan", str(EXAMPLES / "tetrahedron.json"), "-o", str(fan), "--quiet"]) == 0
    capsys.readouterr()
    assert main(["plot", str(fan), "-o", str(tmp_path / "s.png"), "--statistics"]) == 0
    out = capsys.readouterr().out
    traversal = Counter(size for _, size in symmetric_fan(library.tetrahedron()).orbits.representatives)
    assert "orbit sizes " + " ".join(f"{k}:{v}" for k, v in sorted(traversal.items())) + ")" in out
    assert main(["plot", str(fan), "-o", str(tmp_path / "s.html"), "--statistics"]) == 2

"""Statistics of a fan, as plots (matplotlib; ``pip install 'hyperfan[plot]'``).

Three panels: how many rays the maximal cones have, how many flips the interior facets need
(the thesis' count, the larger of the two sides'; planar walls are one flip each), and the
sizes of the orbits of maximal cones under the fan's symmetries
(:meth:`.fan_geometry.FanSection.cone_orbits`).  Each bar is labelled with its count.
"""

from __future__ import annotations

from collections import Counter
from typing import Any

from .extras import pyplot
from .fan_geometry import FanSection

__all__ = ["fan_statistics", "statistics_picture"]


def fan_statistics(fan: Any) -> dict[str, Counter]:
    """The three distributions (exact counts): ``rays per cone``, ``flips per facet``,
    ``orbit sizes`` (orbit size -> number of orbits)."""
    data = FanSection.coerce(fan)
    rays = Counter(len(c.ray_indices) for c in data.cones)
    flips = Counter(max(data.flips_across(f) for _, f in sides) for sides in data.interior_facets().values())
    orbits = Counter(Counter(data.cone_orbits()).values())
    return {"rays per cone": rays, "flips per facet": flips, "orbit sizes": orbits}


def statistics_picture(fan: Any, title: str | None = None) -> tuple[Any, dict[str, Counter]]:
    """The figure of :func:`fan_statistics` and the statistics themselves."""
    plt = pyplot()
    data = FanSection.coerce(fan)
    stats = fan_statistics(data)
    fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.4))
    what = {"rays per cone": ("rays of a maximal cone", "maximal cones", "#4a90c2"),
            "flips per facet": ("flips across an interior facet", "interior facets", "#b2182b"),
            "orbit sizes": ("size of an orbit of maximal cones", "orbits", "#f0a030")}
    for ax, (name, counts) in zip(axes, stats.items()):
        xlabel, ylabel, colour = what[name]
        keys = sorted(counts)
        bars = ax.bar([str(k) for k in keys], [counts[k] for k in keys], color=colour, edgecolor="#222222", lw=0.5)
        ax.bar_label(bars, fontsize=7, padding=1)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.spines[["top", "right"]].set_visible(False)
        ax.margins(y=0.15)
    if len(stats["orbit sizes"]) == 1 and 1 in stats["orbit sizes"]:
        axes[2].set_title("no symmetries known: every cone its own orbit", fontsize=7)
    heading = title or (f"{len(data.cones)} maximal cones, {len(data.interior_facets())} interior facets, "
                        f"{sum(stats['orbit sizes'].values())} orbits")
    fig.suptitle(heading, fontsize=9)
    fig.tight_layout()
    return fig, stats

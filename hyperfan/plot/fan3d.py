"""The interactive 3D view of a fan with four punctures: one self-contained HTML file.

The section of the fan by the 3-simplex ``w_0 + ... + w_3 = 1`` is a partition of a regular
tetrahedron into convex polytopes, one per maximal cone.  The page (plotly, with plotly.js
embedded in the file: it opens offline, nothing is fetched) shows each polytope shrunk
towards its centre by the factor ``shrink`` so that the inner ones can be seen between the
outer ones; drag to rotate, scroll to zoom, click a cone in the legend to hide it (double
click: show only it), hover for its rays and triangulation.  The 2-dimensional faces that
need several flips are drawn unshrunk in translucent red (a legend entry of their own).

The view fills the window (the page's CSS gives the plot the whole height).  The legend
scrolls, and folds: the button "show / hide the legend" in the top left corner does that; it
starts open for at most :data:`LEGEND_OPEN_UP_TO` cones and folded for more (hover still names
each cone).  The scene has a faint tint so that its extent can be seen (and tested).
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any

from .extras import require
from .fan_geometry import TETRAHEDRON, FanSection, greedy_colouring, to_page
from .fan_pictures import PALETTE, SEVERAL_FLIPS_COLOUR

__all__ = ["fan_3d_figure", "write_fan_html", "LEGEND_OPEN_UP_TO"]

LEGEND_OPEN_UP_TO = 50  # cones; a longer legend starts folded
SCENE_TINT = "#f4f6fa"  # the scene's background, a little darker than the white page


def fan_3d_figure(fan: Any, shrink: float = 0.8, title: str | None = None) -> Any:
    """The plotly figure of the section of a fan in R^4 (traces: one mesh and one wireframe
    per maximal cone, the faces needing several flips, the simplex's edges and corners).

    Long because it is one figure: each trace takes a few lines of plotly options, and
    splitting them apart would only pass the same dozen variables around."""
    go = require("plotly.graph_objects")
    data = FanSection.coerce(fan)
    if data.ambient_dim != 4:
        raise ValueError(f"the 3D view is for fans with four punctures; this one has {data.ambient_dim}")
    points = [to_page(p, TETRAHEDRON) for p in data.section_points()]
    polytopes = data.section_polytopes()
    colours = greedy_colouring(len(polytopes), [(a, b) for a, b, _ in data.dual_graph()])
    traces = []
    for poly in polytopes:
        centre = [sum(points[i][k] for i in poly.rays) / len(poly.rays) for k in range(3)]
        local = {r: j for j, r in enumerate(poly.rays)}
        xyz = [[centre[k] + shrink * (points[r][k] - centre[k]) for k in range(3)] for r in poly.rays]
        triangles = [(local[f[0]], local[b], local[c]) for f in poly.faces for b, c in zip(f[1:-1], f[2:])]
        hover = _hover_text(data, poly)
        colour = PALETTE[colours[poly.cone] % len(PALETTE)]
        traces.append(
            go.Mesh3d(
                x=[p[0] for p in xyz], y=[p[1] for p in xyz], z=[p[2] for p in xyz],
                i=[t[0] for t in triangles], j=[t[1] for t in triangles], k=[t[2] for t in triangles],
                color=colour, opacity=1.0, flatshading=True, name=poly.label, legendgroup=poly.label,
                showlegend=True, hovertext=hover, hoverinfo="text",
            )
        )
        xs, ys, zs = [], [], []
        for face in poly.faces:
            for r in list(face) + [face[0]]:
                xs.append(xyz[local[r]][0])
                ys.append(xyz[local[r]][1])
                zs.append(xyz[local[r]][2])
            xs.append(None)
            ys.append(None)
            zs.append(None)
        traces.append(
            go.Scatter3d(x=xs, y=ys, z=zs, mode="lines", line=dict(color="#222222", width=2), legendgroup=poly.label,
                         showlegend=False, hoverinfo="skip", name=poly.label + " edges")
        )
    several = [(rays, counts) for rays, counts in data.facet_flip_counts().items() if max(counts) > 1]
    if several:
        vx, vy, vz, ti, tj, tk, text = [], [], [], [], [], [], []
        for rays, counts in several:
            poly = next(p for p in polytopes if rays <= set(p.rays))
            face = next(f for f in poly.faces if set(f) == rays)
            base = len(vx)
            for r in face:
                vx.append(points[r][0])
                vy.append(points[r][1])
                vz.append(points[r][2])
                text.append("flips: " + "/".join(map(str, counts)))
            for b in range(1, len(face) - 1):
                ti.append(base)
                tj.append(base + b)
                tk.append(base + b + 1)
        traces.append(
            go.Mesh3d(x=vx, y=vy, z=vz, i=ti, j=tj, k=tk, color=SEVERAL_FLIPS_COLOUR, opacity=0.35,
                      name=f"faces needing several flips ({len(several)})", showlegend=True, hovertext=text, hoverinfo="text")
        )
    ex, ey, ez = [], [], []
    for a in range(4):
        for b in range(a + 1, 4):
            for v in (TETRAHEDRON[a], TETRAHEDRON[b]):
                ex.append(v[0])
                ey.append(v[1])
                ez.append(v[2])
            ex.append(None)
            ey.append(None)
            ez.append(None)
    traces.append(go.Scatter3d(x=ex, y=ey, z=ez, mode="lines", line=dict(color="#888888", width=1), name="simplex", hoverinfo="skip"))
    traces.append(
        go.Scatter3d(
            x=[1.12 * v[0] for v in TETRAHEDRON], y=[1.12 * v[1] for v in TETRAHEDRON], z=[1.12 * v[2] for v in TETRAHEDRON],
            mode="text", text=data.corner_names, textfont=dict(size=16), name="punctures", hoverinfo="skip",
        )
    )
    where = data.section_text()
    heading = title or (f"{len(polytopes)} maximal cones met by the section {where} of the fan in R^{data.cut.original.ambient_dim}"
                        if where else f"{len(polytopes)} maximal cones, section by w0+w1+w2+w3 = 1") + f" (cones shrunk by {shrink})"
    legend_open = len(polytopes) <= LEGEND_OPEN_UP_TO
    show, hide = [{"showlegend": True}], [{"showlegend": False}]
    # plotly's toggle: with no button active (-1) a click applies args and makes it active, a click
    # on the active button applies args2 and makes none active
    fold = dict(type="buttons", direction="right", active=-1, showactive=False, x=0.0, xanchor="left", y=1.0, yanchor="top",
                pad=dict(l=4, t=4), bgcolor="white", font=dict(size=11),
                buttons=[dict(label="show / hide the legend", method="relayout", args=hide if legend_open else show,
                              args2=show if legend_open else hide)])
    layout = go.Layout(
        title=dict(text=heading, font=dict(size=14), x=0.5, xanchor="center"),
        showlegend=legend_open,
        updatemenus=[fold],
        # the camera close enough that the tetrahedron fills the scene (plotly's default leaves a third
        # empty), aimed a little above its centre so that it sits in the middle of the window
        scene=dict(xaxis=dict(visible=False), yaxis=dict(visible=False), zaxis=dict(visible=False), aspectmode="data",
                   bgcolor=SCENE_TINT,
                   camera=dict(eye=dict(x=0.95, y=0.95, z=0.8), center=dict(x=0, y=0, z=0.15))),
        # a long legend scrolls inside the window (plotly.js gives it a scroll bar)
        legend=dict(itemclick="toggle", itemdoubleclick="toggleothers", yanchor="top", y=1.0, font=dict(size=11),
                    title=dict(text="cones (click: hide, double click: only)")),
        autosize=True,
        margin=dict(l=0, r=0, t=40, b=0),
        paper_bgcolor="white",
    )
    return go.Figure(data=traces, layout=layout)


def write_fan_html(fan: Any, path: str | Path, shrink: float = 0.8, title: str | None = None) -> Any:
    """Write the 3D view as one HTML file with plotly.js inside it (no network needed to view)."""
    figure = fan_3d_figure(fan, shrink=shrink, title=title)
    from ..io.atomic import atomic_write

    page = figure.to_html(include_plotlyjs=True, full_html=True, include_mathjax=False, default_width="100%",
                          default_height="100vh", config={"responsive": True, "displaylogo": False})
    # the view fills the window: the page and the plot's container take its whole height
    page = page.replace("<head>", "<head><style>html, body {height: 100%; margin: 0; overflow: hidden;}"
                        " body > div {height: 100%;}</style>", 1)
    atomic_write(path, page)
    return figure


def _hover_text(data: FanSection, poly: Any) -> str:
    """What hovering over a cone shows: its name, rays, triangulation and the flips across
    each of its facets to the cone on the other side."""
    lines = [f"<b>cone {poly.label}</b>", "rays: " + ", ".join(str(list(data.rays[r])) for r in poly.rays)]
    if data.cut is not None:
        lines.append("(rays of the section, in " + ", ".join(data.corner_names) + ")")
    lines.extend(textwrap.wrap(data.triangulation_text(poly.cone), 90))
    crossings = []
    for facet in data.cones[poly.cone].facets:
        if facet.neighbour is not None:
            crossings.append(f"{data.labels[facet.neighbour]}: {data.flips_across(facet)}" if data.surface is not None
                             or data.planar else data.labels[facet.neighbour])
    if crossings:
        lines.append("flips to the neighbours: " + ", ".join(sorted(crossings)))
    return "<br>".join(lines)

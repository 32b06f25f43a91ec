"""``hyperfan plot`` (pictures of a fan file) and ``hyperfan draw`` (pictures of a surface).

Both need the optional plotting libraries (``pip install 'hyperfan[plot]'``); without them
they exit with status 2 and say so.  The pictures themselves are :mod:`hyperfan.plot`.
"""

from __future__ import annotations

import argparse
from fractions import Fraction
from pathlib import Path

from ..errors import InputError
from .progress import add_quiet_argument

STATIC_SUFFIXES = (".png", ".svg", ".pdf")


def register(subparsers: argparse._SubParsersAction) -> None:
    plot = subparsers.add_parser(
        "plot",
        help="draw a fan file: the section by the simplex (3 or 4 punctures) or the dual graph",
        description="Draw a fan file (hyperfan-fan/1, from 'hyperfan fan SURFACE -o FAN.json'). "
        "Three punctures: the section by the simplex w0+w1+w2=1, cones as lettered polygons, every interior "
        "facet marked with the number of flips it needs (red: more than one). Four punctures: -o X.html writes "
        "an interactive 3D view of the section by the 3-simplex (one self-contained file); -o X.png|svg|pdf "
        "its orthogonal projection onto the face opposite puncture --face (thesis, figures 17-18). Five or "
        "more: the dual graph of the maximal cones. Needs: pip install 'hyperfan[plot]'.",
    )
    plot.add_argument("fan", help="fan file (hyperfan-fan/1)")
    plot.add_argument("-o", "--output", required=True, help="picture file: .png, .svg, .pdf, or .html (3D, four punctures)")
    plot.add_argument("--flips", choices=("all", "several", "none"), default="all",
                      help="which facets get their number of flips written (default: all)")
    plot.add_argument("--no-labels", action="store_true", help="do not letter the cones")
    plot.add_argument("--triangulations", action="store_true", help="add the key: each cone's triangulation")
    plot.add_argument("--face", default="3", help="four punctures: project onto the face opposite this puncture, "
                      "or 'all' for the four projections (default: 3)")
    plot.add_argument("--shrink", type=float, default=0.8, help="3D view: shrink each cone towards its centre (default 0.8)")
    plot.add_argument("--title", help="title of the picture (default: numbers of cones, f-vector, lengths)")
    plot.add_argument("--dpi", type=int, default=None, help="resolution of a .png (default: 200; 130 for the gallery)")
    plot.add_argument("--section", nargs="?", const="barycentre", metavar="w4=1/5,...",
                      help="five or more punctures (or points of a planar fan): draw the exact section of the fan by "
                      "fixing all but four coordinates (heights), like a fan of four punctures (3D view or projections); "
                      "without a value, w4, w5, ... at the barycentre 1/n")
    plot.add_argument("--planar", choices=("gallery", "polytope"),
                      help="planar fans: 'gallery' draws every regular triangulation, 'polytope' the secondary "
                      "polytope (dimension at most 3: 6 points or fewer)")
    plot.add_argument("--statistics", action="store_true",
                      help="plot the statistics instead: rays per cone, flips per facet, orbit sizes")
    plot.add_argument("--graph", choices=("dual", "orbits"),
                      help="draw a graph of the maximal cones: 'dual' (every cone) or 'orbits' (modulo the symmetries)")
    add_quiet_argument(plot)
    plot.set_defaults(func=run_plot)

    draw = subparsers.add_parser(
        "draw",
        help="draw a triangulated surface: glued triangles, and the ideal triangulation in the Poincaré disk",
        description="Draw the surface as a polygon of triangles whose sides are glued in pairs (labels and arrows "
        "show the gluing; thesis, figures 5, 7, 9, 11) and its decorated ideal triangulation developed into the "
        "Poincaré disk from the Penner lengths, with horocycles (figures 2, 3). "
        "Needs: pip install 'hyperfan[plot]'.",
    )
    draw.add_argument("surface", help="surface file (hyperfan, half-edge or polymake JSON)")
    draw.add_argument("-o", "--output", required=True, help="picture file: .png, .svg or .pdf")
    draw.add_argument("--panels", choices=("both", "surface", "disk"), default="both", help="which pictures (default: both)")
    draw.add_argument("--centre", type=int, help="puncture drawn inside the polygon (it must have at most one corner per triangle)")
    draw.add_argument("--highlight", type=int, nargs="*", default=[], metavar="EDGE", help="edges to draw dashed")
    draw.add_argument("--title", help="title of the picture")
    draw.set_defaults(func=run_draw)


def _suffix(path: str, allowed: tuple[str, ...]) -> str:
    suffix = Path(path).suffix.lower()
    if suffix not in allowed:
        raise InputError(f"cannot write {path!r}: the picture file must end in {', '.join(allowed)}")
    return suffix


def run_plot(args: argparse.Namespace) -> int:
    from ..io import read_fan
    from ..plot.fan_geometry import FanSection

    suffix = _suffix(args.output, STATIC_SUFFIXES + (".html",))
    if args.dpi is not None and not 20 <= args.dpi <= 1200:
        raise InputError(f"--dpi must be between 20 and 1200, not {args.dpi}")
    with args.phases.phase("reading"):
        fan = read_fan(args.fan)
    if args.section is not None:
        for name, value in (("--graph", args.graph), ("--planar", args.planar)):
            if value is not None:
                raise InputError(f"--section and {name} are two different pictures: give one of them")
        from ..polyhedra.section import fan_section

        with args.phases.phase("section"):
            fan = fan_section(fan, section_values(args.section, fan.ambient_dim))
    if args.planar is not None:
        return _planar_picture(args, fan, suffix)
    data = FanSection(fan)
    if args.statistics:
        return _statistics_picture(args, data, suffix)
    face: int | str = args.face
    if face != "all":
        try:
            face = int(face)
        except ValueError:
            raise InputError(f"--face must be a puncture number or 'all', not {args.face!r}") from None
    if data.ambient_dim == 4 and face != "all" and not 0 <= face < 4:  # type: ignore[operator]
        raise InputError(f"--face must be one of the punctures 0..3 or 'all', not {face}")
    if suffix == ".html" and args.graph is not None:
        raise InputError("the graphs of cones are static pictures: write a .png, .svg or .pdf")
    if suffix == ".html":
        if data.fan.lineality:
            raise InputError("the interactive 3D view (.html) is for fans of surfaces with four punctures; this is "
                             "the fan of a planar point set (drawn as its dual graph; --section draws its section "
                             "in 3D): write a .png, .svg or .pdf")
        if data.ambient_dim != 4:
            raise InputError(
                f"the interactive 3D view (.html) is for fans of surfaces with four punctures; this fan has "
                f"{data.ambient_dim}: write a .png, .svg or .pdf"
            )
        if not 0 < args.shrink <= 1:
            raise InputError(f"--shrink must be in (0, 1], not {args.shrink}")
        from ..plot.fan3d import write_fan_html

        with args.phases.phase("plot"):
            write_fan_html(data, args.output, shrink=args.shrink, title=args.title)
        print(f"3D view of {len(data.cones)} maximal cones written: {args.output} (self-contained HTML)")
        return 0
    from ..plot.fan_pictures import plot_fan

    with args.phases.phase("plot", "steps") as progress:  # drawing, then writing the file
        picture = plot_fan(data, flips=args.flips, labels=not args.no_labels,
                           triangulations=args.triangulations, face=face, title=args.title, graph=args.graph)
        progress(1, 2)
        picture.save(args.output, args.dpi or 200)
        progress(2, 2)
    marks = sum(1 for m in picture.facet_marks if m != "1")
    print(f"{picture.kind} of {len(data.cones)} maximal cones written: {args.output} "
          f"({picture.segments} segments, {len(picture.facet_marks)} facet marks, {marks} not 1)")
    return 0


def _planar_picture(args: argparse.Namespace, fan: object, suffix: str) -> int:
    from ..planar.fan import PlanarFan

    if not isinstance(fan, PlanarFan):
        raise InputError(f"--planar {args.planar} draws the fan of a planar point set (hyperfan planar POINTS -o FAN.json); "
                         f"{args.fan} is not one")
    if suffix == ".html":
        raise InputError("the planar pictures are static: write a .png, .svg or .pdf")
    from ..plot.extras import detached, save_figure
    from ..plot.planar_pictures import secondary_polytope_picture, triangulation_gallery

    with args.phases.phase("plot"):
        try:
            figure, record = (triangulation_gallery(fan) if args.planar == "gallery"
                              else secondary_polytope_picture(fan, labels=not args.no_labels))
        except ValueError as error:
            raise InputError(str(error)) from None
        if args.title:
            figure.suptitle(args.title, fontsize=9)
        save_figure(figure, args.output, args.dpi or (200 if args.planar == "polytope" else 130))
        detached(figure)
    if args.planar == "gallery":
        print(f"gallery of {record['panels']} regular triangulations written: {args.output} ({record['fine']} fine)")
    else:
        print(f"secondary polytope of dimension {record['dim']} written: {args.output} ({record['vertices']} vertices, "
              f"{record['edges']} edges, {record['faces']} 2-faces drawn)")
    return 0


def _statistics_picture(args: argparse.Namespace, data: object, suffix: str) -> int:
    if suffix == ".html":
        raise InputError("the statistics are a static picture: write a .png, .svg or .pdf")
    from ..plot.extras import detached, save_figure
    from ..plot.statistics import statistics_picture

    with args.phases.phase("plot"):
        figure, stats = statistics_picture(data, title=args.title)
        save_figure(figure, args.output, args.dpi or 150)
        detached(figure)
    parts = [name + " " + " ".join(f"{k}:{v}" for k, v in sorted(c.items())) for name, c in stats.items()]
    print(f"statistics written: {args.output} ({'; '.join(parts)})")
    return 0


def section_values(text: str, ambient_dim: int) -> dict[int, Fraction]:
    """``--section``'s coordinates: "barycentre" (w4, w5, ... at 1/n) or "w4=1/5,w6=1/7"."""
    if ambient_dim < 5:
        raise InputError(f"--section is for fans of five or more punctures or points (this fan has {ambient_dim}); "
                         "draw it whole")
    if text == "barycentre":
        from ..polyhedra.section import barycentre_values

        return barycentre_values(ambient_dim, range(4, ambient_dim))
    values: dict[int, Fraction] = {}
    for item in text.split(","):
        name, _, value = item.strip().partition("=")
        name = name.strip().lstrip("w")
        try:
            values[int(name)] = Fraction(value.strip())
        except (ValueError, ZeroDivisionError):
            raise InputError(f"--section {text!r}: each item must read like w4=1/5 (a coordinate, an exact number)") from None
    if len(values) != ambient_dim - 4:
        raise InputError(f"--section {text!r}: fix {ambient_dim - 4} of the {ambient_dim} coordinates, so that a "
                         "section of four remains")
    return values


def run_draw(args: argparse.Namespace) -> int:
    from ..plot.surface_pictures import draw_surface
    from ..surface.formats import read_surface

    _suffix(args.output, STATIC_SUFFIXES)
    surface = read_surface(args.surface)
    panels = ("surface", "disk") if args.panels == "both" else (args.panels,)
    for e in args.highlight:
        if not 0 <= e < surface.num_edges:
            raise InputError(f"--highlight {e}: there is no edge {e} (edges are 0..{surface.num_edges - 1})")
    if args.centre is not None and not 0 <= args.centre < surface.num_punctures:
        raise InputError(f"--centre {args.centre}: punctures are 0..{surface.num_punctures - 1}")
    try:
        picture = draw_surface(surface, args.output, panels=panels, highlight=args.highlight, centre=args.centre,
                               title=args.title)
    except ValueError as error:
        if isinstance(error, InputError):
            raise
        raise InputError(str(error)) from None
    print(f"surface drawn: {args.output} ({picture.triangles or picture.ideal_triangles} triangles, "
          f"{picture.glued_pairs} glued pairs of sides, {len(picture.horocycles)} horocycles)")
    return 0

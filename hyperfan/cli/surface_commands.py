"""``hyperfan cone`` and ``hyperfan convert``: one triangulation and its file formats."""

from __future__ import annotations

import argparse
import sys

from ..numbers import format_rational
from ..secondary.triangulation_cone import triangulation_cone
from ..surface.formats import FORMATS, dumps, read_surface, write_surface
from ..surface.triangulation import half_edge_label


def register(subparsers: argparse._SubParsersAction) -> None:
    cone = subparsers.add_parser(
        "cone",
        help="the cone of one triangulation: rays, facets, and the edges weakly Delaunay on each facet",
        description="Print the exact cone of the given triangulation in horocycle-length coordinates "
        "(intersected with the orthant), its rays and facets, and for each facet the edges weakly Delaunay on it.",
    )
    cone.add_argument("surface", help="surface file (hyperfan, half-edge or polymake JSON)")
    cone.set_defaults(func=run_cone)

    convert = subparsers.add_parser(
        "convert",
        help="convert a surface file between formats",
        description="Read a surface in any format and write it in another (punctures kept).",
    )
    convert.add_argument("surface", help="input surface file")
    convert.add_argument("--to", choices=FORMATS, default="hyperfan", help="output format (default: hyperfan)")
    convert.add_argument("-o", "--output", help="output file (default: standard output)")
    convert.set_defaults(func=run_convert)


def run_cone(args: argparse.Namespace) -> int:
    t = read_surface(args.surface)
    tc = triangulation_cone(t)
    cone = tc.cone
    out = sys.stdout
    print(f"surface: genus {t.genus}, {t.num_punctures} punctures, {t.num_edges} edges", file=out)
    print(f"triangulation: {t.cycle_string()}", file=out)
    print(f"lengths: {' '.join(format_rational(x) for x in t.lengths)}", file=out)
    kind = "full-dimensional" if cone.is_full_dimensional else ("{0} (empty)" if cone.dim == 0 else "lower-dimensional")
    print(f"cone: dimension {cone.dim} of {cone.ambient_dim}, {kind}", file=out)
    if tc.trivial_edges:
        print(f"edges with a trivial inequality: {' '.join(map(str, tc.trivial_edges))}", file=out)
    print(f"rays ({len(cone.rays)}):", file=out)
    for i, r in enumerate(cone.rays):
        print(f"  {i}: {' '.join(map(str, r))}", file=out)
    print(f"facets ({len(cone.facets)}): inner normal | rays | edges weakly Delaunay on it", file=out)
    for i, normal in enumerate(cone.facets):
        where = " (orthant boundary)" if tc.facet_in_orthant_boundary(i) else ""
        edges = " ".join(half_edge_label(e) for e in tc.weakly_delaunay_on_facet(i)) or "-"
        rays = " ".join(map(str, sorted(cone.facet_incidences[i])))
        print(f"  {' '.join(map(str, normal))} | {rays} | {edges}{where}", file=out)
    return 0


def run_convert(args: argparse.Namespace) -> int:
    t = read_surface(args.surface)
    if args.output:
        write_surface(t, args.output, args.to)
    else:
        sys.stdout.write(dumps(t, args.to))
    return 0

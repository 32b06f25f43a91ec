"""``hyperfan cone``, ``hyperfan convert`` and ``hyperfan surface``: one triangulation, its file
formats, and the library's surfaces written to a file."""

from __future__ import annotations

import argparse
import re
import sys

from ..numbers import format_rational
from ..secondary.triangulation_cone import triangulation_cone
from ..errors import InputError
from ..surface import library
from ..limits import check_dimension
from ..surface.formats import FORMATS, dumps, read_surface, write_surface
from ..surface.triangulation import DecoratedTriangulation, half_edge_label

# hyperfan surface KIND [NUMBERS]: the library's constructor, the numbers it takes, what it makes
SURFACES = {
    "sphere": (library.sphere, ("punctures",), "the sphere with N >= 3 punctures (pin-cushion, tetrahedron, bipyramid)"),
    "torus": (library.torus, ("punctures",), "the torus with N >= 1 punctures (3: hexagonal, 4: square)"),
    "genus": (library.standard_surface, ("genus", "punctures"), "genus G with N punctures (the thesis' triangulation where it has one)"),
    "thrice-punctured-sphere": (library.thrice_punctured_sphere, (), "thesis, figure 5: two triangles"),
    "tetrahedron": (library.tetrahedron, (), "the sphere with 4 punctures as a tetrahedron"),
    "bipyramid": (library.bipyramid, ("punctures",), "the sphere with N >= 4 punctures as a bipyramid over an (N-2)-gon"),
    "hexagonal-torus": (library.hexagonal_torus, (), "thesis, figure 9: the torus with 3 punctures"),
    "square-torus": (library.square_torus, (), "thesis, 5.4: the torus with 4 punctures"),
    "genus-three-punctures": (library.genus_three_punctures, ("genus",), "thesis, 5.3: a (4G+2)-gon, opposite sides glued, coned"),
    "random": (library.random_surface, ("genus", "punctures"), "a random gluing of genus G with N punctures (--seed, --flips)"),
}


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


    placeholder = {"genus": "G", "punctures": "N"}
    kinds = "\n".join(f"  {(kind + ' ' + ' '.join(placeholder[n] for n in numbers)).strip():28} {text}"
                      for kind, (_, numbers, text) in SURFACES.items())
    surface = subparsers.add_parser(
        "surface",
        help="write one of the library's surfaces (spheres, tori, genus g with n punctures, the thesis' examples, random)",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Write a surface of hyperfan's library to a file (or standard output) in any surface format.\n\n"
        f"KIND and its numbers:\n{kinds}\n\n"
        "Lengths are 1 (the thesis' standard decoration) unless --lengths or --seed says otherwise.\n"
        "Example: hyperfan surface sphere 7 -o sphere7.json",
    )
    surface.add_argument("kind", choices=SURFACES, metavar="KIND", help="which surface: " + ", ".join(SURFACES))
    surface.add_argument("numbers", nargs="*", type=int, metavar="N", help="its genus and/or number of punctures, as KIND needs")
    surface.add_argument("--lengths", nargs="+", metavar="L", help="the edges' lengths, one per edge (exact: 1, 3/2, 1.25)")
    surface.add_argument("--seed", type=int, help="random lengths (and, for 'random', the gluing), reproducible from this seed")
    surface.add_argument("--numerators", default="1..9", metavar="A..B", help="random lengths p/q: p in A..B (default 1..9)")
    surface.add_argument("--denominators", default="1..4", metavar="A..B", help="random lengths p/q: q in A..B (default 1..4)")
    surface.add_argument("--flips", type=int, help="'random': random flips from the standard triangulation when no random "
                         "gluing fits (default 5 x edges)")
    surface.add_argument("--to", choices=FORMATS, default="hyperfan", help="output format (default: hyperfan)")
    surface.add_argument("-o", "--output", help="output file (default: standard output)")
    surface.set_defaults(func=run_surface)


def _range(text: str, option: str) -> tuple[int, int]:
    match = re.fullmatch(r"\s*(\d+)\s*\.\.\s*(\d+)\s*", text)
    if not match:
        raise InputError(f"{option} takes a range A..B of positive integers, e.g. 1..9; not {text!r}")
    return int(match.group(1)), int(match.group(2))


def make_surface(args: argparse.Namespace) -> DecoratedTriangulation:
    """The surface ``hyperfan surface`` describes (see its ``--help``)."""
    make, names, _ = SURFACES[args.kind]
    if len(args.numbers) != len(names):
        wanted = f"{len(names)} number{'s' if len(names) != 1 else ''} ({', '.join(names)})" if names else "no numbers"
        raise InputError(f"{args.kind} takes {wanted}, got {len(args.numbers)}: {' '.join(map(str, args.numbers)) or 'none'}")
    for name, number in zip(names, args.numbers):  # the edges grow with each: refuse before making them
        check_dimension(number, args.kind, name)
    if args.lengths and args.seed is not None and args.kind != "random":
        raise InputError("give --lengths or --seed (random lengths), not both")
    if args.flips is not None and args.kind != "random":
        raise InputError("--flips is for 'random' surfaces")
    if args.flips is not None and args.flips < 0:
        raise InputError(f"--flips must be a whole number at least 0, not {args.flips}")
    numerators, denominators = _range(args.numerators, "--numerators"), _range(args.denominators, "--denominators")
    if args.kind == "random":
        if args.seed is None:
            raise InputError("a random surface needs --seed S (so that it can be made again)")
        genus, punctures = args.numbers
        t = library.random_surface(genus, punctures, seed=args.seed, flips=args.flips,
                                   min_numerator=numerators[0], max_numerator=numerators[1],
                                   min_denominator=denominators[0], max_denominator=denominators[1])  # fmt: skip
        return t if not args.lengths else DecoratedTriangulation(t.faces, args.lengths)
    if args.lengths:
        return make(*args.numbers, lengths=args.lengths)
    t = make(*args.numbers)
    if args.seed is not None:
        return make(*args.numbers, lengths=library.random_lengths(t.num_edges, args.seed, numerators, denominators))
    return t


def run_surface(args: argparse.Namespace) -> int:
    t = make_surface(args)
    if args.output:
        write_surface(t, args.output, args.to)
        print(f"{args.kind} written: {args.output} ({args.to}; genus {t.genus}, {t.num_punctures} punctures, "
              f"{t.num_edges} edges)")
    else:
        sys.stdout.write(dumps(t, args.to))
    return 0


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

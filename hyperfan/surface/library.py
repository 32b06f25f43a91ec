"""Standard decorated surfaces, and random ones for property tests.

Every constructor takes optional ``lengths`` (indexed by edge; default all 1, the thesis'
"standard" decoration) and a ``backend``.  Each docstring says which surface and which
triangulation, with its edge labels.

>>> hexagonal_torus().num_punctures, hexagonal_torus().genus
(3, 1)
>>> sphere(6).num_edges, sphere(6).genus
(12, 0)
"""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any, Sequence

from ..errors import InputError
from ..numbers import Backend
from .triangulation import DecoratedTriangulation

__all__ = [
    "thrice_punctured_sphere",
    "tetrahedron",
    "bipyramid",
    "sphere",
    "hexagonal_torus",
    "genus_three_punctures",
    "square_torus",
    "cone_over_polygon",
    "torus",
    "standard_surface",
    "random_lengths",
    "random_surface",
]


def _make(faces: Sequence[Sequence[int]], lengths: Sequence[Any] | None, backend: str | Backend | None) -> DecoratedTriangulation:
    num_edges = 3 * len(faces) // 2
    return DecoratedTriangulation(faces, [1] * num_edges if lengths is None else lengths, backend=backend)


def cone_faces(boundary: Sequence[int], first_spoke: int) -> list[tuple[int, int, int]]:
    """Faces of a polygon, whose sides (counter-clockwise) carry the half-edges ``boundary``,
    coned to a new centre; spoke ``first_spoke + j`` runs from the centre to corner ``j``."""
    m = len(boundary)
    spoke = [first_spoke + j for j in range(m)]
    return [(boundary[j], ~spoke[(j + 1) % m], spoke[j]) for j in range(m)]


def cone_over_polygon(
    boundary: Sequence[int], lengths: Sequence[Any] | None = None, backend: str | Backend | None = None
) -> DecoratedTriangulation:
    """A polygon whose sides are glued in pairs, coned to a centre.

    ``boundary`` lists the half-edges along the sides counter-clockwise; each edge label
    ``0..m/2-1`` appears once as ``e`` and once as ``~e`` (so the gluing is orientable).  The
    spokes from the centre to the corners are edges ``m/2 .. m/2+m-1``.
    """
    if len(boundary) % 2:
        raise InputError("a polygon with sides glued in pairs needs an even number of sides")
    return _make(cone_faces(boundary, len(boundary) // 2), lengths, backend)


def thrice_punctured_sphere(lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The sphere with three punctures, pin-cushion triangulation ``(0,1,2)(~0,~2,~1)``: two
    triangles glued along their boundaries (thesis, figure 5).  Punctures 0, 1, 2 are the tails
    of edges 0, 1, 2."""
    return _make([(0, 1, 2), (~0, ~2, ~1)], lengths, backend)


def tetrahedron(lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The sphere with four punctures as the boundary of a tetrahedron,
    ``(0,1,2)(~0,3,4)(~1,~4,5)(~2,~5,~3)``.  This is polymake's tetrahedron of
    ``tests/data/surfaces/`` with the same edge order and puncture numbering."""
    return _make([(0, 1, 2), (~0, 3, 4), (~1, ~4, 5), (~2, ~5, ~3)], lengths, backend)


def bipyramid(punctures: int, lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The sphere with ``n = punctures >= 4`` punctures as a bipyramid over an ``(n-2)``-gon.

    With ``m = n - 2``: edge ``i`` is the equator side from corner ``i`` to ``i+1``, edge ``m+i``
    the spoke from the north pole to corner ``i``, edge ``2m+i`` the spoke from the south pole
    to corner ``i``; faces ``(i, ~(m+i+1), m+i)`` (north) and ``(~i, ~(2m+i), 2m+i+1)`` (south),
    indices mod ``m``.  Punctures are numbered by the scanning rule: corner 0, corner 1, the
    north pole, corners 2, ..., m-1, the south pole.
    """
    m = punctures - 2
    if m < 2:
        raise InputError(f"a bipyramid needs at least 4 punctures, got {punctures}")
    north = [(i, ~(m + (i + 1) % m), m + i) for i in range(m)]
    south = [(~i, ~(2 * m + i), 2 * m + (i + 1) % m) for i in range(m)]
    return _make(north + south, lengths, backend)


def sphere(punctures: int, lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The sphere with ``n >= 3`` punctures: the pin-cushion (3), the tetrahedron (4) or the
    bipyramid over an ``(n-2)``-gon (5 and more)."""
    if punctures < 3:
        raise InputError(
            f"a sphere with {punctures} punctures is not hyperbolic (2 - 2g - n = {2 - punctures} is not negative); "
            "it needs at least 3 punctures"
        )
    if punctures == 3:
        return thrice_punctured_sphere(lengths, backend)
    if punctures == 4:
        return tetrahedron(lengths, backend)
    return bipyramid(punctures, lengths, backend)


def genus_three_punctures(genus: int, lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The surface of genus ``g >= 1`` with three punctures: a ``(4g+2)``-gon with opposite
    sides glued (side ``i`` to side ``i+2g+1``, reversed), coned to a centre (thesis, 5.3).

    The polygon's corners fall into two punctures (alternate corners), the centre is the
    third.  Sides are edges ``0..2g``, spokes ``2g+1 .. 6g+2``.  For ``g = 1`` this is the
    hexagonal torus.  (The thesis glues even genera differently, figure 13; this constructor
    always glues opposite sides.)
    """
    if genus < 1:
        raise InputError(f"genus must be at least 1, got {genus} (the sphere is thrice_punctured_sphere)")
    sides = list(range(2 * genus + 1))
    return cone_over_polygon(sides + [~s for s in sides], lengths, backend)


def hexagonal_torus(lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The torus with three punctures: a hexagon with opposite sides glued, coned to a centre
    (thesis, figure 9).  Sides are edges 0, 1, 2 (boundary ``0,1,2,~0,~1,~2``), spokes 3..8
    from the centre to corners 0..5."""
    return genus_three_punctures(1, lengths, backend)


def square_torus(lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The torus with four punctures (thesis, 5.4): a square with opposite sides glued, with
    edges from its centre to the four corners and the four midpoints of the sides.

    The boundary runs through eight half-sides ``0,1,2,3,~1,~0,~3,~2`` (bottom: 0, 1; right:
    2, 3; top and left glued back); spokes 4..11 go from the centre to the corners and
    midpoints in counter-clockwise order starting at the bottom-left corner.  Punctures: the
    corners (one puncture), the midpoints of bottom/top and of left/right, and the centre.
    """
    return cone_over_polygon([0, 1, 2, 3, ~1, ~0, ~3, ~2], lengths, backend)


def standard_surface(
    genus: int, punctures: int, lengths: Sequence[Any] | None = None, backend: str | Backend | None = None
) -> DecoratedTriangulation:
    """The surface of genus ``g >= 0`` with ``n >= 1`` punctures (``2 - 2g - n < 0``).

    The thesis' triangulation where it has one: :func:`sphere` for ``g = 0``,
    :func:`hexagonal_torus` and :func:`square_torus` for the torus with 3 and 4 punctures,
    :func:`genus_three_punctures` for ``n = 3``.  Otherwise the ``4g``-gon with sides glued
    ``a_1 b_1 a_1^-1 b_1^-1 ...``, coned to a centre when ``n >= 2`` (corners: one puncture,
    the centre: another; for ``n = 1`` a fan triangulation from a corner), with one more
    puncture put inside a triangle (three new edges) until there are ``n``.

    >>> standard_surface(2, 1).num_edges, standard_surface(2, 1).genus, standard_surface(2, 1).num_punctures
    (9, 2, 1)
    >>> standard_surface(1, 3) == hexagonal_torus()
    True
    """
    if genus < 0 or punctures < 1 or 2 - 2 * genus - punctures >= 0:
        raise InputError(
            f"no hyperbolic surface of genus {genus} with {punctures} punctures "
            f"(it needs genus >= 0, punctures >= 1 and 2 - 2g - n < 0, here {2 - 2 * genus - punctures})"
        )
    if genus == 0:
        return sphere(punctures, lengths, backend)
    if genus == 1 and punctures == 4:
        return square_torus(lengths, backend)
    if punctures == 3:
        return genus_three_punctures(genus, lengths, backend)
    return _make(_standard_faces(genus, punctures), lengths, backend)


def torus(punctures: int, lengths: Sequence[Any] | None = None, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The torus with ``n >= 1`` punctures (:func:`standard_surface` of genus 1): the hexagonal
    torus for 3, the square torus for 4."""
    return standard_surface(1, punctures, lengths, backend)


# -- random surfaces -----------------------------------------------------------------------


def random_lengths(
    count: int,
    seed: int | random.Random | None = None,
    numerators: tuple[int, int] = (1, 9),
    denominators: tuple[int, int] = (1, 4),
) -> list[Fraction]:
    """``count`` random lengths ``p/q``, ``p`` and ``q`` uniform in the inclusive ranges
    ``numerators`` and ``denominators`` (drawn in the order p, q, p, q, ...), reproducible from
    ``seed``.

    >>> lengths = random_lengths(12, seed=1, numerators=(4, 12), denominators=(4, 9))
    >>> all(Fraction(4, 9) <= x <= 3 for x in lengths), lengths == random_lengths(12, seed=1, numerators=(4, 12), denominators=(4, 9))
    (True, True)
    """
    for name, (low, high) in (("numerators", numerators), ("denominators", denominators)):
        if not 1 <= low <= high:
            raise InputError(f"the {name} of random lengths must be a range 1 <= low <= high, not {low}..{high}")
    rng = seed if isinstance(seed, random.Random) else random.Random(seed)
    return [Fraction(rng.randint(*numerators), rng.randint(*denominators)) for _ in range(count)]



def _stellar(faces: list[tuple[int, int, int]], index: int, label: int) -> None:
    """Put a new puncture inside face ``index`` (spokes ``label, label+1, label+2``)."""
    a, b, c = faces[index]
    px, py, pz = label, label + 1, label + 2  # from the new puncture to the tails of a, b, c
    faces[index] = (a, ~py, px)
    faces.append((b, ~pz, py))
    faces.append((c, ~px, pz))


def _standard_faces(genus: int, punctures: int) -> list[tuple[int, int, int]]:
    if genus == 0:
        faces = [(0, 1, 2), (~0, ~2, ~1)]
        have, label = 3, 3
    else:
        boundary = []
        for k in range(genus):
            a, b = 2 * k, 2 * k + 1
            boundary += [a, b, ~a, ~b]
        if punctures >= 2:
            faces = cone_faces(boundary, 2 * genus)
            have, label = 2, 6 * genus
        else:
            # fan triangulation of the 4g-gon from corner 0 (all corners are one puncture)
            m = 4 * genus
            diagonal = {k: 2 * genus + k - 2 for k in range(2, m - 1)}  # from corner 0 to corner k
            faces = []
            for k in range(1, m - 1):
                first = boundary[0] if k == 1 else diagonal[k]
                last = boundary[m - 1] if k + 1 == m - 1 else ~diagonal[k + 1]
                faces.append((first, boundary[k], last))
            have, label = 1, 2 * genus + m - 3
    while have < punctures:
        _stellar(faces, have % len(faces), label)
        label += 3
        have += 1
    return faces


def _random_pairing(num_faces: int, rng: random.Random) -> list[tuple[int, int, int]]:
    slots = list(range(3 * num_faces))
    rng.shuffle(slots)
    label_of = {}
    for e in range(len(slots) // 2):
        label_of[slots[2 * e]] = e
        label_of[slots[2 * e + 1]] = ~e
    return [tuple(label_of[3 * f + i] for i in range(3)) for f in range(num_faces)]  # type: ignore[misc]


def random_surface(
    genus: int,
    punctures: int,
    seed: int | random.Random | None = None,
    flips: int | None = None,
    max_numerator: int = 9,
    max_denominator: int = 4,
    backend: str | Backend | None = None,
    min_numerator: int = 1,
    min_denominator: int = 1,
) -> DecoratedTriangulation:
    """A random connected decorated surface of the given genus and number of punctures.

    The gluing is random: first uniformly random pairings of the sides of ``2|chi|``
    triangles are tried (kept when connected and of the right type); if none fits quickly, a
    standard triangulation is walked through ``flips`` random flips (default ``5 * edges``;
    the flip graph is connected, so every triangulation can appear).  Edge labels and
    directions are then shuffled, and lengths are random fractions ``p/q`` with
    ``min_numerator <= p <= max_numerator``, ``min_denominator <= q <= max_denominator``
    (:func:`random_lengths`).  Reproducible from ``seed``.
    """
    chi = 2 - 2 * genus - punctures
    if genus < 0 or punctures < 1 or chi >= 0:
        raise InputError(f"no hyperbolic surface of genus {genus} with {punctures} punctures (need 2 - 2g - n < 0)")
    rng = seed if isinstance(seed, random.Random) else random.Random(seed)
    num_faces, num_edges = -2 * chi, -3 * chi

    def lengths() -> list[Any]:
        return random_lengths(num_edges, rng, (min_numerator, max_numerator), (min_denominator, max_denominator))

    for _attempt in range(40):
        faces = _random_pairing(num_faces, rng)
        try:
            t = DecoratedTriangulation(faces, [1] * num_edges, backend=backend)
        except InputError:
            continue  # disconnected
        if t.genus == genus and t.num_punctures == punctures:
            return DecoratedTriangulation(faces, lengths(), backend=backend)
    t = DecoratedTriangulation(_standard_faces(genus, punctures), lengths(), backend=backend)
    for _ in range(5 * num_edges if flips is None else flips):
        e = rng.randrange(num_edges)
        if t.is_flippable(e):
            t = t.flip(e)
    # shuffle labels and directions; then renumber punctures by the scanning rule
    permutation = list(range(num_edges))
    rng.shuffle(permutation)
    mapping = {e: (permutation[e] if rng.random() < 0.5 else ~permutation[e]) for e in range(num_edges)}
    t = t.relabel(mapping)
    faces = list(t.faces)
    rng.shuffle(faces)
    lengths_by_edge = [t.lengths[e] for e in range(num_edges)]
    return DecoratedTriangulation(faces, lengths_by_edge, backend=backend)


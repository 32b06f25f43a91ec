"""Decorated ideal triangulations of punctured surfaces, over half-edges.

Edges are ``0 .. num_edges-1``; the half-edge ``e`` runs along edge ``e`` forwards and
``~e`` (``-e-1``, Python's ``~``) backwards, so ``twin(h) == ~h``.  A face lists its three
half-edges counter-clockwise, and the whole combinatorics is one ``next`` permutation.
Tuples of length ``2 * num_edges`` indexed directly by a signed half-edge (negative indices
count from the end) hold ``next``, the face of each half-edge and the puncture at its tail.

Punctures are numbered as in ``docs/mathematics.md``: scanning the half-edges face by
face in the order written, the first one whose tail is not yet numbered gets the next
number.  The numbering is then *carried* through flips, never recomputed, so coordinates
keep their meaning; an explicit numbering can be given instead.

>>> T = DecoratedTriangulation.from_string("(0,1,2)(~0,~2,~1)", ["1", "1", "1"])
>>> T
DecoratedTriangulation('(0,1,2)(~0,~2,~1)', ['1', '1', '1'])
>>> T.num_punctures, T.genus, T.euler_characteristic
(3, 0, -1)
>>> T.tail(0), T.head(0), T.next(0), T.prev(0)
(0, 1, 1, 2)
>>> T.angle_sums()
(2, 2, 2)
"""

from __future__ import annotations

import re
from typing import Any, Iterable, Mapping, Sequence

from ..cached import cached_property
from ..errors import FlipError, LengthError, TriangulationError
from ..numbers import Backend, format_rational, get_backend

__all__ = ["DecoratedTriangulation", "half_edge_label", "parse_cycles"]

HalfEdge = int
Face = tuple[int, int, int]


def half_edge_label(h: HalfEdge) -> str:
    """``"3"`` for the half-edge 3 and ``"~3"`` for ``~3``."""
    return str(h) if h >= 0 else f"~{~h}"


def edge_of(h: HalfEdge) -> int:
    return h if h >= 0 else ~h


_CYCLE = re.compile(r"\(([^()]*)\)")
_LABEL = re.compile(r"(~?)(\d+)")
_WELL_FORMED = re.compile(r"(?:\(~?[0-9]+(?:,~?[0-9]+)*\))+")


def parse_cycles(text: str) -> list[list[int]]:
    """Read cycle notation such as ``"(0,1,2)(~0,~2,~1)"`` into lists of signed half-edges."""
    stripped = text.strip()
    if _WELL_FORMED.fullmatch(stripped):  # the fast path, for the 10^4-10^5 cones of a fan file
        return [[int(t) if t[0] != "~" else ~int(t[1:]) for t in body.split(",")] for body in stripped[1:-1].split(")(")]
    if not stripped:
        raise TriangulationError("the triangulation is empty: it has no faces")
    rest = _CYCLE.sub("", stripped).strip()
    if rest:
        raise TriangulationError(f"cannot read {text!r} as cycle notation: {rest!r} is outside any '(...)'")
    faces = []
    for number, body in enumerate(_CYCLE.findall(stripped)):
        face = []
        for token in body.split(","):
            token = token.strip()
            match = _LABEL.fullmatch(token)
            if match is None:
                raise TriangulationError(f"face {number} '({body})': {token!r} is not a half-edge label like 3 or ~3")
            e = int(match.group(2))
            face.append(~e if match.group(1) else e)
        faces.append(face)
    return faces


class DecoratedTriangulation:
    """An ideal triangulation of a punctured surface with exact Penner lengths on its edges.

    Immutable and hashable; ``==`` compares the labelled triangulation (faces up to rotation
    and order), the lengths and the puncture numbering.  Build one with
    :meth:`from_string` or from a list of faces (or their cycle notation, as the ``repr``
    writes it); ``check=True`` (the default) validates the input and names the first problem
    it finds.
    """

    __slots__ = ("num_edges", "faces", "lengths", "backend", "_next", "_face", "_tail", "__dict__")

    def __init__(
        self,
        faces: Iterable[Sequence[int]],
        lengths: Sequence[Any] | Mapping[int, Any],
        punctures: Sequence[Sequence[int]] | None = None,
        backend: str | Backend | None = None,
        check: bool = True,
    ):
        self.backend = get_backend(backend)
        faces = [tuple(f) for f in (parse_cycles(faces) if isinstance(faces, str) else faces)]
        if check:
            num_edges = _check_faces(faces)
        else:
            num_edges = 3 * len(faces) // 2
        self.num_edges = num_edges
        self.faces: tuple[Face, ...] = tuple(faces)  # type: ignore[assignment]
        nxt = [0] * (2 * num_edges)
        face_of = [0] * (2 * num_edges)
        for index, (a, b, c) in enumerate(self.faces):
            nxt[a], nxt[b], nxt[c] = b, c, a
            face_of[a] = face_of[b] = face_of[c] = index
        self._next = tuple(nxt)
        self._face = tuple(face_of)
        if check:
            _check_connected(self)
        self.lengths = _read_lengths(lengths, num_edges, self.backend) if check else tuple(lengths)
        self._tail = _read_punctures(self, punctures) if check or punctures is None else _tails_from_ends(punctures, num_edges)
        if check:
            chi = self.euler_characteristic
            if chi >= 0:
                raise TriangulationError(
                    f"the surface has genus {self.genus} and {self.num_punctures} punctures, Euler characteristic {chi}: "
                    "it is not hyperbolic (2 - 2g - n must be negative)"
                )

    @classmethod
    def from_string(
        cls,
        triangulation: str,
        lengths: Sequence[Any] | Mapping[int, Any],
        punctures: Sequence[Sequence[int]] | None = None,
        backend: str | Backend | None = None,
    ) -> "DecoratedTriangulation":
        """From cycle notation, e.g. ``"(0,1,2)(~0,~2,~1)"``, and lengths indexed by edge."""
        return cls(parse_cycles(triangulation), lengths, punctures, backend)

    def _replace(
        self, faces: Sequence[Face], lengths: tuple, tails: tuple, nxt: Sequence[int] | None = None, face_of: Sequence[int] | None = None
    ) -> "DecoratedTriangulation":
        # ``nxt`` and ``face_of``: the next permutation and face of each half-edge of ``faces``,
        # when the caller has them (a flip updates six entries); else rebuilt from ``faces``.
        new = DecoratedTriangulation.__new__(DecoratedTriangulation)
        new.backend = self.backend
        new.num_edges = self.num_edges
        new.faces = tuple(faces)
        if nxt is None or face_of is None:
            nxt = [0] * (2 * self.num_edges)
            face_of = [0] * (2 * self.num_edges)
            for index, (a, b, c) in enumerate(new.faces):
                nxt[a], nxt[b], nxt[c] = b, c, a
                face_of[a] = face_of[b] = face_of[c] = index
        new._next = tuple(nxt)
        new._face = tuple(face_of)
        new.lengths = lengths
        new._tail = tails
        return new

    # -- combinatorics ----------------------------------------------------------------------

    @property
    def half_edges(self) -> range:
        """All half-edges, ``~(num_edges-1) .. num_edges-1``."""
        return range(-self.num_edges, self.num_edges)

    @staticmethod
    def twin(h: HalfEdge) -> HalfEdge:
        return ~h

    @staticmethod
    def edge(h: HalfEdge) -> int:
        return edge_of(h)

    def next(self, h: HalfEdge) -> HalfEdge:
        return self._next[h]

    def prev(self, h: HalfEdge) -> HalfEdge:
        return self._next[self._next[h]]

    def face(self, h: HalfEdge) -> int:
        """Index (into :attr:`faces`) of the face on the left of ``h``."""
        return self._face[h]

    def tail(self, h: HalfEdge) -> int:
        """The puncture at which ``h`` starts."""
        return self._tail[h]

    def head(self, h: HalfEdge) -> int:
        """The puncture at which ``h`` ends."""
        return self._tail[~h]

    @cached_property
    def num_punctures(self) -> int:
        return max(self._tail) + 1

    @property
    def num_faces(self) -> int:
        return len(self.faces)

    @property
    def euler_characteristic(self) -> int:
        """Of the punctured surface: ``2 - 2g - n = num_faces - num_edges``."""
        return self.num_faces - self.num_edges

    @property
    def genus(self) -> int:
        return (2 - self.euler_characteristic - self.num_punctures) // 2

    def is_self_folded(self, e: int) -> bool:
        """Whether both sides of edge ``e`` lie in the same triangle."""
        return self._face[e] == self._face[~e]

    def is_flippable(self, e: int) -> bool:
        """Edges are flippable unless their two sides are one and the same triangle."""
        self._check_edge(e)
        return not self.is_self_folded(e)

    def _check_edge(self, e: int) -> None:
        if not isinstance(e, int) or not 0 <= edge_of(e) < self.num_edges:
            raise FlipError(f"there is no edge {e!r}: edges are 0..{self.num_edges - 1}")

    # -- lengths, corners and angles ----------------------------------------------------

    def length(self, h: HalfEdge) -> Any:
        """Penner length of the edge of ``h``."""
        return self.lengths[edge_of(h)]

    def corner(self, h: HalfEdge) -> Any:
        """Pseudo-angle of the corner opposite ``h``: ``l(h) / (l(next h) l(prev h))``.

        It sits at the puncture :meth:`corner_vertex` ``(h)`` = head of ``next h``.
        """
        lengths, nh = self.lengths, self._next[h]
        ph = self._next[nh]
        return lengths[h if h >= 0 else ~h] / (lengths[nh if nh >= 0 else ~nh] * lengths[ph if ph >= 0 else ~ph])

    def corner_vertex(self, h: HalfEdge) -> int:
        """The puncture at the corner opposite ``h``."""
        return self._tail[self._next[self._next[h]]]

    def angle_sums(self) -> tuple[Any, ...]:
        """Pseudo-angle sum (horocycle length) at every puncture, in puncture order."""
        return self._angle_sums

    @cached_property
    def _angle_sums(self) -> tuple[Any, ...]:
        sums = [self.backend.zero] * self.num_punctures
        for h in self.half_edges:
            v = self.corner_vertex(h)
            sums[v] = sums[v] + self.corner(h)
        return tuple(sums)

    def punctures(self) -> tuple[tuple[int, int], ...]:
        """For every edge e, ``(tail(e), tail(~e))``: the explicit puncture numbering."""
        return tuple((self._tail[e], self._tail[~e]) for e in range(self.num_edges))

    # -- flips ------------------------------------------------------------------------------

    def flip(self, e: int) -> "DecoratedTriangulation":
        r"""The triangulation with edge ``e`` flipped; ``e`` keeps its label.

        With faces ``(e, a, b)`` and ``(~e, c, d)`` the flip gives ``(e, d, a)`` and
        ``(~e, b, c)``: the new ``e`` runs from the corner opposite ``e`` to the corner opposite
        ``~e``, and its length follows Ptolemy, ``l(a) l(c) + l(b) l(d) = l(e) l(e')``::

                 Z                         Z
                / \                       /|\
              b/   \a                   b/ | \a
              /  e  \                   /  |  \
             X------>Y        ==>       X   |e  Y
              \  ~e /                   \  |  /
              c\   /d                   c\ | /d
                \ /                       \|/
                 W                         W
        """
        self._check_edge(e)
        if e < 0:
            e = ~e
        if self.is_self_folded(e):
            raise FlipError(f"edge {e} cannot be flipped: both of its sides lie in face {self.faces[self._face[e]]}")
        a = self._next[e]
        b = self._next[a]
        c = self._next[~e]
        d = self._next[c]
        left, right = self._face[e], self._face[~e]
        faces = list(self.faces)
        faces[left] = (e, d, a)
        faces[right] = (~e, b, c)
        lengths = list(self.lengths)
        lengths[e] = (self.length(a) * self.length(c) + self.length(b) * self.length(d)) / self.lengths[e]
        tails = list(self._tail)
        tails[e] = self._tail[b]
        tails[~e] = self._tail[d]
        # Only the two faces change: update next and face-of in place of rebuilding them.
        nxt = list(self._next)
        nxt[e], nxt[d], nxt[a] = d, a, e
        nxt[~e], nxt[b], nxt[c] = b, c, ~e
        face_of = list(self._face)
        face_of[d], face_of[b] = left, right
        new = self._replace(faces, tuple(lengths), tuple(tails), nxt, face_of)
        for kept in ("_angle_sums", "num_punctures"):  # flips keep the punctures and angle sums (Penner)
            if kept in self.__dict__:
                new.__dict__[kept] = self.__dict__[kept]
        return new

    def flip_all(self, edges: Iterable[int]) -> "DecoratedTriangulation":
        """Flip the edges one after the other, in the order given."""
        result = self
        for e in edges:
            result = result.flip(e)
        return result

    # -- relabelling and rescaling --------------------------------------------------------

    def relabel(self, mapping: Mapping[int, int]) -> "DecoratedTriangulation":
        """The same triangulation with half-edges renamed: ``h`` becomes ``mapping[h]``.

        ``mapping`` may give only half-edges with ``h >= 0`` (``~h`` then follows) and may omit
        edges that keep their label; ``{3: ~3}`` reverses edge 3.  Punctures and lengths move
        with their half-edges.
        """
        full = {h: h for h in self.half_edges}
        for h, target in mapping.items():
            full[h], full[~h] = target, ~target
        if sorted(full.values()) != list(self.half_edges):
            raise TriangulationError(f"relabelling {dict(mapping)} is not a bijection of the half-edges")
        faces = [tuple(full[h] for h in face) for face in self.faces]
        lengths = [None] * self.num_edges
        tails = [0] * (2 * self.num_edges)
        for h in self.half_edges:
            lengths[edge_of(full[h])] = self.length(h)
            tails[full[h]] = self._tail[h]
        return self._replace(faces, tuple(lengths), tuple(tails))

    def rescale(self, factors: Sequence[Any]) -> "DecoratedTriangulation":
        """Change the decoration: every horocycle at puncture v scaled, ``l_e -> x_i x_j l_e``
        where ``i, j`` are the ends of ``e`` and ``x = factors`` (positive rationals)."""
        if len(factors) != self.num_punctures:
            raise LengthError(f"rescaling needs {self.num_punctures} factors, one per puncture, got {len(factors)}")
        xs = [self.backend.parse(x, f"scale factor of puncture {v}") for v, x in enumerate(factors)]
        if any(x <= 0 for x in xs):
            raise LengthError("scale factors must be positive")
        lengths = tuple(self.lengths[e] * xs[self._tail[e]] * xs[self._tail[~e]] for e in range(self.num_edges))
        return self._replace(self.faces, lengths, self._tail)

    def with_backend(self, backend: str | Backend) -> "DecoratedTriangulation":
        """The same triangulation with its lengths in another exact backend."""
        target = get_backend(backend)
        new = self._replace(self.faces, tuple(target.convert(x) for x in self.lengths), self._tail)
        new.backend = target
        return new

    # -- identity and text ----------------------------------------------------------------

    def cycle_string(self) -> str:
        """Cycle notation of the faces, e.g. ``"(0,1,2)(~0,~2,~1)"``."""
        return "".join("(" + ",".join(half_edge_label(h) for h in face) + ")" for face in self.faces)

    def has_scan_numbering(self) -> bool:
        """Whether the carried puncture numbering is the one the scanning rule would give."""
        return tuple(_scan_numbering(self)) == self._tail

    @cached_property
    def key(self) -> tuple:
        faces = frozenset(_rotate_to_min(face) for face in self.faces)
        return (faces, tuple(format_rational(x) for x in self.lengths), self._tail)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, DecoratedTriangulation) and self.key == other.key

    def __hash__(self) -> int:
        return hash(self.key)

    def __repr__(self) -> str:
        lengths = [format_rational(x) for x in self.lengths]
        extra = "" if self.has_scan_numbering() else f", punctures={[list(p) for p in self.punctures()]}"
        return f"DecoratedTriangulation({self.cycle_string()!r}, {lengths}{extra})"


def _rotate_to_min(face: Face) -> Face:
    i = face.index(min(face))
    return face[i:] + face[:i]  # type: ignore[return-value]


# -- validation -------------------------------------------------------------------------


def _check_faces(faces: list[tuple]) -> int:
    if not faces:
        raise TriangulationError("the triangulation is empty: it has no faces")
    seen: dict[int, list[int]] = {}
    for index, face in enumerate(faces):
        if len(face) != 3:
            raise TriangulationError(
                f"face {index} ({', '.join(map(_label_or_repr, face))}) has {len(face)} sides; every face must be a triangle"
            )
        for h in face:
            if isinstance(h, bool) or not isinstance(h, int):
                raise TriangulationError(f"face {index}: {h!r} is not a half-edge (an integer e or ~e)")
            seen.setdefault(h, []).append(index)
    for h, where in seen.items():
        if len(where) < 2:
            continue
        label, e = half_edge_label(h), edge_of(h)
        places = " and ".join(f"face {i}" for i in where) if len(set(where)) == len(where) else f"face {where[0]}"
        if ~h in seen:
            raise TriangulationError(
                f"half-edge {label} is repeated: it appears {len(where)} times ({places}), "
                f"but each half-edge label must be used exactly once"
            )
        raise TriangulationError(
            f"the gluing is not orientable: edge {e} glues two sides in the same direction "
            f"(half-edge {label} appears {len(where)} times, in {places}, and {half_edge_label(~h)} nowhere); "
            f"each edge must be used once as {e} and once as ~{e}"
        )
    for h in seen:
        if ~h not in seen:
            raise TriangulationError(f"half-edge {half_edge_label(h)} has no twin: {half_edge_label(~h)} appears in no face")
    num_edges = len(seen) // 2
    for e in range(num_edges):
        if e not in seen:
            biggest = max(edge_of(h) for h in seen)
            raise TriangulationError(
                f"edge labels must be 0..{num_edges - 1}, but edge {e} is missing and edge {biggest} is used"
            )
    return num_edges


def _label_or_repr(h: Any) -> str:
    return half_edge_label(h) if isinstance(h, int) and not isinstance(h, bool) else repr(h)


def _check_connected(t: DecoratedTriangulation) -> None:
    reached = {0}
    stack = [0]
    while stack:
        f = stack.pop()
        for h in t.faces[f]:
            g = t._face[~h]
            if g not in reached:
                reached.add(g)
                stack.append(g)
    if len(reached) != len(t.faces):
        missing = min(set(range(len(t.faces))) - reached)
        raise TriangulationError(
            f"the gluing is disconnected: face {missing} {t.faces[missing]} cannot be reached from face 0"
        )


def _read_lengths(lengths: Sequence[Any] | Mapping[int, Any], num_edges: int, backend: Backend) -> tuple:
    if isinstance(lengths, Mapping):
        missing = [e for e in range(num_edges) if e not in lengths]
        if missing:
            raise LengthError(f"edge {missing[0]} has no length")
        values = [lengths[e] for e in range(num_edges)]
    else:
        values = list(lengths)
        if len(values) < num_edges:
            raise LengthError(f"{num_edges} edges need {num_edges} lengths, got {len(values)}: edge {len(values)} has no length")
        if len(values) > num_edges:
            raise LengthError(f"{num_edges} edges need {num_edges} lengths, got {len(values)}")
    result = []
    for e, value in enumerate(values):
        if value is None:
            raise LengthError(f"edge {e} has no length")
        try:
            x = backend.parse(value, f"length of edge {e}")
        except LengthError:
            raise
        except ValueError as error:
            raise LengthError(str(error)) from None
        if x <= 0:
            raise LengthError(f"length of edge {e} is {format_rational(x)}; Penner lengths must be positive")
        result.append(x)
    return tuple(result)


def _scan_numbering(t: DecoratedTriangulation) -> list[int]:
    """The scanning rule of mathematics.md: number tails in the order half-edges are written."""
    tails = [-1] * (2 * t.num_edges)
    count = 0
    for face in t.faces:
        for h in face:
            if tails[h] >= 0:
                continue
            # walk the orbit of h -> next(twin(h)): all half-edges with the same tail
            g = h
            while tails[g] < 0:
                tails[g] = count
                g = t._next[~g]
            count += 1
    return tails


def _tails_from_ends(punctures: Sequence[Sequence[int]], num_edges: int) -> tuple[int, ...]:
    tails = [0] * (2 * num_edges)
    for e, (start, end) in enumerate(punctures):
        tails[e], tails[~e] = int(start), int(end)
    return tuple(tails)


def _read_punctures(t: DecoratedTriangulation, punctures: Sequence[Sequence[int]] | None) -> tuple[int, ...]:
    scanned = _scan_numbering(t)
    if punctures is None:
        return tuple(scanned)
    shape = f"the puncture numbering must give, for each of the {t.num_edges} edges e, [tail of e, tail of ~e]"
    if isinstance(punctures, (str, bytes)) or not isinstance(punctures, Sequence):
        raise TriangulationError(f"{shape}, not {punctures!r}")
    if len(punctures) != t.num_edges:
        raise TriangulationError(f"{shape}; got {len(punctures)} entries")
    for e, pair in enumerate(punctures):
        if isinstance(pair, (str, bytes)) or not isinstance(pair, Sequence) or len(pair) != 2:
            raise TriangulationError(f"{shape}; the entry of edge {e} is {pair!r}")
        for x in pair:
            if isinstance(x, bool) or not isinstance(x, int):
                raise TriangulationError(f"puncture numbering of edge {e}: {x!r} is not an integer")
    tails = _tails_from_ends(punctures, t.num_edges)
    count = max(scanned) + 1
    relation: dict[int, int] = {}  # scanned puncture -> the number given to it
    witness: dict[int, int] = {}  # scanned puncture -> the first half-edge starting there
    for h in t.half_edges:
        v = scanned[h]
        witness.setdefault(v, h)
        if relation.setdefault(v, tails[h]) != tails[h]:
            raise TriangulationError(
                f"puncture numbering is inconsistent: half-edges {half_edge_label(witness[v])} and {half_edge_label(h)} "
                f"start at the same puncture but are numbered {relation[v]} and {tails[h]}"
            )
    if sorted(relation.values()) != list(range(count)):
        raise TriangulationError(
            f"puncture numbering must use each of 0..{count - 1} for exactly one of the {count} punctures, got {sorted(set(tails))}"
        )
    return tails

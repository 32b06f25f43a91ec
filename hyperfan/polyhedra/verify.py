"""The fan verifier: exactly, do the cones meet in common faces and cover the claimed support?

``verify(fan, support)`` returns a :class:`Report` listing every violation it finds, each
named (:data:`KINDS`) with the cones involved and an integer witness point: a point of a bad
intersection, or a point of a gap.  ``support`` is ``"complete"`` (R^n), ``"orthant"``, a
:class:`~.cone.Cone`, or ``None`` / ``"none"`` (only the fan axioms).

>>> from hyperfan.polyhedra.fan import Fan
>>> rays = [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1)]
>>> verify(Fan(rays, [[0, 1], [1, 2], [2, 3], [3, 0]]), "complete").is_valid
True
>>> report = verify(Fan(rays, [[0, 1], [1, 2], [2, 3]]), "complete")
>>> [(v.kind, v.cones, v.point) for v in report.violations]
[('gap', (0,), (1, -1)), ('gap', (2,), (1, -1))]
>>> report = verify(Fan(rays, [[0, 1], [1, 2], [2, 3], [3, 0], [4, 2]]), "none")
>>> sorted({v.kind for v in report.violations})
['overlapping cones']

The method for pure fans: facet matching
========================================

Let S be a convex cone of dimension d (the support), and C_1, ..., C_m cones of dimension d
in the span of S with the fan's lineality space, each the conical hull of its rays (plus the
lineality space).  The verifier computes the facets of every C_i from its rays (the compiled
double description, :meth:`Cone.from_rays`); facets recorded with the cones (in a fan file,
or by a traversal) are never used, only compared, and a difference is a violation of its
own (``wrong facets``).  It checks

(a) every C_i lies in S;
(b) for every facet F of a C_i (as a set: its rays) that does not lie in a facet hyperplane
    of S, as many C_j have F as a facet with their inner normal at F on one side as on the
    other (in a fan: one on each side); in a facet hyperplane of S, only one C_j has F;
(c) one point p in the interior of C_1 lies in no other C_j.

(b) is one dictionary of facets in which a cone on the other side of a facet cancels a cone
already there, and a matched facet is dropped: what is left at the end are the facets in
the boundary of S and the violations.  So the cones can come one at a time
(:func:`verify_stream`), holding only the facets not matched yet.  Cost: the facets of every
cone, one dictionary of facets, one point test per cone: linear in the number of cones (and
in the number of rays for the boundary test).

*Theorem.*  (a), (b), (c) hold iff the C_i are the maximal cones of a fan with support S.

*Proof.*  Only if: in a fan with support S the points just beyond the relative interior of
a facet F of C_i that is not in the boundary of S are covered, by a cone meeting C_i in a
common face that contains a relative interior point of F, hence in F; so F is a facet of it,
which lies on the other side, and there is only one such cone (two would share interior
points), and only one on the side of C_i for the same reason.  A facet in one cone only has
uncovered points just beyond it, so it lies in the boundary of S, i.e. in a proper face of
S, i.e. in a facet hyperplane of S, and two cones with it would share interior points.
(c) holds as interiors are disjoint.

If: (1) *Every generic point of S is covered exactly once.*  For x generic (in the interior
of S, in no face of dimension d-2 of any C_i and in no intersection of two different facet
hyperplanes) let c(x) be the number of C_i containing x.  Along a generic segment c changes
only where the segment crosses a facet hyperplane, at a point z of the relative interior of
some facets F, all in one hyperplane.  Each such F is interior (z is in the interior of S),
so by (b) as many cones have it on one side as on the other: leaving one side and entering
the other, c does not change.  So c is constant on the generic points (they are connected,
S being convex) and c = 1 near p by (c).  Hence the interiors are pairwise disjoint and, the
cones being closed, they cover S; with (a) the union is S.  In particular no cone is listed
twice, and the cones having a facet F are one on each side (F interior) or one (F in the
boundary of S): cones on the same side of F would share the points just beyond it.

(2) *All cones have the same lineality space.*  A generic path from the interior of C_i to
that of C_j crosses facets F from one cone to the cone across F, which shares F; a cone and
its facet have the same lineality space.

(3) *Intersections are common faces.*  For x in C_i ∩ C_j let G_i(x) be the smallest face of
C_i containing x.  If G_i(x) = G_j(x) for all such x, then C_i ∩ C_j is a common face (take x
in its relative interior: every point of the intersection lies on a segment through x inside
it, hence in G_i(x)).  The tangent cones at x of the cones containing x satisfy (a)-(c) for
the support T_x S (facets through x match as before; the generic covering is local), so by
(2) they have the same lineality space: span G_i(x) = span G_j(x) =: W.  If G_i(x) ≠ G_j(x),
these two cones of dimension dim W in W, both with x in their relative interior, differ, so
some y lies in the relative interior of one and the relative boundary of the other; there
the smallest faces have different spans, contradicting (2) at y.  So the C_i form a fan.  QED

Non-pure input, cones of different spans and non-convex supports (with ``support=None``)
fall back to checking pairs, pruned by a separating facet hyperplane (which reduces most
pairs to a comparison of two faces); that costs about m^2/2 cheap tests.  With a support of
dimension d, a valid fan is pure, so lower-dimensional cones are reported (as not maximal or
as meeting a d-dimensional cone improperly).

The verdict is always exact.  The witnesses: every violation found is reported, except that
only the first 100 facets without a neighbour are diagnosed (a scan of all cones each: is
it a gap, an overlap or an improper intersection?); the others are counted in one
``more unmatched facets`` entry.  A fan checked against the wrong support has one such
facet per boundary facet.

Two entry points, one method: :func:`verify` holds the fan (and diagnoses every violation
with the cones at hand); :func:`verify_stream` takes the cones one at a time and holds only
the rays and the facets not matched yet, and says "valid" or hands over to :func:`verify`
(``hyperfan.io.verify_file`` does both).  They share the facets from the rays
(:func:`exact_facets`), the comparison with the recorded ones (:func:`facet_difference`),
the support's tests (:class:`_Support`) and the facet dictionary (:class:`_Facets`).  Written
by hand rather than delegated to polymake's ``check_fan`` (a peer the tests compare with):
the core does not depend on polymake, and a report names each violation with a witness.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable, Optional, Sequence

from ..errors import InputError
from ..numbers import dot
from ..numbers.linalg import IntegerMatrix
from ..progress import ProgressCallback, no_progress
from .cone import Cone
from .fan import Fan

IntVector = tuple[int, ...]

__all__ = ["Violation", "Report", "verify", "verify_stream", "support_cone", "KINDS"]

DUPLICATE = "duplicated cone"
OVERLAP = "overlapping cones"
IMPROPER = "improper intersection"
NOT_MAXIMAL = "not maximal"
GAP = "gap"
OUTSIDE = "outside the support"
LINEALITY = "lineality"
UNMATCHED = "more unmatched facets"
FACETS = "wrong facets"
KINDS = (DUPLICATE, OVERLAP, IMPROPER, NOT_MAXIMAL, GAP, OUTSIDE, LINEALITY, UNMATCHED, FACETS)
DIAGNOSED = 100 # unmatched facets diagnosed in detail (each costs a scan of all cones)


@dataclass(frozen=True)
class Violation:
    """One failure: its kind, the cones involved (indices of maximal cones) and a witness."""

    kind: str
    cones: tuple[int, ...]
    point: Optional[IntVector]
    message: str

    def to_data(self) -> dict[str, Any]:
        return {"kind": self.kind, "cones": list(self.cones), "point": None if self.point is None else list(self.point), "message": self.message}


@dataclass(frozen=True)
class Report:
    """The verdict: valid iff there is no violation."""

    support: str
    method: str
    num_cones: int
    violations: tuple[Violation, ...] = field(default=())

    @property
    def is_valid(self) -> bool:
        return not self.violations

    @property
    def kinds(self) -> set[str]:
        return {v.kind for v in self.violations}

    def to_data(self) -> dict[str, Any]:
        return {
            "valid": self.is_valid,
            "support": self.support,
            "method": self.method,
            "maximal_cones": self.num_cones,
            "violations": [v.to_data() for v in self.violations],
        }

    def __str__(self) -> str:
        head = f"{self.num_cones} maximal cones, support {self.support}, checked by {self.method}: "
        if self.is_valid:
            return head + "a valid fan"
        lines = [head + f"{len(self.violations)} violation(s)"]
        lines += [f"  {v.kind}: {v.message}" for v in self.violations]
        return "\n".join(lines)


def support_cone(support: Any, ambient_dim: int) -> Optional[Cone]:
    """The cone a support specification means (``None`` for ``None``/``"none"``)."""
    if support is None or support == "none":
        return None
    if isinstance(support, Cone):
        if support.ambient_dim != ambient_dim:
            raise InputError(f"the support lives in R^{support.ambient_dim}, the fan in R^{ambient_dim}")
        return support
    if support == "complete":
        return Cone.from_inequalities([], ambient_dim=ambient_dim)
    if support == "orthant":
        return Cone.orthant(ambient_dim)
    raise InputError(f"unknown support {support!r}: use 'complete', 'orthant', 'none' or a Cone")


def _describe(support: Any, cone: Optional[Cone]) -> str:
    if cone is None:
        return "none (fan axioms only)"
    if isinstance(support, str):
        return support
    return f"the cone with rays {[list(r) for r in cone.rays]}" + (f" and lineality {[list(v) for v in cone.lineality]}" if cone.lineality else "")


def _scaled(point: Sequence[Any]) -> IntVector:
    from ..numbers import primitive_integer_vector

    return primitive_integer_vector(point) if any(point) else tuple(0 for _ in point)


class _Locator:
    """Which of the given cones contain a point: all their facet normals and equations stacked
    in one integer matrix, so that a query is one FLINT product."""

    def __init__(self, cones: Sequence[Cone], indices: Sequence[int]):
        self.rows: list[IntVector] = []
        self.spans: list[tuple[int, int, int, int]] = []  # (cone, first row, facets, equations)
        for k in indices:
            cone = cones[k]
            start = len(self.rows)
            self.rows.extend(cone.facets)
            self.rows.extend(cone.equations)
            self.spans.append((k, start, len(cone.facets), len(cone.equations)))
        self.matrix = IntegerMatrix(self.rows, cones[0].ambient_dim if cones else 0)

    def containing(self, point: Sequence[int]) -> list[int]:
        if not self.rows:
            return [k for k, *_ in self.spans]
        values = self.matrix.times(point)
        found = []
        for k, start, facets, equations in self.spans:
            if all(v >= 0 for v in values[start : start + facets]) and not any(values[start + facets : start + facets + equations]):
                found.append(k)
        return found


# -- the pieces both verifiers share: facets from the rays, the support, the facet dictionary --

Keyed = list[tuple[IntVector, tuple[int, ...]]]  # a cone's facets: (inner normal, sorted global ray indices)


def exact_facets(rays: Sequence[IntVector], lineality: Sequence[IntVector], ambient_dim: int, ids: Sequence[int]) -> tuple[Cone, Keyed]:
    """The cone of ``rays`` (and ``lineality``) and its facets, computed from the rays alone
    (:meth:`Cone.from_rays`: the compiled double description for pointed full-dimensional
    cones, cdd otherwise), each as ``(inner normal, key)`` with the key the sorted global indices
    of its rays (``ids[i]`` that of ``rays[i]``).  Nothing a file or a traversal recorded is used."""
    cone = Cone.from_rays(rays, lineality, ambient_dim=ambient_dim)
    index = dict(zip(rays, ids))
    local = [index.get(r, -1) for r in cone.rays]
    ordered = all(a < b for a, b in zip(local, local[1:]))  # then every key comes out sorted
    keyed = []
    for normal, mask in zip(cone.facets, cone.facet_masks):
        key = [g for i, g in enumerate(local) if mask >> i & 1]
        keyed.append((normal, tuple(key if ordered else sorted(key))))
    return cone, keyed


def facet_difference(facets: Keyed, recorded: Sequence[tuple[IntVector, Sequence[int]]], cone: Cone, ids: Sequence[int]) -> Optional[tuple[str, Optional[IntVector]]]:
    """``None`` if the ``recorded`` facets (normal, global ray indices) are exactly ``facets``
    (:func:`exact_facets` of ``cone``); else what differs, and a witness: a ray of the cone on
    the wrong side of a recorded normal, or a point inside a facet that is not recorded
    (``ids``: the global indices of ``cone.rays``; empty, no such point)."""
    claimed = [(tuple(normal), tuple(sorted(key))) for normal, key in recorded]
    if len(claimed) == len(facets) and set(claimed) == set(facets):
        return None
    wrong = [f for f in dict.fromkeys(claimed) if f not in set(facets)]
    missing = [f for f in facets if f not in set(claimed)]
    parts, point = [], None
    for normal, key in wrong:
        negative = next((r for r in cone.rays if dot(normal, r) < 0), None) if len(normal) == cone.ambient_dim else None
        if negative is not None:
            parts.append(f"the recorded normal {list(normal)} (rays {list(key)}) is negative at the ray {list(negative)}")
            point = point or negative
        else:
            parts.append(f"the recorded normal {list(normal)} with rays {list(key)} is not a facet of it")
    position = {g: i for i, g in enumerate(ids)}
    for normal, key in missing:
        parts.append(f"its facet with normal {list(normal)} on the rays {list(key)} is not recorded")
        if point is None and all(g in position for g in key):
            point = tuple(map(sum, zip(*(cone.rays[position[g]] for g in key)))) if key else None
    if not parts:
        parts.append("a facet is recorded twice")
    return "; ".join(parts), point


class _Support:
    """Tests of the support S on rays, each ray once: whether it lies in S, and the bit mask of
    the facets of S vanishing on it (a facet of a cone lies in a facet hyperplane of S iff the
    masks of its rays meet)."""

    def __init__(self, cone: Cone):
        self.cone = cone
        self.everything = (1 << len(cone.facets)) - 1
        self.known: dict[IntVector, tuple[bool, int]] = {}

    def _test(self, r: IntVector) -> tuple[bool, int]:
        found = self.known.get(r)
        if found is None:
            mask = sum(1 << i for i, s in enumerate(self.cone.facets) if not dot(s, r))
            found = self.known[r] = (self.cone.contains(r), mask)
        return found

    def contains(self, r: IntVector) -> bool:
        return self._test(r)[0]

    def in_boundary(self, rays: Iterable[IntVector]) -> bool:
        mask = self.everything
        for r in rays:
            mask &= self._test(r)[1]
        return bool(mask)


class _Facets:
    """The facet dictionary of condition (b), one for both verifiers.  For each facet, by its
    key (the sorted global indices of its rays), the cones having it that are not matched yet,
    all on one side: a cone on the other side cancels one of them.  A cone is stored as the
    integer ``2 k + (side < 0)``, one per facet, a list only when several are left; matched
    facets are dropped, so a stream holds only the facets still open."""

    def __init__(self) -> None:
        self.open: dict[tuple[int, ...], Any] = {}

    def add(self, key: tuple[int, ...], cone: int, normal: IntVector) -> None:
        code = 2 * cone + (next(x for x in normal if x) < 0 if any(normal) else 0)
        entry = self.open.get(key)
        if entry is None:
            self.open[key] = code
        elif type(entry) is int:
            if (entry ^ code) & 1:
                del self.open[key]
            else:
                self.open[key] = [entry, code]
        elif (entry[0] ^ code) & 1:
            entry.pop()
            if len(entry) == 1:
                self.open[key] = entry[0]
        else:
            entry.append(code)

    def left(self) -> Iterable[tuple[tuple[int, ...], list[int]]]:
        """The facets not matched: their keys and cones (all on one side)."""
        for key, entry in self.open.items():
            yield key, [entry >> 1] if type(entry) is int else [c >> 1 for c in entry]


def _certified(fan: Fan) -> tuple[tuple[Cone, ...], dict[int, Keyed], tuple[Violation, ...]]:
    """Every maximal cone of ``fan`` as the cone of its rays, with the facets computed from them
    (:func:`exact_facets`), and a ``wrong facets`` violation for each cone whose recorded facets
    differ: its :class:`FanFacet`s when the fan has them (what a fan file says; the readers
    make the cone from the same normals), else the cone's own.  Computed once per fan object (``polytopality`` verifies more than once)."""
    known = fan.__dict__.get("_certified")
    if known is not None:
        return known
    index = fan._ray_index
    cones, facets, wrong = [], {}, []
    records = fan.fan_cones if "fan_cones" in fan.__dict__ else None
    for k, claimed in enumerate(fan.maximal_cones):
        ids = [index.get(r, -1) for r in claimed.rays]
        exact, keyed = exact_facets(claimed.rays, claimed.lineality, fan.ambient_dim, ids)
        if records is not None:  # what a fan file records, literally (the cone's candidates are its normals)
            recorded = [(f.normal, f.rays) for f in records[k].facets]
        else:
            recorded = [(normal, [ids[i] for i in incident]) for normal, incident in zip(claimed.facets, claimed.facet_incidences)]
        problem = facet_difference(keyed, recorded, exact, [index.get(r, -1) for r in exact.rays])
        if problem is not None:
            message = f"cone {k} {sorted(fan.cone_rays[k])}: the facets recorded are not those of the cone of its rays: {problem[0]}"
            wrong.append(Violation(FACETS, (k,), problem[1], message))
        cones.append(exact)
        facets[k] = keyed
    known = fan.__dict__["_certified"] = (tuple(cones), facets, tuple(wrong))
    return known


class _Checker:
    def __init__(self, fan: Fan, cones: Optional[list[Cone]] = None, facets: Optional[dict[int, Keyed]] = None):
        """``cones``, ``facets``: those of :func:`_certified` (computed when not given)."""
        self.fan = fan
        if cones is None or facets is None:
            exact, facets, _ = _certified(fan)
            cones = list(exact)
        self.cones = cones
        self.facets = facets  # per cone, from its rays
        self.found: list[Violation] = []
        self._seen: set[tuple[str, tuple[int, ...]]] = set()
        self.locator: Optional[_Locator] = None

    def add(self, kind: str, cones: Iterable[int], point: Optional[Sequence[int]], message: str) -> None:
        cones = tuple(cones)
        if (kind, tuple(sorted(cones))) in self._seen:
            return
        self._seen.add((kind, tuple(sorted(cones))))
        self.found.append(Violation(kind, cones, None if point is None else tuple(point), message))

    def rays_text(self, k: int) -> str:
        return str(sorted(self.fan.cone_rays[k]))

    # -- a pair of cones ------------------------------------------------------------------

    def pair(self, i: int, j: int) -> bool:
        """Report what is wrong with cones i and j meeting; True if something was."""
        a, b = self.cones[i], self.cones[j]
        meet = a.intersection(b)
        point = meet.relative_interior_point()
        face_a, face_b = meet.is_face_of(a), meet.is_face_of(b)
        if face_a and face_b:
            return False
        where = f"at {list(point)}"
        if meet.dim == a.dim == b.dim and a.equations == b.equations:
            self.add(OVERLAP, (i, j), point, f"cones {i} {self.rays_text(i)} and {j} {self.rays_text(j)} share interior points, e.g. {list(point)}")
        elif meet == a or meet == b:
            small, big = (i, j) if meet == a else (j, i)
            self.add(IMPROPER, (small, big), point, f"cone {small} {self.rays_text(small)} lies in cone {big} {self.rays_text(big)} but is not a face of it ({where})")
        else:
            which = "either" if not (face_a or face_b) else (f"cone {i}" if not face_a else f"cone {j}")
            self.add(
                IMPROPER, (i, j), point,
                f"cones {i} {self.rays_text(i)} and {j} {self.rays_text(j)} meet in a {meet.dim}-dimensional cone "
                f"through {list(point)} that is not a face of {which}",
            )
        return True

    def quick_common_face(self, i: int, j: int) -> bool:
        """True when a separating facet (or equation) hyperplane shows that i and j meet in a
        common face without computing the intersection."""
        a, b = self.cones[i], self.cones[j]
        for first, second, fi, fj in ((a, b, i, j), (b, a, j, i)):
            separators = [*first.facets, *first.equations, *(tuple(-x for x in e) for e in first.equations)]
            for normal in separators:
                values = [dot(normal, r) for r in second.rays]
                if any(v > 0 for v in values):
                    continue
                face_second = frozenset(k for k, v in enumerate(values) if v == 0)
                tight_first = frozenset(k for k, r in enumerate(first.rays) if dot(normal, r) == 0)
                g_second = {second.rays[k] for k in face_second}
                g_first = {first.rays[k] for k in tight_first}
                if g_second <= g_first or g_first <= g_second:
                    small = g_second if g_second <= g_first else g_first
                    # the intersection is the smaller of the two faces; is it a face of both?
                    probe = tuple(sum(col) for col in zip(*small)) if small else (0,) * a.ambient_dim
                    ok = True
                    for cone in (first, second):
                        carrier = {cone.rays[k] for k in cone.face_containing(probe)}
                        ok &= carrier == small
                    return ok
                return False
        return False

    # -- facet matching -------------------------------------------------------------------

    def facet_matching(self, top: list[int], support: Cone, others: list[int]) -> None:
        facets = _Facets()
        for k in top:
            for normal, key in self.facets[k]:
                facets.add(key, k, normal)
        boundary = _Support(support)
        undiagnosed: list[tuple[int, tuple[int, ...]]] = []
        diagnosed = 0
        for key, entries in facets.left():
            rays = [self.fan.rays[i] for i in key]
            if len(entries) == 1:
                if boundary.in_boundary(rays):
                    continue
                k = entries[0]
                if diagnosed < DIAGNOSED:
                    diagnosed += 1
                    normal = next(a for a, f in self.facets[k] if f == key)
                    self.unmatched(k, normal, key, rays, support, top)
                else:
                    undiagnosed.append((k, key))
                continue
            for other in entries[1:]:
                self.pair(entries[0], other)
        if undiagnosed:
            k, key = undiagnosed[0]
            z = tuple(sum(col) for col in zip(*(self.fan.rays[i] for i in key))) if key else None
            self.add(
                UNMATCHED, sorted({c for c, _ in undiagnosed}), z,
                f"{len(undiagnosed)} more facets lie in one maximal cone only and not in the support's boundary "
                f"(after {DIAGNOSED} diagnosed above), e.g. the facet {sorted(key)} of cone {k}, through {list(z or ())}",
            )

    def unmatched(self, k: int, normal: IntVector, key: tuple[int, ...], rays: list[IntVector], support: Cone, top: list[int]) -> None:
        z = tuple(sum(col) for col in zip(*rays)) if rays else (0,) * self.fan.ambient_dim
        locator = self.locate(top)
        for j in locator.containing(z):
            if j != k and self.pair(k, j):
                return
        scale = 1
        for _ in range(400):
            q = tuple(scale * x - y for x, y in zip(z, normal))
            if support.contains(q) and not locator.containing(q):
                self.add(
                    GAP, (k,), q,
                    f"beyond the facet {sorted(key)} of cone {k} {self.rays_text(k)} no cone covers {list(q)}",
                )
                return
            scale *= 2
        self.add(IMPROPER, (k,), z, f"the facet {sorted(key)} of cone {k} is in no other cone, but the points beyond it are covered")

    def locate(self, top: list[int]) -> _Locator:
        if self.locator is None:
            self.locator = _Locator(self.cones, top)
        return self.locator

    def generic_point(self, top: list[int]) -> None:
        first = top[0]
        p = self.cones[first].relative_interior_point()
        for j in self.locate(top).containing(p):
            if j != first:
                self.pair(first, j)

    def lower(self, low: list[int], top: list[int]) -> None:
        for k in low:
            cone = self.cones[k]
            p = cone.relative_interior_point()
            for j in self.locate(top).containing(p)[:1]:
                if cone.is_face_of(self.cones[j]):
                    self.add(NOT_MAXIMAL, (k, j), p, f"cone {k} {self.rays_text(k)} is a face of cone {j} {self.rays_text(j)}")
                else:
                    self.pair(k, j)

    def pairwise(self, active: list[int]) -> None:
        for x, i in enumerate(active):
            for j in active[x + 1 :]:
                if not self.quick_common_face(i, j):
                    self.pair(i, j)


VERIFY_STEPS = 4  # the checks of verify(), for its progress reports


def verify(fan: Fan, support: Any = None, progress: ProgressCallback | None = None) -> Report:
    """Check exactly that ``fan`` is a fan and, unless ``support`` is ``None``, that its support
    is ``support`` (see the module docstring for the method and its proof).
    ``progress(steps done, VERIFY_STEPS)`` is called as the checks go on."""
    step = progress or no_progress
    target = support_cone(support, fan.ambient_dim)
    check = _Checker(fan)
    cones = check.cones
    for v in _certified(fan)[2]:
        check.add(v.kind, v.cones, v.point, v.message)
    active: list[int] = []
    keys: dict[tuple, int] = {}
    inside = _Support(target) if target is not None else None  # the cones share their rays: each is tested once

    for k, cone in enumerate(cones):
        if cone.lineality != fan.lineality:
            extra = next(v for v in cone.lineality if not Cone.from_rays([], fan.lineality, ambient_dim=fan.ambient_dim).contains(v))
            check.add(LINEALITY, (k,), extra, f"cone {k} {check.rays_text(k)} contains the line through {list(extra)}, which is not in the fan's lineality space")
            continue
        if cone.key in keys:
            check.add(DUPLICATE, (keys[cone.key], k), cone.relative_interior_point(), f"cones {keys[cone.key]} and {k} are the same cone {check.rays_text(k)}")
            continue
        keys[cone.key] = k
        if inside is not None:
            outside = next((r for r in [*cone.rays, *cone.lineality, *(tuple(-x for x in v) for v in cone.lineality)] if not inside.contains(r)), None)
            if outside is not None:
                check.add(OUTSIDE, (k,), outside, f"cone {k} {check.rays_text(k)} contains {list(outside)}, which is not in the support")
                continue
        active.append(k)
    step(1, VERIFY_STEPS)
    method = "facet matching"
    if target is not None:
        top = [k for k in active if cones[k].dim == target.dim]
        low = [k for k in active if cones[k].dim < target.dim]
        if not top:
            point = _uncovered_point(target, [cones[k] for k in active])
            check.add(GAP, (), point, f"no cone has the support's dimension {target.dim}; {list(point)} is not covered")
        else:
            check.facet_matching(top, target, low)
            step(2, VERIFY_STEPS)
            check.generic_point(top)
            step(3, VERIFY_STEPS)
            check.lower(low, top)
    elif active:
        method = _verify_without_support(check, active)
    step(VERIFY_STEPS, VERIFY_STEPS)
    return Report(_describe(support, target), method, len(cones), tuple(check.found))


def _verify_without_support(check: _Checker, active: list[int]) -> str:
    cones = check.cones
    dim = max(cones[k].dim for k in active)
    span = cones[active[0]].equations
    if all(cones[k].dim == dim and cones[k].equations == span for k in active):
        rays = list(dict.fromkeys(r for k in active for r in cones[k].rays))  # each once: cdd's time grows with the copies
        hull = Cone.from_rays(rays, check.fan.lineality, ambient_dim=check.fan.ambient_dim)
        trial = _Checker(check.fan, check.cones, check.facets)
        trial.facet_matching(active, hull, [])
        trial.generic_point(active)
        if not trial.found:
            return "facet matching (support: the convex hull of the rays)"
        if any(v.kind != GAP for v in trial.found):
            for v in trial.found:
                if v.kind != GAP:
                    check.add(v.kind, v.cones, v.point, v.message)
            return "facet matching (support: the convex hull of the rays)"
    check.pairwise(active)
    return "pairwise comparison"


def _uncovered_point(support: Cone, cones: Sequence[Cone]) -> IntVector:
    """A point of the relative interior of ``support`` in none of the lower-dimensional cones:
    on the curve q + t b_1 + ... + t^d b_d each proper subspace has at most d points."""
    q = support.relative_interior_point()
    basis = [*support.rays, *support.lineality]
    for denominator in range(2, 2 + 64 * (1 + len(cones)) * (1 + len(basis))):
        power = len(basis)
        point = [x * denominator**power for x in q]
        for i, b in enumerate(basis, start=1):
            point = [x + y * denominator ** (power - i) for x, y in zip(point, b)]
        point = tuple(point)
        if support.relative_interior_contains(point) and not any(c.contains(point) for c in cones):
            return _scaled(point)
    return q


def verify_stream(
    cones: Iterable[tuple[Sequence[int], Optional[Sequence[tuple[IntVector, Sequence[int]]]]]],
    rays: Sequence[IntVector],
    ambient_dim: int,
    support: Any,
    lineality: Sequence[IntVector] = (),
    progress: ProgressCallback | None = None,
    total: int = 0,
) -> Optional[Report]:
    """The verifier of the module docstring on a fan given one maximal cone at a time, in
    memory proportional to its facets rather than to its cones: the report of a valid fan, or
    ``None`` when the fan needs :func:`verify` on the whole of it to say what is wrong (or is
    not of the kind checked here: the support ``None`` or not full-dimensional, a cone not of
    full dimension, not pointed modulo ``lineality``, given with a ray that is not extreme or
    by rays not primitive and orthogonal to ``lineality``).

    ``cones`` yields per maximal cone the global indices of its rays into ``rays`` (which may
    grow while the cones are read) and the facets the file recorded, ``(inner normal, global
    ray indices)`` (``None``: nothing recorded).  Each cone's facets are computed from its
    rays (:func:`exact_facets`) and the recorded ones must be exactly those; (a) every ray is
    tested in the support once; (b) the facets go into the one facet dictionary
    (:class:`_Facets`), matched ones dropped; (c) the point of the first cone is tested in
    every other as it passes.  A cone listed twice fails (b) or (c) (the theorem's step (1)),
    so no set of the cones is kept: held at once are the rays, the facets not matched yet (in
    a valid fan those in the support's boundary, which stay to the end, and a frontier), and
    one cone.
    ``progress(cones done, total or cones done)`` as they are read."""
    target = support_cone(support, ambient_dim)
    if target is None or target.dim != ambient_dim:
        return None
    lineality = Cone.from_rays([], lineality, ambient_dim=ambient_dim).lineality
    inside = _Support(target)
    if not all(inside.contains(v) and inside.contains(tuple(-x for x in v)) for v in lineality):
        return None
    facets = _Facets()
    point: Optional[IntVector] = None
    count = 0
    for count, (ids, recorded) in enumerate(cones, start=1):
        if progress is not None and count % 256 == 0:
            progress(count, max(total, count))
        k = count - 1
        ids = list(dict.fromkeys(ids))
        vectors = [rays[i] for i in ids]
        cone, keyed = exact_facets(vectors, lineality, ambient_dim, ids)
        if cone.dim != ambient_dim or cone.lineality != lineality or len(cone.rays) != len(ids) or set(cone.rays) != set(vectors):
            return None
        if not all(inside.contains(r) for r in vectors):
            return None
        if recorded is not None and facet_difference(keyed, recorded, cone, ()) is not None:
            return None
        for normal, facet in keyed:
            facets.add(facet, k, normal)
        if point is None:
            point = cone.relative_interior_point()
        elif all(dot(a, point) >= 0 for a in cone.facets):
            return None
    if not count:
        return None
    for key, entries in facets.left():
        if len(entries) != 1 or not inside.in_boundary(rays[i] for i in key):
            return None
    if progress is not None:
        progress(count, count)
    return Report(_describe(support, target), "facet matching", count)

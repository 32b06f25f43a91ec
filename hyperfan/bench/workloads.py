"""The workloads of the backend benchmarks: what each measures and how it should grow.

A :class:`Workload` has an untimed ``prepare(backend)`` that builds fresh input in that
backend's numbers (so no cached angle sum or form survives from an earlier run) and a timed
``run(state)``.  ``fingerprint(result)`` is the exact answer, compared across backends: a
benchmark that gave different answers with different backends would be a bug, and the
runner stops on it.

The workloads (``default_workloads``):

``fan``
    :func:`~hyperfan.secondary.traversal.secondary_fan` of an example surface.  Grows about
    linearly in the number of maximal cones times the cost of one cone (edges, punctures).
``ptolemy``
    A flip sequence whose numbers grow: on the once-punctured torus ``(0,1,2)(~0,~1,~2)``
    with lengths ``2/3, 5/7, 3/2``, flip edges ``0, 1, 0, 1, ...`` (a pseudo-Anosov mapping
    class: lengths grow exponentially, so their *bit size* grows linearly, about 22 bits per
    flip).  A flip costs a few multiplications and one division of numbers of that size,
    so the time of ``n`` flips grows like ``n * M(22 n)`` (``M`` the cost of multiplying and
    reducing numbers of that many bits: quasi-linear in FLINT/GMP, ``b^1.58`` multiplication
    and quadratic gcd for Python's ``int`` under ``Fraction``).
``edge inequalities``
    Edge forms (pseudo-angles, normalised corners, the Delaunay inequalities) of every
    triangulation of a fan, each evaluated exactly at eight weights.  Linear in
    triangulations x edges x punctures; numbers stay small.
``flip algorithm``
    :func:`~hyperfan.surface.delaunay.flip_to_delaunay` from the input triangulation to
    the Delaunay triangulation at the interior point of each maximal cone of the fan.
    Linear in the total number of flips (each updates five edge forms).
``cone conversions``
    The H-to-V conversion of every cone of a fan: the forms (backend numbers) to primitive
    integer vectors, then the extreme rays through pycddlib (``Cone.from_inequalities``),
    and, as a second row, through hyperfan's own integer double description
    (``Cone.in_orthant``, what the traversal uses).  Linear in the number of cones; the
    backend only enters in the conversion to integers, so ratios should be near 1.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

from ..numbers import Backend, format_rational, primitive_integer_vector, to_fraction
from ..polyhedra.cone import Cone
from ..secondary.traversal import SurfaceFan, secondary_fan
from ..secondary.triangulation_cone import TriangulationWithCone
from ..surface.delaunay import edge_forms, flip_to_delaunay, sign_at
from ..surface.formats import read_surface
from ..surface.triangulation import DecoratedTriangulation

__all__ = [
    "Workload",
    "bit_size",
    "once_punctured_torus",
    "ptolemy_sequence",
    "flip_bit_series",
    "fan_fingerprint",
    "default_workloads",
]

PTOLEMY_LENGTHS = ("2/3", "5/7", "3/2")
PTOLEMY_WORD = (0, 1)


@dataclass
class Workload:
    """One benchmark: ``run(prepare(backend))`` is timed; ``measures`` says what and how it grows."""

    name: str
    kind: str
    measures: str
    prepare: Callable[[Backend], Any]
    run: Callable[[Any], Any]
    fingerprint: Callable[[Any], Any]
    describe: Callable[[Any], dict[str, Any]] = field(default=lambda result: {})
    surface: str | None = None


def bit_size(t: DecoratedTriangulation) -> int:
    """The largest ``bits(numerator) + bits(denominator)`` among the lengths of ``t``."""
    best = 0
    for x in t.lengths:
        frac = to_fraction(x)
        best = max(best, frac.numerator.bit_length() + frac.denominator.bit_length())
    return best


def once_punctured_torus(lengths: Sequence[Any] = PTOLEMY_LENGTHS, backend: str | Backend | None = None) -> DecoratedTriangulation:
    """The once-punctured torus ``(0,1,2)(~0,~1,~2)``, by default with lengths 2/3, 5/7, 3/2."""
    return DecoratedTriangulation.from_string("(0,1,2)(~0,~1,~2)", list(lengths), backend=backend)


def ptolemy_sequence(t: DecoratedTriangulation, flips: int, word: Sequence[int] = PTOLEMY_WORD) -> DecoratedTriangulation:
    """``t`` after ``flips`` flips of the edges ``word[0], word[1], ...`` (cyclically)."""
    for i in range(flips):
        t = t.flip(word[i % len(word)])
    return t


def flip_bit_series(backend: str | Backend, flips: int, block: int, clock: Callable[[], float]) -> list[tuple[int, int, float]]:
    """``(flips done, bit size, seconds per flip in the last block)`` along the Ptolemy sequence."""
    t = once_punctured_torus(backend=backend)
    series = []
    done = 0
    while done < flips:
        steps = min(block, flips - done)
        started = clock()
        for i in range(done, done + steps):
            t = t.flip(PTOLEMY_WORD[i % len(PTOLEMY_WORD)])
        seconds = clock() - started
        done += steps
        series.append((done, bit_size(t), seconds / steps))
    return series


def fan_fingerprint(fan: SurfaceFan) -> tuple:
    """Everything exact about a fan: rays, cones, f-vector, every facet record and the
    triangulation of every cone (lengths as exact text)."""
    cones = tuple(
        (
            c.ray_indices,
            c.triangulation.key,
            c.removed_edges,
            tuple((tuple(sorted(f.rays)), f.normal, f.neighbour, f.weakly_delaunay, f.flip_sequence) for f in c.facets),
        )
        for c in fan.fan_cones
    )
    return (tuple(fan.rays), fan.f_vector, cones)


# -- the workloads ------------------------------------------------------------------------

_REFERENCE_FANS: dict[str, SurfaceFan] = {}


def reference_fan(path: str) -> SurfaceFan:
    """The fan of a surface file, computed once with the default backend (untimed setup)."""
    if path not in _REFERENCE_FANS:
        _REFERENCE_FANS[path] = secondary_fan(read_surface(path))
    return _REFERENCE_FANS[path]


def fan_workload(path: str) -> Workload:
    name = Path(path).stem
    surface = read_surface(path)
    return Workload(
        name=f"fan {name}",
        kind="fan",
        measures="secondary_fan of the surface; grows ~ maximal cones x cost of one cone",
        prepare=lambda backend: surface.with_backend(backend),
        run=secondary_fan,
        fingerprint=fan_fingerprint,
        describe=lambda fan: {"maximal_cones": len(fan.maximal_cones), "f_vector": list(fan.f_vector)},
        surface=path,
    )


def ptolemy_workload(flips: int) -> Workload:
    return Workload(
        name=f"Ptolemy {flips} flips",
        kind="ptolemy",
        measures="flips 0,1,0,1,... of the once-punctured torus, lengths 2/3, 5/7, 3/2; "
        "bits grow linearly (~22 per flip), time ~ flips x M(bits)",
        prepare=lambda backend: once_punctured_torus(backend=backend),
        run=lambda t: ptolemy_sequence(t, flips),
        fingerprint=lambda t: tuple(format_rational(x) for x in t.lengths),
        describe=lambda t: {"flips": flips, "bits": bit_size(t)},
    )


def edge_inequality_workload(path: str, weights: int = 8) -> Workload:
    fan = reference_fan(path)
    triangulations = [c.triangulation for c in fan.fan_cones]
    points = [c.relative_interior_point() for c in fan.maximal_cones[:weights]]

    def run(ts: list[DecoratedTriangulation]) -> tuple:
        return tuple(tuple(sign_at(form, w) for form in edge_forms(t) for w in points) for t in ts)

    return Workload(
        name=f"edge inequalities {Path(path).stem}",
        kind="edge inequalities",
        measures=f"edge forms of every triangulation of the fan, each evaluated at {len(points)} weights; "
        "linear in triangulations x edges x punctures",
        prepare=lambda backend: [t.with_backend(backend) for t in triangulations],
        run=run,
        fingerprint=lambda signs: signs,
        describe=lambda signs: {"triangulations": len(triangulations), "evaluations": sum(len(s) for s in signs)},
        surface=path,
    )


def flip_algorithm_workload(path: str) -> Workload:
    fan = reference_fan(path)
    surface = read_surface(path)
    points = [c.relative_interior_point() for c in fan.maximal_cones]

    def run(start: DecoratedTriangulation) -> tuple:
        return tuple(tuple(flip_to_delaunay(start, w)[1]) for w in points)

    return Workload(
        name=f"flip algorithm {Path(path).stem}",
        kind="flip algorithm",
        measures="flip_to_delaunay from the input triangulation to the interior point of every maximal cone; "
        "linear in the number of flips",
        prepare=lambda backend: surface.with_backend(backend),
        run=run,
        fingerprint=lambda flips: flips,
        describe=lambda flips: {"runs": len(flips), "flips": sum(len(f) for f in flips)},
        surface=path,
    )


def cone_conversion_workload(path: str, through: str) -> Workload:
    """``through="pycddlib"`` (``Cone.from_inequalities``) or ``"hyperfan"`` (``Cone.in_orthant``)."""
    fan = reference_fan(path)
    triangulations = [c.triangulation for c in fan.fan_cones]
    n = fan.ambient_dim
    orthant = [tuple(int(i == j) for j in range(n)) for i in range(n)]

    def prepare(backend: Backend) -> list[TriangulationWithCone]:
        return [TriangulationWithCone(t.with_backend(backend)) for t in triangulations]  # forms computed here

    def run(cones: list[TriangulationWithCone]) -> tuple:
        result = []
        for tc in cones:
            ints = [primitive_integer_vector(f) for f in tc.forms]
            if through == "pycddlib":
                cone = Cone.from_inequalities([f for f in ints if any(f)] + orthant, ambient_dim=n)
            else:
                cone = Cone.in_orthant(ints, n)
            result.append(cone.rays)
        return tuple(result)

    how = "pycddlib (Cone.from_inequalities)" if through == "pycddlib" else "hyperfan's double description (Cone.in_orthant)"
    return Workload(
        name=f"cones via {through} {Path(path).stem}",
        kind=f"cone conversions ({through})",
        measures=f"forms -> primitive integer vectors -> extreme rays through {how}, for every cone of the fan; "
        "linear in cones; the backend enters only in the conversion to integers",
        prepare=prepare,
        run=run,
        fingerprint=lambda rays: rays,
        describe=lambda rays: {"cones": len(rays)},
        surface=path,
    )


def default_workloads(surfaces: Sequence[str], ptolemy_flips: int, detail_surface: str | None = None) -> list[Workload]:
    """Fans of ``surfaces``, the Ptolemy sequence, and the inner workloads on ``detail_surface``
    (default: the surface with the most punctures)."""
    if detail_surface is None:
        detail_surface = max(surfaces, key=lambda p: (read_surface(p).num_punctures, list(surfaces).index(p)))
    workloads = [fan_workload(p) for p in surfaces]
    workloads.append(ptolemy_workload(ptolemy_flips))
    workloads.append(edge_inequality_workload(detail_surface))
    workloads.append(flip_algorithm_workload(detail_surface))
    workloads.append(cone_conversion_workload(detail_surface, "pycddlib"))
    workloads.append(cone_conversion_workload(detail_surface, "hyperfan"))
    return workloads


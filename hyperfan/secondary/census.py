"""A census of secondary fans over a family of decorated surfaces (``hyperfan census SPEC``).

The spec file, a JSON object, is documented with an example of each kind of entry in
``docs/census.md`` (whose examples are tests)::

    {
      "jobs": 2,
      "surfaces": [
        {"genus": 0, "punctures": [3, 4, 5], "decoration": "standard"},
        {"genus": 0, "punctures": 4, "decoration": "random", "seeds": [1, 2, 3]},
        {"file": "examples/torus3_polymake.json"}
      ]
    }

:func:`read_spec` reads it, :func:`surfaces_of` makes its surfaces (standard ones are
:func:`hyperfan.surface.library.standard_surface`, random ones
:func:`~hyperfan.surface.library.random_surface`), :func:`run_census` computes the rows
(:func:`census_row`: maximal cones, rays, f-vector, facets needing several flips, facets
with non-commuting flips, triangulations met with lower-dimensional or empty cones, the
polytopality certificate, seconds).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Optional

from ..errors import FormatError, InputError
from ..limits import check_cones, check_surface, estimate_surface_cones
from ..surface import library
from ..surface.formats import from_data, read_surface, to_data
from ..surface.triangulation import DecoratedTriangulation
from ..limits import read_json
from .reverse_search import triangulation_fingerprint
from .triangulation_cone import TriangulationWithCone

__all__ = ["CensusRow", "read_spec", "surfaces_of", "census_row", "run_census", "format_table"]

COLUMNS = [
    ("surface", "surface"),
    ("genus", "g"),
    ("punctures", "n"),
    ("decoration", "decoration"),
    ("maximal_cones", "maximal cones"),
    ("rays", "rays"),
    ("f_vector", "f-vector"),
    ("several_flips", "facets needing several flips"),
    ("noncommuting", "facets with non-commuting flips"),
    ("lower_dimensional", "triangulations with lower-dim./empty cones"),
    ("polytopal", "polytopality certificate"),
    ("seconds", "seconds"),
]


@dataclass
class CensusRow:
    surface: str
    genus: int
    punctures: int
    decoration: str
    maximal_cones: int
    rays: int
    f_vector: str
    several_flips: int
    noncommuting: int
    lower_dimensional: str
    polytopal: str
    seconds: float


SPEC_KEYS = {"surfaces", "jobs", "polytopality_max_cones"}
ENTRY_KEYS = {"file", "name", "genus", "punctures", "decoration", "seeds", "max_numerator", "max_denominator"}


def read_spec(path: str | Path) -> dict[str, Any]:
    """The spec of ``path``, checked: an :class:`InputError` names the key and the entry of
    anything that is not as ``docs/census.md`` says."""
    spec = read_json(path)
    if not isinstance(spec, dict) or not isinstance(spec.get("surfaces"), list) or not spec["surfaces"]:
        raise FormatError(f"{path}: a census spec is a JSON object with a non-empty list \"surfaces\"")
    unknown = sorted(set(spec) - SPEC_KEYS)
    if unknown:
        raise FormatError(f"{path}: unknown key {unknown[0]!r} (a spec has {', '.join(sorted(SPEC_KEYS))})")
    for key, least in (("jobs", 1), ("polytopality_max_cones", 0)):
        if key in spec:
            _whole(spec[key], f"{path}: {key!r}", least)
    for number, entry in enumerate(spec["surfaces"]):
        _check_entry(entry, f"{path}: surfaces[{number}]")
    spec["_folder"] = str(Path(path).resolve().parent)
    return spec


def _whole(value: Any, what: str, least: int) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or value < least:
        raise FormatError(f"{what} must be a whole number at least {least}, not {value!r}")
    return value


def _check_entry(entry: Any, where: str) -> None:
    if not isinstance(entry, dict):
        raise FormatError(f"{where} must be an object")
    unknown = sorted(set(entry) - ENTRY_KEYS)
    if unknown:
        raise FormatError(f"{where}: unknown key {unknown[0]!r} (an entry has {', '.join(sorted(ENTRY_KEYS))})")
    if "name" in entry and not isinstance(entry["name"], str):
        raise FormatError(f"{where}: \"name\" must be a string, not {entry['name']!r}")
    if "file" in entry:
        if not isinstance(entry["file"], str) or not entry["file"]:
            raise FormatError(f"{where}: \"file\" must be a file name, not {entry['file']!r}")
        return
    if "genus" not in entry or "punctures" not in entry:
        raise FormatError(f"{where} needs \"genus\" and \"punctures\" (or a \"file\")")
    _whole(entry["genus"], f"{where}: \"genus\"", 0)
    punctures = entry["punctures"]
    if isinstance(punctures, list):
        if not punctures:
            raise FormatError(f"{where}: \"punctures\" is an empty list")
        for n in punctures:
            _whole(n, f"{where}: every entry of \"punctures\"", 1)
    else:
        _whole(punctures, f"{where}: \"punctures\"", 1)
    decoration = entry.get("decoration", "standard")
    if decoration not in ("standard", "random"):
        raise FormatError(f"{where}: \"decoration\" must be \"standard\" or \"random\", not {decoration!r}")
    if "seeds" in entry:
        seeds = entry["seeds"]
        if decoration != "random":
            raise FormatError(f"{where}: \"seeds\" is for \"decoration\": \"random\"")
        if not isinstance(seeds, list) or not seeds or not all(isinstance(x, int) and not isinstance(x, bool) for x in seeds):
            raise FormatError(f"{where}: \"seeds\" must be a non-empty list of whole numbers, such as [1, 2, 3], not {seeds!r}")
    for key in ("max_numerator", "max_denominator"):
        if key in entry:
            _whole(entry[key], f"{where}: {key!r}", 1)


def surfaces_of(spec: dict[str, Any]) -> list[tuple[str, str, DecoratedTriangulation]]:
    """``(name, decoration, surface)`` for every row of the spec, in order."""
    result = []
    folder = Path(spec.get("_folder", "."))
    for number, entry in enumerate(spec["surfaces"]):
        where = f"surfaces[{number}]"
        if not isinstance(entry, dict):
            raise InputError(f"{where} must be an object")
        if "file" in entry:
            path = Path(entry["file"])
            if not path.is_absolute() and not path.exists():
                path = folder / path
            surface = read_surface(path)
            check_surface(surface, f"{where}: {path}")
            result.append((entry.get("name", Path(entry["file"]).stem), "file", surface))
            continue
        if "genus" not in entry or "punctures" not in entry:
            raise InputError(f"{where} needs \"genus\" and \"punctures\" (or a \"file\")")
        genus = entry["genus"]
        punctures = entry["punctures"] if isinstance(entry["punctures"], list) else [entry["punctures"]]
        decoration = entry.get("decoration", "standard")
        if decoration not in ("standard", "random"):
            raise InputError(f"{where}: decoration must be \"standard\" or \"random\", not {decoration!r}")
        for n in punctures:
            if not isinstance(genus, int) or not isinstance(n, int):
                raise InputError(f"{where}: genus and punctures must be integers")
            check_cones(estimate_surface_cones(n), f"{where}: a surface with {n} punctures")
            if decoration == "standard":
                name = entry.get("name", f"g{genus} n{n} standard")
                result.append((name, "standard", library.standard_surface(genus, n)))
            else:
                sizes = {key: entry[key] for key in ("max_numerator", "max_denominator") if key in entry}
                for key, value in sizes.items():
                    if not isinstance(value, int) or isinstance(value, bool) or value < 1:
                        raise InputError(f"{where}: {key} must be a positive integer, not {value!r}")
                for seed in entry.get("seeds", [1]):
                    name = entry.get("name", f"g{genus} n{n} random") + f" seed {seed}"
                    result.append((name, f"random (seed {seed})", library.random_surface(genus, n, seed=seed, **sizes)))
    return result


def census_row(name: str, decoration: str, surface: DecoratedTriangulation, polytopality_max_cones: Optional[int] = None) -> CensusRow:
    """One row of the census (see the module docstring)."""
    from .parallel import run_reverse_search

    started = time.perf_counter()
    run = run_reverse_search(surface, inspect=True)
    fan = run.fan
    met: dict[str, int] = {}
    start = TriangulationWithCone(surface)
    if not start.cone.is_full_dimensional:
        met[triangulation_fingerprint(surface)] = start.cone.dim
    for record in run.records:
        for fingerprint, dim in record.lower_dimensional:
            met.setdefault(fingerprint, dim)
    empty = sum(1 for d in met.values() if d == 0)
    polytopal = "skipped"
    if polytopality_max_cones is None or len(fan.maximal_cones) <= polytopality_max_cones:
        polytopal = _polytopality(fan)
    return CensusRow(
        name,
        surface.genus,
        surface.num_punctures,
        decoration,
        len(fan.maximal_cones),
        len(fan.rays),
        " ".join(map(str, fan.f_vector)),
        len(fan.facets_needing_several_flips()),
        len(fan.facets_with_noncommuting_flips()),
        f"{len(met)} ({empty} empty)",
        polytopal,
        round(time.perf_counter() - started, 2),
    )


def _polytopality(fan) -> str:
    try:
        from ..polyhedra.polytopal import check_certificate
    except ImportError:
        return "unavailable"
    result = fan.polytopality()
    verdict = check_certificate(fan, result.certificate_data())
    if result.polytopal and verdict.startswith("polytopal"):
        return "yes, checked"
    if not result.polytopal and verdict.startswith("not polytopal"):
        return "NO, Farkas checked"
    return f"unchecked: {verdict}"


def _row_task(payload: tuple[str, str, dict[str, Any], Optional[int]]) -> dict[str, Any]:
    name, decoration, data, limit = payload
    return asdict(census_row(name, decoration, from_data(data), limit))


def run_census(spec: dict[str, Any], jobs: Optional[int] = None, progress=None) -> list[CensusRow]:
    """Every row of the spec, computed on ``jobs`` processes (default: the spec's ``jobs``)."""
    jobs = int(spec.get("jobs", 1) if jobs is None else jobs)
    if jobs < 1:
        raise InputError(f"jobs must be at least 1, got {jobs}")
    limit = None if spec.get("polytopality_max_cones") is None else int(spec["polytopality_max_cones"])
    payloads = [(name, decoration, to_data(s), limit) for name, decoration, s in surfaces_of(spec)]
    if jobs == 1 or len(payloads) == 1:
        rows = []
        for p in payloads:
            rows.append(_row_task(p))
            if progress is not None:
                progress(len(rows), len(payloads))
    else:
        from .parallel import worker_pool

        with worker_pool(jobs) as pool:  # workers ignore Ctrl-C and die with the master
            rows = []
            for row in pool.map(_row_task, payloads):
                rows.append(row)
                if progress is not None:
                    progress(len(rows), len(payloads))
    return [CensusRow(**r) for r in rows]


def format_table(rows: list[CensusRow]) -> str:
    """The census as a Markdown table."""
    head = "| " + " | ".join(title for _, title in COLUMNS) + " |"
    rule = "|" + "|".join("---" for _ in COLUMNS) + "|"
    lines = [head, rule]
    for row in rows:
        values = asdict(row)
        lines.append("| " + " | ".join(str(values[key]) for key, _ in COLUMNS) + " |")
    return "\n".join(lines) + "\n"

"""Remake the peers' reference outputs of ``tests/data/`` with the installed peers.

    .venv/bin/python tests/data/make_reference.py            # make them in a temporary folder, compare
    .venv/bin/python tests/data/make_reference.py --write    # ... and overwrite tests/data/

Needs TOPCOM, gfan and polymake (``bash scripts/setup --peers``).  What it runs, for every
planar configuration ``planar/NAME.points`` that has reference outputs (``x y`` per line):

- TOPCOM: ``topcom-points2triangs --regular`` with the points homogenised as ``[x,y,1]``
  on standard input -> ``NAME.topcom_regular_triangs.txt``;
- gfan: ``gfan _secondaryfan`` with the points as ``{(1,x,y),...}`` on standard input ->
  ``NAME.gfan.txt``;
- polymake: ``polymake --script`` of a script that saves
  ``fan::secondary_fan(new polytope::PointConfiguration(POINTS=>[[1,x,y],...]))`` with its
  RAYS, MAXIMAL_CONES, LINEALITY_SPACE, N_MAXIMAL_CONES,
  N_RAYS, FAN_AMBIENT_DIM and LINEALITY_DIM computed, by ``save_data`` -> ``NAME.polymake.poly``;

and for the surfaces of ``surfaces/polymake.json`` (polymake DCEL and Penner coordinates)
one ``polymake --script`` that asks each ``topaz::HyperbolicSurface`` for its
``SECONDARY_FAN`` and records the number of maximal cones and the f-vector.

Then it compares: TOPCOM's and gfan's files must be the stored ones byte for byte; polymake's
planar fans the stored ones up to the order of rays and cones (the same cones, as sets of
rays modulo the lineality space); the surface answers must be equal.  Exit status 0 when
everything agrees, 1 otherwise.  The versions of the Debian packages are printed.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

DATA = Path(__file__).resolve().parent
PLANAR = DATA / "planar"
SURFACES = DATA / "surfaces"
WITH_REFERENCES = ["grid2x3", "grid3x3", "ngon5", "ngon6", "pent1", "rand7_s7"]
PACKAGES = ["topcom", "gfan", "polymake"]


def package_versions() -> dict[str, str]:
    versions = {}
    for package in PACKAGES:
        done = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package], capture_output=True, text=True)
        versions[package] = done.stdout.strip() if done.returncode == 0 else "not installed"
    return versions


def read_points(name: str) -> list[tuple[int, int]]:
    lines = (PLANAR / f"{name}.points").read_text().splitlines()
    return [tuple(int(x) for x in line.split()) for line in lines if line.strip()]


def run(command: list[str], text: str | None = None, cwd: Path | None = None, timeout: int = 900) -> str:
    return subprocess.run(command, input=text, capture_output=True, text=True, check=True, cwd=cwd, timeout=timeout).stdout


def make_planar(out: Path) -> None:
    script = ['use application "fan";']
    for name in WITH_REFERENCES:
        points = read_points(name)
        topcom = "[" + ",".join(f"[{x},{y},1]" for x, y in points) + "]\n"
        (out / f"{name}.topcom_regular_triangs.txt").write_text(run(["topcom-points2triangs", "--regular"], topcom))
        gfan = "{" + ",".join(f"(1,{x},{y})" for x, y in points) + "}\n"
        (out / f"{name}.gfan.txt").write_text(run(["gfan", "_secondaryfan"], gfan))
        homogenised = ",".join(f"[1,{x},{y}]" for x, y in points)
        script += [
            f"my $f = secondary_fan(new polytope::PointConfiguration(POINTS=>[{homogenised}]));",
            "$f->RAYS; $f->MAXIMAL_CONES; $f->LINEALITY_SPACE; $f->N_MAXIMAL_CONES; $f->N_RAYS; $f->FAN_AMBIENT_DIM; $f->LINEALITY_DIM;",
            f'save_data($f, "{name}.polymake.poly");',
        ]
    (out / "planar.pl").write_text("\n".join(script) + "\n")
    run(["polymake", "--script", "planar.pl"], cwd=out)
    (out / "planar.pl").unlink()


def make_surfaces(out: Path) -> None:
    surfaces = json.loads((SURFACES / "polymake.json").read_text())["surfaces"]
    script = ["use application 'fan';", "use application 'topaz';"]
    for name, entry in surfaces.items():
        dcel = ",".join("[" + ",".join(map(str, row)) + "]" for row in entry["dcel"])
        lengths = ",".join(f'"{x}"' for x in entry["lengths"])
        script += [
            f"my $s = new HyperbolicSurface(DCEL=>new Matrix<Int>([{dcel}]), PENNER_COORDINATES=>new Vector<Rational>([{lengths}]));",
            'my $f = $s->give("SECONDARY_FAN");',
            f'print "{name} ", $f->N_MAXIMAL_CONES, " ", $f->F_VECTOR, "\\n";',
        ]
    (out / "surfaces.pl").write_text("\n".join(script) + "\n")
    output = run(["polymake", "--script", "surfaces.pl"], cwd=out)
    (out / "surfaces.pl").unlink()
    for line in output.splitlines():
        name, cones, *f_vector = line.split()
        surfaces[name]["maximal_cones"] = int(cones)
        surfaces[name]["f_vector"] = [int(x) for x in f_vector]
    about = json.loads((SURFACES / "polymake.json").read_text())["about"]
    (out / "polymake.json").write_text(surfaces_json(about, surfaces))


def surfaces_json(about: str, surfaces: dict) -> str:
    """The file ``surfaces/polymake.json``: one line per surface."""
    lines = [f"  {json.dumps(name)}: {json.dumps(entry, separators=(', ', ': '))}" for name, entry in surfaces.items()]
    return "{\n " + json.dumps("about") + ": " + json.dumps(about) + ',\n "surfaces": {\n' + ",\n".join(lines) + "\n }\n}\n"


def polymake_cones(path: Path):
    """polymake's planar fan as a set of cones (sets of primitive rays modulo the lineality)."""
    sys.path.insert(0, str(DATA.parents[1]))
    from hyperfan.io import read_fan

    return read_fan(path).cone_sets()


def compare(out: Path) -> list[str]:
    problems = []
    for name in WITH_REFERENCES:
        for suffix in ("topcom_regular_triangs.txt", "gfan.txt"):
            if (out / f"{name}.{suffix}").read_text() != (PLANAR / f"{name}.{suffix}").read_text():
                problems.append(f"planar/{name}.{suffix} differs")
        if polymake_cones(out / f"{name}.polymake.poly") != polymake_cones(PLANAR / f"{name}.polymake.poly"):
            problems.append(f"planar/{name}.polymake.poly: another fan")
    made = json.loads((out / "polymake.json").read_text())["surfaces"]
    stored = json.loads((SURFACES / "polymake.json").read_text())["surfaces"]
    for name in stored:
        for key in ("maximal_cones", "f_vector"):
            if made[name].get(key) != stored[name].get(key):
                problems.append(f"surfaces/polymake.json: {name} {key} {made[name].get(key)} != {stored[name].get(key)}")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", action="store_true", help="overwrite the files in tests/data/ with the new ones")
    parser.add_argument("--out", type=Path, help="make the files in this folder (kept) instead of a temporary one")
    args = parser.parse_args(argv)
    for program in ("topcom-points2triangs", "gfan", "polymake"):
        if shutil.which(program) is None:
            print(f"make_reference: {program} is not installed (bash scripts/setup --peers)", file=sys.stderr)
            return 1
    print("peers:", ", ".join(f"{p} {v}" for p, v in package_versions().items()))
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) if args.out is None else args.out
        out.mkdir(parents=True, exist_ok=True)
        make_planar(out)
        make_surfaces(out)
        problems = compare(out)
        if args.write:
            for path in out.iterdir():
                target = SURFACES if path.name == "polymake.json" else PLANAR
                shutil.copyfile(path, target / path.name)
            print("make_reference: written to", DATA)
    for problem in problems:
        print("make_reference:", problem)
    print("make_reference:", "the peers' outputs agree with tests/data/" if not problems else f"{len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

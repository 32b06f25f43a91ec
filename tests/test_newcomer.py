"""A newcomer's first minutes, as a test: clone, then the README's two commands.

The repository is cloned (``git clone`` of this checkout's HEAD) into an empty temporary
folder; the two commands of the README's section "Two commands" are read from the README
(not retyped here) and run in the clone with ``bash -c``, as a new user on Debian runs them:

- ``PATH`` is Debian's (``/usr/bin:/bin``) behind a folder whose ``python3``, ``python``,
  ``pip`` and ``pip3`` fail loudly, so the commands pass only if ``scripts/setup`` never
  uses whichever Python comes first on ``PATH`` (a pyenv or conda Python on a newcomer's
  machine);
- when these tests run in an environment that ``scripts/setup`` made (``.venv``), the clone's
  setup is pointed at it with ``HYPERFAN_DEPS_FROM`` (the option the README documents): the
  clone gets its own ``.venv`` with this checkout's hyperfan installed and its compiled module
  built, and takes the third-party packages from the existing environment instead of
  installing them again (seconds instead of a minute).  Elsewhere setup installs everything.

The first command must print the tetrahedron's fan (47 maximal cones, f-vector
42 132 138 47) and write it; the second must run tests and pass.  The second command's pytest
gets a few tests through ``PYTEST_ADDOPTS`` (the whole suite again would double its time, and
would run this test inside itself).  Under CI a missing git or Debian Python fails the test.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NESTED = "HYPERFAN_IN_NEWCOMER_TEST"
SELECTION = "tests/secondary/test_facts.py::test_tetrahedron_has_47_cones tests/test_standalone.py README.md"


def readme_commands() -> list[str]:
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## Two commands", 1)[1].split("\n## ", 1)[0]
    return [block.strip() for block in re.findall(r"```\n(.*?)```", section, re.S)]


def cannot(message: str):
    if os.environ.get("CI"):
        pytest.fail(message)
    pytest.skip(message)


def setup_environment() -> Path | None:
    """This interpreter's environment, when ``scripts/setup`` made it."""
    prefix = Path(sys.prefix)
    if (prefix / ".hyperfan-setup").is_file() and (prefix / "pyvenv.cfg").is_file():
        return prefix
    return None


def peers_installed() -> bool:
    return all(
        subprocess.run(["dpkg-query", "-W", "-f=${Status}", p], capture_output=True, text=True).stdout.endswith("ok installed")
        for p in ("polymake", "gfan", "topcom")
    )


def run(command: str, cwd: Path, env: dict[str, str], timeout: int) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", "-c", command], cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                          capture_output=True, text=True, timeout=timeout)


def test_a_fresh_clone_follows_the_readme(tmp_path):
    if os.environ.get(NESTED):
        pytest.skip("already inside the newcomer test")
    git = shutil.which("git")
    if git is None or not (ROOT / ".git").exists():
        cannot("the newcomer test needs git and a git checkout")
    if not Path("/usr/bin/python3").exists() or shutil.which("dpkg-query") is None:
        cannot("the newcomer test needs Debian's /usr/bin/python3 and dpkg")
    first, second = readme_commands()

    clone = tmp_path / "hyperfan"
    subprocess.run([git, "clone", "-q", str(ROOT), str(clone)], check=True, capture_output=True, timeout=300)

    decoys = tmp_path / "decoys"
    decoys.mkdir()
    for name in ("python3", "python", "pip", "pip3"):
        decoy = decoys / name
        decoy.write_text(f"#!/bin/sh\necho \"newcomer test: {name} from PATH was run: $*\" >&2\nexit 97\n")
        decoy.chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PYTEST_ADDOPTS")}
    env.update(PATH=f"{decoys}:/usr/bin:/bin", **{NESTED: "1"})
    base = setup_environment()
    if base is not None:
        env["HYPERFAN_DEPS_FROM"] = str(base)
    else:
        env.pop("HYPERFAN_DEPS_FROM", None)

    done = run(first, clone, env, timeout=1800)
    output = done.stdout + done.stderr
    assert done.returncode == 0, f"{first}\n{output}"
    assert re.search(r"^maximal cones:\s+47$", done.stdout, re.M), output
    assert re.search(r"^f-vector:\s+42 132 138 47$", done.stdout, re.M), output
    fan_file = clone / first.split(" -o ")[1].split()[0]
    assert len(json.loads(fan_file.read_text())["maximal_cones"]) == 47
    where = subprocess.run([str(clone / ".venv" / "bin" / "python"), "-c", "import hyperfan, hyperfan.polyhedra._motzkin as m; print(hyperfan.__file__); print(m.__file__)"],
                           cwd="/", env=env, capture_output=True, text=True, timeout=60)  # env: no PYTHONPATH of ours
    assert where.returncode == 0, where.stderr
    assert all(line.startswith(str(clone) + "/") for line in where.stdout.split()), where.stdout  # the clone's own code and build

    if not peers_installed() and not os.environ.get("CI"):
        pytest.skip("the second command's setup --peers would install polymake, gfan and TOPCOM here; the first passed")
    done = run(second, clone, dict(env, PYTEST_ADDOPTS=f"-p no:cacheprovider {SELECTION}"), timeout=1800)
    output = done.stdout + done.stderr
    assert done.returncode == 0, f"{second}\n{output}"
    summary = done.stdout.strip().splitlines()[-1]
    assert re.search(r"\b\d+ passed\b", summary) and "failed" not in summary and "error" not in summary, output

"""The repository stands alone: no tracked file reads or names a path outside it.

A clone has the repository and nothing beside it (``.ci/run`` proves it by running the suite
in such a clone).  These tests read every file ``git ls-files`` lists and refuse:

- references to a folder next to the repository (the project's shared folder, its docs,
  peers or seed), to this project's machine (its work folder) or to anybody's home folder
  (root's, ``home``'s, a Mac's ``Users``, a pyenv installation), see ``FORBIDDEN``;
- in Python files, ``Path(__file__).parents[k]`` climbing out of the repository.

They also check that ``.ci/run`` runs the README's test command and that pytest does not
collect the virtual environment ``.venv`` that ``scripts/setup`` makes.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# Built from pieces so that this file does not name what it forbids.
SHARED = "sh" + "ared"
FORBIDDEN = {
    "a folder beside the repository": re.compile(r"\.\./+" + SHARED + r"\b|(?<![\w.-])" + SHARED + r"/(peers|docs|seed|hooks)\b"),
    "this project's machine": re.compile(r"/" + "work/"),
    "a home folder": re.compile(r"(?<![\w.])/(" + "root|home|Users" + r")/"),
    "a pyenv installation": re.compile(r"\." + "pyenv" + r"\b"),
}
PARENTS = re.compile(r"__file__\)(?:\.resolve\(\))?\.parents\[(\d+)\]")


def tracked_files() -> list[Path]:
    git = shutil.which("git")
    if git is None or not (ROOT / ".git").exists():
        message = "not a git checkout (or no git): cannot list the tracked files"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    listed = subprocess.run([git, "ls-files", "-z"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    return [ROOT / name for name in listed.split("\0") if name and (ROOT / name).is_file()]


def text_of(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        return None  # pictures


def test_no_tracked_file_names_a_path_outside_the_repository():
    problems = []
    for path in tracked_files():
        text = text_of(path)
        if text is None:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            for what, pattern in FORBIDDEN.items():
                if pattern.search(line):
                    problems.append(f"{path.relative_to(ROOT)}:{number}: {what}: {line.strip()[:120]}")
    assert not problems, "\n".join(problems)


def test_the_climbing_pattern_catches_what_it_should():
    assert [m.group(1) for m in PARENTS.finditer("ROOT = Path(__file__).resolve().parents[" + "3]")] == ["3"]
    assert [m.group(1) for m in PARENTS.finditer("Path(__file__).parents[" + "1] / 'data'")] == ["1"]


def test_no_python_file_climbs_out_of_the_repository():
    problems = []
    for path in tracked_files():
        if path.suffix != ".py":
            continue
        depth = len(path.relative_to(ROOT).parts) - 1  # parents[depth] is the repository
        for number, line in enumerate(path.read_text().splitlines(), 1):
            for match in PARENTS.finditer(line):
                if int(match.group(1)) > depth:
                    problems.append(f"{path.relative_to(ROOT)}:{number}: parents[{match.group(1)}] is outside the repository")
    assert not problems, "\n".join(problems)


def test_the_patterns_catch_what_they_should():
    bad = [
        "see ../" + SHARED + "/peers/planar",
        "see " + SHARED + "/docs/mathematics.md",
        "/" + "work/" + SHARED + "/seed/thesis.txt",
        "/" + "root/.cache/pip",
        "/" + "home/someone/hyperfan",
        "~/." + "pyenv/versions/3.11.7/bin/python",
    ]
    for line in bad:
        assert any(p.search(line) for p in FORBIDDEN.values()), line
    good = ["a " + SHARED + " machine", SHARED + " by two cones", "tests/data/planar/ngon6.gfan.txt", "docs/mathematics.md",
            "/usr/bin/python3", ".venv/bin/python"]
    for line in good:
        assert not any(p.search(line) for p in FORBIDDEN.values()), line


def readme_commands() -> list[str]:
    """The README's two commands: the code blocks of its section "Two commands"."""
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## Two commands", 1)[1].split("\n## ", 1)[0]
    return [block.strip() for block in re.findall(r"```\n(.*?)```", section, re.S)]


def test_the_readme_has_two_commands():
    commands = readme_commands()
    assert len(commands) == 2 and all("\n" not in c for c in commands), commands
    assert commands[0].startswith("bash scripts/setup && .venv/bin/hyperfan fan examples/")
    assert commands[1].startswith("bash scripts/setup --peers && .venv/bin/python -m pytest")


def test_ci_runs_the_readmes_test_command_in_a_lone_clone_with_debians_python():
    lines = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    code = [line for line in lines if line and not line.startswith("#")]
    assert code[-1] == readme_commands()[1]
    assert "export PATH=/usr/bin:/bin" in code
    assert any(line.startswith("work=$(mktemp -d)") for line in code)
    assert any(line.startswith("git clone") and '"$work/hyperfan"' in line for line in code)


def test_pytest_does_not_collect_the_virtual_environment():
    """``python -m pytest`` collects only its testpaths, and ``pytest .`` skips ``.venv``."""
    import tomllib

    options = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]
    assert set(options["testpaths"]) == {"tests", "hyperfan", "README.md"}
    assert ".venv" in options["norecursedirs"] and ".*" in options["norecursedirs"]


def test_ignored_files_include_the_environment():
    ignored = (ROOT / ".gitignore").read_text().splitlines()
    assert ".venv/" in ignored

"""Shared test helpers.

Peers (polymake, gfan, TOPCOM) are external programs.  A test that needs one calls
``require_peer("polymake")``: it returns the executable's path; when the peer is missing it
skips on a developer's machine and *fails* under CI (``CI`` set), where ``.ci/run`` installs
every peer.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

PEER_EXECUTABLES = {
    "polymake": "polymake",
    "gfan": "gfan",
    "topcom": "topcom-points2triangs",
    "chromium": "chromium",  # the headless-browser test of the 3D view (tests/plot/test_browser.py)
}


def require_peer(name: str) -> str:
    executable = shutil.which(PEER_EXECUTABLES.get(name, name))
    if executable is None:
        message = f"peer {name} is not installed (bash scripts/setup --peers installs it)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return executable


@pytest.fixture
def polymake() -> str:
    return require_peer("polymake")


@pytest.fixture
def gfan() -> str:
    return require_peer("gfan")


@pytest.fixture
def topcom() -> str:
    return require_peer("topcom")


@pytest.fixture
def chromium() -> str:
    return require_peer("chromium")


# fan files written by the command line, once per session (the polyhedra and io tests read them)


@pytest.fixture(scope="session")
def tetrahedron_fan_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("fans") / "tetrahedron.json"
    subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(ROOT / "examples" / "tetrahedron.json"), "-o", str(path), "--quiet"], check=True, capture_output=True)
    return path


@pytest.fixture(scope="session")
def sphere6_fan_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("fans") / "sphere6.json"
    subprocess.run([sys.executable, "-m", "hyperfan", "fan", str(ROOT / "examples" / "sphere6.json"), "-o", str(path), "--quiet"], check=True, capture_output=True)
    return path

"""The stored reference outputs of ``tests/data/`` are what the installed peers make today.

Runs ``tests/data/make_reference.py`` (TOPCOM, gfan and polymake on every stored case, about
50 s, most of it polymake) without ``--write``: it exits 0 only if every output agrees with
the stored one (``tests/data/README.md``).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = [pytest.mark.peer, pytest.mark.slow]


def test_the_peers_remake_the_stored_outputs(polymake, gfan, topcom):
    done = subprocess.run([sys.executable, str(ROOT / "tests" / "data" / "make_reference.py")],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "the peers' outputs agree with tests/data/" in done.stdout
    assert "peers: topcom " in done.stdout

"""Optional Python packages in tests: skip when missing on a developer's machine, fail under CI.

``bash scripts/setup`` installs the optional packages the tests use (the extra ``backends``:
gmpy2, sympy), so under CI (``CI`` set) a missing one is a failure, never a silent skip.
"""

from __future__ import annotations

import importlib
import os

import pytest


def require_module(module: str, install: str = "bash scripts/setup") -> object:
    """Import ``module``; when it is missing, skip (developer) or fail (CI), naming ``install``."""
    try:
        return importlib.import_module(module)
    except ImportError:
        message = f"the Python package {module} is not installed ({install} installs it)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)

"""Optional libraries of the pictures: imported on demand, with an install hint when missing.

The core of hyperfan never imports this package; the pictures import matplotlib (extra
``plot``) or plotly (extra ``plot``, for the interactive 3D view) only inside the functions
that draw.
"""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import Any

from ..errors import InputError

__all__ = ["MissingExtraError", "require", "INSTALL_HINT"]

INSTALL_HINT = "pip install 'hyperfan[plot]'"


class MissingExtraError(InputError):
    """An optional library that a picture needs is not installed (the message says how to get it)."""


def require(module: str, extra: str = "plot") -> ModuleType:
    """Import ``module`` or raise :class:`MissingExtraError` naming the extra that installs it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        top = module.split(".")[0]
        raise MissingExtraError(
            f"this picture needs {top}, which is not installed; install it with: pip install 'hyperfan[{extra}]'"
        ) from None


def pyplot() -> ModuleType:
    """matplotlib's pyplot; on the non-interactive Agg backend (files only, no display needed)
    unless pyplot was already imported with another backend (a notebook's inline one)."""
    import sys

    matplotlib = require("matplotlib")
    if "matplotlib.pyplot" not in sys.modules and "MPLBACKEND" not in __import__("os").environ:
        matplotlib.use("Agg")
    return require("matplotlib.pyplot")


def detached(figure: Any) -> Any:
    """``figure``, closed in pyplot: it is still drawn and saved, and shown where a notebook
    displays it, but pyplot (a notebook's inline backend) no longer shows it by itself at the
    end of the cell, so that each picture appears once, and many pictures do not pile up."""
    pyplot().close(figure)
    return figure


def save_figure(figure: object, path: object, dpi: int = 200) -> None:
    """Write a matplotlib figure to ``path`` (png, svg or pdf, by the suffix) through the one
    atomic writer (:mod:`hyperfan.io.atomic`)."""
    from pathlib import Path

    from ..io.atomic import atomic_writer

    suffix = Path(str(path)).suffix.lstrip(".").lower() or "png"
    with atomic_writer(path, binary=True) as handle:
        figure.savefig(handle, format=suffix, dpi=dpi, bbox_inches="tight")  # type: ignore[attr-defined]

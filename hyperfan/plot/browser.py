"""The 3D view's page in a headless browser (Debian's ``chromium``): its DOM and its screenshot.

Used by the gallery (``scripts/gallery``) and the browser tests, so that both see the page the
same way.  Written by hand over ``subprocess`` because a browser-automation library
(playwright, selenium) would be a large dependency for two calls of the command line.

Why a screenshot needs care: in headless Chromium ``--window-size=W,H`` is the size of the
window, frame included; the page's viewport is smaller (by 143 pixels in Chromium 156) while
the page loads and draws, and only just before ``--screenshot`` captures is the viewport
stretched to the full window.  plotly draws at the size of the viewport it had, and has no time
to redraw before the capture: a page that fills its window showed a white band at the bottom.
:func:`screenshot` measures the frame first (:func:`viewport`), opens a window taller by the
frame, so that the page is drawn in a viewport of exactly the size asked for, and keeps the top
of the capture: the whole page as drawn, nothing stretched.
"""

from __future__ import annotations

import functools
import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = ["CHROMIUM_FLAGS", "find_chromium", "run_chromium", "viewport", "screenshot"]

# offline and quiet: nothing fetched, no first-run pages, no GPU in a container
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars",
                  "--virtual-time-budget=8000"]

_PROBE = """<!DOCTYPE html><html><body><script>
document.body.appendChild(Object.assign(document.createElement('pre'), {id: 'viewport',
  textContent: JSON.stringify([window.innerWidth, window.innerHeight])}));
</script></body></html>"""


def find_chromium() -> str | None:
    """The path of ``chromium`` (or ``chromium-browser``), ``None`` when neither is installed."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


def run_chromium(chromium: str, page: Path, size: tuple[int, int], *extra: str, timeout: float = 180) -> str:
    """Open ``page`` (a file) in a fresh headless profile with the window ``size`` and the
    ``extra`` flags (``--dump-dom``, ``--screenshot=...``); the browser's standard output."""
    with tempfile.TemporaryDirectory() as profile:
        done = subprocess.run([chromium, *CHROMIUM_FLAGS, f"--window-size={size[0]},{size[1]}",
                               f"--user-data-dir={profile}", *extra, Path(page).resolve().as_uri()],
                              capture_output=True, text=True, timeout=timeout)
    return done.stdout


@functools.lru_cache(maxsize=None)
def viewport(chromium: str, size: tuple[int, int]) -> tuple[int, int]:
    """The size of the viewport a page gets while it loads in a window of ``size`` (asked of the
    browser once per size)."""
    with tempfile.TemporaryDirectory() as folder:
        probe = Path(folder) / "viewport.html"
        probe.write_text(_PROBE)
        found = re.search(r'<pre id="viewport">(.*?)</pre>', run_chromium(chromium, probe, size, "--dump-dom"))
    if not found:
        raise RuntimeError(f"{chromium} did not load a local page (is it a working headless Chromium?)")
    width, height = json.loads(found.group(1))
    return int(width), int(height)


def screenshot(page: Path, png: Path, size: tuple[int, int] = (1200, 900), chromium: str | None = None) -> Path:
    """A ``size`` screenshot of ``page`` as drawn in a viewport of exactly that size (see the
    module docstring), written to ``png``."""
    from PIL import Image  # matplotlib's own dependency: there with the plot extra

    chromium = chromium or find_chromium()
    if chromium is None:
        raise RuntimeError("chromium is not installed (Debian: apt-get install chromium)")
    width, height = size
    _, inner = viewport(chromium, size)
    frame = max(0, height - inner)
    with tempfile.TemporaryDirectory() as folder:
        raw = Path(folder) / "capture.png"
        run_chromium(chromium, page, (width, height + frame), f"--screenshot={raw}")
        if not raw.exists():
            raise RuntimeError(f"{chromium} wrote no screenshot of {page}")
        from ..io.atomic import atomic_writer

        with Image.open(raw) as image, atomic_writer(png, binary=True) as handle:
            image.crop((0, 0, width, height)).save(handle, format="PNG")
    return Path(png)

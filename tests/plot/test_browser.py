"""The 3D HTML view in a real headless browser (Debian's ``chromium``; ``bash scripts/setup --peers``).

The page is loaded offline (``file://``, background networking off).  A probe script put at the
top of a copy of the page records console errors and uncaught exceptions and, once plotly has
drawn, the sizes of the window and of the plot and the number of legend entries; the browser's
DOM is dumped and checked; a screenshot is taken and must not be blank.
"""

from __future__ import annotations

import re
import subprocess
import tempfile
import zlib
from pathlib import Path

import pytest

from hyperfan.plot.fan3d import write_fan_html
from hyperfan.polyhedra.section import barycentre_values, fan_section

pytestmark = [pytest.mark.peer, pytest.mark.usefixtures("plotly_available")]

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--no-first-run", "--window-size=1200,900", "--virtual-time-budget=8000"]

PROBE = """<script>
window.__errors = [];
window.addEventListener('error', function (e) { window.__errors.push('uncaught: ' + e.message); });
(function () { var original = console.error; console.error = function () {
  window.__errors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); original.apply(console, arguments); }; })();
window.addEventListener('load', function () { setTimeout(function () {
  var plot = document.querySelector('.plotly-graph-div'), box = plot ? plot.getBoundingClientRect() : {height: 0, width: 0};
  var report = document.createElement('pre'); report.id = 'probe';
  report.textContent = JSON.stringify({errors: window.__errors, window: [window.innerWidth, window.innerHeight],
    plot: [box.width, box.height], legend: document.querySelectorAll('.legend .traces').length,
    scene: document.querySelectorAll('.gl-container canvas, #scene canvas, canvas').length});
  document.body.appendChild(report); }, 2500); });
</script>"""


def _browser(chromium: str, page: Path, *extra: str) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run([chromium, *FLAGS, f"--user-data-dir={profile}", *extra, page.as_uri()],
                              capture_output=True, text=True, timeout=180)


def _png_rows(data: bytes) -> tuple[int, int, list[bytes]]:
    """Width, height and the unfiltered-size rows of an 8-bit RGB(A) PNG (enough to count colours)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    idat, pos = b"", 8
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        if data[pos + 4:pos + 8] == b"IDAT":
            idat += data[pos + 8:pos + 8 + length]
        pos += 12 + length
    return width, height, [zlib.decompress(idat)]


@pytest.fixture(scope="module")
def page(fans, tmp_path_factory):
    folder = tmp_path_factory.mktemp("html")
    path = folder / "tetrahedron.html"
    write_fan_html(fans["tetrahedron"], path)
    probed = folder / "probed.html"
    probed.write_text(path.read_text().replace("<head>", "<head>" + PROBE, 1))
    return path, probed


def test_3d_view_in_headless_chromium(chromium, page, fans, tmp_path):
    import json

    path, probed = page
    dom = _browser(chromium, probed, "--dump-dom").stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
    assert found, "the page did not finish loading in the browser"
    report = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert report["errors"] == []
    width, height = report["window"]
    assert report["plot"][0] >= 0.98 * width and report["plot"][1] >= 0.98 * height  # the view fills the window
    # the legend (a cone each, the simplex, the punctures' names) and the WebGL scene are in the DOM
    assert report["legend"] == len(fans["tetrahedron"].cones) + 2 and report["scene"] >= 1
    shot = tmp_path / "shot.png"
    _browser(chromium, path, f"--screenshot={shot}")
    data = shot.read_bytes()
    w, h, (raw,) = _png_rows(data)
    assert (w, h) == (1200, 900)
    assert len(set(raw[i:i + 3] for i in range(0, len(raw) - 3, 997))) > 20  # many colours: the cones are drawn


def test_section_view_in_headless_chromium(chromium, tmp_path):
    import hyperfan
    from hyperfan.surface import library

    cut = fan_section(hyperfan.secondary_fan(library.sphere(5)), barycentre_values(5, [4]))
    path = tmp_path / "section.html"
    write_fan_html(cut, path)
    probed = tmp_path / "probed.html"
    probed.write_text(path.read_text().replace("<head>", "<head>" + PROBE, 1))
    dom = _browser(chromium, probed, "--dump-dom").stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
    assert found and '"errors":[]' in found.group(1).replace("&quot;", '"')
    assert "w4 = 1/5" in dom  # the title says which section is drawn

"""The 3D HTML view in a real headless browser (Debian's ``chromium``; ``bash scripts/setup --peers``).

The page is loaded offline (``file://``, background networking off) through
:mod:`hyperfan.plot.browser`, as the gallery loads it.  A probe script put at the top of a copy of
the page records console errors and uncaught exceptions and, once plotly has drawn, the sizes of
the window and of the plot and the number of legend entries; it then clicks the legend's fold
button twice and records the legend after each click.  The browser's DOM is dumped and checked;
a screenshot is taken and must not be blank, down to its bottom rows (issue 17: headless
Chromium drew the page in a viewport shorter than the window and left a white band there).
"""

from __future__ import annotations

import json
import re

import pytest

from hyperfan.plot.browser import run_chromium, screenshot
from hyperfan.plot.fan3d import LEGEND_OPEN_UP_TO, SCENE_TINT, write_fan_html
from hyperfan.polyhedra.section import barycentre_values, fan_section

pytestmark = [pytest.mark.peer, pytest.mark.usefixtures("plotly_available")]

SIZE = (1200, 900)

PROBE = """<script>
window.__errors = [];
window.addEventListener('error', function (e) { window.__errors.push('uncaught: ' + e.message); });
(function () { var original = console.error; console.error = function () {
  window.__errors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); original.apply(console, arguments); }; })();
function legend() { return document.querySelectorAll('.legend .traces').length; }
function fold() { var button = document.querySelector('.updatemenu-button');
  if (button) { button.dispatchEvent(new MouseEvent('click', {bubbles: true})); } return !!button; }
window.addEventListener('load', function () { setTimeout(function () {
  var plot = document.querySelector('.plotly-graph-div'), box = plot ? plot.getBoundingClientRect() : {height: 0, width: 0};
  var report = {errors: window.__errors, window: [window.innerWidth, window.innerHeight], plot: [box.width, box.height],
    legend: legend(), scene: document.querySelectorAll('.gl-container canvas, #scene canvas, canvas').length};
  report.button = fold();
  setTimeout(function () { report.legend_after_one_click = legend(); fold();
    setTimeout(function () { report.legend_after_two_clicks = legend();
      var pre = document.createElement('pre'); pre.id = 'probe'; pre.textContent = JSON.stringify(report);
      document.body.appendChild(pre); }, 500); }, 500); }, 2500); });
</script>"""


def _probe(chromium: str, page, folder) -> tuple[dict, str]:
    """The probe's report on a copy of ``page``, and the dumped DOM."""
    probed = folder / ("probed-" + page.name)
    probed.write_text(page.read_text().replace("<head>", "<head>" + PROBE, 1))
    dom = run_chromium(chromium, probed, SIZE, "--dump-dom")
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
    assert found, "the page did not finish loading in the browser"
    return json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&")), dom


def _check_screenshot(page, png) -> None:
    """Not blank: many colours; and the scene's tint (or a cone) reaches the bottom rows."""
    from PIL import Image

    screenshot(page, png, SIZE)
    with Image.open(png) as image:
        rgb = image.convert("RGB")
        assert rgb.size == SIZE
        assert len(rgb.getcolors(maxcolors=1 << 20) or ()) > 20  # many colours: the cones are drawn
        width, height = rgb.size
        tint = tuple(int(SCENE_TINT[i:i + 2], 16) for i in (1, 3, 5))
        for y in range(height - 6, height):  # the bottom rows: the scene, not a white band
            row = [rgb.getpixel((x, y)) for x in range(0, width // 2)]
            assert sum(1 for p in row if p != (255, 255, 255)) > 0.9 * len(row), f"row {y} of the screenshot is white"
            assert tint in row


@pytest.fixture(scope="module")
def page(fans, tmp_path_factory):
    path = tmp_path_factory.mktemp("html") / "tetrahedron.html"
    write_fan_html(fans["tetrahedron"], path)
    return path


def test_3d_view_in_headless_chromium(chromium, page, fans, tmp_path):
    report, _ = _probe(chromium, page, tmp_path)
    assert report["errors"] == []
    width, height = report["window"]
    assert report["plot"][0] >= 0.98 * width and report["plot"][1] >= 0.98 * height  # the view fills the window
    # the legend (a cone each, the simplex, the punctures' names) and the WebGL scene are in the DOM
    cones = len(fans["tetrahedron"].cones)
    assert cones <= LEGEND_OPEN_UP_TO and report["legend"] == cones + 2 and report["scene"] >= 1
    # the legend folds: one click on the button hides it, the next shows it again
    assert report["button"] and report["legend_after_one_click"] == 0 and report["legend_after_two_clicks"] == cones + 2
    _check_screenshot(page, tmp_path / "shot.png")


def test_section_view_in_headless_chromium(chromium, tmp_path):
    """A long legend (171 cones) starts folded; the button opens it."""
    import hyperfan
    from hyperfan.surface import library

    cut = fan_section(hyperfan.secondary_fan(library.sphere(5)), barycentre_values(5, [4]))
    path = tmp_path / "section.html"
    write_fan_html(cut, path)
    report, dom = _probe(chromium, path, tmp_path)
    assert report["errors"] == [] and "w4 = 1/5" in dom  # the title says which section is drawn
    entries = len(cut.cones) + 3  # a cone each, the faces needing several flips, the simplex, the punctures
    assert len(cut.cones) > LEGEND_OPEN_UP_TO and report["legend"] == 0
    assert report["legend_after_one_click"] == entries and report["legend_after_two_clicks"] == 0
    _check_screenshot(path, tmp_path / "shot.png")

"""``import hyperfan`` needs no plotting library, and the CLI says how to install them."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

BLOCK = textwrap.dedent(
    """
    import sys
    class Blocker:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in ("matplotlib", "plotly", "numpy", "networkx", "scipy", "nbclient", "nbformat"):
                raise ImportError(f"{name} is blocked for this test")
            return None
    sys.meta_path.insert(0, Blocker())
    """
)


def _run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", BLOCK + textwrap.dedent(code)], cwd=ROOT, capture_output=True, text=True, timeout=120)


def test_import_hyperfan_without_plotting_libraries():
    result = _run(
        """
        import hyperfan, hyperfan.cli.main, hyperfan.plot, hyperfan.plot.fan_geometry, hyperfan.plot.surface_layout
        import hyperfan.plot.fan_pictures, hyperfan.plot.surface_pictures, hyperfan.plot.fan3d
        import hyperfan.plot.graphs, hyperfan.plot.planar_pictures, hyperfan.plot.statistics, hyperfan.polyhedra.section
        fan = hyperfan.secondary_fan(hyperfan.library.thrice_punctured_sphere())
        from hyperfan.plot.fan_geometry import FanSection
        assert sum(p.area for p in FanSection(fan).section_polygons()) == 1
        from hyperfan.polyhedra.section import fan_section
        five = hyperfan.secondary_fan(hyperfan.library.sphere(5))
        from fractions import Fraction
        assert len(fan_section(five, {4: Fraction(1, 5)}).cones) > 0  # the exact section needs no plotting library
        assert not any(m.split(".")[0] in ("matplotlib", "plotly", "networkx", "scipy") for m in sys.modules)
        print("ok")
        """
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "ok"


def test_import_hyperfan_does_not_load_plotting_even_when_installed():
    code = "import sys, hyperfan, hyperfan.cli.main; print(sorted(m for m in sys.modules if m.split('.')[0] in ('matplotlib', 'plotly', 'networkx')))"
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_cli_says_how_to_install_the_extra(tmp_path):
    result = _run(
        f"""
        from hyperfan.cli.main import main
        import hyperfan
        hyperfan.secondary_fan(hyperfan.library.thrice_punctured_sphere()).write({str(tmp_path / 'fan.json')!r})
        codes = [main(["plot", {str(tmp_path / 'fan.json')!r}, "-o", {str(tmp_path / 'fan.png')!r}]),
                 main(["draw", "examples/hexagonal_torus.json", "-o", {str(tmp_path / 'tri.png')!r}])]
        print(codes)
        """
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[2, 2]"
    assert result.stderr.count("pip install 'hyperfan[plot]'") == 2
    assert "hyperfan plot: error: this picture needs matplotlib" in result.stderr

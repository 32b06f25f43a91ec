"""The notebooks of ``notebooks/`` run, and their key numbers are the thesis' (section 5).

Each notebook ends with a cell printing ``RESULTS {json}``; the numbers asserted here are the
ones the thesis' figures show (or, where our choice of input differs, the ones the notebook
states).  Needs the ``notebook`` extra (nbclient, ipykernel); under CI a missing extra fails.
"""

from __future__ import annotations

import ast
import importlib
import json
import re
import sys
from pathlib import Path

import pytest
from optional_packages import require_module

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def _require(module: str):
    return require_module(module, "pip install 'hyperfan[notebook]' or bash scripts/setup")


@pytest.fixture(scope="module")
def kernel(tmp_path_factory):
    """One Jupyter kernel for all the notebooks (starting one costs seconds); each notebook
    begins with ``%reset -f`` so none sees another's variables.  The kernel is this very
    interpreter (``.venv/bin/python`` after ``bash scripts/setup``), whatever other kernels
    named ``python3`` the machine has (Debian's python3-ipykernel has one on /usr/bin/python3)."""
    _require("nbformat")
    _require("nbclient")
    _require("matplotlib")
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager

    specs = tmp_path_factory.mktemp("kernels")
    (specs / "python3").mkdir()
    argv = [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"]
    (specs / "python3" / "kernel.json").write_text(json.dumps({"argv": argv, "display_name": "Python 3", "language": "python"}))
    manager = KernelManager(kernel_name="python3", kernel_spec_manager=KernelSpecManager(kernel_dirs=[str(specs)]))
    manager.start_kernel(cwd=str(NOTEBOOKS))
    yield manager
    manager.shutdown_kernel(now=True)


def run_notebook(name: str, tmp_path: Path, kernel) -> dict:
    import nbformat
    from nbclient import NotebookClient

    notebook = nbformat.read(NOTEBOOKS / name, as_version=4)
    out = str(tmp_path).replace("\\", "/")
    notebook.cells.insert(0, nbformat.v4.new_code_cell(f"%reset -f\nimport os\nos.environ['HYPERFAN_NOTEBOOK_OUT'] = {out!r}"))
    NotebookClient(notebook, km=kernel, timeout=120, kernel_name="python3").execute()
    check_each_figure_shown_once(name, notebook)
    for output in notebook.cells[-1].get("outputs", []):
        for line in output.get("text", "").splitlines():
            if line.startswith("RESULTS "):
                return json.loads(line[len("RESULTS "):])
    raise AssertionError(f"{name} printed no RESULTS line")


FIGURE_SHOWN = re.compile(r"^(?!\s*[\w.]+\s*=[^=]).*\.figure\s*$")  # a cell whose value is "....figure" shows it


def check_each_figure_shown_once(name: str, notebook) -> None:
    """Issue 13: figures appeared twice (pyplot's inline display and the cell's value).  Every
    cell that ends in ``X.figure`` shows exactly one picture, no other cell shows one, and no
    picture appears twice in the notebook."""
    seen: dict[str, int] = {}
    for index, cell in enumerate(notebook.cells):
        if cell.cell_type != "code":
            continue
        images = [o["data"]["image/png"] for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
        lines = [line for line in cell.source.splitlines() if line.strip()]
        wanted = 1 if lines and FIGURE_SHOWN.match(lines[-1]) else 0
        assert len(images) == wanted, f"{name}, cell {index}: {len(images)} pictures shown, {wanted} displayed"
        for image in images:
            assert image not in seen, f"{name}: cell {index} shows the picture of cell {seen[image]} again"
            seen[image] = index


# The modules the docs call public (docs/architecture.md, "Public names").
PUBLIC_MODULES = ("hyperfan", "hyperfan.library", "hyperfan.io", "hyperfan.plot", "hyperfan.planar")


def notebook_code(path: Path) -> str:
    cells = json.loads(path.read_text())["cells"]
    lines = []
    for cell in cells:
        if cell["cell_type"] == "code":
            source = "".join(cell["source"])
            # IPython's magics and shell escapes are not Python
            lines.extend(line for line in source.splitlines() if not line.lstrip().startswith(("%", "!")))
    return "\n".join(lines)


def public_names(module: str) -> set[str]:
    return set(importlib.import_module(module).__all__)


def private_uses(code: str) -> list[str]:
    """What a piece of notebook code takes from hyperfan that the docs do not call public:
    an import from another module, a name its module does not export, an attribute ``_x``."""
    problems = []
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "hyperfan" and alias.name not in PUBLIC_MODULES:
                    problems.append(f"import {alias.name}")
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "hyperfan":
            if node.module not in PUBLIC_MODULES:
                problems.append(f"from {node.module}")
                continue
            for alias in node.names:
                if alias.name != "*" and alias.name not in public_names(node.module):
                    problems.append(f"from {node.module} import {alias.name}")
        elif isinstance(node, ast.Attribute):
            if node.attr.startswith("_") and not (node.attr.startswith("__") and node.attr.endswith("__")):
                problems.append(f"attribute {node.attr}")
            if isinstance(node.value, ast.Name) and node.value.id == "hyperfan" and node.attr not in public_names("hyperfan"):
                problems.append(f"hyperfan.{node.attr}")
        elif isinstance(node, ast.Name) and node.id.startswith("_") and node.id != "_" and not node.id.startswith("__"):
            problems.append(f"name {node.id}")
    return problems


@pytest.mark.parametrize("name", sorted(p.name for p in NOTEBOOKS.glob("*.ipynb")))
def test_notebooks_use_only_public_names(name):
    """Nothing private, and only from the modules the docs call public (issues 13, 14)."""
    assert private_uses(notebook_code(NOTEBOOKS / name)) == []


def test_the_public_names_check_catches_private_and_internal_names():
    code = (
        "import hyperfan\nfrom hyperfan.secondary.census import run_census\nimport hyperfan.cli.interactive\n"
        "from hyperfan.plot import _private\nx = hyperfan.secondary\ny = fan._cones\nfrom hyperfan import Session\n"
        "from hyperfan.library import *\nz = _hidden\n"
    )
    assert private_uses(code) == [
        "from hyperfan.secondary.census",
        "import hyperfan.cli.interactive",
        "from hyperfan.plot import _private",
        "hyperfan.secondary",
        "attribute _cones",
        "name _hidden",
    ]


def test_the_public_modules_export_what_they_promise():
    import hyperfan

    for module in PUBLIC_MODULES:
        names = public_names(module)
        assert names and not any(n.startswith("_") for n in names), module
        for name in names:
            assert getattr(importlib.import_module(module), name) is not None, (module, name)
    assert hyperfan.Session.__module__ == "hyperfan.cli.interactive"
    assert hyperfan.run_census.__module__ == "hyperfan.secondary.census"
    from hyperfan.library import hexagonal_torus

    assert hyperfan.library.hexagonal_torus is hexagonal_torus


def test_the_kernel_is_this_interpreter(kernel):
    import nbformat
    from nbclient import NotebookClient

    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("import sys; print(sys.executable)")])
    NotebookClient(notebook, km=kernel, timeout=60, kernel_name="python3").execute()
    assert notebook.cells[0].outputs[0]["text"].strip() == sys.executable


def test_every_notebook_is_tested():
    tested = {"00_tutorial.ipynb", "05_1_sphere.ipynb", "05_2_hexagonal_torus.ipynb", "05_3_higher_genus.ipynb",
              "05_4_four_punctures.ipynb", "06_census.ipynb"}
    assert {p.name for p in NOTEBOOKS.glob("*.ipynb")} == tested


def test_tutorial(tmp_path, kernel):
    r = run_notebook("00_tutorial.ipynb", tmp_path, kernel)
    assert r["cones"] == 4 and r["f_vector"] == [6, 9, 4]
    assert r["area_sum"] == "1" and r["polygons"] == 4 and r["triangles_drawn"] == 2
    assert (tmp_path / "tutorial-fan.png").stat().st_size > 0


def test_sphere_5_1(tmp_path, kernel):
    r = run_notebook("05_1_sphere.ipynb", tmp_path, kernel)
    assert r["cones"] == 4 and r["f_vector"] == [6, 9, 4]
    assert r["facet_marks"] == ["1", "1", "1"]  # figure 6: every facet one flip
    assert r["same_fan_for_all_lengths"] and r["triangulations"] == 4
    assert r["polygons"] == 4
    for figure in ("figure5.png", "figure6.png", "figure7.png"):
        assert (tmp_path / figure).exists()


def test_hexagonal_torus_5_2(tmp_path, kernel):
    r = run_notebook("05_2_hexagonal_torus.ipynb", tmp_path, kernel)
    assert r["standard_cones"] == 4 and r["standard_flips_per_facet"] == [3]
    assert r["figure10_cones"] == 13 and r["figure10_f_vector"] == [14, 26, 13]
    assert r["figure10_several"] == 7 and r["figure10_noncommuting"] == 4
    assert r["figure10_trivial_cones"] == 2  # maximal cones with two triangulations
    assert r["figure10_every_edge_same"] == [13]
    assert r["figure10_polygons"] == 13 and r["figure10_marks_above_one"] > 0
    assert r["figure12_cones"] == 82 and r["figure12_several"] == 0
    assert r["empty_cone_dim"] == 0
    assert r["same_facet_dims"] == [3] and r["different_facet_dims"] == [0]  # see the notebook: differs from the text


def test_higher_genus_5_3(tmp_path, kernel):
    r = run_notebook("05_3_higher_genus.ipynb", tmp_path, kernel)
    assert r["genus3_standard_cones"] == 4 and r["genus3_flips_per_facet"] == [7]
    assert r["genus3_one_perturbed_cones"] == 13  # the torus' perturbed fan
    assert r["genus2_standard"] == [38, 42] and r["genus4_standard"] == [114, 158]
    assert r["figure15_cones"] == 552 and r["figure15_several"] == 0
    assert r["figure16_cones"] == 308 and r["figure16_several"] == 0
    assert r["figure16_genus4_several"] == 0  # thesis: "the same pattern" works for genus four
    assert r["figure16_genus4_cones"] == 1142
    assert r["figure15_polygons"] == 552


def test_four_punctures_5_4(tmp_path, kernel):
    r = run_notebook("05_4_four_punctures.ipynb", tmp_path, kernel)
    assert r["tetrahedron_cones"] == 47 and r["tetrahedron_f_vector"] == [42, 132, 138, 47]
    assert r["tetrahedron_several"] == 0
    assert r["tetrahedron_central_cube"] == [7, 8, 6]
    assert r["tetrahedron_volume"] == "1" and r["tetrahedron_projection_symmetries"] == [6, 6, 6, 6]
    assert r["torus_cones"] == 18 and r["torus_f_vector"] == [18, 52, 53, 18] and r["torus_several"] == 25
    assert r["torus_projection_symmetries"] == [2, 2, 2, 2] and r["torus_projections_congruent"]
    assert r["figure17_segments"] == 132
    assert (tmp_path / "figure17.html").stat().st_size > 1_000_000  # plotly.js is inside


def test_census_and_the_questions_of_section_6(tmp_path, kernel):
    # Each statement of the notebook is asserted inside it; here the numbers it rests on.
    r = run_notebook("06_census.ipynb", tmp_path, kernel)
    assert r["rows"] == 33 and r["all_checked_polytopal"] and r["checked_polytopal"] >= 20  # question 4
    assert r["sphere3_f_vectors"] == ["6 9 4"]  # section 5.1: one fan for every decoration
    assert r["sphere4_generic_cones"] == [53] and r["sphere4_special_cones"] == 20
    assert all(len(counts) > 1 for counts in r["varying_generic"].values())  # generic fans are not unique
    assert r["generic_several_flips"] == 0  # asymmetry removes simultaneous flips (question 3)
    assert r["perturbed_seed1"] == [[53, 0]] * 3
    assert r["polymake_torus"] == [13, 4]
    # question 2: on the square torus, flips necessitate new flips at 8 crossings
    assert r["square_torus_crossings"] == {"exactly the weakly Delaunay edges": 42, "4 flips for 2 weakly Delaunay edges": 8}

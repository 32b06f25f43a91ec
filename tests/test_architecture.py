"""docs/architecture.md against the code, and the notebooks against the public names.

- every module path the architecture page names exists, and every layer imports at module
  level only the layers to its left (the one-way data flow the page describes);
- the notebooks import nothing private and only from the modules the docs call public.
"""

from __future__ import annotations

import ast
import importlib
import json
import re
from pathlib import Path

import pytest

import hyperfan

ROOT = Path(__file__).resolve().parent.parent
ARCHITECTURE = ROOT / "docs" / "architecture.md"

# The layers in the order of the data flow; a layer may import those before it.  The
# shared small modules (errors, cached, progress) may be imported by everyone.
LAYERS = ["numbers", "surface", "polyhedra", "secondary|planar", "io", "cli|plot|bench"]
SHARED = {"errors", "cached", "progress", "files"}

# The modules the docs call public (docs/architecture.md, "Public names").
PUBLIC_MODULES = ("hyperfan", "hyperfan.library", "hyperfan.io", "hyperfan.plot", "hyperfan.planar")


def named_paths(text: str) -> list[str]:
    return sorted(set(re.findall(r"`(hyperfan/[\w/]*(?:\.\w+)?)`", text)))


def test_every_path_the_architecture_page_names_exists():
    paths = named_paths(ARCHITECTURE.read_text())
    assert len(paths) >= 30, paths  # the page names the modules of every concept
    missing = [p for p in paths if not (ROOT / p).exists()]
    assert not missing, missing


def test_the_path_pattern_catches_a_missing_module():
    paths = named_paths("the builder: `hyperfan/polyhedra/no_such_module.py` and `hyperfan/io/`")
    assert paths == ["hyperfan/io/", "hyperfan/polyhedra/no_such_module.py"]
    assert not (ROOT / paths[1]).exists()


def test_the_readme_links_the_architecture_page_from_its_layout():
    readme = (ROOT / "README.md").read_text()
    layout = readme[readme.index("## Layout") :]
    assert "docs/architecture.md" in layout


def layer_of(package: str) -> int | None:
    for i, names in enumerate(LAYERS):
        if package in names.split("|"):
            return i
    return None


def top_level_imports(path: Path) -> set[str]:
    """The hyperfan modules a module imports when it is imported (not inside functions), as
    ``package.module`` (or ``package`` for a package itself or a module at the top)."""
    tree = ast.parse(path.read_text())
    relative = path.relative_to(ROOT / "hyperfan").parts
    found: set[str] = set()
    for node in tree.body:
        targets: list[list[str]] = []
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = list(relative[:-1])[: len(relative) - node.level]
                target = [*base, *(node.module.split(".") if node.module else [])]
                if target:
                    targets.append(target)
                else:  # from .. import x: a subpackage, or a name of the top-level package
                    targets.extend([a.name] for a in node.names if (ROOT / "hyperfan" / a.name).exists() or (ROOT / "hyperfan" / f"{a.name}.py").exists())
            elif node.module and node.module.startswith("hyperfan."):
                targets.append(node.module.split(".")[1:])
        elif isinstance(node, ast.Import):
            targets.extend(a.name.split(".")[1:] for a in node.names if a.name.startswith("hyperfan."))
        found.update(".".join(t[:2]) for t in targets)
    return found


# The atomic writer depends on nothing but the errors: every layer that writes a file may use
# it.  parallel.py writes the streamed fan file while reverse search runs (docs/architecture.md).
SHARED_MODULES = {"io.atomic"}
EXCEPTIONS = {("hyperfan/secondary/parallel.py", "io.stream")}


@pytest.mark.parametrize("package", sorted({p for names in LAYERS for p in names.split("|")}))
def test_each_layer_imports_only_the_layers_before_it(package):
    own = layer_of(package)
    wrong = []
    for path in sorted((ROOT / "hyperfan" / package).rglob("*.py")):
        where = str(path.relative_to(ROOT))
        for imported in top_level_imports(path):
            top = imported.split(".")[0]
            if top in SHARED or top == package or imported in SHARED_MODULES or (where, imported) in EXCEPTIONS:
                continue
            other = layer_of(top)
            if other is None or other >= own:
                wrong.append((where, imported))
    assert not wrong, wrong


def test_the_layer_check_sees_what_a_module_imports():
    imports = top_level_imports(ROOT / "hyperfan" / "planar" / "fan.py")
    assert {"polyhedra.fan_builder", "numbers.signs", "errors", "planar.points"} <= imports
    assert "plot" not in {i.split(".")[0] for i in imports}
    assert layer_of("plot") > layer_of("numbers") and layer_of("secondary") == layer_of("planar")


# -- the notebooks use public names only ---------------------------------------------------------

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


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
    """What a piece of notebook code takes from hyperfan that the docs do not call public."""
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
    return problems


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 6


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_a_notebook_imports_only_public_names(path):
    assert private_uses(notebook_code(path)) == []


def test_the_check_catches_private_and_internal_names():
    code = (
        "import hyperfan\nfrom hyperfan.secondary.census import run_census\nimport hyperfan.cli.interactive\n"
        "from hyperfan.plot import _private\nx = hyperfan.secondary\ny = fan._cones\nfrom hyperfan import Session\n"
    )
    assert private_uses(code) == [
        "from hyperfan.secondary.census",
        "import hyperfan.cli.interactive",
        "from hyperfan.plot import _private",
        "hyperfan.secondary",
        "attribute _cones",
    ]


def test_the_public_modules_export_what_they_promise():
    for module in PUBLIC_MODULES:
        names = public_names(module)
        assert names and not any(n.startswith("_") for n in names), module
        for name in names:
            assert getattr(importlib.import_module(module), name) is not None, (module, name)
    assert hyperfan.Session.__module__ == "hyperfan.cli.interactive"
    assert hyperfan.run_census.__module__ == "hyperfan.secondary.census"
    from hyperfan.library import hexagonal_torus

    assert hyperfan.library.hexagonal_torus is hexagonal_torus

"""docs/architecture.md against the code, and the notebooks against the public names.

Every module path the architecture page names exists, and every layer imports at module
level only the layers to its left (the one-way data flow the page describes).  That the
notebooks use only the public names the page lists: ``tests/notebooks/test_notebooks.py``.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
ARCHITECTURE = ROOT / "docs" / "architecture.md"

# The layers in the order of the data flow; a layer may import those before it.  The
# shared small modules (errors, cached, progress, limits) may be imported by everyone.
LAYERS = ["numbers", "surface", "polyhedra", "secondary|planar", "io", "cli|plot|bench"]
SHARED = {"errors", "cached", "progress", "limits"}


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

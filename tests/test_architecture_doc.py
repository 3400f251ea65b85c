"""docs/architecture.md names only code that exists, and the layers it draws are the imports' layers.

Every `backticked` path (`relviz/view.py`, `shaders/`), path with a definition
(`relviz/view.py:View.from_scene`, `shaders/physics.glsl:ray_energy`) or dotted name starting with
relviz (`relviz.Renderer`) is followed from the repository root to its file and, through the file's
syntax tree (Python) or its function definitions (GLSL), to the name: the page cannot rot silently.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "architecture.md"
TOP_FOLDERS = ("relviz/", "shaders/", "tests/", "docs/", "data/", "examples/", "lessons/")
PATH = re.compile(r"^(?P<path>[\w./-]+?)(?::(?P<name>[A-Za-z_]\w*(?:\.[A-Za-z_]\w*)*))?$")
DOTTED = re.compile(r"^relviz(?:\.[A-Za-z_]\w*)+$")


def references(text: str) -> list[tuple[int, str]]:
    """(line number, reference) of every backticked path or relviz dotted name in `text`."""
    found = []
    for number, line in enumerate(text.splitlines(), start=1):
        for span in re.findall(r"`([^`\s]+)`", line):
            if span.startswith(TOP_FOLDERS) or DOTTED.match(span):
                found.append((number, span))
    return found


def _defined(body, name: str):
    """The node of `body` (statements) that defines `name`: def, class, assignment or import."""
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and node.name == name:
            return node
        if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == name for t in node.targets):
            return node
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and node.target.id == name:
            return node
        if isinstance(node, ast.ImportFrom) and any((a.asname or a.name) == name for a in node.names):
            return node
    return None


def _module_file(dotted: str) -> Path | None:
    base = ROOT / Path(*dotted.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _lazy_target(tree: ast.Module, name: str) -> str | None:
    """The module a PEP 562 table (a module-level dict literal of name → "relviz.module") gives for name."""
    for node in tree.body:
        value = node.value if isinstance(node, (ast.Assign, ast.AnnAssign)) else None
        if isinstance(value, ast.Dict):
            for key, target in zip(value.keys, value.values):
                if isinstance(key, ast.Constant) and key.value == name and isinstance(target, ast.Constant):
                    return target.value
    return None


def python_problem(path: Path, names: list[str], hops: int = 4) -> str | None:
    """Why `names` (a chain such as ["View", "from_scene"]) is not defined in the Python file, or None.
    A name imported from another relviz module is followed there (`hops` at most)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    node = _defined(tree.body, names[0])
    if node is None:
        lazy = _lazy_target(tree, names[0])
        if lazy and hops and _module_file(lazy):
            return python_problem(_module_file(lazy), names, hops - 1)
        return f"{names[0]} is not defined in {path.relative_to(ROOT)}"
    if isinstance(node, ast.ImportFrom):
        source = _module_file(node.module or "") if node.level == 0 else None
        if source is None or not hops:
            return None if len(names) == 1 else f"cannot follow {names[0]} out of {path.relative_to(ROOT)}"
        original = next(a.name for a in node.names if (a.asname or a.name) == names[0])
        return python_problem(source, [original, *names[1:]], hops - 1)
    for name in names[1:]:
        if not isinstance(node, ast.ClassDef):
            return f"{node_name(node)} in {path.relative_to(ROOT)} is not a class, so has no {name}"
        inner = _defined(node.body, name)
        if inner is None:
            return f"{name} is not defined in class {node.name} of {path.relative_to(ROOT)}"
        node = inner
    return None


def node_name(node) -> str:
    return getattr(node, "name", type(node).__name__)


def glsl_problem(path: Path, name: str) -> str | None:
    """Why GLSL function `name` is not defined in the file (a line `type name(`, macros included), or None."""
    definition = re.compile(rf"^\s*\w+\s+{re.escape(name)}\s*\(", re.MULTILINE)
    return None if definition.search(path.read_text(encoding="utf-8")) else \
        f"no GLSL function {name} in {path.relative_to(ROOT)}"


def problem(reference: str) -> str | None:
    """Why `reference` does not lead from the repository root to what it names, or None."""
    if DOTTED.match(reference):
        parts = reference.split(".")
        for cut in range(len(parts), 0, -1):
            module = _module_file(".".join(parts[:cut]))
            if module is not None:
                rest = parts[cut:]
                return python_problem(module, rest) if rest else None
        return f"no module for {reference}"
    match = PATH.match(reference)
    if match is None:
        return f"cannot read {reference!r} as path[:name]"
    path = ROOT / match["path"]
    if not path.exists():
        return f"{match['path']} does not exist"
    if match["name"] is None:
        return None
    if path.suffix == ".py":
        return python_problem(path, match["name"].split("."))
    if path.suffix == ".glsl":
        return glsl_problem(path, match["name"])
    return f"{match['path']} is not Python or GLSL, so cannot hold {match['name']}"


def test_every_reference_in_the_architecture_page_leads_to_its_code():
    found = references(DOC.read_text(encoding="utf-8"))
    assert len(found) > 150  # the parser reads the page's references, not none of them
    problems = [f"docs/architecture.md:{line}: `{ref}`: {why}" for line, ref in found if (why := problem(ref))]
    assert not problems, "\n".join(problems)


def test_the_page_names_every_layer_and_every_glsl_twin():
    found = {ref for _, ref in references(DOC.read_text(encoding="utf-8"))}
    for package in ("relviz/physics/", "relviz/scene/", "relviz/render/", "relviz/gui/", "relviz/figures/"):
        assert package in found
    physics_glsl = (ROOT / "shaders" / "physics.glsl").read_text(encoding="utf-8")
    functions = re.findall(r"^\w+\s+(\w+)\s*\(", physics_glsl, re.MULTILINE)
    assert functions and {f"shaders/physics.glsl:{f}" for f in functions} <= found


@pytest.mark.parametrize("reference, why", [
    ("relviz/view.py:View.from_scen", "from_scen is not defined in class View"),
    ("relviz/viewy.py", "does not exist"),
    ("relviz/physics/rays.py:sky_azimut", "sky_azimut is not defined"),
    ("relviz/render/gl.py:read_rgb.x", "is not a class"),
    ("shaders/physics.glsl:ray_energi", "no GLSL function ray_energi"),
    ("relviz.physics.rays.sky_azimuth_", "sky_azimuth_ is not defined"),
    ("relviz.Rendrer", "Rendrer is not defined"),
    ("relviz.scene.Scene.validat", "validat is not defined in class Scene"),
    ("tests/render/test_glsl_parity.py:test_aberate", "test_aberate is not defined"),
])
def test_a_misspelt_reference_is_caught(reference, why):
    assert why in (problem(reference) or "")


@pytest.mark.parametrize("reference", [
    "relviz.Renderer", "relviz.scene.Scene.validate", "relviz/scene/model.py:Scene.with_changes",
    "shaders/physics.glsl:aberrate", "relviz/physics/optics.py:Rays.one_plus_z_kin", "shaders/",
])
def test_a_right_reference_passes(reference):
    assert problem(reference) is None


# -- the layers of the page's diagram: an import may only go to its own layer or one below ------

LAYERS = [
    {"physics", "sky.catalog", "colour", "resources", "outputs", "fonts", "quadrature", "i18n", "__init__"},
    {"scene"},
    {"view", "probe", "sky.named", "teaching"},
    {"render", "sky.labels"},
    {"gui", "figures", "movie", "bench"},
    {"cli", "__main__"},
]
# The two wings are placed module by module: the sky's catalogue is data, its named objects a view's,
# its labels a renderer's; the teaching wing (lessons, questions, glossary, progress, worksheet) is one.
WINGS = {"sky"}


def layer_of(module: str) -> int:
    """The rank of relviz.X... (relviz.X.Y for a wing in WINGS) in LAYERS."""
    parts = module.split(".")
    top = parts[1] if len(parts) > 1 else "__init__"
    if top in WINGS and len(parts) > 2:
        top = f"{top}.{parts[2]}"
    ranks = [rank for rank, names in enumerate(LAYERS) if top in names]
    assert ranks, f"{module} is in no layer of docs/architecture.md: place it there and in LAYERS"
    return ranks[0]


def relviz_imports(source: str) -> list[str]:
    """The relviz modules a module's source imports (absolute imports; the code uses no relative ones)."""
    names = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            assert node.level == 0, "relative import"
            names.append(node.module)
        elif isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
    return [name for name in names if name == "relviz" or name.startswith("relviz.")]


def upward_imports(sources: dict[str, str]) -> list[str]:
    """"A imports B" for each import (module name → source) of a layer above the importer's."""
    return [f"{module} imports {target}" for module, source in sources.items()
            for target in relviz_imports(source) if target != "relviz" and layer_of(target) > layer_of(module)]


def test_no_module_imports_a_layer_above_its_own():
    sources = {".".join(path.relative_to(ROOT).with_suffix("").parts): path.read_text(encoding="utf-8")
               for path in sorted((ROOT / "relviz").rglob("*.py"))}
    assert len(sources) > 50
    upward = upward_imports(sources)
    assert not upward, "\n".join(upward)


def test_the_layer_check_sees_an_upward_import():
    sources = {"relviz.physics.optics": "import numpy\nfrom relviz.physics.rays import ray_origin",
               "relviz.scene.model": "from relviz.render.gl import Renderer",
               "relviz.view": "import relviz.gui.model",
               "relviz.gui.plots": "from relviz.teaching.lessons import Lesson"}
    assert upward_imports(sources) == ["relviz.scene.model imports relviz.render.gl",
                                       "relviz.view imports relviz.gui.model"]

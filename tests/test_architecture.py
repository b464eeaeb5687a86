"""The shape of the package: layers, arrows, names, light import, no stray references.

The import graph of ``lg_avc`` is built from the source with :mod:`ast` (every
``import`` and ``from ... import`` that names an ``lg_avc`` module, at module
level or inside a function), so the checks do not depend on what happens to be
imported at run time.
"""

from __future__ import annotations

import ast
import functools
import importlib
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path


ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "lg_avc"

#: Layers, lowest first: a module may import modules of its own layer or below.
LAYERS = ("assumptions", "core", "studies", "audit", "presentation")

def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def layer(module: str) -> int | None:
    parts = module.split(".")
    return LAYERS.index(parts[1]) if len(parts) > 1 and parts[1] in LAYERS else None


def imports(module: str) -> list[tuple[str, bool]]:
    """``(imported lg_avc module, inside a function)`` for every import of ``module``."""
    path = MODULES[module]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            nested = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
            if isinstance(child, ast.Import):
                out.extend((a.name, nested) for a in child.names if a.name.startswith("lg_avc"))
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = package.split(".")[: len(package.split(".")) - child.level + 1]
                    target = ".".join(base + ([child.module] if child.module else []))
                else:
                    target = child.module or ""
                if target.startswith("lg_avc"):
                    for a in child.names:
                        sub = f"{target}.{a.name}"
                        out.append((sub if sub in MODULES else target, nested))
            visit(child, nested)

    visit(tree, False)
    return out


GRAPH = {m: sorted({t for t, _ in imports(m) if t != m}) for m in MODULES}


def test_the_import_graph_has_no_cycle():
    state: dict[str, int] = {}
    cycles = []

    def dfs(node, stack):
        state[node] = 1
        stack.append(node)
        for nxt in GRAPH.get(node, ()):
            if state.get(nxt) == 1:
                cycles.append(" -> ".join(stack[stack.index(nxt):] + [nxt]))
            elif nxt in GRAPH and state.get(nxt) is None:
                dfs(nxt, stack)
        stack.pop()
        state[node] = 2

    for m in GRAPH:
        if m not in state:
            dfs(m, [])
    assert not cycles, cycles


def test_every_arrow_points_down_or_sideways():
    upward = [f"{m} -> {t}" for m, targets in GRAPH.items() for t in targets
              if layer(m) is not None and layer(t) is not None and layer(t) > layer(m)]
    assert not upward, upward


def test_no_lg_avc_import_hides_in_a_function():
    hidden = [f"{m} imports {t} inside a function" for m in MODULES
              for t, nested in imports(m) if nested]
    assert not hidden, hidden


def test_no_module_is_imported_by_a_string():
    for module, path in MODULES.items():
        text = path.read_text(encoding="utf-8")
        assert "importlib" not in text and "__import__" not in text, module


def test_sympy_is_used_only_in_the_audit():
    for module, path in MODULES.items():
        if layer(module) is not None and layer(module) < LAYERS.index("audit"):
            tree = ast.parse(path.read_text(encoding="utf-8"))
            names = [a.name for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))
                     for a in (n.names if isinstance(n, ast.Import) else [ast.alias(n.module or "")])]
            assert not any(n.split(".")[0] == "sympy" for n in names), module


def test_every_module_says_what_it_holds():
    for module, path in MODULES.items():
        text = path.read_text(encoding="utf-8")
        doc = ast.get_docstring(ast.parse(text))
        assert doc and len(doc.split()) >= 5, f"{module}: no opening docstring"


@functools.cache
def public_definitions() -> dict[str, list[str]]:
    """Public top-level name -> the modules that define it (re-exports excluded)."""
    where = defaultdict(list)
    for module, path in MODULES.items():
        if path.name == "__init__.py":
            continue
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            names = []
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                names = [node.name]
            elif isinstance(node, ast.Assign):
                names = [t.id for t in node.targets if isinstance(t, ast.Name)]
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                names = [node.target.id]
            for name in names:
                if not name.startswith("_"):
                    where[name].append(module)
    return where


def test_no_public_name_has_two_homes():
    twice = {name: mods for name, mods in public_definitions().items() if len(mods) > 1}
    assert not twice, twice


def test_every_public_name_is_in_its_modules_all():
    definitions = public_definitions()
    for module, path in MODULES.items():
        if path.name == "__init__.py":
            continue
        declared = getattr(importlib.import_module(module), "__all__", None)
        assert declared is not None, f"{module} has no __all__"
        defined = [n for n, mods in definitions.items() if module in mods]
        assert sorted(set(defined) - set(declared)) == [], module
        assert sorted(set(declared) - set(defined)) == [], module


def run(code: str) -> dict:
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=ROOT)
    return json.loads(out.stdout)


def test_import_lg_avc_is_light_and_the_studies_do_not_need_sympy():
    got = run("import sys, json, lg_avc\n"
              "light = {m: m in sys.modules for m in ('matplotlib.pyplot', 'sympy', 'control')}\n"
              "import lg_avc.studies.cancellation, lg_avc.studies.quarter_car, "
              "lg_avc.studies.case_study, lg_avc.studies.methodology\n"
              "print(json.dumps({'light': light, 'studies_sympy': 'sympy' in sys.modules}))")
    assert got["light"] == {"matplotlib.pyplot": False, "sympy": False, "control": False}
    assert got["studies_sympy"] is False


def test_packages_hold_no_code_and_re_export_nothing():
    """Modules are imported by name (``from lg_avc.core import avc``): a package's
    ``__init__`` is its docstring (and the version, at the top)."""
    for module, path in MODULES.items():
        if path.name != "__init__.py":
            continue
        body = ast.parse(path.read_text(encoding="utf-8")).body[1:]
        assert all(isinstance(n, ast.Assign) and [t.id for t in n.targets] == ["__version__"]
                   for n in body), module

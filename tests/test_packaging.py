"""requirements.txt and environment.yml pin the same versions; the package installs."""

import ast
import re
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def requirement_pins():
    pins, direct, section = {}, set(), "direct"
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        if line.startswith("# Everything"):
            section = "transitive"
        line = line.split("#")[0].strip()
        if not line:
            continue
        match = re.fullmatch(r"([A-Za-z0-9_.\-]+)==([A-Za-z0-9_.+\-]+)", line)
        assert match, f"requirements.txt line {line!r} is not an exact '==' pin"
        name = match[1].lower().replace("_", "-")
        pins[name] = match[2]
        if section == "direct":
            direct.add(name)
    return pins, direct


def conda_pins():
    pins, in_deps = {}, False
    for line in (ROOT / "environment.yml").read_text().splitlines():
        if line.startswith("dependencies:"):
            in_deps = True
            continue
        match = re.fullmatch(r"  - ([A-Za-z0-9_.\-]+)=([A-Za-z0-9_.+\-]+)", line)
        if in_deps and match:
            pins[match[1].lower().replace("_", "-")] = match[2]
    return pins


def test_requirements_are_exact_pins_of_what_we_import():
    pins, direct = requirement_pins()
    for name in ("control", "slycot", "numpy", "scipy", "matplotlib", "jupyterlab", "nbval",
                 "pytest", "ipykernel", "nbclient", "nbconvert", "sympy", "ipywidgets"):
        assert name in direct, f"{name} is not a pinned direct requirement"
    assert pins["control"] == "0.10.2"


def test_environment_yml_agrees_with_requirements():
    pins, direct = requirement_pins()
    conda = conda_pins()
    assert conda.pop("python").startswith("3.11")
    assert set(conda) == direct, "environment.yml and the direct requirements list different packages"
    for name, version in conda.items():
        assert pins[name] == version, f"{name}: environment.yml {version} != requirements.txt {pins[name]}"


@pytest.mark.parametrize("name", ["control", "numpy", "scipy", "matplotlib", "sympy", "nbval"])
def test_installed_versions_are_the_pinned_ones(name):
    pins, _ = requirement_pins()
    assert metadata.version(name) == pins[name]


def test_slycot_is_available_to_python_control():
    import control

    assert control.slycot_check()


def test_pyproject_declares_every_package_lg_avc_imports():
    """``pip install .`` alone must give lg_avc what it imports (ipywidgets for the explorer)."""
    declared = {re.split(r"[<>=!~ \[]", d)[0].lower().replace("_", "-")
                for d in tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]}
    imported = set()
    for path in (ROOT / "lg_avc").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                imported |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                imported.add(node.module.split(".")[0])
    third_party = {m for m in imported if m != "lg_avc" and m not in sys.stdlib_module_names}
    distribution = {"PIL": "pillow"}          # import name -> the name pip installs
    names = {distribution.get(m, m).replace("_", "-").lower() for m in third_party}
    missing = sorted(names - declared)
    assert not missing, f"imported by lg_avc but not in pyproject.toml's dependencies: {missing}"

"""``import oscillation`` loads numpy only: sympy, matplotlib, scipy and control load on use."""

from __future__ import annotations

import ast
import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

HEAVY = ("sympy", "matplotlib", "scipy", "control")


def _loaded_after(code: str) -> list[str]:
    script = f"import sys, json\n{code}\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run(
        [sys.executable, "-c", script], check=True, capture_output=True, text=True
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_import_is_light():
    """A fresh interpreter: none of the heavy packages is in sys.modules."""
    modules = _loaded_after("import oscillation")
    heavy = [m for m in modules if m.split(".")[0] in HEAVY]
    assert heavy == []


def test_numeric_use_stays_light():
    """Time and frequency responses use numpy only (no scipy, sympy, control)."""
    code = (
        "import oscillation as osc\n"
        "s = osc.Oscillator(1, 0.5, 2)\n"
        "s.response([0.0, 1.0], 1, 0, osc.Pulse(width=0.2, at=0.1) + osc.Harmonic(1, 1.4))\n"
        "s.velocity([1.0], force=osc.Step())\n"
        "s.frequency_response([1.0]); s.peak_amplitude(); s.half_power_band()\n"
        "s.steady_state(osc.Harmonic(1, 2))(1.0)"
    )
    modules = _loaded_after(code)
    assert [m for m in modules if m.split(".")[0] in HEAVY] == []


@pytest.mark.slow  # a fresh interpreter importing scipy and python-control
def test_heavy_packages_load_on_first_use():
    """The callable-force path loads scipy; to_control loads control."""
    code = (
        "import oscillation as osc\n"
        "s = osc.Oscillator(1, 0.5, 2)\n"
        "s.response([1.0], force=lambda t: 1.0)\n"
        "s.to_control()"
    )
    modules = _loaded_after(code)
    assert "scipy" in modules
    assert "control" in modules


# The layers of CONTRIBUTING.md, lowest first. A module may import from its own layer
# and the layers below; the rules below are checked on the source (every import
# statement, also those inside functions, which is how heavy packages load on use).
PARAMETERS = {"model", "_facade", "forcing", "_numbers", "_optional", "_near_critical", "_docs"}
#: The pictures are the two picture packages and the applications on top of them.
PICTURES = {"plots", "animation", "figures", "cli", "_cli_options", "explore"}
PACKAGE = Path(__file__).resolve().parents[1] / "pkg" / "oscillation"
#: Every other module or package at the top of the folder is numeric (found, not listed).
NUMERIC = {
    info.name
    for info in pkgutil.iter_modules([str(PACKAGE)])
    if info.name not in PARAMETERS | PICTURES | {"symbolic", "lti", "__main__"}
}


def _imports(module: str) -> tuple[set[str], set[str]]:
    """(everything the module's files import anywhere, what they import at module level).

    Names are top-level packages (``sympy``) or, for the package's own modules,
    ``oscillation.<module>``. A package (``symbolic/``) is all its files together.
    """
    files = [PACKAGE / f"{module}.py"] if (PACKAGE / f"{module}.py").is_file() else []
    files += sorted((PACKAGE / module).glob("*.py")) if (PACKAGE / module).is_dir() else []
    anywhere: set[str] = set()
    top: set[str] = set()
    for path in files:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names = _imported(node)
            anywhere |= names
            if node in tree.body:
                top |= names
    return anywhere, top


def _imported(node: ast.AST) -> set[str]:
    if isinstance(node, ast.Import):
        return {alias.name.split(".")[0] for alias in node.names}
    if not isinstance(node, ast.ImportFrom):
        return set()
    if node.level == 0:
        return {(node.module or "").split(".")[0]}
    if node.module:  # from .plots import x; from ..model import y (inside a subpackage)
        return {f"oscillation.{node.module.split('.')[0]}"}
    return {f"oscillation.{alias.name}" for alias in node.names}  # from . import plots


def _ours(names: set[str]) -> set[str]:
    return {n.removeprefix("oscillation.") for n in names if n.startswith("oscillation.")}


def _existing(modules: set[str]) -> list[str]:
    return sorted(m for m in modules if (PACKAGE / f"{m}.py").is_file() or (PACKAGE / m).is_dir())


@pytest.mark.parametrize("module", _existing(PARAMETERS | NUMERIC))
def test_numeric_layers_never_draw_and_load_no_heavy_package_at_import(module):
    """Parameters and solutions: no matplotlib, no picture module, anywhere; sympy, scipy,
    control and the symbolic layer only inside the function that needs them."""
    anywhere, top = _imports(module)
    assert "matplotlib" not in anywhere
    assert not _ours(anywhere) & PICTURES
    assert not top & {"sympy", "scipy", "control"}
    assert not _ours(top) & {"symbolic", "lti"}
    if module in PARAMETERS:
        assert not _ours(top) & (NUMERIC | {"symbolic", "lti"})


@pytest.mark.parametrize("module", _existing({"symbolic", "lti"}))
def test_symbolic_and_control_layers_never_draw(module):
    anywhere, top = _imports(module)
    assert "matplotlib" not in anywhere
    assert not _ours(anywhere) & PICTURES
    if module == "lti":
        assert "sympy" not in anywhere
        assert "control" not in top  # imported on first use


def test_layer_lists_name_existing_modules():
    """The layers follow the folder: the named modules exist and the numeric ones are found."""
    modules = {info.name for info in pkgutil.iter_modules([str(PACKAGE)])}
    assert PARAMETERS | PICTURES | {"symbolic", "lti"} <= modules
    assert {"response", "sampled", "frequency", "energy", "stepinfo", "identify"} <= NUMERIC
